// Isotropic remeshing: edge lengths near the target, topology (closed stays closed, boundary loops kept), area and
// shape kept (Hausdorff distance to the input small), valences regular, on spheres, cylinders, grids and the body.
#include "core/mesh/remesh.h"

#include "core/mesh/bvh.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/primitives.h"
#include "core/util/error.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace stylevo;

namespace {

// Symmetric Hausdorff distance, sampled at vertices and face centroids of each mesh against the other surface.
double hausdorff(const Body& a, const Body& b) {
  auto oneSided = [](const Body& from, const Body& to) {
    const FaceBvh bvh(to);
    double d = 0;
    for (int i = 0; i < from.numVertices(); ++i)
      d = std::max(d, bvh.closestPoint(from.positions().row(i).transpose()).distance);
    for (int f = 0; f < from.numFaces(); ++f)
      d = std::max(d, bvh.closestPoint((from.corner(f, 0) + from.corner(f, 1) + from.corner(f, 2)) / 3.0).distance);
    return d;
  };
  return std::max(oneSided(a, b), oneSided(b, a));
}

// Fraction of interior vertices with valence 5, 6 or 7.
double regularFraction(const Body& b) {
  int regular = 0, interior = 0;
  for (const auto& v : b.mesh().vertices()) {
    if (b.mesh().is_boundary(v)) continue;
    ++interior;
    const auto val = b.mesh().valence(v);
    if (val >= 5 && val <= 7) ++regular;
  }
  return interior ? double(regular) / interior : 1.0;
}

double minAngleDeg(const Body& b) {
  double m = 180;
  for (int f = 0; f < b.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d u = b.corner(f, (k + 1) % 3) - b.corner(f, k),
                            w = b.corner(f, (k + 2) % 3) - b.corner(f, k);
      m = std::min(m, std::acos(std::clamp(u.normalized().dot(w.normalized()), -1.0, 1.0)) * 180 / M_PI);
    }
  return m;
}

void expectGoodRemesh(const Body& in, const Body& out, double L, double areaTol = 0.01, double flippedFraction = 0) {
  EXPECT_NEAR(out.meanEdgeLength(), L, 0.1 * L) << "mean edge";
  EXPECT_EQ(out.hasBoundary(), in.hasBoundary());
  EXPECT_EQ(countBoundaryLoops(out), countBoundaryLoops(in));
  EXPECT_NEAR(out.totalArea(), in.totalArea(), areaTol * in.totalArea());
  EXPECT_GT(regularFraction(out), 0.85);
  EXPECT_GT(minAngleDeg(out), 5.0);
  for (int f = 0; f < out.numFaces(); ++f) ASSERT_GT(out.faceAreas()(f), 0.0) << "face " << f;
  // No face is flipped: each output normal agrees with the input's normal at the closest point. (On thin folds of
  // a real body, ears and fingers, the closest input point may lie on the other side of the fold.)
  const FaceBvh bvh(in);
  int flipped = 0;
  for (int f = 0; f < out.numFaces(); ++f) {
    const ClosestPoint cp = bvh.closestPoint((out.corner(f, 0) + out.corner(f, 1) + out.corner(f, 2)) / 3.0);
    if (in.faceNormals().row(cp.point.face).dot(out.faceNormals().row(f)) <= 0) ++flipped;
  }
  EXPECT_LE(flipped, flippedFraction * out.numFaces());
}

} // namespace

TEST(Remesh, RefinesCoarseSphere) {
  const Body in = makeIcosphere(20.0, 3); // edge ~ 4.9 cm
  RemeshStats st;
  const Body out = remesh(in, RemeshOptions{}, &st);
  expectGoodRemesh(in, out, 1.0);
  EXPECT_GT(st.splits, 0);
  // Output faces cut across the input's creases (dihedral ~0.25 rad): a deviation of about L * 0.25 / 4.
  EXPECT_LT(hausdorff(in, out), 0.1);
  // Every vertex on the input polyhedron (projection), which is within its own sagitta of the sphere.
  for (int i = 0; i < out.numVertices(); ++i) ASSERT_LE(out.positions().row(i).norm(), 20.0 + 1e-9);
}

TEST(Remesh, CoarsensFineSphere) {
  const Body in = makeSphere(10.0, 0.4);
  RemeshOptions opt;
  opt.targetEdge = 1.5;
  RemeshStats st;
  const Body out = remesh(in, opt, &st);
  expectGoodRemesh(in, out, 1.5, 0.01);
  EXPECT_GT(st.collapses, 0);
  EXPECT_LT(hausdorff(in, out), 0.1);
  // Euler characteristic of a sphere.
  EXPECT_EQ(out.numVertices() - out.numFaces() * 3 / 2 + out.numFaces(), 2);
}

TEST(Remesh, KeepsBoundariesOfOpenCylinder) {
  const Body in = makeCylinder(8.0, 30.0, 2.5);
  ASSERT_EQ(countBoundaryLoops(in), 2);
  const Body out = remesh(in, RemeshOptions{});
  expectGoodRemesh(in, out, 1.0);
  EXPECT_LT(hausdorff(in, out), 0.1); // creases of the 2.5 cm prism, as on the sphere
  // Boundary vertices stay on the rims y = 0 and y = 30.
  for (int i = 0; i < out.numVertices(); ++i)
    if (out.boundaryVertices()[i]) {
      const double y = out.positions()(i, 1);
      ASSERT_TRUE(std::abs(y) < 1e-9 || std::abs(y - 30.0) < 1e-9) << "vertex " << i << " y " << y;
    }
}

TEST(Remesh, KeepsCornersOfFlatGrid) {
  const Body in = makeGrid(10, 6, 2.0); // 20 x 12 cm
  RemeshOptions opt;
  opt.targetEdge = 0.7;
  const Body out = remesh(in, opt);
  expectGoodRemesh(in, out, 0.7, 1e-9);
  EXPECT_EQ(countBoundaryLoops(out), 1);
  EXPECT_LT((out.positions().col(1)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(out.bboxMax().x() - out.bboxMin().x(), 20.0, 1e-9);
  EXPECT_NEAR(out.bboxMax().z() - out.bboxMin().z(), 12.0, 1e-9);
  for (int f = 0; f < out.numFaces(); ++f) ASSERT_GT(out.faceNormals()(f, 1), 0.99);
}

TEST(Remesh, NoProjectionStillConverges) {
  const Body in = makeIcosphere(10.0, 2);
  RemeshOptions opt;
  opt.projectToInput = false;
  opt.targetEdge = 1.0;
  const Body out = remesh(in, opt);
  EXPECT_NEAR(out.meanEdgeLength(), 1.0, 0.1);
  EXPECT_FALSE(out.hasBoundary());
}

TEST(Remesh, RejectsBadTarget) {
  const Body in = makeIcosphere(10.0, 1);
  RemeshOptions opt;
  opt.targetEdge = 0.0;
  EXPECT_THROW(remesh(in, opt), Error);
  opt.targetEdge = 1e-4;
  EXPECT_THROW(remesh(in, opt), Error);
}

TEST(Remesh, SharedRealBody) {
  const std::string path = test::sharedBodyPath();
  if (path.empty()) GTEST_SKIP() << "shared body absent";
  const LoadedBody body = loadBody(path);
  const Body out = remesh(body.body, RemeshOptions{});
  expectGoodRemesh(body.body, out, 1.0, 0.01, 1e-3);
  EXPECT_EQ(countBoundaryLoops(out), 0);
  // At 1 cm the remesh cannot follow the ears, fingers and the tight armpit fold: there it deviates by up to
  // ~0.6 cm. Elsewhere it stays within a few mm: check the distribution of input-vertex distances.
  EXPECT_LT(hausdorff(body.body, out), 0.8);
  const FaceBvh bvh(out);
  std::vector<double> d;
  for (int i = 0; i < body.body.numVertices(); ++i)
    d.push_back(bvh.closestPoint(body.body.positions().row(i).transpose()).distance);
  std::sort(d.begin(), d.end());
  EXPECT_LT(d[d.size() / 2], 0.03);
  EXPECT_LT(d[d.size() * 99 / 100], 0.3);
  EXPECT_NEAR(out.bboxMax().y() - out.bboxMin().y(), 178.9, 0.3);
}
