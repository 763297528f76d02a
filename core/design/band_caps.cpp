#include "core/design/band_caps.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace stylevo {

namespace {

Eigen::Vector3d toEigen(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}

// The point at arc length s back from the end of the polyline (its first point when it is shorter).
Eigen::Vector3d pointBack(const std::vector<Eigen::Vector3d>& axis, double s) {
  double acc = 0.0;
  for (size_t i = axis.size() - 1; i > 0; --i) {
    const double len = (axis[i] - axis[i - 1]).norm();
    if (acc + len >= s && len > 0.0) return axis[i] + (axis[i - 1] - axis[i]) * ((s - acc) / len);
    acc += len;
  }
  return axis.front();
}

double axisLength(const std::vector<Eigen::Vector3d>& axis) {
  double len = 0.0;
  for (size_t i = 1; i < axis.size(); ++i) len += (axis[i] - axis[i - 1]).norm();
  return len;
}

} // namespace

BandCaps::BandCaps(const TriMesh& band) : band_(band) {
  for (const auto vh : band.vertices()) {
    if (!band.is_boundary(vh)) continue;
    for (const auto heh : band.voh_range(vh))
      if (band.is_boundary(heh)) {
        boundary_.push_back(heh);
        break;
      }
  }
}

std::optional<BandCap> BandCaps::fit(const std::vector<Eigen::Vector3d>& axis, const Eigen::Vector3d& normal,
                                     const BandCapOptions& options) const {
  if (axis.size() < 2 || boundary_.empty() || axisLength(axis) < options.tangentFrom) return std::nullopt;
  const Eigen::Vector3d p = axis.back();
  const Eigen::Vector3d n = normal.normalized();
  Eigen::Vector3d t = pointBack(axis, options.tangentFrom) - pointBack(axis, options.tangentTo);
  t = t - t.dot(n) * n;
  if (!(t.norm() > 1e-9)) return std::nullopt;
  t.normalize();
  const Eigen::Vector3d b = n.cross(t);

  // The boundary around the cap, in order: from the boundary vertex nearest the axis's end (a corner of the
  // terminal triangle) both ways, as far as the cap could reach.
  const double reach = options.maxShift + options.maxRadius;
  size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < boundary_.size(); ++i) {
    const double d = (toEigen(band_.point(band_.from_vertex_handle(boundary_[i]))) - p).squaredNorm();
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  if (std::sqrt(best) > reach) return std::nullopt;
  const int maxSteps = 256;
  std::vector<Eigen::Vector2d> ahead, behind; // tangent-plane coordinates (along t, along b) from p
  auto planar = [&](TriMesh::VertexHandle vh) {
    const Eigen::Vector3d d = toEigen(band_.point(vh)) - p;
    return Eigen::Vector2d(d.dot(t), d.dot(b));
  };
  const TriMesh::HalfedgeHandle start = boundary_[nearest];
  ahead.push_back(planar(band_.from_vertex_handle(start)));
  bool wholeLoop = false; // a loop within reach all round: walked once
  for (auto heh = start; static_cast<int>(ahead.size()) < maxSteps;) {
    const auto vh = band_.to_vertex_handle(heh);
    wholeLoop = vh == band_.from_vertex_handle(start);
    if (wholeLoop || (toEigen(band_.point(vh)) - p).norm() > reach) break;
    ahead.push_back(planar(vh));
    heh = band_.next_halfedge_handle(heh);
  }
  for (auto heh = band_.prev_halfedge_handle(start); !wholeLoop && static_cast<int>(behind.size()) < maxSteps;) {
    const auto vh = band_.from_vertex_handle(heh);
    if (vh == band_.from_vertex_handle(start) || (toEigen(band_.point(vh)) - p).norm() > reach) break;
    behind.push_back(planar(vh));
    heh = band_.prev_halfedge_handle(heh);
  }
  std::vector<Eigen::Vector2d> chain(behind.rbegin(), behind.rend());
  chain.insert(chain.end(), ahead.begin(), ahead.end());
  if (chain.size() < 4) return std::nullopt;

  // The tip: the chain's point farthest along t.
  size_t tip = 0;
  for (size_t i = 1; i < chain.size(); ++i)
    if (chain[i].x() > chain[tip].x()) tip = i;

  Eigen::Vector2d c(0.0, 0.0);
  BandCap cap;
  for (int iter = 0; iter < options.iterations; ++iter) {
    // The run of boundary points ahead of the centre, from the tip both ways, closed off by the points where the
    // boundary crosses the line through the centre across the curve.
    std::vector<Eigen::Vector2d> run{chain[tip]};
    if (chain[tip].x() <= c.x()) return std::nullopt;
    for (int dir = -1; dir <= 1; dir += 2) {
      for (long i = static_cast<long>(tip) + dir; i >= 0 && i < static_cast<long>(chain.size()); i += dir) {
        const Eigen::Vector2d& q = chain[static_cast<size_t>(i)];
        if (q.x() < c.x()) {
          const Eigen::Vector2d& prev = chain[static_cast<size_t>(i - dir)];
          const double u = (prev.x() - c.x()) / (prev.x() - q.x());
          run.push_back(prev + u * (q - prev));
          break;
        }
        run.push_back(q);
      }
    }
    if (run.size() < 4) return std::nullopt;
    // Algebraic circle fit: x^2 + y^2 + D x + E y + F = 0 in least squares, about the run's mean (conditioning).
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& q : run) mean += q;
    mean /= static_cast<double>(run.size());
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (const auto& q : run) {
      const Eigen::Vector2d r = q - mean;
      const Eigen::Vector3d row(r.x(), r.y(), 1.0);
      A += row * row.transpose();
      rhs -= row * r.squaredNorm();
    }
    const Eigen::Vector3d sol = A.ldlt().solve(rhs);
    if (!sol.allFinite()) return std::nullopt;
    const Eigen::Vector2d next = mean + Eigen::Vector2d(-0.5 * sol[0], -0.5 * sol[1]);
    const double r2 = 0.25 * (sol[0] * sol[0] + sol[1] * sol[1]) - sol[2];
    if (!(r2 > 0.0)) return std::nullopt;
    cap.radius = std::sqrt(r2);
    cap.points = static_cast<int>(run.size());
    if (cap.radius < options.minRadius || cap.radius > options.maxRadius || next.norm() > options.maxShift)
      return std::nullopt;
    const double moved = (next - c).norm();
    c = next;
    if (moved < 1e-4) break;
  }
  cap.centre = p + c.x() * t + c.y() * b;
  cap.direction = t;
  return cap;
}

} // namespace stylevo
