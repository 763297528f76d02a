// Isotropic remeshing: Botsch & Kobbelt, "A remeshing approach to multiresolution modeling" (SGP 2004), with
// the usual safeguards (no collapse that creates a long edge or folds a face, no flip that folds a face) and
// boundary handling as described in remesh.h.
#include "core/mesh/remesh.h"

#include "core/mesh/bvh.h"
#include "core/util/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace stylevo {
namespace {

using Vec = Eigen::Vector3d;
using VH = TriMesh::VertexHandle;
using HH = TriMesh::HalfedgeHandle;
using EH = TriMesh::EdgeHandle;
using FH = TriMesh::FaceHandle;

Vec toEigen(const TriMesh::Point& p) {
  return Vec(p[0], p[1], p[2]);
}
TriMesh::Point toOm(const Vec& v) {
  return TriMesh::Point(v[0], v[1], v[2]);
}

// Distance from p to triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
double pointTriangleDistance(const Vec& p, const Vec& a, const Vec& b, const Vec& c) {
  const Vec ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Vec bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Vec cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

// Closest points on the input's boundary edges, through a uniform hash grid of the segments.
class BoundaryProjector {
public:
  BoundaryProjector(const Body& body, double cell) : cell_(cell) {
    const TriMesh& m = body.mesh();
    for (const auto& eh : m.edges()) {
      if (!m.is_boundary(eh)) continue;
      const auto h = m.halfedge_handle(eh, 0);
      segments_.push_back({toEigen(m.point(m.from_vertex_handle(h))), toEigen(m.point(m.to_vertex_handle(h)))});
    }
    for (size_t s = 0; s < segments_.size(); ++s) {
      const auto& [a, b] = segments_[s];
      const Vec lo = a.cwiseMin(b), hi = a.cwiseMax(b);
      const auto c0 = cellOf(lo), c1 = cellOf(hi);
      for (auto x = c0[0]; x <= c1[0]; ++x)
        for (auto y = c0[1]; y <= c1[1]; ++y)
          for (auto z = c0[2]; z <= c1[2]; ++z) grid_[key({x, y, z})].push_back(static_cast<int>(s));
    }
  }
  bool empty() const { return segments_.empty(); }

  Vec project(const Vec& q) const {
    double best = INFINITY;
    Vec bestP = q;
    auto test = [&](int s) {
      const auto& [a, b] = segments_[s];
      const Vec d = b - a;
      const double len2 = d.squaredNorm();
      const double t = len2 > 0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
      const Vec p = a + t * d;
      const double dist = (p - q).squaredNorm();
      if (dist < best) {
        best = dist;
        bestP = p;
      }
    };
    const auto c = cellOf(q);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == grid_.end()) continue;
          for (int s : it->second) test(s);
        }
    // A hit within one cell is exact (every segment within `cell_` of q is in the 27 cells).
    if (best > cell_ * cell_)
      for (size_t s = 0; s < segments_.size(); ++s) test(static_cast<int>(s));
    return bestP;
  }

private:
  std::array<std::int64_t, 3> cellOf(const Vec& p) const {
    return {static_cast<std::int64_t>(std::floor(p[0] / cell_)), static_cast<std::int64_t>(std::floor(p[1] / cell_)),
            static_cast<std::int64_t>(std::floor(p[2] / cell_))};
  }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
    std::uint64_t h = 1469598103934665603ull;
    for (auto v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return h;
  }
  double cell_;
  std::vector<std::pair<Vec, Vec>> segments_;
  std::unordered_map<std::uint64_t, std::vector<int>> grid_; // hash collisions only add candidates
};

class Remesher {
public:
  Remesher(TriMesh& m, double L) : m_(m) { setTarget(L); }
  void setTarget(double L) {
    L_ = L;
    high_ = 4.0 / 3.0 * L;
    low_ = 4.0 / 5.0 * L;
  }
  double meanEdge() const {
    double sum = 0;
    size_t n = 0;
    for (const auto& e : m_.edges()) {
      sum += m_.calc_edge_length(e);
      ++n;
    }
    return n ? sum / n : 0.0;
  }

  int splitLong() {
    int n = 0;
    const double high2 = high_ * high_;
    // Passes over the edges present at the start of each pass (as pmp-library does); splitting the new edges
    // within the same pass would keep cutting the same slivers.
    for (int pass = 0; pass < 10; ++pass) {
      int splitsThisPass = 0;
      const size_t ne = m_.n_edges();
      for (size_t i = 0; i < ne; ++i) {
        const EH e(static_cast<int>(i));
        if (m_.status(e).deleted()) continue;
        const HH h = m_.halfedge_handle(e, 0);
        const Vec a = toEigen(m_.point(m_.from_vertex_handle(h))), b = toEigen(m_.point(m_.to_vertex_handle(h)));
        if (!((b - a).squaredNorm() > high2)) continue;
        m_.split(e, toOm(0.5 * (a + b)));
        locked_.push_back(0);
        if (m_.n_vertices() > maxVertices_)
          throw Error("remesh: more than " + std::to_string(maxVertices_) + " vertices");
        ++splitsThisPass;
      }
      n += splitsThisPass;
      if (splitsThisPass == 0) break;
    }
    return n;
  }

  int collapseShort() {
    int n = 0;
    const double low2 = low_ * low_, high2 = high_ * high_;
    for (size_t i = 0; i < m_.n_edges(); ++i) {
      const EH e(static_cast<int>(i));
      if (m_.status(e).deleted()) continue;
      HH h = m_.halfedge_handle(e, 0);
      if (sqrLen(h) >= low2) continue;
      for (int side = 0; side < 2; ++side) {
        const HH hh = side == 0 ? h : m_.opposite_halfedge_handle(h);
        if (canCollapse(hh, high2)) {
          m_.collapse(hh);
          ++n;
          break;
        }
      }
    }
    return n;
  }

  int flipValence() {
    int n = 0;
    for (size_t i = 0; i < m_.n_edges(); ++i) {
      const EH e(static_cast<int>(i));
      if (m_.status(e).deleted() || m_.is_boundary(e)) continue;
      const HH h0 = m_.halfedge_handle(e, 0), h1 = m_.halfedge_handle(e, 1);
      const VH a = m_.to_vertex_handle(h0), b = m_.to_vertex_handle(h1);
      const VH c = m_.to_vertex_handle(m_.next_halfedge_handle(h0));
      const VH d = m_.to_vertex_handle(m_.next_halfedge_handle(h1));
      auto dev = [&](VH v, int delta) {
        const int target = m_.is_boundary(v) ? 4 : 6;
        return std::abs(static_cast<int>(m_.valence(v)) + delta - target);
      };
      const int before = dev(a, 0) + dev(b, 0) + dev(c, 0) + dev(d, 0);
      const int after = dev(a, -1) + dev(b, -1) + dev(c, 1) + dev(d, 1);
      if (after >= before) continue;
      if (m_.valence(a) <= 3 || m_.valence(b) <= 3) continue;
      if (!m_.is_flip_ok(e)) continue;
      // The two new faces (c, d, a) ... must not fold against the old ones.
      const Vec pa = pos(a), pb = pos(b), pc = pos(c), pd = pos(d);
      const Vec nOld0 = (pa - pb).cross(pc - pb), nOld1 = (pb - pa).cross(pd - pa);
      const Vec nNew0 = (pd - pc).cross(pa - pc), nNew1 = (pc - pd).cross(pb - pd);
      const Vec nOld = nOld0.normalized() + nOld1.normalized();
      if (nNew0.dot(nOld) <= 0 || nNew1.dot(nOld) <= 0) continue;
      if (nNew0.normalized().dot(nNew1.normalized()) < 0.2) continue;
      // Do not cut across a ridge: the two diagonals must nearly meet (gap between the lines ab and cd).
      const Vec cross = (pb - pa).cross(pd - pc);
      const double cn = cross.norm();
      if (cn > 0 && std::abs((pc - pa).dot(cross)) / cn > 0.1 * L_) continue;
      m_.flip(e);
      ++n;
    }
    return n;
  }

  // Boundary vertices whose boundary turns by more than 30 degrees are kept in place (corners).
  void markCorners() {
    locked_.assign(m_.n_vertices(), 0);
    for (const auto& v : m_.vertices()) {
      if (!m_.is_boundary(v)) continue;
      VH prev, next;
      boundaryNeighbours(v, prev, next);
      if (!prev.is_valid() || !next.is_valid()) {
        locked_[v.idx()] = 1;
        continue;
      }
      const Vec d0 = (pos(v) - pos(prev)).normalized(), d1 = (pos(next) - pos(v)).normalized();
      if (d0.dot(d1) < std::cos(M_PI / 6)) locked_[v.idx()] = 1;
    }
  }

  void relax(const FaceBvh* bvh, const Eigen::MatrixX3d* inputNormals, const BoundaryProjector* boundary) {
    const size_t nv = m_.n_vertices();
    // Vertex normals and areas (area-weighted face normals, a third of each face's area).
    std::vector<Vec> normal(nv, Vec::Zero());
    std::vector<double> area(nv, 0.0);
    for (const auto& f : m_.faces()) {
      auto fv = m_.fv_iter(f);
      const VH a = *fv, b = *++fv, c = *++fv;
      const Vec n = (pos(b) - pos(a)).cross(pos(c) - pos(a)); // twice the area times the unit normal
      for (VH v : {a, b, c}) {
        normal[v.idx()] += n;
        area[v.idx()] += n.norm() / 6.0;
      }
    }
    std::vector<Vec> next(nv);
    for (const auto& v : m_.vertices()) {
      const Vec p = pos(v);
      next[v.idx()] = p;
      if (locked_[v.idx()]) continue;
      if (m_.is_boundary(v)) {
        VH a, b;
        boundaryNeighbours(v, a, b);
        if (!a.is_valid() || !b.is_valid()) continue;
        const Vec t = (pos(b) - pos(a)).normalized();
        const Vec q = 0.5 * (pos(a) + pos(b));
        next[v.idx()] = p + t * t.dot(q - p);
        continue;
      }
      Vec q = Vec::Zero();
      double w = 0;
      for (const auto& u : m_.vv_range(v)) {
        q += area[u.idx()] * pos(u);
        w += area[u.idx()];
      }
      if (!(w > 0)) continue;
      q /= w;
      const double nn = normal[v.idx()].norm();
      if (!(nn > 0)) continue;
      const Vec n = normal[v.idx()] / nn;
      const Vec d = q - p;
      next[v.idx()] = p + relaxWeight_ * (d - n * n.dot(d));
    }
    for (const auto& v : m_.vertices()) {
      Vec p = next[v.idx()];
      if (!locked_[v.idx()]) {
        if (m_.is_boundary(v)) {
          if (boundary && !boundary->empty()) p = boundary->project(p);
        } else if (bvh) {
          // The closest point must lie on a part of the input facing the same way; where two sheets nearly touch
          // (armpits, between the legs) the nearest point may belong to the other one: then the vertex stays.
          const ClosestPoint cp = bvh->closestPoint(p, L_);
          const double nn = normal[v.idx()].norm();
          const bool agrees =
              cp.point.valid() && nn > 0 && inputNormals->row(cp.point.face).dot(normal[v.idx()] / nn) > 0.3;
          p = agrees ? cp.position : pos(v);
        }
      }
      next[v.idx()] = p;
    }
    for (const auto& v : m_.vertices()) m_.set_point(v, toOm(next[v.idx()]));
  }

private:
  Vec pos(VH v) const { return toEigen(m_.point(v)); }
  double sqrLen(HH h) const { return (pos(m_.to_vertex_handle(h)) - pos(m_.from_vertex_handle(h))).squaredNorm(); }

  void boundaryNeighbours(VH v, VH& prev, VH& next) const {
    prev = next = VH();
    for (const auto& h : m_.voh_range(v)) {
      if (m_.is_boundary(h)) next = m_.to_vertex_handle(h);
      if (m_.is_boundary(m_.opposite_halfedge_handle(h))) prev = m_.to_vertex_handle(h);
    }
  }

  // Collapse from(h) into to(h).
  bool canCollapse(HH h, double high2) const {
    const VH v0 = m_.from_vertex_handle(h), v1 = m_.to_vertex_handle(h);
    if (locked_[v0.idx()]) return false;
    const bool b0 = m_.is_boundary(v0), b1 = m_.is_boundary(v1);
    const bool be = m_.is_boundary(m_.edge_handle(h));
    if (b0 && !be) return false; // a boundary vertex may only slide along the boundary
    if (b0 && b1 && !be) return false;
    if (!m_.is_collapse_ok(h)) return false;
    const Vec p1 = pos(v1);
    for (const auto& w : m_.vv_range(v0))
      if (w != v1 && (pos(w) - p1).squaredNorm() > high2) return false;
    // No face around v0 may fold when v0 moves to p1.
    const Vec p0 = pos(v0);
    for (const auto& f : m_.vf_range(v0)) {
      auto fv = m_.fv_iter(f);
      VH c[3] = {*fv, *++fv, *++fv};
      bool hasV1 = false;
      for (VH x : c) hasV1 = hasV1 || x == v1;
      if (hasV1) continue;
      Vec q[3];
      for (int k = 0; k < 3; ++k) q[k] = pos(c[k]);
      const Vec nOld = (q[1] - q[0]).cross(q[2] - q[0]);
      for (int k = 0; k < 3; ++k)
        if (c[k] == v0) q[k] = p1;
      const Vec nNew = (q[1] - q[0]).cross(q[2] - q[0]);
      if (nNew.dot(nOld) <= 0.2 * nOld.norm() * nNew.norm()) return false;
      if (nNew.norm() < 1e-12 * std::max(1.0, nOld.norm())) return false;
    }
    // The removed vertex must stay close to the surface that replaces it (keeps tips and thin features).
    double nearest = INFINITY;
    for (const auto& f : m_.vf_range(v0)) {
      auto fv = m_.fv_iter(f);
      VH c[3] = {*fv, *++fv, *++fv};
      bool hasV1 = false;
      for (VH x : c) hasV1 = hasV1 || x == v1;
      if (hasV1) continue;
      Vec q[3];
      for (int k = 0; k < 3; ++k) q[k] = c[k] == v0 ? p1 : pos(c[k]);
      nearest = std::min(nearest, pointTriangleDistance(p0, q[0], q[1], q[2]));
    }
    if (std::isfinite(nearest) && nearest > 0.1 * L_) return false;
    return true;
  }

  TriMesh& m_;
  double L_ = 1.0, high_ = 4.0 / 3.0, low_ = 0.8;

public:
  size_t maxVertices_ = 50'000'000;
  double relaxWeight_ = 1.0;
  std::vector<char> locked_;
};

Body toBody(const TriMesh& m, const std::string& name) {
  Eigen::MatrixX3d P(static_cast<Eigen::Index>(m.n_vertices()), 3);
  for (const auto& v : m.vertices()) P.row(v.idx()) = toEigen(m.point(v)).transpose();
  Eigen::MatrixX3i F(static_cast<Eigen::Index>(m.n_faces()), 3);
  for (const auto& f : m.faces()) {
    int k = 0;
    for (const auto& v : m.fv_range(f)) F(f.idx(), k++) = v.idx();
  }
  return Body(std::move(P), std::move(F), name);
}

} // namespace

Body remesh(const Body& body, const RemeshOptions& options, RemeshStats* stats) {
  const double L = options.targetEdge;
  if (!(L > 0) || !std::isfinite(L)) throw Error("remesh " + body.name() + ": target edge length must be positive");
  const double expectedFaces = body.totalArea() / (std::sqrt(3.0) / 4.0 * L * L);
  if (expectedFaces > 2e7)
    throw Error("remesh " + body.name() + ": target edge " + std::to_string(L) + " cm would give about " +
                std::to_string(static_cast<long long>(expectedFaces)) + " faces");
  TriMesh m = body.mesh();
  std::unique_ptr<FaceBvh> bvh;
  std::unique_ptr<BoundaryProjector> boundary;
  if (options.projectToInput) {
    bvh = std::make_unique<FaceBvh>(body);
    if (body.hasBoundary())
      boundary = std::make_unique<BoundaryProjector>(body, 2.0 * std::max(L, body.meanEdgeLength()));
  }
  Remesher r(m, L);
  r.relaxWeight_ = std::clamp(options.relaxation, 0.0, 1.0);
  r.maxVertices_ = static_cast<size_t>(8 * expectedFaces) + 10 * body.numVertices() + 1000;
  RemeshStats st;
  // The split/collapse band [4/5, 4/3] L leaves the mean edge anywhere inside it depending on the input, so the
  // working target is corrected after each iteration to bring the mean edge to L.
  double working = L;
  for (int it = 0; it < options.iterations; ++it) {
    if (it > 0) {
      const double mean = r.meanEdge();
      if (mean > 0) working = std::clamp(working * L / mean, 0.75 * L, 1.33 * L);
      r.setTarget(working);
    }
    r.markCorners();
    st.splits += r.splitLong();
    st.collapses += r.collapseShort();
    m.garbage_collection();
    r.markCorners();
    st.flips += r.flipValence();
    for (int s = 0; s < std::max(1, options.relaxationSteps); ++s)
      r.relax(bvh.get(), &body.faceNormals(), boundary.get());
  }
  m.garbage_collection();
  if (stats) *stats = st;
  return toBody(m, body.name());
}

} // namespace stylevo
