#pragma once
// Two-level aggregation multigrid for the hard-constrained direction field of direction_field.h (ALGORITHMS.md
// "4-direction field from strokes"): given the stroke faces K and their targets z_K, the field off the strokes solves
// A_UU z_U = −A_UK z_K (U = the other faces, A = E + εM Hermitian positive definite). A stroke edit changes K and a
// few targets, so this system changes with every edit: instead of back-substitutions of A's factor (one costs as much
// as the whole edit may), it is solved by conjugate gradients started from the previous field, preconditioned by one
// V-cycle: a Gauss-Seidel sweep, a coarse correction on aggregates of faces, a reverse sweep.
//
// Aggregates: greedy balls of `aggregateRings` face rings (about 13 faces each at 3 rings), the phase of each face
// relative to its seed carried along the breadth-first tree by the connection (z_g ≈ r_fg z_f), so a smooth field is
// (nearly) constant on an aggregate in the seed's frame; the tentative prolongation P maps an aggregate value to its
// faces with those phases. Coarse operator: the Galerkin product P_Uᵀ A_UU P_U restricted to the free faces, updated
// from the unconstrained one by subtracting the stroke faces' entries (its pattern is fixed, ordered once by AMD), then
// factored numerically per solve by an up-looking LDLᴴ whose symbolic part (elimination tree, row patterns, positions
// in L) is computed once in the constructor (4.3k unknowns, 74k entries in L on the default body). The V-cycle's
// forward sweep restricts its residual as it goes, and the backward sweep accumulates A_UU y alongside, so a CG
// iteration makes no separate operator product.
//
// Measured on the default body (56k faces, 42 default strokes; streamlines_bench BM_FieldStrokeEditMultigrid, one
// 2-core machine at load ~7, CPU time): a stroke edit converges in 4 iterations, 10.5-10.9 ms for the whole solveEdit
// (13.4-13.6 ms before the own coarse factorisation and the fused sweeps, same run) against 40-68 ms for the
// back-substitution warm start (one back-substitution: 9 ms). Where the time goes (thread CPU time, loaded): the two
// Gauss-Seidel sweeps ~40% (4 iterations), the coarse factorisation ~15%, toField ~8%, coarse solves ~8%, the CG
// vector updates ~6%, right-hand side, coarse assembly, stroke targets and setup ~12% together. The iteration is the
// same as before those changes up to rounding (the same angles to a converged solve on the benchmark's edits): over
// all 42 single-stroke edits the mean angle to a converged solve is 0.01° (0.15° for the old path), the worst face
// with |z| > 0.1 3.8° (4.8°).
//
// Built once per operator (a few ms), then immutable: solve() is const and thread-safe.
#include <Eigen/SparseCore>
#include <complex>
#include <vector>

namespace stylevo {

using ComplexSparse = Eigen::SparseMatrix<std::complex<double>>;

struct FieldMultigridOptions {
  // An aggregate gathers the faces within this many adjacency rings of its seed: 3 rings ≈ 13 faces (~4k coarse
  // unknowns on the default body); fewer rings converge in fewer iterations but factor a larger coarse system.
  int aggregateRings = 3;
  int maxIterations = 100;         // preconditioned CG iterations
  double absoluteTolerance = 1e-4; // also stop when ‖r‖ ≤ absoluteTolerance · ‖A_UK z_K‖ (nothing left to resolve)
};

struct FieldMultigridStats {
  int iterations = 0;          // preconditioned CG iterations
  double initialResidual = 0;  // ‖r₀‖ / ‖A_UK z_K‖
  double relativeResidual = 0; // ‖r‖ / ‖A_UK z_K‖ at the end
};

class FieldMultigrid {
public:
  // a: #F by #F Hermitian positive definite, both triangles stored, off-diagonals −w r_fg (r_fg unit: the
  // transport from f to g), at most three per column (the faces of a triangle mesh), as DirectionFieldSolver builds
  // it. Throws Error otherwise.
  explicit FieldMultigrid(const ComplexSparse& a, FieldMultigridOptions options = {});
  FieldMultigrid(const FieldMultigrid&) = delete;
  FieldMultigrid& operator=(const FieldMultigrid&) = delete;

  // constrained: #F flags (K). z: on entry the constraint values on K and the initial guess elsewhere (e.g. the
  // previous field); on exit the solution off K (K unchanged). Stops when the residual r on the free faces has dropped
  // to tolerance · ‖r₀‖ (r₀ that of the initial guess; after an edit, the edit's own residual). Throws Error when the
  // coarse system cannot be factored.
  FieldMultigridStats solve(const std::vector<char>& constrained, Eigen::VectorXcd& z, double tolerance) const;

  int numCoarse() const { return numCoarse_; }
  const FieldMultigridOptions& options() const { return options_; }

private:
  FieldMultigridOptions options_;
  // Rows of A without the diagonal, three slots per face (a face has at most three neighbours; unused slots hold 0
  // and point at the face itself): row f's entries A(f, g) at 3f .. 3f + 2. Then A(f, f) and its inverse.
  std::vector<int> offCol_;
  std::vector<std::complex<double>> offVal_;
  std::vector<double> diagonal_, invDiagonal_;
  // Per nonzero of A's columns (f, g), f = row: its value and the positions below. Column storage of A.
  std::vector<int> colStart_, colRow_;
  std::vector<std::complex<double>> colVal_;
  int numCoarse_ = 0;
  std::vector<int> aggregate_;              // per face: its aggregate (coarse unknown, in fill-reducing order)
  std::vector<std::complex<double>> phase_; // per face: P(f, aggregate(f))
  ComplexSparse coarse_;                    // P^T A P, both triangles
  std::vector<int> coarseIndex_; // per nonzero of A's columns (f, g): position of (aggregate f, aggregate g) in coarse_
  std::vector<int> coarseIndexT_;   // ... and of (aggregate g, aggregate f)
  std::vector<int> coarseDiagonal_; // per aggregate: position of its diagonal in coarse_
  // Fused sweeps, per slot 3f + k of offCol_: restriction of the forward sweep's residual, conj(P_c) A(c, f) for a
  // lower neighbour c < f (0 otherwise), and 1 for an upper neighbour c > f (0 otherwise).
  std::vector<std::complex<double>> restrictCoef_;
  std::vector<double> upperSlot_;
  // Symbolic LDLᴴ factorisation of the coarse pattern (up-looking, natural order = the fill-reducing one): L by
  // columns (lStart_, lRow_), and per row k the columns of its off-diagonal entries, ascending (rowStart_, rowCol_),
  // with the position of each in L (rowSlot_).
  std::vector<int> lStart_, lRow_, rowStart_, rowCol_, rowSlot_;
};

} // namespace stylevo
