// Bounded biharmonic weights (§4.1): bounds enforced by the active set, KKT conditions at the solution, monotone
// between two caps of a sphere; on the default domain with a crossover's buffers.
#include "core/evolve/bounded_biharmonic.h"

#include "core/evolve/crossover.h"
#include "core/mesh/primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace stylevo {
namespace {

// Every free vertex: inside the bounds (1e-9); strictly inside -> zero gradient; at a bound -> the gradient (Q w)_i
// points outwards (>= 0 at the lower bound, <= 0 at the upper one). Tolerances relative to the largest |Q_ii|.
void expectKkt(const SparseMatrix& Q, const std::vector<bool>& fixed, const Eigen::VectorXd& values,
               const BoundedBiharmonicResult& r) {
  ASSERT_EQ(r.w.size(), values.size());
  const Eigen::VectorXd g = Q * r.w;
  const double scale = Q.diagonal().cwiseAbs().maxCoeff();
  int lower = 0, upper = 0;
  for (int i = 0; i < r.w.size(); ++i) {
    if (fixed[static_cast<size_t>(i)]) {
      EXPECT_EQ(r.w[i], values[i]) << "fixed vertex " << i << " changed";
      continue;
    }
    EXPECT_GE(r.w[i], -1e-9);
    EXPECT_LE(r.w[i], 1.0 + 1e-9);
    if (r.w[i] <= 0.0) {
      ++lower;
      EXPECT_GE(g[i], -1e-8 * scale) << "vertex " << i << " at the lower bound wants to go below it";
    } else if (r.w[i] >= 1.0) {
      ++upper;
      EXPECT_LE(g[i], 1e-8 * scale) << "vertex " << i << " at the upper bound wants to go above it";
    } else {
      EXPECT_NEAR(g[i], 0.0, 1e-8 * scale) << "free vertex " << i << " is not stationary";
    }
  }
  EXPECT_EQ(lower, r.activeLower);
  EXPECT_EQ(upper, r.activeUpper);
}

SparseMatrix biLaplacian(const Body& b) {
  const Eigen::VectorXd invMass = b.vertexAreas().cwiseInverse();
  return SparseMatrix(b.cotanLaplacian() * invMass.asDiagonal() * b.cotanLaplacian());
}

TEST(BoundedBiharmonic, MonotoneAlongTheAxisBetweenTwoCapsOfASphere) {
  const double R = 10.0;
  const Body sphere = makeSphere(R, 1.0);
  const SparseMatrix Q = biLaplacian(sphere);
  const int n = sphere.numVertices();
  std::vector<bool> fixed(static_cast<size_t>(n), false);
  Eigen::VectorXd values = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < n; ++v) {
    const double z = sphere.positions()(v, 2);
    if (z < -0.6 * R) fixed[static_cast<size_t>(v)] = true;
    if (z > 0.6 * R) {
      fixed[static_cast<size_t>(v)] = true;
      values[v] = 1.0;
    }
  }
  const BoundedBiharmonicResult r = solveBoundedBiharmonic(Q, fixed, values);
  ASSERT_TRUE(r.converged);
  EXPECT_GT(r.unknowns, n / 3);
  expectKkt(Q, fixed, values, r);
  // Sorted by height, w never decreases by more than the mesh's asymmetry allows across more than two edges of
  // height, and runs from 0 to 1.
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return sphere.positions()(a, 2) < sphere.positions()(b, 2); });
  const double h = 2.0 * sphere.meanEdgeLength();
  double worst = 0.0;
  size_t j = 0;
  double maxBelow = -1.0; // max w among vertices more than h below the current one
  for (size_t i = 0; i < order.size(); ++i) {
    const double zi = sphere.positions()(order[i], 2);
    while (j < i && sphere.positions()(order[j], 2) < zi - h) maxBelow = std::max(maxBelow, r.w[order[j++]]);
    if (maxBelow >= 0.0) worst = std::max(worst, maxBelow - r.w[order[i]]);
  }
  EXPECT_LT(worst, 1e-6) << "w decreases along the axis";
  // Near the equator w is about one half (the problem is symmetric under z -> -z, w -> 1 - w).
  for (int v = 0; v < n; ++v) {
    if (std::abs(sphere.positions()(v, 2)) < 0.05 * R) {
      EXPECT_NEAR(r.w[v], 0.5, 0.05);
    }
  }
}

TEST(BoundedBiharmonic, ActiveSetEnforcesTheBoundsWhereTheFreeSolutionOvershoots) {
  // w = 1 on a small cap at +x, 0 on both poles: the unconstrained biharmonic interpolant dips below 0 around the
  // cap (biharmonic functions have no maximum principle), so the lower bound becomes active.
  const double R = 10.0;
  const Body sphere = makeSphere(R, 1.0);
  const SparseMatrix Q = biLaplacian(sphere);
  const int n = sphere.numVertices();
  std::vector<bool> fixed(static_cast<size_t>(n), false);
  Eigen::VectorXd values = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < n; ++v) {
    const Eigen::Vector3d p = sphere.positions().row(v).transpose();
    if (std::abs(p.z()) > 0.8 * R) fixed[static_cast<size_t>(v)] = true;
    if (p.x() > 0.9 * R) {
      fixed[static_cast<size_t>(v)] = true;
      values[v] = 1.0;
    }
  }
  BoundedBiharmonicOptions free;
  free.lower = -1e9;
  free.upper = 1e9;
  const BoundedBiharmonicResult unconstrained = solveBoundedBiharmonic(Q, fixed, values, free);
  ASSERT_LT(unconstrained.w.minCoeff(), -1e-4) << "test setup: the free solution should undershoot";
  EXPECT_EQ(unconstrained.iterations, 1);

  const BoundedBiharmonicResult r = solveBoundedBiharmonic(Q, fixed, values);
  ASSERT_TRUE(r.converged);
  EXPECT_GT(r.iterations, 1);
  EXPECT_GT(r.activeLower, 0);
  expectKkt(Q, fixed, values, r);
}

TEST(BoundedBiharmonic, NoUnknownsAndUncoupledComponents) {
  const Body sphere = makeSphere(5.0, 1.0);
  const SparseMatrix Q = biLaplacian(sphere);
  const int n = sphere.numVertices();
  const Eigen::VectorXd values = Eigen::VectorXd::Constant(n, 0.25);
  const BoundedBiharmonicResult all =
      solveBoundedBiharmonic(Q, std::vector<bool>(static_cast<size_t>(n), true), values);
  EXPECT_TRUE(all.converged);
  EXPECT_EQ(all.unknowns, 0);
  EXPECT_EQ(all.iterations, 0);
  EXPECT_EQ(all.w, values);
  // Nothing fixed: Q kills constants, so there is no unique minimiser; every vertex gets isolatedValue.
  const BoundedBiharmonicResult none =
      solveBoundedBiharmonic(Q, std::vector<bool>(static_cast<size_t>(n), false), values);
  EXPECT_EQ(none.isolated, n);
  EXPECT_TRUE((none.w.array() == 0.5).all());
  EXPECT_THROW(solveBoundedBiharmonic(Q, std::vector<bool>(3, true), values), Error);
}

const WorkSurface& defaultSurface() {
  static const std::shared_ptr<const WorkSurface> ws = WorkSurface::build(BodySource::defaultBody());
  return *ws;
}

TEST(BoundedBiharmonic, CrossoverBuffersOnTheDefaultDomain) {
  const WorkSurface& ws = defaultSurface();
  CrossoverSelection sel;
  sel.fromA = {Region::Chest,     Region::Abdomen,         Region::UpperBack,
               Region::LowerBack, Region::LeftShoulderCap, Region::RightShoulderCap};
  sel.fromB = {Region::LeftThigh, Region::LeftLowerLeg, Region::RightThigh, Region::RightLowerLeg};
  sel.bufferWidth = 6.0;
  Rng rng(1);
  const CrossoverPlan plan = crossoverPlan(ws, sel, rng);
  const std::vector<bool> undefined = crossoverBuffers(ws, plan);
  const int n = ws.surface().numVertices();
  std::vector<bool> fixed(static_cast<size_t>(n));
  Eigen::VectorXd values(n);
  for (int v = 0; v < n; ++v) {
    fixed[static_cast<size_t>(v)] = !undefined[static_cast<size_t>(v)];
    values[v] = crossoverPrescribed(plan, ws.surfaceAnatomy().vertexRegion[static_cast<size_t>(v)], {});
  }
  const BoundedBiharmonicResult r = solveBoundedBiharmonic(ws.biLaplacian(), fixed, values);
  ASSERT_TRUE(r.converged);
  EXPECT_GT(r.unknowns, 1000);
  expectKkt(ws.biLaplacian(), fixed, values, r);
  // The arms are unselected (0.5) and the torso/legs interfaces are buffered: the weights span the whole range.
  EXPECT_EQ(r.w.minCoeff(), 0.0);
  EXPECT_EQ(r.w.maxCoeff(), 1.0);

  // The same through crossoverWeights, fine and coarse: prescribed values off the buffers, bounds everywhere.
  CrossoverOptions coarse;
  coarse.support = std::make_shared<const CrossoverSupport>(ws);
  for (const CrossoverOptions& o : {CrossoverOptions{}, coarse}) {
    const CrossoverWeights w = crossoverWeights(ws, plan, undefined, o);
    ASSERT_EQ(w.w.size(), n);
    EXPECT_TRUE(w.converged);
    EXPECT_GE(w.w.minCoeff(), -1e-9);
    EXPECT_LE(w.w.maxCoeff(), 1.0 + 1e-9);
    for (int v = 0; v < n; ++v) {
      if (!undefined[static_cast<size_t>(v)]) {
        ASSERT_EQ(w.w[v], values[v]) << "vertex " << v;
      }
    }
  }
}

} // namespace
} // namespace stylevo
