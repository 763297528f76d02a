// Geometry kernels on the shared real body (../shared/bodies; skipped when absent): heat-method distances against
// the lengths of traced shortest paths (two independent methods), path invariants, BVH projection.
#include "core/geodesic/heat_geodesics.h"
#include "core/mesh/bvh.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/surface_path.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

using namespace stylevo;

namespace {

// "" when the path satisfies the invariants, else what is wrong.
std::string checkPath(const Body& body, const SurfacePolyline& p, const SurfacePoint& a, const SurfacePoint& b) {
  if (p.empty()) return "empty";
  for (size_t i = 0; i < p.size(); ++i) {
    for (const Eigen::Vector3d& bc : {p[i].a, p[i].b})
      if (bc.minCoeff() < 0.0 || bc.maxCoeff() > 1.0 || std::abs(bc.sum() - 1.0) > 1e-12)
        return "segment " + std::to_string(i) + " leaves its face";
    if (i > 0 && (body.position(p[i - 1].end()) - body.position(p[i].start())).norm() > 1e-9)
      return "gap before segment " + std::to_string(i);
  }
  if ((body.position(p.front().start()) - body.position(a)).norm() > 1e-9) return "does not start at a";
  if ((body.position(p.back().end()) - body.position(b)).norm() > 1e-9) return "does not end at b";
  return "";
}

double maxEdgeSlope(const Body& body, const Eigen::VectorXd& d) {
  double worst = 0.0;
  for (int f = 0; f < body.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = body.faces()(f, k), j = body.faces()(f, (k + 1) % 3);
      worst = std::max(worst, std::abs(d(i) - d(j)) / (body.positions().row(i) - body.positions().row(j)).norm());
    }
  return worst;
}

} // namespace

TEST(RealBodyGeodesics, HeatDistancesAgreeWithShortestPathsOnTheRemeshedBody) {
  const std::string path = test::sharedBodyPath();
  if (path.empty()) GTEST_SKIP() << "shared body not present";
  LoadOptions options;
  options.remeshEdge = 1.0;
  const Body body = loadBody(path, options).body;
  const HeatGeodesicSolver solver(body);
  const SurfacePathTracer tracer(body);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> vertex(0, body.numVertices() - 1);
  double worstRel = 0.0, sumRel = 0.0, worstSlope = 0.0;
  int n = 0;
  for (int s = 0; s < 3; ++s) {
    const int src = vertex(rng);
    const Eigen::VectorXd d = solver.distance({body.vertexPoint(src)});
    ASSERT_TRUE(d.allFinite());
    EXPECT_LT(d(src), 0.3 * body.meanEdgeLength());
    worstSlope = std::max(worstSlope, maxEdgeSlope(body, d));
    for (int i = 0; i < 40; ++i) {
      const int t = vertex(rng);
      if (t == src) continue;
      const SurfacePolyline p = tracer.shortestPath(body.vertexPoint(src), body.vertexPoint(t));
      ASSERT_EQ(checkPath(body, p, body.vertexPoint(src), body.vertexPoint(t)), "") << src << " -> " << t;
      const double len = polylineLength(body, p);
      // Every surface path is at least as long as the straight chord.
      EXPECT_GE(len, (body.positions().row(src) - body.positions().row(t)).norm() - 1e-9);
      if (len < 5.0) continue;
      const double rel = std::abs(d(t) - len) / len;
      worstRel = std::max(worstRel, rel);
      sumRel += rel;
      ++n;
    }
  }
  std::printf("remeshed real body (%d vertices): heat vs traced path over %d pairs: mean rel %.4f, max rel %.4f; max "
              "edge slope %.3f\n",
              body.numVertices(), n, sumRel / n, worstRel, worstSlope);
  EXPECT_LT(sumRel / n, 0.02);
  EXPECT_LT(worstRel, 0.06);
  EXPECT_LT(worstSlope, 1.5);
}

TEST(RealBodyGeodesics, KernelsStayValidOnTheRawScan) {
  // The raw mesh has needles (angles up to 172 degrees), folds and negative cotan weights: the kernels must still
  // give valid, finite results.
  const std::string path = test::sharedBodyPath();
  if (path.empty()) GTEST_SKIP() << "shared body not present";
  const Body body = loadBody(path).body;
  const SurfacePathTracer tracer(body);
  const FaceBvh bvh(body);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> face(0, body.numFaces() - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    Eigen::Vector3d ba(u(rng), u(rng), u(rng)), bb(u(rng), u(rng), u(rng));
    const SurfacePoint a(face(rng), ba / ba.sum()), b(face(rng), bb / bb.sum());
    const SurfacePolyline p = tracer.path(a, b);
    ASSERT_EQ(checkPath(body, p, a, b), "") << "pair " << i;
    // Projecting a surface point finds it again.
    const ClosestPoint cp = bvh.closestPoint(body.position(a));
    EXPECT_LT(cp.distance, 1e-9);
  }
  const HeatGeodesicSolver solver(body);
  EXPECT_GT(solver.intrinsicFlips(), 0);
  const Eigen::VectorXd d = solver.distance({body.vertexPoint(0)});
  ASSERT_TRUE(d.allFinite());
  // Against traced paths, looser than on the remeshed body (measured: mean 0.5-1.6 %, max 8 %).
  std::uniform_int_distribution<int> vertex(0, body.numVertices() - 1);
  double sumRel = 0.0, worstRel = 0.0;
  int n = 0;
  for (int i = 0; i < 60; ++i) {
    const int t = vertex(rng);
    const double len = polylineLength(body, tracer.shortestPath(body.vertexPoint(0), body.vertexPoint(t)));
    if (len < 5.0) continue;
    const double rel = std::abs(d(t) - len) / len;
    sumRel += rel;
    worstRel = std::max(worstRel, rel);
    ++n;
  }
  std::printf("raw scan: heat vs traced path over %d pairs: mean rel %.4f, max rel %.4f\n", n, sumRel / n, worstRel);
  EXPECT_LT(sumRel / n, 0.03);
  EXPECT_LT(worstRel, 0.12);
  EXPECT_GE(d.minCoeff(), 0.0);
  // Farther than the chord, less than a body height and a half.
  const Eigen::Vector3d p0 = body.positions().row(0).transpose();
  int belowChord = 0;
  for (int i = 0; i < body.numVertices(); ++i)
    if (d(i) < 0.9 * (body.positions().row(i).transpose() - p0).norm() - 1.0) ++belowChord;
  EXPECT_LT(belowChord, body.numVertices() / 100);
  EXPECT_LT(d.maxCoeff(), 1.5 * (body.bboxMax() - body.bboxMin()).maxCoeff());
}
