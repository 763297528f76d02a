#include "core/streamlines/field_multigrid.h"

#include "core/mesh/primitives.h"
#include "core/streamlines/direction_field.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <random>

namespace stylevo {
namespace {

using Complex = std::complex<double>;

// The direction-field operator A = E + εM of a sphere, a random constrained set K (a band of faces and scattered
// ones) with unit targets, and the exact solution of A_UU z_U = −A_UK z_K by a direct factorisation.
struct Problem {
  Body sphere = makeSphere(20.0, 1.5);
  ComplexSparse a;
  std::vector<char> constrained;
  Eigen::VectorXcd exact;

  Problem() {
    DirectionFieldSolver solver(sphere);
    a = solver.smoothnessMatrix(4);
    for (int f = 0; f < sphere.numFaces(); ++f) a.coeffRef(f, f) += sphere.faceAreas()(f) / 900.0;
    a.makeCompressed();
    const int n = sphere.numFaces();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    constrained.assign(n, 0);
    Eigen::VectorXcd z = Eigen::VectorXcd::Zero(n);
    for (int f = 0; f < n; ++f) {
      const Eigen::Vector3d c = (sphere.corner(f, 0) + sphere.corner(f, 1) + sphere.corner(f, 2)) / 3.0;
      if (std::abs(c.y()) < 1.0 || f % 97 == 0) {
        constrained[f] = 1;
        z(f) = std::polar(1.0, angle(rng));
      }
    }
    std::vector<int> freeIndex(n, -1), freeFaces;
    for (int f = 0; f < n; ++f)
      if (!constrained[f]) freeIndex[f] = static_cast<int>(freeFaces.size()), freeFaces.push_back(f);
    std::vector<Eigen::Triplet<Complex>> trip;
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(static_cast<int>(freeFaces.size()));
    for (int g = 0; g < n; ++g)
      for (ComplexSparse::InnerIterator it(a, g); it; ++it) {
        const int f = static_cast<int>(it.row());
        if (constrained[f]) continue;
        if (constrained[g]) {
          rhs(freeIndex[f]) -= it.value() * z(g);
        } else {
          trip.emplace_back(freeIndex[f], freeIndex[g], it.value());
        }
      }
    ComplexSparse auu(static_cast<int>(freeFaces.size()), static_cast<int>(freeFaces.size()));
    auu.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<ComplexSparse> ldlt(auu);
    const Eigen::VectorXcd zu = ldlt.solve(rhs);
    exact = z;
    for (size_t i = 0; i < freeFaces.size(); ++i) exact(freeFaces[i]) = zu(static_cast<int>(i));
  }
  Eigen::VectorXcd constraintsOnly() const {
    Eigen::VectorXcd z = Eigen::VectorXcd::Zero(exact.size());
    for (int f = 0; f < exact.size(); ++f)
      if (constrained[f]) z(f) = exact(f);
    return z;
  }
};

TEST(FieldMultigrid, ConvergesToTheDirectSolveAndKeepsTheConstraints) {
  const Problem pb;
  FieldMultigridOptions o;
  o.absoluteTolerance = 1e-14;
  const FieldMultigrid mg(pb.a, o);
  EXPECT_GT(mg.numCoarse(), pb.sphere.numFaces() / 25);
  EXPECT_LT(mg.numCoarse(), pb.sphere.numFaces() / 5);
  Eigen::VectorXcd z = pb.constraintsOnly();
  const FieldMultigridStats stats = mg.solve(pb.constrained, z, 1e-8);
  EXPECT_LE(stats.relativeResidual, 1e-8 * stats.initialResidual + 1e-12);
  // A two-level preconditioner: the iteration count does not grow like the mesh's diameter in faces.
  EXPECT_LT(stats.iterations, 40);
  EXPECT_LT((z - pb.exact).norm(), 1e-6 * pb.exact.norm());
  for (int f = 0; f < z.size(); ++f)
    if (pb.constrained[f]) {
      EXPECT_EQ(z(f), pb.exact(f));
    }
  // Started from the solution there is nothing to do.
  Eigen::VectorXcd again = pb.exact;
  EXPECT_EQ(mg.solve(pb.constrained, again, 1e-3).iterations, 0);
  EXPECT_LT((again - pb.exact).norm(), 1e-12 * pb.exact.norm());
}

TEST(FieldMultigrid, WarmStartResolvesAnEditInAFewIterations) {
  // The solution with some constraints released (an edit) is the start: the edit's residual is reduced 100-fold in
  // a few iterations, and the result is within that fraction of the edit's change.
  const Problem pb;
  const FieldMultigrid mg(pb.a);
  std::vector<char> fewer = pb.constrained;
  int released = 0;
  for (int f = 0; f < static_cast<int>(fewer.size()) && released < 60; ++f)
    if (fewer[f] && f % 97 != 0) fewer[f] = 0, ++released;
  Eigen::VectorXcd before = pb.constraintsOnly();
  mg.solve(fewer, before, 1e-10);
  Eigen::VectorXcd z = before;
  for (int f = 0; f < z.size(); ++f)
    if (pb.constrained[f]) z(f) = pb.exact(f);
  const FieldMultigridStats stats = mg.solve(pb.constrained, z, 1e-2);
  EXPECT_GE(stats.iterations, 1);
  EXPECT_LE(stats.iterations, 8);
  EXPECT_LT((z - pb.exact).norm(), 0.05 * (before - pb.exact).norm());
}

TEST(FieldMultigrid, RejectsBadInput) {
  const Body small = makeIcosphere(5.0, 2);
  const ComplexSparse a = DirectionFieldSolver(small).smoothnessMatrix(4) + [&] {
    ComplexSparse m(small.numFaces(), small.numFaces());
    for (int f = 0; f < small.numFaces(); ++f) m.insert(f, f) = small.faceAreas()(f);
    return m;
  }();
  const FieldMultigrid mg(a);
  Eigen::VectorXcd z = Eigen::VectorXcd::Zero(3);
  EXPECT_THROW(mg.solve(std::vector<char>(small.numFaces(), 0), z, 1e-3), Error);
  FieldMultigridOptions o;
  o.aggregateRings = 0;
  EXPECT_THROW(FieldMultigrid(a, o), Error);
  ComplexSparse dense(5, 5);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) dense.insert(i, j) = i == j ? 5.0 : -0.5;
  EXPECT_THROW(FieldMultigrid{dense}, Error); // four neighbours: not a triangle mesh's faces
}

} // namespace
} // namespace stylevo
