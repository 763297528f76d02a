#pragma once
// Bounded biharmonic weights (paper §4.1 after Jacobson et al. 2011; ALGORITHMS.md "Bounded biharmonic blend"):
// minimise 1/2 w^T Q w over the free vertices, w fixed on the others, lower <= w <= upper on the free ones. The bounds
// are enforced by a primal active-set loop on the restricted system Q_UU (never by clamping a solution afterwards):
// solve on the free set, move the vertices that leave the bounds into the active set at the bound they crossed and
// re-solve; once the free solution is feasible, release every active vertex whose multiplier (the gradient (Q w)_i)
// has the wrong sign (negative at the lower bound, positive at the upper one); stop when nothing changes.
#include "core/mesh/body.h"

#include <Eigen/Dense>
#include <vector>

namespace stylevo {

struct BoundedBiharmonicOptions {
  double lower = 0.0;     // bounds on the free vertices
  double upper = 1.0;     //
  int maxIterations = 50; // solves; the boundary data are in the bounds, so a handful suffice
  // A free vertex leaves the bounds when it is beyond them by more than this (absolute). Free values within it are
  // snapped onto the bound when the loop ends.
  double boundTolerance = 1e-12;
  // A multiplier has the wrong sign when it is beyond this fraction of the largest diagonal entry of Q_UU.
  double multiplierTolerance = 1e-10;
  // Free vertices whose connected component (in the sparsity graph of Q_UU) is not coupled to any fixed vertex have
  // no unique minimiser (Q kills constants); they get this value and count as `isolated`.
  double isolatedValue = 0.5;
};

struct BoundedBiharmonicResult {
  Eigen::VectorXd w;      // #n: the fixed values and the solution on the free vertices
  int unknowns = 0;       // free vertices
  int iterations = 0;     // solves (factorisations of the restricted system)
  int activeLower = 0;    // free vertices at the lower / upper bound at the solution
  int activeUpper = 0;    //
  int isolated = 0;       // free vertices not coupled to a fixed one (set to isolatedValue)
  bool converged = false; // false only when maxIterations ran out (w is then the last iterate clamped to the bounds)
};

// Q: n x n symmetric positive semi-definite (e.g. L M^-1 L); fixed: n flags; values: n, read where fixed. Throws Error
// on mismatched sizes or when a restricted system cannot be factored.
BoundedBiharmonicResult solveBoundedBiharmonic(const SparseMatrix& Q, const std::vector<bool>& fixed,
                                               const Eigen::VectorXd& values,
                                               const BoundedBiharmonicOptions& options = {});

} // namespace stylevo
