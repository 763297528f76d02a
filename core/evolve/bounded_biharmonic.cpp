#include "core/evolve/bounded_biharmonic.h"

#include "core/util/error.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>

namespace stylevo {

namespace {

enum class State : unsigned char { Free, Lower, Upper, Isolated };

} // namespace

BoundedBiharmonicResult solveBoundedBiharmonic(const SparseMatrix& Q, const std::vector<bool>& fixed,
                                               const Eigen::VectorXd& values, const BoundedBiharmonicOptions& options) {
  const int n = static_cast<int>(Q.rows());
  if (Q.cols() != n || static_cast<int>(fixed.size()) != n || values.size() != n)
    throw Error("bounded biharmonic: Q, fixed flags and values must have the same size");
  if (!(options.lower < options.upper)) throw Error("bounded biharmonic: lower bound must be below the upper bound");

  BoundedBiharmonicResult r;
  r.w = values;
  std::vector<int> local(static_cast<size_t>(n), -1), global;
  for (int i = 0; i < n; ++i)
    if (!fixed[static_cast<size_t>(i)]) {
      local[static_cast<size_t>(i)] = static_cast<int>(global.size());
      global.push_back(i);
    }
  const int m = static_cast<int>(global.size());
  r.unknowns = m;
  if (m == 0) {
    r.converged = true;
    return r;
  }

  // Q_UU and b = -Q_UK w_K (Q symmetric: column u holds row u).
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<size_t>(m) * 19);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
  std::vector<bool> coupled(static_cast<size_t>(m), false);
  for (int u = 0; u < m; ++u)
    for (SparseMatrix::InnerIterator it(Q, global[static_cast<size_t>(u)]); it; ++it) {
      const int lr = local[static_cast<size_t>(it.row())];
      if (lr >= 0) {
        trip.emplace_back(lr, u, it.value());
      } else if (it.value() != 0.0) {
        b[u] -= it.value() * values[it.row()];
        coupled[static_cast<size_t>(u)] = true;
      }
    }
  SparseMatrix Quu(m, m);
  Quu.setFromTriplets(trip.begin(), trip.end());
  Quu.makeCompressed();
  double diagScale = 0.0;
  for (int u = 0; u < m; ++u) diagScale = std::max(diagScale, std::abs(Quu.coeff(u, u)));
  const double gtol = options.multiplierTolerance * std::max(diagScale, 1e-300);

  // Components of the free set not coupled to any fixed vertex.
  std::vector<State> state(static_cast<size_t>(m), State::Free);
  {
    std::vector<int> comp(static_cast<size_t>(m), -1), stack, members;
    int nc = 0;
    for (int s = 0; s < m; ++s) {
      if (comp[static_cast<size_t>(s)] >= 0) continue;
      bool anyCoupled = false;
      members.clear();
      stack.push_back(s);
      comp[static_cast<size_t>(s)] = nc;
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        members.push_back(u);
        anyCoupled = anyCoupled || coupled[static_cast<size_t>(u)];
        for (SparseMatrix::InnerIterator it(Quu, u); it; ++it) {
          const int v = static_cast<int>(it.row());
          if (it.value() != 0.0 && comp[static_cast<size_t>(v)] < 0) {
            comp[static_cast<size_t>(v)] = nc;
            stack.push_back(v);
          }
        }
      }
      if (!anyCoupled)
        for (int u : members) state[static_cast<size_t>(u)] = State::Isolated;
      ++nc;
    }
  }

  Eigen::VectorXd wu(m);
  for (int u = 0; u < m; ++u)
    wu[u] = state[static_cast<size_t>(u)] == State::Isolated
                ? std::clamp(options.isolatedValue, options.lower, options.upper)
                : 0.5 * (options.lower + options.upper);

  std::vector<int> freeLocal(static_cast<size_t>(m), -1), freeList;
  Eigen::SimplicialLDLT<SparseMatrix> ldlt;
  while (r.iterations < options.maxIterations) {
    freeList.clear();
    for (int u = 0; u < m; ++u) {
      freeLocal[static_cast<size_t>(u)] = -1;
      if (state[static_cast<size_t>(u)] == State::Free) {
        freeLocal[static_cast<size_t>(u)] = static_cast<int>(freeList.size());
        freeList.push_back(u);
      }
    }
    const int nf = static_cast<int>(freeList.size());
    if (nf > 0) {
      // Q_FF w_F = b_F - Q_FA w_A, the active vertices sitting on their bounds.
      trip.clear();
      Eigen::VectorXd rhs(nf);
      for (int f = 0; f < nf; ++f) {
        const int u = freeList[static_cast<size_t>(f)];
        rhs[f] = b[u];
        for (SparseMatrix::InnerIterator it(Quu, u); it; ++it) {
          const int lf = freeLocal[static_cast<size_t>(it.row())];
          if (lf >= 0)
            trip.emplace_back(lf, f, it.value());
          else
            rhs[f] -= it.value() * wu[it.row()];
        }
      }
      SparseMatrix Qff(nf, nf);
      Qff.setFromTriplets(trip.begin(), trip.end());
      ldlt.compute(Qff);
      if (ldlt.info() != Eigen::Success)
        throw Error("bounded biharmonic: the restricted system (" + std::to_string(nf) +
                    " unknowns) cannot be factored");
      const Eigen::VectorXd wf = ldlt.solve(rhs);
      if (!wf.allFinite()) throw Error("bounded biharmonic: the restricted solve is not finite");
      for (int f = 0; f < nf; ++f) wu[freeList[static_cast<size_t>(f)]] = wf[f];
    }
    ++r.iterations;

    // Free vertices beyond a bound join the active set there.
    int moved = 0;
    for (int u : freeList) {
      if (wu[u] < options.lower - options.boundTolerance) {
        state[static_cast<size_t>(u)] = State::Lower;
        wu[u] = options.lower;
        ++moved;
      } else if (wu[u] > options.upper + options.boundTolerance) {
        state[static_cast<size_t>(u)] = State::Upper;
        wu[u] = options.upper;
        ++moved;
      }
    }
    if (moved > 0) continue;

    // Feasible: release the active vertices whose multiplier (Q w)_u = (Q_UU w_U - b)_u pushes them inwards.
    int released = 0;
    for (int u = 0; u < m; ++u) {
      const State s = state[static_cast<size_t>(u)];
      if (s != State::Lower && s != State::Upper) continue;
      double g = -b[u];
      for (SparseMatrix::InnerIterator it(Quu, u); it; ++it) g += it.value() * wu[it.row()];
      if ((s == State::Lower && g < -gtol) || (s == State::Upper && g > gtol)) {
        state[static_cast<size_t>(u)] = State::Free;
        ++released;
      }
    }
    if (released == 0) {
      r.converged = true;
      break;
    }
  }

  for (int u = 0; u < m; ++u) {
    const State s = state[static_cast<size_t>(u)];
    double v = wu[u];
    if (s == State::Free) v = std::clamp(v, options.lower, options.upper); // within boundTolerance, or not converged
    r.activeLower += s == State::Lower;
    r.activeUpper += s == State::Upper;
    r.isolated += s == State::Isolated;
    r.w[global[static_cast<size_t>(u)]] = v;
  }
  return r;
}

} // namespace stylevo
