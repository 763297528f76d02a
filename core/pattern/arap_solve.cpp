#include "core/pattern/arap_solve.h"

#include "core/util/error.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>

namespace stylevo {

int countFlipped(const Eigen::MatrixX3i& faces, const Eigen::MatrixX2d& uv) {
  int flipped = 0;
  for (int f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector2d a = uv.row(faces(f, 0)), b = uv.row(faces(f, 1)), c = uv.row(faces(f, 2));
    const Eigen::Vector2d u = b - a, v = c - a;
    flipped += u.x() * v.y() - u.y() * v.x() <= 0.0;
  }
  return flipped;
}

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Sutherland-Hodgman: the part of a convex polygon left of the directed line a -> b, shrunk by `margin`.
std::vector<Eigen::Vector2d> clipLeft(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& a,
                                      const Eigen::Vector2d& b, double margin) {
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  if (len == 0.0) return {};
  auto side = [&](const Eigen::Vector2d& p) { return cross(d, p - a) / len - margin; };
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0.0) out.push_back(p);
    if ((sp >= 0.0) != (sq >= 0.0)) out.push_back(p + (sp / (sp - sq)) * (q - p));
  }
  return out;
}

} // namespace

int untangle(const Eigen::MatrixX3i& F, const std::vector<bool>& fixed, Eigen::MatrixX2d& uv, int rounds) {
  const int nv = static_cast<int>(uv.rows()), nf = static_cast<int>(F.rows());
  std::vector<std::vector<int>> incident(nv);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) incident[F(f, k)].push_back(f);
  auto flippedFace = [&](int f) {
    return cross(uv.row(F(f, 1)) - uv.row(F(f, 0)), uv.row(F(f, 2)) - uv.row(F(f, 0))) <= 0.0;
  };
  int left = countFlipped(F, uv);
  for (int round = 0; round < rounds && left > 0; ++round) {
    std::vector<int> movable;
    for (int f = 0; f < nf; ++f)
      if (flippedFace(f))
        for (int k = 0; k < 3; ++k)
          if (!fixed[F(f, k)]) movable.push_back(F(f, k));
    std::sort(movable.begin(), movable.end());
    movable.erase(std::unique(movable.begin(), movable.end()), movable.end());
    for (int v : movable) {
      // Start from the ring's bounding box, clip by every incident triangle's opposite edge.
      Eigen::Vector2d lo = uv.row(v), hi = uv.row(v);
      double shortest = std::numeric_limits<double>::infinity();
      for (int f : incident[v])
        for (int k = 0; k < 3; ++k) {
          lo = lo.cwiseMin(uv.row(F(f, k)).transpose());
          hi = hi.cwiseMax(uv.row(F(f, k)).transpose());
          const double l = (uv.row(F(f, k)) - uv.row(F(f, (k + 1) % 3))).norm();
          if (l > 0.0) shortest = std::min(shortest, l);
        }
      std::vector<Eigen::Vector2d> kernel{lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())};
      const double margin = 1e-3 * (std::isfinite(shortest) ? shortest : 0.0);
      for (int f : incident[v]) {
        int k = 0;
        while (F(f, k) != v) ++k;
        kernel = clipLeft(kernel, uv.row(F(f, (k + 1) % 3)), uv.row(F(f, (k + 2) % 3)), margin);
        if (kernel.size() < 3) break;
      }
      if (kernel.size() < 3) continue;
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (const auto& p : kernel) c += p;
      uv.row(v) = (c / static_cast<double>(kernel.size())).transpose();
    }
    const int now = countFlipped(F, uv);
    if (now >= left) {
      left = now;
      break;
    }
    left = now;
  }
  return left;
}

ArapSolveResult arapSolve(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F, const std::vector<bool>& fixed,
                          Eigen::MatrixX2d& uv, const std::string& name, const ArapSolveOptions& options,
                          const EdgeSprings* springs) {
  const int nv = static_cast<int>(P.rows()), nf = static_cast<int>(F.rows());
  // Per triangle: area and the gradients g0, g1, g2 of its hat functions in a local frame of its plane
  // (J = sum_k uv_k g_k^T).
  std::vector<Eigen::Matrix<double, 2, 3>> grad(nf);
  std::vector<double> area(nf, 0.0);
  double totalArea = 0.0;
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d e1 = P.row(F(f, 1)) - P.row(F(f, 0)), e2 = P.row(F(f, 2)) - P.row(F(f, 0));
    const Eigen::Vector3d n = e1.cross(e2);
    const double a = 0.5 * n.norm();
    grad[f].setZero();
    if (!(a > 1e-14 * (e1.squaredNorm() + e2.squaredNorm()))) continue; // degenerate: carries no energy
    const Eigen::Vector3d x = e1.normalized(), y = n.cross(e1).normalized();
    Eigen::Matrix2d D;
    D << e1.dot(x), e2.dot(x), e1.dot(y), e2.dot(y);
    const Eigen::Matrix2d Di = D.inverse(); // rows: gradients of the hat functions of corners 1 and 2
    grad[f].col(1) = Di.row(0).transpose();
    grad[f].col(2) = Di.row(1).transpose();
    grad[f].col(0) = -grad[f].col(1) - grad[f].col(2);
    area[f] = a;
    totalArea += a;
  }
  std::vector<int> index(nv, -1);
  int nFree = 0;
  for (int v = 0; v < nv; ++v)
    if (!fixed[v]) index[v] = nFree++;
  ArapSolveResult result;
  if (nFree == 0 || nFree == nv) {
    if (nFree == nv) throw Error(name + ": ARAP needs at least one fixed vertex");
    return result;
  }
  // Global matrix: sum_t area_t G_t^T G_t on the free vertices (the cotangent Laplacian); fixed vertices go to the
  // right-hand side.
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(9 * nf);
  for (int f = 0; f < nf; ++f) {
    if (area[f] == 0.0) continue;
    const Eigen::Matrix3d K = area[f] * grad[f].transpose() * grad[f];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (index[F(f, i)] >= 0 && index[F(f, j)] >= 0) triplets.emplace_back(index[F(f, i)], index[F(f, j)], K(i, j));
  }
  const int ns = springs ? static_cast<int>(springs->edges.size()) : 0;
  for (int e = 0; e < ns; ++e) {
    const int i = index[springs->edges[e][0]], j = index[springs->edges[e][1]];
    const double w = springs->weights[e];
    if (i >= 0) triplets.emplace_back(i, i, w);
    if (j >= 0) triplets.emplace_back(j, j, w);
    if (i >= 0 && j >= 0) {
      triplets.emplace_back(i, j, -w);
      triplets.emplace_back(j, i, -w);
    }
  }
  Eigen::SparseMatrix<double> L(nFree, nFree);
  L.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
  if (solver.info() != Eigen::Success) throw Error(name + ": ARAP system cannot be factorised");

  std::vector<Eigen::Matrix2d> R(nf, Eigen::Matrix2d::Identity());
  std::vector<Eigen::Vector2d> targets(static_cast<size_t>(ns), Eigen::Vector2d::Zero());
  auto jacobian = [&](int f) {
    Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
    for (int k = 0; k < 3; ++k) J += uv.row(F(f, k)).transpose() * grad[f].col(k).transpose();
    return J;
  };
  // Local step: the rotation nearest each Jacobian (polar decomposition through the 2x2 SVD, det +1); returns the
  // ARAP energy of the current map (with those rotations).
  auto local = [&]() {
    double e = 0.0;
    for (int f = 0; f < nf; ++f) {
      if (area[f] == 0.0) continue;
      const Eigen::Matrix2d J = jacobian(f);
      const Eigen::JacobiSVD<Eigen::Matrix2d> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix2d U = svd.matrixU();
      if ((U * svd.matrixV().transpose()).determinant() < 0.0) U.col(1) = -U.col(1);
      R[f] = U * svd.matrixV().transpose();
      e += area[f] * (J - R[f]).squaredNorm();
    }
    if (ns > 0) {
      springs->project(uv, targets);
      for (int k = 0; k < ns; ++k) {
        const Eigen::Vector2d d = (uv.row(springs->edges[k][1]) - uv.row(springs->edges[k][0])).transpose();
        e += springs->weights[k] * (d - targets[k]).squaredNorm();
      }
    }
    return totalArea > 0.0 ? e / totalArea : 0.0;
  };
  // Global step: the free vertices minimising the energy for the current rotations.
  auto global = [&]() {
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(nFree, 2);
    for (int f = 0; f < nf; ++f) {
      if (area[f] == 0.0) continue;
      // d/du_k of area |sum_j u_j g_j^T - R|^2 = 0  ->  sum_j (g_k . g_j) u_j = R g_k.
      for (int k = 0; k < 3; ++k) {
        const int i = index[F(f, k)];
        if (i < 0) continue;
        Eigen::Vector2d b = R[f] * grad[f].col(k);
        for (int j = 0; j < 3; ++j)
          if (index[F(f, j)] < 0) b -= grad[f].col(k).dot(grad[f].col(j)) * uv.row(F(f, j)).transpose();
        rhs.row(i) += area[f] * b.transpose();
      }
    }
    // Springs: d/du_b of w |u_b - u_a - t|^2 = 0  ->  w u_b - w u_a = w t (and the negative for a).
    for (int k = 0; k < ns; ++k) {
      const int a = springs->edges[k][0], b = springs->edges[k][1];
      const double w = springs->weights[k];
      const int ia = index[a], ib = index[b];
      if (ib >= 0)
        rhs.row(ib) +=
            w * targets[k].transpose() + (ia < 0 ? Eigen::RowVector2d(w * uv.row(a)) : Eigen::RowVector2d::Zero());
      if (ia >= 0)
        rhs.row(ia) +=
            -w * targets[k].transpose() + (ib < 0 ? Eigen::RowVector2d(w * uv.row(b)) : Eigen::RowVector2d::Zero());
    }
    Eigen::MatrixX2d x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite()) throw Error(name + ": ARAP global step failed");
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(x.data(), 2 * nFree));
  };
  auto freeOf = [&]() {
    Eigen::VectorXd x(2 * nFree);
    for (int v = 0; v < nv; ++v)
      if (index[v] >= 0) x(index[v]) = uv(v, 0), x(nFree + index[v]) = uv(v, 1);
    return x;
  };
  auto setFree = [&](const Eigen::VectorXd& x) {
    for (int v = 0; v < nv; ++v)
      if (index[v] >= 0) uv(v, 0) = x(index[v]), uv(v, 1) = x(nFree + index[v]);
  };
  // Anderson acceleration of the local/global fixed point x -> G(x) (Peng et al. 2018, "Anderson Acceleration for
  // Geometry Optimization and Physics Simulation"): the next iterate mixes the last `depth` steps; an accelerated
  // iterate that raises the energy is dropped for the plain step, so the energy never increases.
  constexpr int depth = 5;
  std::vector<Eigen::VectorXd> dG, dF; // differences of successive G(x) and of residuals G(x) - x
  Eigen::VectorXd x = freeOf(), gPrev, fPrev, gPlain;
  double accepted = std::numeric_limits<double>::infinity(), last = -1.0;
  bool accelerated = false;
  for (int it = 0; it < options.iterations; ++it) {
    double e = local();
    if (accelerated && e >= accepted) {
      // Reject the accelerated iterate: back to the plain step, forget the history.
      x = gPlain;
      setFree(x);
      e = local();
      dG.clear();
      dF.clear();
      gPrev.resize(0);
    }
    result.iterations = it + 1;
    if (last >= 0.0 && std::abs(last - e) <= options.tolerance * std::max(e, 1e-12)) {
      last = e;
      break;
    }
    last = accepted = e;
    const Eigen::VectorXd g = global();
    const Eigen::VectorXd f = g - x;
    if (gPrev.size() > 0) {
      dG.push_back(g - gPrev);
      dF.push_back(f - fPrev);
      if (static_cast<int>(dG.size()) > depth) {
        dG.erase(dG.begin());
        dF.erase(dF.begin());
      }
    }
    gPrev = g;
    fPrev = f;
    gPlain = g;
    accelerated = !dF.empty();
    if (accelerated) {
      const int m = static_cast<int>(dF.size());
      Eigen::MatrixXd A(2 * nFree, m);
      for (int j = 0; j < m; ++j) A.col(j) = dF[j];
      const Eigen::VectorXd gamma = A.colPivHouseholderQr().solve(f);
      x = g;
      for (int j = 0; j < m; ++j) x -= gamma(j) * dG[j];
      if (!x.allFinite()) {
        x = g;
        accelerated = false;
      }
    } else {
      x = g;
    }
    setFree(x);
  }
  if (accelerated && local() >= accepted) setFree(gPlain);
  result.energy = last;
  return result;
}

} // namespace stylevo
