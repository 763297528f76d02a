#include "core/streamlines/field_multigrid.h"

#include "core/util/error.h"

#include <Eigen/OrderingMethods>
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

  restrictCoef_.assign(3 * static_cast<size_t>(n), Complex(0.0));
  upperSlot_.assign(3 * static_cast<size_t>(n), 0.0);
  for (int f = 0; f < n; ++f)
    for (int k = 3 * f; k < 3 * f + 3; ++k) {
      const int c = offCol_[k];
      // offVal_[k] = A(f, c), so A(c, f) = conj(offVal_[k]).
      if (c < f) restrictCoef_[k] = mulConj(phase_[c], std::conj(offVal_[k]));
      if (c > f) upperSlot_[k] = 1.0;
    }

  // Symbolic factorisation of the coarse pattern: elimination tree, then row k's pattern is the union of the tree
  // paths from the entries of column k above the diagonal up to k (Liu; Davis, "Direct methods", ch. 4).
  const int* cOuter = coarse_.outerIndexPtr();
  const int* cInner = coarse_.innerIndexPtr();
  std::vector<int> parent(count, -1), ancestor(count, -1), mark(count, -1), path;
  for (int k = 0; k < count; ++k)
    for (int p = cOuter[k]; p < cOuter[k + 1]; ++p)
      for (int i = cInner[p]; i != -1 && i < k;) {
        const int up = ancestor[i];
        ancestor[i] = k;
        if (up == -1) parent[i] = k;
        i = up;
      }
  rowStart_.assign(count + 1, 0);
  rowCol_.clear();
  std::vector<int> colCount(count, 0);
  for (int k = 0; k < count; ++k) {
    mark[k] = k;
    path.clear();
    for (int p = cOuter[k]; p < cOuter[k + 1]; ++p)
      for (int i = cInner[p]; i < k && mark[i] != k; i = parent[i]) {
        mark[i] = k;
        path.push_back(i);
      }
    std::sort(path.begin(), path.end());
    for (int i : path) ++colCount[i];
    rowCol_.insert(rowCol_.end(), path.begin(), path.end());
    rowStart_[k + 1] = static_cast<int>(rowCol_.size());
  }
  lStart_.assign(count + 1, 0);
  for (int i = 0; i < count; ++i) lStart_[i + 1] = lStart_[i] + colCount[i];
  lRow_.resize(rowCol_.size());
  rowSlot_.resize(rowCol_.size());
  std::vector<int> fill(lStart_.begin(), lStart_.end() - 1);
  for (int k = 0; k < count; ++k)
    for (int t = rowStart_[k]; t < rowStart_[k + 1]; ++t) {
      const int slot = fill[rowCol_[t]]++;
      lRow_[slot] = k;
      rowSlot_[t] = slot;
    }
}

FieldMultigridStats FieldMultigrid::solve(const std::vector<char>& constrained, Eigen::VectorXcd& z,
                                          double tolerance) const {
  const int n = static_cast<int>(diagonal_.size());
  if (static_cast<int>(constrained.size()) != n || z.size() != n)
    throw Error("FieldMultigrid: constraint flags and values must have one entry per face");
  const int* outer = colStart_.data();
  const int* inner = colRow_.data();
  const Complex* val = colVal_.data();
  const int* oc = offCol_.data();
  const Complex* ov = offVal_.data();
  const double* diag = diagonal_.data();
  const double* invDiag = invDiagonal_.data();
  const int nc = numCoarse_;
  // Per face: its aggregate, or the dummy coarse slot nc for a constrained face (its residual is not restricted and
  // it receives no correction).
  std::vector<int> freeFaces, fixedFaces, aggregateFree(n);
  freeFaces.reserve(n);
  for (int f = 0; f < n; ++f) {
    if (constrained[f]) {
      fixedFaces.push_back(f);
      aggregateFree[f] = nc;
    } else {
      freeFaces.push_back(f);
      aggregateFree[f] = aggregate_[f];
    }
  }
  // Σ_{g ≠ f} A(f, g) x_g.
  auto offRow = [&](const Complex* x, int f) {
    const int* c = oc + 3 * f;
    const Complex* v = ov + 3 * f;
    return mul(v[0], x[c[0]]) + mul(v[1], x[c[1]]) + mul(v[2], x[c[2]]);
  };

  // Right-hand side b = −A_UK z_K, and the residual r = b − A_UU z_U of the initial guess (zero on K).
  std::vector<Complex> r(n, Complex(0.0));
  Complex* zp = z.data();
  double bnorm2 = 0.0, rnorm2 = 0.0;
  for (int f : freeFaces) {
    Complex sb = 0.0, sr = -diag[f] * zp[f];
    for (int k = 3 * f; k < 3 * f + 3; ++k) {
      const Complex t = mul(ov[k], zp[oc[k]]);
      sr -= t;
      if (constrained[oc[k]]) sb -= t;
    }
    bnorm2 += std::norm(sb);
    rnorm2 += std::norm(sr);
    r[f] = sr;
  }
  FieldMultigridStats stats;
  const double bnorm = std::sqrt(bnorm2);
  if (!(bnorm > 0.0)) {
    for (int f : freeFaces) zp[f] = 0.0;
    return stats;
  }
  double rnorm = std::sqrt(rnorm2);
  stats.initialResidual = stats.relativeResidual = rnorm / bnorm;
  const double goal = std::max(tolerance * rnorm, options_.absoluteTolerance * bnorm);
  if (!(rnorm > goal)) return stats;

  // Coarse operator of the free faces: the full one minus the entries of the constrained faces' rows and columns.
  std::vector<Complex> cv(coarse_.valuePtr(), coarse_.valuePtr() + coarse_.nonZeros());
  std::vector<int> freeCount(nc, 0);
  for (int f : freeFaces) ++freeCount[aggregate_[f]];
  for (int k : fixedFaces)
    for (int p = outer[k]; p < outer[k + 1]; ++p) {
      const int f = inner[p];
      const Complex c = mulConj(phase_[f], mul(val[p], phase_[k]));
      cv[coarseIndex_[p]] -= c;
      if (!constrained[f]) cv[coarseIndexT_[p]] -= std::conj(c);
    }
  for (int c = 0; c < nc; ++c)
    if (freeCount[c] == 0) cv[coarseDiagonal_[c]] = 1.0; // a fully constrained aggregate: decoupled

  // Its LDLᴴ factorisation on the precomputed pattern, row by row: row k of L solves L D l̄ = C(0:k, k).
  const int* cOuter = coarse_.outerIndexPtr();
  const int* cInner = coarse_.innerIndexPtr();
  const int* lStart = lStart_.data();
  const int* lRow = lRow_.data();
  std::vector<Complex> lVal(lRow_.size());
  std::vector<double> dVal(nc);
  {
    std::vector<Complex> y(nc, Complex(0.0));
    for (int k = 0; k < nc; ++k) {
      double d = 0.0;
      for (int p = cOuter[k]; p < cOuter[k + 1]; ++p) {
        const int i = cInner[p];
        if (i < k)
          y[i] = cv[p];
        else if (i == k)
          d = cv[p].real();
      }
      for (int t = rowStart_[k]; t < rowStart_[k + 1]; ++t) {
        const int i = rowCol_[t];
        const Complex yi = y[i];
        y[i] = 0.0;
        const int end = rowSlot_[t];
        for (int q = lStart[i]; q < end; ++q) y[lRow[q]] -= mul(lVal[q], yi);
        const Complex l = std::conj(yi) / dVal[i];
        d -= l.real() * yi.real() - l.imag() * yi.imag();
        lVal[end] = l;
      }
      if (!(d > 0.0)) throw Error("FieldMultigrid: the coarse system could not be factored");
      dVal[k] = d;
    }
  }
  auto coarseSolve = [&](Complex* x) {
    for (int i = 0; i < nc; ++i) {
      const Complex xi = x[i];
      for (int q = lStart[i]; q < lStart[i + 1]; ++q) x[lRow[q]] -= mul(lVal[q], xi);
    }
    for (int i = 0; i < nc; ++i) x[i] /= dVal[i];
    for (int i = nc - 1; i >= 0; --i) {
      Complex s = x[i];
      for (int q = lStart[i]; q < lStart[i + 1]; ++q) s -= mulConj(lVal[q], x[lRow[q]]);
      x[i] = s;
    }
  };

  // One symmetric V-cycle from y = 0: forward Gauss-Seidel, coarse correction, backward Gauss-Seidel. Returns r·y
  // and leaves ay = A_UU y (zero on K), accumulated during the backward sweep: there face f's equation holds with
  // its lower neighbours at their values before the sweep, so (A y)_f = r_f + Σ_{g < f} A(f, g) (y_g − y_g,before).
  std::vector<Complex> coarseX(nc + 1);
  const Complex* rc = restrictCoef_.data();
  const double* upper = upperSlot_.data();
  const int* agg = aggregateFree.data();
  const Complex* phase = phase_.data();
  auto precondition = [&](Complex* y, Complex* ay) {
    std::fill(y, y + n, Complex(0.0));
    std::fill(coarseX.begin(), coarseX.end(), Complex(0.0));
    Complex* cx = coarseX.data();
    // The sweep leaves row c's equation satisfied with the later faces still at zero: its residual is
    // −Σ_{f > c} A(c, f) y_f, restricted to the aggregates as each y_f is set.
    for (int f : freeFaces) {
      const Complex yf = (r[f] - offRow(y, f)) * invDiag[f];
      y[f] = yf;
      for (int k = 3 * f; k < 3 * f + 3; ++k) cx[agg[oc[k]]] -= mul(rc[k], yf);
    }
    cx[nc] = 0.0;
    coarseSolve(cx);
    cx[nc] = 0.0;
    for (int f = 0; f < n; ++f) y[f] += mul(phase[f], cx[agg[f]]);
    double rho = 0.0;
    for (auto it = freeFaces.rbegin(); it != freeFaces.rend(); ++it) {
      const int f = *it;
      const Complex yf = (r[f] - offRow(y, f)) * invDiag[f];
      const Complex delta = yf - y[f];
      y[f] = yf;
      ay[f] = r[f];
      for (int k = 3 * f; k < 3 * f + 3; ++k) ay[oc[k]] += upper[k] * mulConj(ov[k], delta);
      rho += r[f].real() * yf.real() + r[f].imag() * yf.imag();
    }
    for (int f : fixedFaces) ay[f] = 0.0;
    return rho;
  };

  std::vector<Complex> y(n), ay(n), p(n, Complex(0.0)), q(n, Complex(0.0));
  double rho = 0.0;
  for (int it = 0; it < options_.maxIterations && rnorm > goal; ++it) {
    const double rhoNew = precondition(y.data(), ay.data());
    const double beta = it == 0 ? 0.0 : rhoNew / rho;
    rho = rhoNew;
    double pq = 0.0;
    for (int f = 0; f < n; ++f) {
      p[f] = y[f] + beta * p[f];
      q[f] = ay[f] + beta * q[f];
      pq += p[f].real() * q[f].real() + p[f].imag() * q[f].imag();
    }
    const double alpha = rho / pq;
    rnorm2 = 0.0;
    for (int f = 0; f < n; ++f) {
      zp[f] += alpha * p[f]; // p is zero on K
      r[f] -= alpha * q[f];
      rnorm2 += std::norm(r[f]);
    }
    rnorm = std::sqrt(rnorm2);
    stats.iterations = it + 1;
  }
  stats.relativeResidual = rnorm / bnorm;
  return stats;
}

} // namespace stylevo
