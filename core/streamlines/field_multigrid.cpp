#include "core/streamlines/field_multigrid.h"

#include "core/util/error.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <string>

namespace stylevo {

using Complex = std::complex<double>;

namespace {

// a · b and conj(a) · b without the C99 Annex G infinity/NaN recovery of std::complex's operator* (a branch per
// product in the inner loops; the operator's entries are finite).
inline Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}
inline Complex mulConj(Complex a, Complex b) {
  return {a.real() * b.real() + a.imag() * b.imag(), a.real() * b.imag() - a.imag() * b.real()};
}

} // namespace

FieldMultigrid::FieldMultigrid(const ComplexSparse& matrix, FieldMultigridOptions options) : options_(options) {
  if (matrix.rows() != matrix.cols()) throw Error("FieldMultigrid: the operator must be square");
  if (options_.aggregateRings < 1) throw Error("FieldMultigrid: aggregateRings must be at least 1");
  ComplexSparse a = matrix;
  a.makeCompressed();
  const int n = static_cast<int>(a.rows());
  colStart_.assign(a.outerIndexPtr(), a.outerIndexPtr() + n + 1);
  colRow_.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
  colVal_.assign(a.valuePtr(), a.valuePtr() + a.nonZeros());
  const int* outer = colStart_.data();
  const int* inner = colRow_.data();
  const Complex* val = colVal_.data();
  // Row f of the Hermitian A is the conjugate of its column f.
  diagonal_.assign(n, 0.0);
  offCol_.resize(3 * static_cast<size_t>(n));
  offVal_.assign(3 * static_cast<size_t>(n), Complex(0.0));
  for (int f = 0; f < n; ++f) {
    int slot = 0;
    for (int p = outer[f]; p < outer[f + 1]; ++p) {
      if (inner[p] == f) {
        diagonal_[f] += val[p].real();
      } else if (val[p] != Complex(0.0)) {
        if (slot == 3) throw Error("FieldMultigrid: a face has more than three neighbours");
        offCol_[3 * f + slot] = inner[p];
        offVal_[3 * f + slot] = std::conj(val[p]);
        ++slot;
      }
    }
    for (; slot < 3; ++slot) offCol_[3 * f + slot] = f;
  }
  invDiagonal_.resize(n);
  for (int f = 0; f < n; ++f) {
    if (!(diagonal_[f] > 0.0)) throw Error("FieldMultigrid: the operator's diagonal must be positive");
    invDiagonal_[f] = 1.0 / diagonal_[f];
  }

  // Greedy aggregation: a face whose neighbours are all free seeds a ball of `aggregateRings` rings; the phases follow
  // the breadth-first tree (z_g ≈ r_fg z_f, r_fg = −A(g, f) / |A(g, f)|). The faces left over join the neighbouring
  // aggregate they are most strongly connected to.
  aggregate_.assign(n, -1);
  phase_.assign(n, Complex(1.0, 0.0));
  std::vector<int> frontier, next;
  int count = 0;
  for (int s = 0; s < n; ++s) {
    if (aggregate_[s] >= 0) continue;
    bool free = true;
    for (int p = outer[s]; p < outer[s + 1] && free; ++p) free = aggregate_[inner[p]] < 0;
    if (!free) continue;
    const int id = count++;
    aggregate_[s] = id;
    frontier.assign(1, s);
    for (int ring = 0; ring < options_.aggregateRings && !frontier.empty(); ++ring) {
      next.clear();
      for (int f : frontier)
        for (int p = outer[f]; p < outer[f + 1]; ++p) {
          const int g = inner[p];
          if (aggregate_[g] >= 0 || std::abs(val[p]) == 0.0) continue;
          aggregate_[g] = id;
          phase_[g] = -val[p] / std::abs(val[p]) * phase_[f];
          next.push_back(g);
        }
      frontier.swap(next);
    }
  }
  for (int f = 0; f < n; ++f) {
    if (aggregate_[f] >= 0) continue;
    int best = -1;
    for (int p = outer[f]; p < outer[f + 1]; ++p) {
      const int g = inner[p];
      if (g != f && aggregate_[g] >= 0 && (best < 0 || std::abs(val[p]) > std::abs(val[best]))) best = p;
    }
    if (best < 0) {
      aggregate_[f] = count++; // isolated face (or all weights zero): its own aggregate
      continue;
    }
    // val[best] = A(g, f) is in column f: z_f ≈ r_gf z_g with r_gf = conj(r_fg) = −conj(A(g, f)) / |A(g, f)|.
    const int g = inner[best];
    aggregate_[f] = aggregate_[g];
    phase_[f] = -std::conj(val[best]) / std::abs(val[best]) * phase_[g];
  }
  numCoarse_ = count;

  // Coarse pattern, renumbered by a fill-reducing ordering so that every solve factors it with the natural ordering.
  std::vector<Eigen::Triplet<Complex>> trip;
  trip.reserve(colRow_.size());
  for (int g = 0; g < n; ++g)
    for (int p = outer[g]; p < outer[g + 1]; ++p) trip.emplace_back(aggregate_[inner[p]], aggregate_[g], Complex(1.0));
  ComplexSparse pattern(count, count);
  pattern.setFromTriplets(trip.begin(), trip.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;
  Eigen::AMDOrdering<int>()(pattern, order); // order.indices()(new) = old
  std::vector<int> renumber(count);
  for (int k = 0; k < count; ++k) renumber[order.indices()(k)] = k;
  for (int f = 0; f < n; ++f) aggregate_[f] = renumber[aggregate_[f]];

  // P^T A P: entry (f, g) of A adds conj(P_f) A(f, g) P_g at (aggregate f, aggregate g).
  trip.clear();
  for (int g = 0; g < n; ++g)
    for (int p = outer[g]; p < outer[g + 1]; ++p) {
      const int f = inner[p];
      trip.emplace_back(aggregate_[f], aggregate_[g], std::conj(phase_[f]) * val[p] * phase_[g]);
    }
  coarse_.resize(count, count);
  coarse_.setFromTriplets(trip.begin(), trip.end());
  coarse_.makeCompressed();
  auto position = [&](int row, int col) {
    const int* begin = coarse_.innerIndexPtr() + coarse_.outerIndexPtr()[col];
    const int* end = coarse_.innerIndexPtr() + coarse_.outerIndexPtr()[col + 1];
    return static_cast<int>(std::lower_bound(begin, end, row) - coarse_.innerIndexPtr());
  };
  coarseIndex_.resize(colRow_.size());
  coarseIndexT_.resize(colRow_.size());
  for (int g = 0; g < n; ++g)
    for (int p = outer[g]; p < outer[g + 1]; ++p) {
      coarseIndex_[p] = position(aggregate_[inner[p]], aggregate_[g]);
      coarseIndexT_[p] = position(aggregate_[g], aggregate_[inner[p]]);
    }
  coarseDiagonal_.resize(count);
  for (int c = 0; c < count; ++c) coarseDiagonal_[c] = position(c, c);
}

FieldMultigridStats FieldMultigrid::solve(const std::vector<char>& constrained, Eigen::VectorXcd& z,
                                          double tolerance) const {
  const int n = static_cast<int>(diagonal_.size());
  if (static_cast<int>(constrained.size()) != n || z.size() != n)
    throw Error("FieldMultigrid: constraint flags and values must have one entry per face");
  const int* outer = colStart_.data();
  const int* inner = colRow_.data();
  const Complex* val = colVal_.data();
  std::vector<int> freeFaces;
  freeFaces.reserve(n);
  for (int f = 0; f < n; ++f)
    if (!constrained[f]) freeFaces.push_back(f);

  Eigen::SimplicialLDLT<ComplexSparse, Eigen::Lower, Eigen::NaturalOrdering<int>> coarseSolver;
  const int* oc = offCol_.data();
  const Complex* ov = offVal_.data();
  // Σ_{g ≠ f} A(f, g) x_g.
  auto offRow = [&](const Complex* x, int f) {
    const int* c = oc + 3 * f;
    const Complex* v = ov + 3 * f;
    return mul(v[0], x[c[0]]) + mul(v[1], x[c[1]]) + mul(v[2], x[c[2]]);
  };
  // y = A_UU x for x zero on K (y stays zero on K).
  auto multiply = [&](const Eigen::VectorXcd& x, Eigen::VectorXcd& y) {
    const Complex* xp = x.data();
    for (int f : freeFaces) y(f) = diagonal_[f] * xp[f] + offRow(xp, f);
  };
  Eigen::VectorXcd coarseRhs(numCoarse_), coarseCorrection(numCoarse_);
  // One symmetric V-cycle from e = 0: forward Gauss-Seidel, coarse correction, backward Gauss-Seidel.
  auto precondition = [&](const Eigen::VectorXcd& r, Eigen::VectorXcd& e) {
    Complex* ep = e.data();
    e.setZero();
    for (int f : freeFaces) ep[f] = (r(f) - offRow(ep, f)) * invDiagonal_[f];
    // The sweep left row f's equation satisfied with the later faces still at zero: its residual is now
    // −Σ_{g > f} A(f, g) e_g. Restricted to the aggregates on the way.
    coarseRhs.setZero();
    for (int f : freeFaces) {
      Complex s = 0.0;
      for (int k = 3 * f; k < 3 * f + 3; ++k)
        if (oc[k] > f) s -= mul(ov[k], ep[oc[k]]);
      coarseRhs(aggregate_[f]) += mulConj(phase_[f], s);
    }
    coarseCorrection = coarseSolver.solve(coarseRhs);
    for (int f : freeFaces) ep[f] += mul(phase_[f], coarseCorrection(aggregate_[f]));
    for (auto it = freeFaces.rbegin(); it != freeFaces.rend(); ++it)
      ep[*it] = (r(*it) - offRow(ep, *it)) * invDiagonal_[*it];
  };

  // Right-hand side b = −A_UK z_K, and the residual r = b − A_UU z_U of the initial guess.
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(n), r = Eigen::VectorXcd::Zero(n);
  for (int f : freeFaces) {
    Complex sb = 0.0, sr = -diagonal_[f] * z(f);
    for (int k = 3 * f; k < 3 * f + 3; ++k) {
      const Complex t = mul(ov[k], z(oc[k]));
      sr -= t;
      if (constrained[oc[k]]) sb -= t;
    }
    b(f) = sb;
    r(f) = sr;
  }
  FieldMultigridStats stats;
  const double bnorm = b.norm();
  if (!(bnorm > 0.0)) {
    for (int f : freeFaces) z(f) = 0.0;
    return stats;
  }
  double rnorm = r.norm();
  stats.initialResidual = stats.relativeResidual = rnorm / bnorm;
  const double goal = std::max(tolerance * rnorm, options_.absoluteTolerance * bnorm);
  if (!(rnorm > goal)) return stats;

  // Coarse operator of the free faces: the full one minus the entries of the constrained faces' rows and columns.
  ComplexSparse coarse = coarse_;
  Complex* cv = coarse.valuePtr();
  std::vector<int> freeCount(numCoarse_, 0);
  for (int f : freeFaces) ++freeCount[aggregate_[f]];
  for (int k = 0; k < n; ++k) {
    if (!constrained[k]) continue;
    for (int p = outer[k]; p < outer[k + 1]; ++p) {
      const int f = inner[p];
      const Complex c = mulConj(phase_[f], mul(val[p], phase_[k]));
      cv[coarseIndex_[p]] -= c;
      if (!constrained[f]) cv[coarseIndexT_[p]] -= std::conj(c);
    }
  }
  for (int c = 0; c < numCoarse_; ++c)
    if (freeCount[c] == 0) cv[coarseDiagonal_[c]] = 1.0; // a fully constrained aggregate: decoupled
  coarseSolver.compute(coarse);
  if (coarseSolver.info() != Eigen::Success) throw Error("FieldMultigrid: the coarse system could not be factored");

  Eigen::VectorXcd y = Eigen::VectorXcd::Zero(n), p = Eigen::VectorXcd::Zero(n), q = Eigen::VectorXcd::Zero(n);
  double rho = 0.0;
  for (int it = 0; it < options_.maxIterations && rnorm > goal; ++it) {
    precondition(r, y);
    const double rhoNew = std::real(r.dot(y));
    if (it == 0)
      p = y;
    else
      p = y + (rhoNew / rho) * p;
    rho = rhoNew;
    multiply(p, q);
    const double alpha = rho / std::real(p.dot(q));
    z += alpha * p; // p is zero on K
    r -= alpha * q;
    rnorm = r.norm();
    stats.iterations = it + 1;
  }
  stats.relativeResidual = rnorm / bnorm;
  return stats;
}

} // namespace stylevo
