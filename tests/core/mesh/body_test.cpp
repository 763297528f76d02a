#include "core/mesh/body.h"
#include "core/mesh/primitives.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace stylevo;

TEST(Body, SphereAreaAndClosedness) {
  const Body s = makeIcosphere(10.0, 4);
  EXPECT_EQ(s.numVertices(), 10 * 256 + 2);
  EXPECT_FALSE(s.hasBoundary());
  EXPECT_NEAR(s.totalArea(), 4 * M_PI * 100.0, 0.01 * 4 * M_PI * 100.0);
  EXPECT_NEAR(s.vertexAreas().sum(), s.totalArea(), 1e-9);
  // Area-weighted vertex normals: unit, and on a sphere within a few degrees of the radial direction.
  for (int v = 0; v < s.numVertices(); ++v) {
    const Eigen::Vector3d n = s.vertexNormals().row(v).transpose();
    ASSERT_NEAR(n.norm(), 1.0, 1e-12) << "vertex " << v;
    ASSERT_GT(n.dot(s.positions().row(v).transpose().normalized()), std::cos(2.0 * M_PI / 180.0)) << "vertex " << v;
  }
  for (int f = 0; f < s.numFaces(); ++f) {
    // Outward normals on a sphere centred at the origin.
    const Eigen::Vector3d c = (s.corner(f, 0) + s.corner(f, 1) + s.corner(f, 2)) / 3.0;
    ASSERT_GT(c.dot(s.faceNormals().row(f).transpose()), 0.0) << "face " << f;
    for (int k = 0; k < 3; ++k) ASSERT_GE(s.faceAdjacency()(f, k), 0);
  }
}

TEST(Body, LaplacianAnnihilatesConstantsAndMatchesDivGrad) {
  const Body s = makeIcosphere(5.0, 3);
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(s.numVertices());
  EXPECT_LT((s.cotanLaplacian() * one).cwiseAbs().maxCoeff(), 1e-9);
  const SparseMatrix dg = s.divergence() * s.gradient();
  EXPECT_LT((SparseMatrix(dg + s.cotanLaplacian())).coeffs().cwiseAbs().maxCoeff(), 1e-9);
  // Dirichlet energy of the linear function z on a sphere of radius r: integral |grad_S z|^2 = (8/3) pi r^2.
  const Eigen::VectorXd z = s.positions().col(2);
  EXPECT_NEAR(z.dot(s.cotanLaplacian() * z), 8.0 / 3.0 * M_PI * 25.0, 0.02 * 8.0 / 3.0 * M_PI * 25.0);
}

TEST(Body, GradientOfLinearFunctionIsExactOnGrid) {
  const Body g = makeGrid(4, 3, 2.0);
  const Eigen::VectorXd x = g.positions().col(0);
  const Eigen::VectorXd gx = g.gradient() * x;
  for (int f = 0; f < g.numFaces(); ++f) {
    EXPECT_NEAR(gx(3 * f + 0), 1.0, 1e-12);
    EXPECT_NEAR(gx(3 * f + 1), 0.0, 1e-12);
    EXPECT_NEAR(gx(3 * f + 2), 0.0, 1e-12);
  }
  EXPECT_TRUE(g.hasBoundary());
  int boundary = 0;
  for (bool b : g.boundaryVertices()) boundary += b;
  EXPECT_EQ(boundary, 2 * (4 + 3));
}

TEST(Body, CylinderHasTwoBoundaryLoopsAndOutwardNormals) {
  const Body c = makeCylinder(5.0, 20.0, 1.0);
  EXPECT_NEAR(c.totalArea(), 2 * M_PI * 5.0 * 20.0, 0.01 * 2 * M_PI * 5.0 * 20.0);
  for (int f = 0; f < c.numFaces(); ++f) {
    Eigen::Vector3d ctr = (c.corner(f, 0) + c.corner(f, 1) + c.corner(f, 2)) / 3.0;
    ctr.y() = 0;
    ASSERT_GT(ctr.dot(c.faceNormals().row(f).transpose()), 0.0);
  }
}

TEST(Body, RejectsBadArrays) {
  Eigen::MatrixX3d V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Eigen::MatrixX3i F(1, 3);
  F << 0, 1, 3;
  EXPECT_THROW(Body(V, F, "bad.obj"), InputError);
  F << 0, 1, 1;
  EXPECT_THROW(Body(V, F, "bad.obj"), InputError);
  V(1, 1) = std::nan("");
  F << 0, 1, 2;
  try {
    Body b(V, F, "nan.obj");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nan.obj"), std::string::npos);
  }
}

namespace {
double maxAbsDiff(const SparseMatrix& a, const SparseMatrix& b) {
  return SparseMatrix(a - b).coeffs().cwiseAbs().maxCoeff();
}
} // namespace

TEST(Body, WithPositionsEqualsAFreshlyBuiltBody) {
  const Body src = makeIcosphere(10.0, 3);
  // An anisotropic, position-dependent deformation (not a similarity).
  Eigen::MatrixX3d q = src.positions();
  for (int i = 0; i < q.rows(); ++i) {
    const Eigen::Vector3d p = q.row(i).transpose();
    q.row(i) << 1.7 * p.x() + 0.02 * p.y() * p.y(), 0.6 * p.y(), p.z() + 0.01 * p.x() * p.y();
  }
  const Body fresh(q, src.faces(), "fresh");
  const Body moved = src.withPositions(q, "moved");
  EXPECT_EQ(moved.name(), "moved");
  EXPECT_EQ(moved.positions(), q);
  EXPECT_TRUE(moved.fingerprint().sameConnectivity(fresh.fingerprint()));
  EXPECT_EQ(moved.fingerprint().geometryHash, fresh.fingerprint().geometryHash);
  EXPECT_NE(moved.fingerprint().geometryHash, src.fingerprint().geometryHash);
  EXPECT_LT((moved.faceNormals() - fresh.faceNormals()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((moved.vertexAreas() - fresh.vertexAreas()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((moved.vertexNormals() - fresh.vertexNormals()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(moved.meanEdgeLength(), fresh.meanEdgeLength(), 1e-12);
  EXPECT_LT(maxAbsDiff(moved.cotanLaplacian(), fresh.cotanLaplacian()), 1e-12);
  EXPECT_LT(maxAbsDiff(moved.gradient(), fresh.gradient()), 1e-12);
  EXPECT_LT(maxAbsDiff(moved.divergence(), fresh.divergence()), 1e-12);
  EXPECT_LT(maxAbsDiff(moved.lumpedMass(), fresh.lumpedMass()), 1e-12);
  EXPECT_EQ(moved.faceAdjacency(), fresh.faceAdjacency());
  // the half-edge mesh carries the new points
  EXPECT_NEAR(moved.mesh().point(TriMesh::VertexHandle(5))[0], q(5, 0), 1e-12);
}

TEST(Body, WithPositionsKeepsBoundaryDataAndRejectsBadPositions) {
  const Body g = makeGrid(5, 4, 1.0);
  Eigen::MatrixX3d q = g.positions();
  q.col(2) = 0.3 * q.col(0).cwiseProduct(q.col(1));
  const Body moved = g.withPositions(q, "bent grid");
  const Body fresh(q, g.faces(), "fresh");
  EXPECT_TRUE(moved.hasBoundary());
  EXPECT_EQ(moved.boundaryVertices(), fresh.boundaryVertices());
  EXPECT_LT(maxAbsDiff(moved.cotanLaplacian(), fresh.cotanLaplacian()), 1e-12);
  Eigen::MatrixX3d nan = q;
  nan(3, 1) = std::nan("");
  EXPECT_THROW(g.withPositions(nan, "nan body"), InputError);
  EXPECT_THROW(g.withPositions(q.topRows(q.rows() - 1), "short body"), InputError);
}
