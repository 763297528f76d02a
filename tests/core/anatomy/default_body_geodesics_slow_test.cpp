// Heat-method distances on the generated default body (the template moved by generate()) against the lengths of
// traced shortest paths: the template's triangle quality is what keeps the two in agreement.
#include "core/anatomy/body_generator.h"
#include "core/geodesic/heat_geodesics.h"
#include "core/mesh/surface_path.h"
#include "support/bodies.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace stylevo {
namespace {

struct Agreement {
  double mean = 0, worst = 0;
  int pairs = 0;
};

Agreement heatVersusPaths(const Body& body, unsigned seed) {
  const HeatGeodesicSolver solver(body);
  const SurfacePathTracer tracer(body);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> vertex(0, body.numVertices() - 1);
  Agreement a;
  double sum = 0;
  for (int s = 0; s < 3; ++s) {
    const int src = vertex(rng);
    const Eigen::VectorXd d = solver.distance({body.vertexPoint(src)});
    EXPECT_TRUE(d.allFinite());
    for (int i = 0; i < 40; ++i) {
      const int t = vertex(rng);
      const SurfacePolyline p = tracer.shortestPath(body.vertexPoint(src), body.vertexPoint(t));
      if (p.empty()) continue;
      const double len = polylineLength(body, p);
      if (len < 5.0) continue;
      const double rel = std::abs(d(t) - len) / len;
      a.worst = std::max(a.worst, rel);
      sum += rel;
      ++a.pairs;
    }
  }
  a.mean = a.pairs ? sum / a.pairs : 0;
  return a;
}

TEST(DefaultBodyGeodesics, HeatDistancesAgreeWithShortestPaths) {
  const DefaultBody& b = test::defaultBody();
  for (const Body* body : {&b.body, &b.domain.surface}) {
    const Agreement a = heatVersusPaths(*body, 3);
    std::printf("%s (%d vertices): heat vs traced path over %d pairs: mean rel %.4f, max rel %.4f\n",
                body->name().c_str(), body->numVertices(), a.pairs, a.mean, a.worst);
    EXPECT_GT(a.pairs, 60);
    // measured: body 0.65 % mean / 1.85 % worst, its domain 0.60 % / 2.27 % (the template before its quality pass:
    // 0.91 % / 4.25 % and 0.88 % / 2.66 %; a scan remeshed to 1 cm: 0.7 % / 4.2 %)
    EXPECT_LT(a.mean, 0.01);
    EXPECT_LT(a.worst, 0.04);
  }
}

// Shortest paths between random vertices of generated bodies of other sizes keep the path invariants (every
// segment inside its face, consecutive segments joined, ends at the requested points, no shorter than the chord).
// (The stale-layout bug fixed in surface_path.cpp does not show on random vertex pairs; the default-streamline
// test on the large male caught it.)
TEST(DefaultBodyGeodesics, ShortestPathsOnGeneratedBodiesAreWellFormed) {
  for (auto [p, s] :
       {std::pair{BodyPreset::Male, test::BodySize::Large}, std::pair{BodyPreset::Female, test::BodySize::Small}}) {
    const Body& body = test::testBody(p, s).body;
    const SurfacePathTracer tracer(body);
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> vertex(0, body.numVertices() - 1);
    for (int i = 0; i < 150; ++i) {
      const SurfacePoint a = body.vertexPoint(vertex(rng)), b = body.vertexPoint(vertex(rng));
      const SurfacePolyline path = tracer.shortestPath(a, b);
      ASSERT_FALSE(path.empty());
      for (size_t k = 0; k < path.size(); ++k) {
        for (const Eigen::Vector3d& bc : {path[k].a, path[k].b}) {
          ASSERT_GE(bc.minCoeff(), 0.0) << "path " << i << " segment " << k;
          ASSERT_NEAR(bc.sum(), 1.0, 1e-9) << "path " << i << " segment " << k;
        }
        if (k > 0) {
          ASSERT_LT((body.position(path[k - 1].end()) - body.position(path[k].start())).norm(), 1e-6);
        }
      }
      EXPECT_LT((body.position(path.front().start()) - body.position(a)).norm(), 1e-6);
      EXPECT_LT((body.position(path.back().end()) - body.position(b)).norm(), 1e-6);
      EXPECT_GE(polylineLength(body, path), (body.position(a) - body.position(b)).norm() - 1e-9);
    }
  }
}

} // namespace
} // namespace stylevo
