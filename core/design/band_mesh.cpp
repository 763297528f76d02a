#include "core/design/band_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace stylevo {
namespace {

using VH = TriMesh::VertexHandle;

Eigen::Vector3d toEigen(const TriMesh::Point& p) {
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

// Cotangent of the angle at apex in the triangle (apex, a, b).
double cotAt(const Eigen::Vector3d& apex, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = a - apex, v = b - apex;
  const double s = u.cross(v).norm();
  return s > 0.0 ? u.dot(v) / s : -std::numeric_limits<double>::infinity();
}

// |grad d| of face f (d linear on the face).
double gradientNorm(const Body& body, const DesignField& field, int f) {
  const auto& F = body.faces();
  const Eigen::Vector3d p0 = body.positions().row(F(f, 0)).transpose();
  const Eigen::Vector3d p1 = body.positions().row(F(f, 1)).transpose();
  const Eigen::Vector3d p2 = body.positions().row(F(f, 2)).transpose();
  const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0); // 2 A times the unit normal
  const double n2 = n.squaredNorm();
  if (!(n2 > 0.0)) return 0.0;
  // grad d = sum_i d_i (n x e_i) / |n|^2, e_i the edge opposite corner i (counter-clockwise).
  const Eigen::Vector3d g =
      (field[F(f, 0)] * n.cross(p2 - p1) + field[F(f, 1)] * n.cross(p0 - p2) + field[F(f, 2)] * n.cross(p1 - p0)) / n2;
  return g.norm();
}

int findSetRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// The slope of the field on each side of its zero set, at the vertices of the faces the zero set crosses (0 where
// there is no estimate): per connected component of negative vertices (a band) and of positive vertices (a patch),
// the 75th percentile of |grad d| over its faces next to the zero set. A design field is a distance scaled by
// different factors on the two sides (the band's values by d_min / delta_d = 10, a patch's by
// d_max / (g_max - delta_d), ~0.1-0.3), so the linear interpolant of the scaled values crosses zero next to the
// positive vertex, not where the distance is delta_d: the band's edge followed the mesh vertices, a zigzag of up to
// an edge length whose pattern changed with every sub-millimetre shift of the curves (measured on the default body:
// the curves moved 0.06 cm on the first round trip and 0.03-0.06 cm on the second; with the slopes 0.01-0.03 and
// 0.007-0.017). Dividing each value by its side's slope first puts the crossing where the underlying distance
// crosses delta_d. The upper percentile skips the faces the curve itself runs through (the distance's kink, where
// the interpolated slope is lower). Where a vertex's own slope is off its component's by more than 3x (blends,
// erosions: no scaled distance there), the raw values.
std::vector<double> sideScales(const Body& body, const DesignField& field) {
  const double quantile = 0.75;
  const auto& F = body.faces();
  const int nf = body.numFaces();
  const int nv = body.numVertices();
  auto negative = [&](int v) { return field[v] < 0.0; };
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> needed(nv, 0);
  const auto& adj = body.faceAdjacency();
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a > b && adj(f, k) >= 0) continue; // an interior edge is seen from both faces: once is enough
      if (negative(a) != negative(b)) {
        needed[a] = needed[b] = 1;
        continue;
      }
      const int ra = findSetRoot(parent, a), rb = findSetRoot(parent, b);
      if (ra != rb) parent[ra] = rb;
    }
  }
  std::vector<std::vector<double>> samples(nv);
  std::vector<double> local(nv, 0.0);
  for (int f = 0; f < nf; ++f) {
    const bool n0 = negative(F(f, 0)), n1 = negative(F(f, 1)), n2 = negative(F(f, 2));
    if (n0 != n1 || n1 != n2) continue;
    if (!needed[F(f, 0)] && !needed[F(f, 1)] && !needed[F(f, 2)]) continue;
    const double g = gradientNorm(body, field, f);
    if (!(g > 0.0) || !std::isfinite(g)) continue;
    samples[findSetRoot(parent, F(f, 0))].push_back(g);
    for (int k = 0; k < 3; ++k) local[F(f, k)] = std::max(local[F(f, k)], g);
  }
  std::vector<double> rootScale(nv, 0.0);
  for (int r = 0; r < nv; ++r) {
    auto& v = samples[r];
    if (v.empty()) continue;
    const size_t k = std::min(v.size() - 1, static_cast<size_t>(quantile * static_cast<double>(v.size())));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    rootScale[r] = v[k];
  }
  std::vector<double> scale(nv, 0.0);
  for (int v = 0; v < nv; ++v)
    if (needed[v]) scale[v] = rootScale[findSetRoot(parent, v)];
  // Where the vertex's own slope (the steepest same-sign face around it) is off its component's by more than 3x, the
  // field is no scaled distance there (an eroded panel's middle, a crossover's blend in the buffer): no estimate, so
  // the crossings there interpolate the raw values.
  for (int v = 0; v < nv; ++v)
    if (needed[v] && (local[v] > 3.0 * scale[v] || 3.0 * local[v] < scale[v])) scale[v] = 0.0;
  return scale;
}

} // namespace

BandMesh buildBandMesh(const Body& body, const DesignField& field) {
  BandMesh band;
  const auto& F = body.faces();
  const int nv = body.numVertices();
  auto negative = [&](int v) { return field[v] < 0.0; };
  std::vector<int> vertexIndex(nv, -1);
  std::vector<int> crossingIndex(3 * static_cast<size_t>(body.numFaces()), -1); // by (face, edge)
  const auto& adj = body.faceAdjacency();

  auto addPoint = [&](const Eigen::Vector3d& p, const SurfacePoint& sp) {
    band.mesh.add_vertex(TriMesh::Point(p.x(), p.y(), p.z()));
    band.points.push_back(sp);
    return static_cast<int>(band.points.size()) - 1;
  };
  auto bodyVertex = [&](int f, int k) {
    const int v = F(f, k);
    if (vertexIndex[v] < 0) {
      Eigen::Vector3d b = Eigen::Vector3d::Zero();
      b[k] = 1.0;
      vertexIndex[v] = addPoint(body.positions().row(v).transpose(), SurfacePoint(f, b));
    }
    return vertexIndex[v];
  };
  band.sideScale = sideScales(body, field);
  const std::vector<double>& scale = band.sideScale;
  auto crossing = [&](int f, int k) {
    const int a = F(f, k), b = F(f, (k + 1) % 3);
    if (crossingIndex[3 * f + k] >= 0) return crossingIndex[3 * f + k];
    // t along a -> b, from the values divided by their side's slope (see sideScales); clamped away from the corners
    // so no band triangle degenerates.
    const bool scaled = scale[a] > 0.0 && scale[b] > 0.0; // else the raw values
    const double da = scaled ? field[a] / scale[a] : field[a], db = scaled ? field[b] / scale[b] : field[b];
    const double t = std::clamp(da / (da - db), 1e-3, 1.0 - 1e-3);
    Eigen::Vector3d bary = Eigen::Vector3d::Zero();
    bary[k] = 1.0 - t;
    bary[(k + 1) % 3] = t;
    const Eigen::Vector3d p = (1.0 - t) * body.positions().row(a).transpose() + t * body.positions().row(b).transpose();
    const int idx = addPoint(p, SurfacePoint(f, bary));
    crossingIndex[3 * f + k] = idx;
    if (const int g = adj(f, k); g >= 0) // the same crossing for the face across the edge
      for (int j = 0; j < 3; ++j)
        if (F(g, j) == b && F(g, (j + 1) % 3) == a) crossingIndex[3 * g + j] = idx;
    return idx;
  };

  // Room for the band up front (a face part adds at most 2 triangles and 2 vertices of its own): growing OpenMesh's
  // property arrays one face at a time cost more than the faces themselves.
  {
    int touched = 0;
    for (int f = 0; f < body.numFaces(); ++f)
      if (negative(F(f, 0)) || negative(F(f, 1)) || negative(F(f, 2))) ++touched;
    band.mesh.reserve(2 * touched + 16, 5 * touched + 16, 2 * touched + 16);
    band.points.reserve(2 * touched + 16);
  }
  for (int f = 0; f < body.numFaces(); ++f) {
    const bool n0 = negative(F(f, 0)), n1 = negative(F(f, 1)), n2 = negative(F(f, 2));
    if (!n0 && !n1 && !n2) continue;
    std::array<int, 4> poly{};
    int m = 0;
    for (int k = 0; k < 3; ++k) {
      const bool nk = negative(F(f, k)), nj = negative(F(f, (k + 1) % 3));
      if (nk) poly[m++] = bodyVertex(f, k);
      if (nk != nj) poly[m++] = crossing(f, k);
    }
    std::array<std::array<int, 3>, 2> tris;
    int nt = 0;
    if (m == 3) {
      tris[nt++] = {poly[0], poly[1], poly[2]};
    } else {
      auto P = [&](int i) { return toEigen(band.mesh.point(VH(poly[i]))); };
      if ((P(0) - P(2)).norm() <= (P(1) - P(3)).norm()) {
        tris[nt++] = {poly[0], poly[1], poly[2]};
        tris[nt++] = {poly[0], poly[2], poly[3]};
      } else {
        tris[nt++] = {poly[0], poly[1], poly[3]};
        tris[nt++] = {poly[1], poly[2], poly[3]};
      }
    }
    for (int i = 0; i < nt; ++i) {
      const auto fh = band.mesh.add_face(VH(tris[i][0]), VH(tris[i][1]), VH(tris[i][2]));
      if (!fh.is_valid()) ++band.skippedFaces;
    }
  }
  return band;
}

namespace {

// Delaunay flips: an interior edge whose opposite angles sum to more than pi is flipped when the flip keeps
// both triangles facing the same way as before. Returns the number of flips.
int delaunayFlips(TriMesh& mesh) {
  // A work list of edges to test: all at first, then the four outer edges of every flipped pair.
  std::vector<TriMesh::EdgeHandle> queue;
  std::vector<char> queued(mesh.n_edges(), 0);
  for (auto eh : mesh.edges()) {
    if (mesh.is_boundary(eh)) continue; // never flipped, and never queued again (not an inner edge of a face pair)
    queue.push_back(eh);
    queued[eh.idx()] = 1;
  }
  std::reverse(queue.begin(), queue.end()); // pop_back then visits edges in index order
  int total = 0;
  const size_t maxFlips = 20 * mesh.n_edges();
  while (!queue.empty() && static_cast<size_t>(total) < maxFlips) {
    const auto eh = queue.back();
    queue.pop_back();
    queued[eh.idx()] = 0;
    if (mesh.status(eh).deleted() || mesh.is_boundary(eh)) continue;
    const auto h0 = mesh.halfedge_handle(eh, 0), h1 = mesh.halfedge_handle(eh, 1);
    const Eigen::Vector3d a = toEigen(mesh.point(mesh.from_vertex_handle(h0)));
    const Eigen::Vector3d b = toEigen(mesh.point(mesh.to_vertex_handle(h0)));
    const Eigen::Vector3d c = toEigen(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h0))));
    const Eigen::Vector3d d = toEigen(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h1))));
    // Opposite angles summing to more than pi: their cotangents sum below 0.
    if (cotAt(c, a, b) + cotAt(d, b, a) >= -1e-9) continue;
    if (!mesh.is_flip_ok(eh)) continue;
    // Before: (a, b, c) and (b, a, d); after: (a, d, c) and (b, c, d).
    const Eigen::Vector3d nOld = (b - a).cross(c - a) + (a - b).cross(d - b);
    const Eigen::Vector3d n1 = (d - a).cross(c - a), n2 = (c - b).cross(d - b);
    if (n1.dot(nOld) <= 0.0 || n2.dot(nOld) <= 0.0) continue;
    const std::array<TriMesh::HalfedgeHandle, 4> outer = {mesh.next_halfedge_handle(h0), mesh.prev_halfedge_handle(h0),
                                                          mesh.next_halfedge_handle(h1), mesh.prev_halfedge_handle(h1)};
    mesh.flip(eh);
    ++total;
    for (const auto h : outer) {
      const auto e = mesh.edge_handle(h);
      if (!queued[e.idx()]) {
        queued[e.idx()] = 1;
        queue.push_back(e);
      }
    }
  }
  return total;
}

int countInterior(const TriMesh& mesh) {
  int n = 0;
  for (auto vh : mesh.vertices())
    if (!mesh.is_boundary(vh)) ++n;
  return n;
}

} // namespace

namespace {

// Collapses interior vertex v into one of its neighbours: the nearest one for which the collapse is topologically
// legal and turns no remaining face by more than the allowed deviation (nor makes it degenerate). Boundary
// neighbours are preferred (each collapse then removes v for good). Returns whether v went.
// One outgoing halfedge v -> a of a vertex's one-ring, with its face (v, a, b) when it has one.
struct Spoke {
  TriMesh::HalfedgeHandle h;
  VH a, b; // b invalid: no face on this side (boundary halfedge)
  Eigen::Vector3d pa, pb, n0;
  double l0 = 0.0;
};

// OpenMesh's TriConnectivity::is_collapse_ok(v -> w) for an interior vertex v whose whole one-ring (all nc spokes,
// each with its face) is at hand, without its calls into the library: for such a v the edge and both vertices are
// live and neither of its boundary tests can fail (every halfedge at v has a face), so what is left is that the two
// vertices opposite the edge differ and that v and w share no other neighbour (the link condition). Same answer, no
// mesh change (OpenMesh's version tags the rings' vertices, which nothing here reads).
bool linkConditionOk(TriMesh& mesh, const Spoke* ring, int nc, const Spoke& target) {
  const VH w = target.a, vl = target.b;
  const VH vr = mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(target.h)));
  if (vl == vr) return false;
  // The neighbours of w, walked around it (outgoing halfedges, next of opposite).
  std::array<VH, 64> around;
  int na = 0;
  const auto h0 = mesh.halfedge_handle(w);
  auto hw = h0;
  do {
    if (na == static_cast<int>(around.size())) return mesh.is_collapse_ok(target.h); // a huge ring: the library
    around[na++] = mesh.to_vertex_handle(hw);
    hw = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(hw));
  } while (hw != h0);
  for (int j = 0; j < nc; ++j) {
    const VH x = ring[j].a;
    if (x == vl || x == vr) continue;
    for (int i = 0; i < na; ++i)
      if (around[i] == x) return false;
  }
  return true;
}

bool collapseInterior(TriMesh& mesh, VH v, double minCos) {
  const Eigen::Vector3d pv = toEigen(mesh.point(v));
  // The one-ring, read once: every outgoing halfedge v -> a with its face (v, a, b) when it has one. The geometric
  // test below is the cheaper one, so it runs before the topological one (both must pass; neither changes the mesh,
  // so the order does not change which neighbour is chosen).
  std::array<Spoke, 32> ring;
  std::array<std::pair<double, int>, 32> cand;
  int nc = 0;
  bool complete = true;
  for (auto h : mesh.voh_range(v)) {
    if (nc == static_cast<int>(ring.size())) {
      complete = false;
      break;
    }
    Spoke& sp = ring[nc];
    sp.h = h;
    sp.a = mesh.to_vertex_handle(h);
    sp.pa = toEigen(mesh.point(sp.a));
    if (!mesh.is_boundary(h)) {
      sp.b = mesh.to_vertex_handle(mesh.next_halfedge_handle(h));
      sp.pb = toEigen(mesh.point(sp.b));
      sp.n0 = (sp.pa - pv).cross(sp.pb - pv);
      sp.l0 = sp.n0.norm();
    } else {
      sp.b = VH();
    }
    const double d = (sp.pa - pv).squaredNorm();
    cand[nc] = {mesh.is_boundary(sp.a) ? d : d + 1e30, nc}; // boundary targets first
    ++nc;
  }
  bool interior = true; // every spoke has its face: v is an interior vertex
  for (int j = 0; j < nc; ++j)
    if (!ring[j].b.is_valid()) interior = false;
  std::sort(cand.begin(), cand.begin() + nc, [](const auto& a, const auto& b) { return a.first < b.first; });
  for (int i = 0; i < nc; ++i) {
    const Spoke& target = ring[cand[i].second];
    const auto h = target.h;
    const VH w = target.a;
    const Eigen::Vector3d& pw = target.pa;
    bool ok = true;
    auto check = [&](const Eigen::Vector3d& pa, const Eigen::Vector3d& pb, const Eigen::Vector3d& n0, double l0) {
      const Eigen::Vector3d n1 = (pa - pw).cross(pb - pw);
      const double l1 = n1.norm();
      return l1 > 1e-12 * std::max(l0, 1e-30) && !(n0.dot(n1) < minCos * l0 * l1);
    };
    if (complete) {
      for (int j = 0; j < nc && ok; ++j) { // face (v, a, b) of every outgoing halfedge v -> a
        const Spoke& o = ring[j];
        if (!o.b.is_valid() || o.a == w || o.b == w) continue; // no face, or removed by the collapse
        ok = check(o.pa, o.pb, o.n0, o.l0);
      }
    } else {
      for (auto o : mesh.voh_range(v)) {
        if (mesh.is_boundary(o)) continue;
        const VH va = mesh.to_vertex_handle(o), vb = mesh.to_vertex_handle(mesh.next_halfedge_handle(o));
        if (va == w || vb == w) continue;
        const Eigen::Vector3d pa = toEigen(mesh.point(va)), pb = toEigen(mesh.point(vb));
        const Eigen::Vector3d n0 = (pa - pv).cross(pb - pv);
        if (!check(pa, pb, n0, n0.norm())) {
          ok = false;
          break;
        }
      }
    }
    if (!ok || !(complete && interior ? linkConditionOk(mesh, ring.data(), nc, target) : mesh.is_collapse_ok(h)))
      continue;
    mesh.collapse(h);
    return true;
  }
  return false;
}

// A vertex no collapse can remove (its fan is not star-shaped from any neighbour): edges of its fan are flipped
// away (each flip keeps both new faces facing like the old pair) until its valence is 3, where removing it leaves
// one triangle. Returns whether v went.
bool flipOutInterior(TriMesh& mesh, VH v, double minCos) {
  for (int guard = 0; guard < 64; ++guard) {
    if (collapseInterior(mesh, v, minCos)) return true;
    if (mesh.valence(v) <= 3) return false;
    bool flipped = false;
    for (auto h : mesh.voh_range(v)) {
      const auto eh = mesh.edge_handle(h);
      if (!mesh.is_flip_ok(eh)) continue;
      const auto o = mesh.opposite_halfedge_handle(h);
      const Eigen::Vector3d a = toEigen(mesh.point(v)), b = toEigen(mesh.point(mesh.to_vertex_handle(h)));
      const Eigen::Vector3d c = toEigen(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h))));
      const Eigen::Vector3d d = toEigen(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(o))));
      // Faces (a, b, c) and (b, a, d) become (a, d, c) and (b, c, d).
      const Eigen::Vector3d n0 = (b - a).cross(c - a), n1 = (a - b).cross(d - b);
      const Eigen::Vector3d m0 = (d - a).cross(c - a), m1 = (c - b).cross(d - b);
      const Eigen::Vector3d nOld = n0.normalized() + n1.normalized();
      auto agrees = [&](const Eigen::Vector3d& m) {
        const double l = m.norm();
        return l > 1e-12 * (n0.norm() + n1.norm()) && m.dot(nOld) >= minCos * l * nOld.norm();
      };
      if (!agrees(m0) || !agrees(m1)) continue;
      mesh.flip(eh);
      flipped = true;
      break;
    }
    if (!flipped) return false;
  }
  return false;
}

} // namespace

DecimationStats decimateBand(TriMesh& mesh, double maxNormalDeviationDeg, bool collectGarbage) {
  DecimationStats stats;
  for (auto vh : mesh.vertices()) {
    if (mesh.is_isolated(vh)) {
      mesh.delete_vertex(vh, false);
      continue;
    }
    if (!mesh.is_boundary(vh)) ++stats.interiorBefore;
  }
  // Greedy halfedge collapses of the interior vertices (the boundary, the zero contour, stays as it is): no
  // quadrics and no priority queue, since nothing of the interior survives and the Delaunay flips afterwards
  // decide the triangulation. Work is a few valence-sized checks per interior vertex. Rounds of collapses and
  // Delaunay flips: a flip often makes a blocked collapse legal again.
  const double minCos = std::cos(maxNormalDeviationDeg * M_PI / 180.0);
  std::vector<VH> interior;
  for (auto vh : mesh.vertices())
    if (!mesh.status(vh).deleted() && !mesh.is_boundary(vh)) interior.push_back(vh);
  for (int round = 0; round < 6; ++round) {
    for (int pass = 0; pass < 4 && !interior.empty(); ++pass) {
      std::vector<VH> left;
      for (VH v : interior)
        if (!mesh.status(v).deleted() && !collapseInterior(mesh, v, minCos)) left.push_back(v);
      const bool progress = left.size() < interior.size();
      interior = std::move(left);
      if (!progress) break;
    }
    const int flips = delaunayFlips(mesh);
    stats.flips += flips;
    if (interior.empty()) break;
    if (flips == 0 || round == 4) {
      std::vector<VH> left;
      for (VH v : interior)
        if (!mesh.status(v).deleted() && !flipOutInterior(mesh, v, minCos)) left.push_back(v);
      interior = std::move(left);
      stats.flips += delaunayFlips(mesh);
      break;
    }
  }
  if (collectGarbage) mesh.garbage_collection();
  stats.interiorAfter = countInterior(mesh);
  return stats;
}

namespace {

struct AxisMesh {
  std::vector<Eigen::Vector3d> P;
  std::vector<std::array<int, 3>> tri;
  std::vector<std::array<int, 3>> oppFace; // face across edge k (v_k -> v_k+1), -1 on the boundary
  std::vector<std::array<int, 3>> oppEdge; // which edge of that face
  std::vector<int> type;                   // number of boundary edges
  std::vector<bool> boundary;              // per vertex
  std::vector<DomainEdge> domainEdge;      // per vertex (all None when none is given)
  Eigen::Vector3d mid(int f, int k) const { return 0.5 * (P[tri[f][k]] + P[tri[f][(k + 1) % 3]]); }
  Eigen::Vector3d centroid(int f) const { return (P[tri[f][0]] + P[tri[f][1]] + P[tri[f][2]]) / 3.0; }
};

// The order OpenMesh's garbage_collection leaves n elements in (deleted(i): element i is deleted): it fills the first
// deleted slot with the last live element, repeatedly, from both ends. order[k] = the element at index k afterwards.
template <class Deleted>
std::vector<int> collectedOrder(int n, Deleted deleted) {
  std::vector<int> slot(static_cast<size_t>(n));
  std::iota(slot.begin(), slot.end(), 0);
  if (n == 0) return slot;
  int i0 = 0, i1 = n - 1;
  while (true) {
    while (!deleted(slot[i0]) && i0 < i1) ++i0;
    while (deleted(slot[i1]) && i0 < i1) --i1;
    if (i0 >= i1) break;
    std::swap(slot[i0], slot[i1]);
  }
  slot.resize(deleted(slot[i0]) ? i0 : i0 + 1);
  return slot;
}

// The flat triangle mesh of a decimated band, its vertices and faces in the order garbage collection leaves them in
// (so the axis is the same whether or not decimateBand collected the garbage).
AxisMesh axisMesh(const TriMesh& mesh, const std::vector<DomainEdge>& domainEdge) {
  AxisMesh m;
  const std::vector<int> vertexOrder =
      collectedOrder(static_cast<int>(mesh.n_vertices()), [&](int i) { return mesh.status(VH(i)).deleted(); });
  const std::vector<int> faceOrder = collectedOrder(
      static_cast<int>(mesh.n_faces()), [&](int i) { return mesh.status(TriMesh::FaceHandle(i)).deleted(); });
  std::vector<int> vertexIndex(mesh.n_vertices(), -1);
  for (const int i : vertexOrder) {
    vertexIndex[i] = static_cast<int>(m.P.size());
    m.P.push_back(toEigen(mesh.point(VH(i))));
    m.boundary.push_back(mesh.is_boundary(VH(i)));
    m.domainEdge.push_back(static_cast<size_t>(i) < domainEdge.size() ? domainEdge[i] : DomainEdge::None);
  }
  std::vector<int> faceIndex(mesh.n_faces(), -1);
  for (const int i : faceOrder) {
    faceIndex[i] = static_cast<int>(m.tri.size());
    m.tri.push_back({0, 0, 0});
  }
  m.oppFace.assign(m.tri.size(), {-1, -1, -1});
  m.oppEdge.assign(m.tri.size(), {-1, -1, -1});
  m.type.assign(m.tri.size(), 0);
  // Halfedge -> (face, k).
  std::vector<std::pair<int, int>> halfedgeSlot(mesh.n_halfedges(), {-1, -1});
  for (auto fh : mesh.faces()) {
    const int f = faceIndex[fh.idx()];
    if (f < 0) continue;
    int k = 0;
    for (auto h : mesh.fh_range(fh)) {
      if (k < 3) {
        m.tri[f][k] = vertexIndex[mesh.from_vertex_handle(h).idx()];
        halfedgeSlot[h.idx()] = {f, k};
      }
      ++k;
    }
  }
  for (auto fh : mesh.faces()) {
    const int f = faceIndex[fh.idx()];
    if (f < 0) continue;
    int k = 0;
    for (auto h : mesh.fh_range(fh)) {
      if (k >= 3) break;
      const auto oh = mesh.opposite_halfedge_handle(h);
      const auto& slot = halfedgeSlot[oh.idx()];
      if (!mesh.is_boundary(oh) && slot.first >= 0) {
        m.oppFace[f][k] = slot.first;
        m.oppEdge[f][k] = slot.second;
      } else {
        ++m.type[f];
      }
      ++k;
    }
  }
  return m;
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

} // namespace

ChordalAxis chordalAxis(const TriMesh& decimatedBand, const ChordalAxisOptions& options,
                        const std::vector<DomainEdge>& domainEdge) {
  const AxisMesh m = axisMesh(decimatedBand, domainEdge);
  const int nf = static_cast<int>(m.tri.size());
  ChordalAxis axis;
  for (int f = 0; f < nf; ++f) {
    if (m.type[f] == 0) ++axis.junctionTriangles;
    if (m.type[f] == 1) ++axis.sleeveTriangles;
    if (m.type[f] == 2) ++axis.terminalTriangles;
    if (m.type[f] == 3) ++axis.isolatedTriangles;
  }
  auto isKey = [&](int f) { return m.type[f] == 0 || m.type[f] == 2; };
  auto chordEdge = [&](int f, int k) {
    return std::max(m.domainEdge[m.tri[f][k]], m.domainEdge[m.tri[f][(k + 1) % 3]]);
  };

  struct RawChain {
    int a = -1, b = -1; // key triangles (-1: closed S loop)
    std::vector<Eigen::Vector3d> mids;
    std::vector<DomainEdge> edges; // per mid: the larger of its chord's two ends
    int sleeves = 0;
    bool alive = true;
  };
  std::vector<RawChain> chains;
  std::vector<std::array<bool, 3>> edgeUsed(nf, {false, false, false});
  std::vector<bool> sleeveUsed(nf, false);

  // Chains from key triangles.
  for (int f = 0; f < nf; ++f) {
    if (!isKey(f)) continue;
    for (int k = 0; k < 3; ++k) {
      if (m.oppFace[f][k] < 0 || edgeUsed[f][k]) continue;
      RawChain c;
      c.a = f;
      edgeUsed[f][k] = true;
      int cf = f, ck = k;
      while (true) {
        c.mids.push_back(m.mid(cf, ck));
        c.edges.push_back(chordEdge(cf, ck));
        const int g = m.oppFace[cf][ck], gk = m.oppEdge[cf][ck];
        if (isKey(g)) {
          edgeUsed[g][gk] = true;
          c.b = g;
          break;
        }
        // S triangle: leave through its other internal edge.
        sleeveUsed[g] = true;
        ++c.sleeves;
        int next = -1;
        for (int j = 0; j < 3; ++j)
          if (j != gk && m.oppFace[g][j] >= 0) next = j;
        cf = g;
        ck = next;
      }
      chains.push_back(std::move(c));
    }
  }
  // Closed loops of S triangles only.
  for (int f = 0; f < nf; ++f) {
    if (m.type[f] != 1 || sleeveUsed[f]) continue;
    RawChain c;
    int k0 = -1;
    for (int j = 0; j < 3; ++j)
      if (m.oppFace[f][j] >= 0) k0 = j;
    int cf = f, ck = k0;
    while (true) {
      sleeveUsed[cf] = true;
      ++c.sleeves;
      c.mids.push_back(m.mid(cf, ck));
      c.edges.push_back(chordEdge(cf, ck));
      const int g = m.oppFace[cf][ck], gk = m.oppEdge[cf][ck];
      if (g == f) break;
      int next = -1;
      for (int j = 0; j < 3; ++j)
        if (j != gk && m.oppFace[g][j] >= 0) next = j;
      if (next < 0 || sleeveUsed[g]) break; // cannot happen for a pure S loop; guards against bad topology
      cf = g;
      ck = next;
    }
    c.mids.push_back(c.mids.front());
    c.edges.push_back(c.edges.front());
    chains.push_back(std::move(c));
  }

  auto chainLength = [&](const RawChain& c) {
    double len = (m.centroid(c.a) - c.mids.front()).norm() + (m.centroid(c.b) - c.mids.back()).norm();
    for (size_t i = 1; i < c.mids.size(); ++i) len += (c.mids[i] - c.mids[i - 1]).norm();
    return len;
  };
  // Prune short T-to-J branches.
  for (auto& c : chains) {
    if (c.a < 0) continue;
    const bool tj = (m.type[c.a] == 2 && m.type[c.b] == 0) || (m.type[c.a] == 0 && m.type[c.b] == 2);
    if (tj && (c.sleeves < options.minSleeve || chainLength(c) < options.minBranchLength)) {
      c.alive = false;
      ++axis.prunedBranches;
    }
  }
  // Repeatedly prune leaf branches (a node with one live chain, through pass-through nodes, to a node with three
  // or more) shorter than minBranchLength: spurs whose S triangles were themselves cut off by the first pass.
  for (size_t pass = 0; pass <= chains.size(); ++pass) {
    std::vector<std::vector<int>> live(nf);
    for (int i = 0; i < static_cast<int>(chains.size()); ++i)
      if (chains[i].alive && chains[i].a >= 0 && chains[i].a != chains[i].b) {
        live[chains[i].a].push_back(i);
        live[chains[i].b].push_back(i);
      }
    int removed = 0;
    for (int f = 0; f < nf; ++f) {
      if (live[f].size() != 1) continue;
      std::vector<int> branch;
      double len = 0.0;
      int node = f, ci = live[f][0];
      bool reachesJunction = false;
      for (int guard = 0; guard < nf && len < options.minBranchLength; ++guard) {
        if (!chains[ci].alive) break;
        branch.push_back(ci);
        len += chainLength(chains[ci]);
        node = chains[ci].a == node ? chains[ci].b : chains[ci].a;
        if (live[node].size() >= 3) {
          reachesJunction = true;
          break;
        }
        if (live[node].size() != 2) break;
        ci = live[node][0] == ci ? live[node][1] : live[node][0];
      }
      if (!reachesJunction || len >= options.minBranchLength) continue;
      for (int b : branch) chains[b].alive = false;
      ++axis.prunedBranches;
      ++removed;
      break; // degrees changed: recompute them before the next removal
    }
    if (removed == 0) break;
  }
  // Merge J triangles joined by a short chain into one X junction.
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  // Only true junctions (three live branches after pruning) merge; a J whose spur was pruned is a pass-through.
  std::vector<int> liveDegree(nf, 0);
  for (const auto& c : chains)
    if (c.alive && c.a >= 0) {
      ++liveDegree[c.a];
      ++liveDegree[c.b];
    }
  for (auto& c : chains) {
    if (!c.alive || c.a < 0 || c.a == c.b) continue;
    if (liveDegree[c.a] < 3 || liveDegree[c.b] < 3) continue;
    if (chainLength(c) >= options.xJunctionDistance) continue;
    const int ra = findRoot(parent, c.a), rb = findRoot(parent, c.b);
    if (ra == rb) continue;
    parent[ra] = rb;
    c.alive = false;
    ++axis.mergedJunctions;
  }
  // Interior vertices the decimater could not remove: the key triangles of their fan are one junction, and the
  // short chains that circle the vertex inside that fan are dropped.
  {
    std::vector<std::vector<int>> vertexKeys(m.P.size());
    for (int f = 0; f < nf; ++f)
      if (isKey(f))
        for (int k = 0; k < 3; ++k) vertexKeys[m.tri[f][k]].push_back(f);
    for (size_t v = 0; v < m.P.size(); ++v) {
      if (m.boundary[v] || vertexKeys[v].size() < 2) continue;
      for (size_t i = 1; i < vertexKeys[v].size(); ++i) {
        const int ra = findRoot(parent, vertexKeys[v][0]), rb = findRoot(parent, vertexKeys[v][i]);
        if (ra != rb) parent[ra] = rb;
      }
    }
    for (auto& c : chains) {
      if (!c.alive || c.a < 0 || findRoot(parent, c.a) != findRoot(parent, c.b)) continue;
      if (chainLength(c) < 4.0 * options.xJunctionDistance) c.alive = false;
    }
  }
  // Nodes: roots of key triangles that still have live chains.
  std::vector<int> nodeOf(nf, -1);
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> members;
  for (int f = 0; f < nf; ++f) {
    if (!isKey(f)) continue;
    const int r = findRoot(parent, f);
    if (nodeOf[r] < 0) {
      nodeOf[r] = static_cast<int>(sum.size());
      sum.push_back(Eigen::Vector3d::Zero());
      members.push_back(0);
    }
  }
  // A node's position: the mean centroid of its junction triangles (three live branches), else of all members.
  std::vector<int> finalDegree(nf, 0);
  for (const auto& c : chains)
    if (c.alive && c.a >= 0) {
      ++finalDegree[c.a];
      ++finalDegree[c.b];
    }
  std::vector<bool> hasJunction(sum.size(), false);
  for (int f = 0; f < nf; ++f) {
    if (!isKey(f) || finalDegree[f] < 3) continue;
    const int node = nodeOf[findRoot(parent, f)];
    sum[node] += m.centroid(f);
    ++members[node];
    hasJunction[node] = true;
  }
  for (int f = 0; f < nf; ++f) {
    if (!isKey(f)) continue;
    const int node = nodeOf[findRoot(parent, f)];
    if (hasJunction[node]) continue;
    sum[node] += m.centroid(f);
    ++members[node];
  }
  axis.nodePositions.resize(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) axis.nodePositions[i] = sum[i] / members[i];
  axis.openEnd.assign(sum.size(), 0);
  // Runs along the domain boundary over a filled panel (minOpenLength). A chain's elements are its start node, its
  // chords' midpoints and its end node; an element lies on the boundary when its chord (a node: its key triangle) has
  // an end on a body vertex of the domain boundary. Between the band's far contour and the boundary every chord
  // does; a band's own chords end on its two contours.
  auto keyEdge = [&](int f) {
    return std::max({m.domainEdge[m.tri[f][0]], m.domainEdge[m.tri[f][1]], m.domainEdge[m.tri[f][2]]});
  };
  auto openNode = [&](const Eigen::Vector3d& p) {
    axis.nodePositions.push_back(p);
    axis.openEnd.push_back(1);
    return static_cast<int>(axis.nodePositions.size()) - 1;
  };
  std::vector<int> lostChains(sum.size(), 0);      // per node: chain ends cut away from it
  std::vector<std::vector<DomainEdge>> pointEdges; // per output chain: each point's DomainEdge
  for (const auto& c : chains) {
    if (!c.alive) continue;
    if (c.a < 0) {
      ChordalAxis::Chain out;
      out.points = c.mids;
      axis.chains.push_back(std::move(out));
      pointEdges.emplace_back(c.edges);
      continue;
    }
    const int na = nodeOf[findRoot(parent, c.a)], nb = nodeOf[findRoot(parent, c.b)];
    const int n = static_cast<int>(c.mids.size());
    auto edgeAt = [&](int k) { return k == 0 ? keyEdge(c.a) : k == n + 1 ? keyEdge(c.b) : c.edges[k - 1]; };
    std::vector<Eigen::Vector3d> pos;
    pos.reserve(static_cast<size_t>(n) + 2);
    pos.push_back(axis.nodePositions[na]);
    pos.insert(pos.end(), c.mids.begin(), c.mids.end());
    pos.push_back(axis.nodePositions[nb]);
    std::vector<bool> cut(static_cast<size_t>(n) + 2, false);
    if (!domainEdge.empty() && options.minOpenLength > 0.0) {
      for (int r0 = 0; r0 < n + 2;) {
        if (edgeAt(r0) == DomainEdge::None) {
          ++r0;
          continue;
        }
        int r1 = r0;
        while (r1 + 1 < n + 2 && edgeAt(r1 + 1) != DomainEdge::None) ++r1;
        bool filled = false;
        for (int k = r0; k <= r1; ++k) filled = filled || edgeAt(k) == DomainEdge::Filled;
        double length = 0.0; // from the element before the run to the one after it
        for (int k = std::max(r0 - 1, 0); k < std::min(r1 + 1, n + 1); ++k) length += (pos[k + 1] - pos[k]).norm();
        const bool whole = n > 0 ? r0 <= 1 && r1 >= n : r0 == 0 && r1 == 1; // every chord of the chain
        if (filled && (whole || length >= options.minOpenLength)) {
          ++axis.openRuns;
          for (int k = whole ? 0 : r0; k <= (whole ? n + 1 : r1); ++k) cut[k] = true;
        }
        r0 = r1 + 1;
      }
    }
    // The pieces left, each ending at the chain's node or, next to a cut, at a new open end.
    bool keptA = false, keptB = false;
    for (int p0 = 0; p0 < n + 2;) {
      if (cut[p0]) {
        ++p0;
        continue;
      }
      int p1 = p0;
      while (p1 + 1 < n + 2 && !cut[p1 + 1]) ++p1;
      if (p1 > p0) {
        ChordalAxis::Chain out;
        keptA = keptA || p0 == 0;
        keptB = keptB || p1 == n + 1;
        out.startNode = p0 == 0 ? na : openNode(pos[p0]);
        out.endNode = p1 == n + 1 ? nb : openNode(pos[p1]);
        out.points.assign(pos.begin() + p0, pos.begin() + p1 + 1);
        axis.chains.push_back(std::move(out));
        pointEdges.emplace_back();
        for (int k = p0; k <= p1; ++k) pointEdges.back().push_back(edgeAt(k));
      }
      p0 = p1 + 1;
    }
    if (!keptA) ++lostChains[na];
    if (!keptB) ++lostChains[nb];
  }
  auto degrees = [&] {
    axis.nodeDegree.assign(axis.nodePositions.size(), 0);
    for (const auto& c : axis.chains)
      if (c.startNode >= 0) {
        ++axis.nodeDegree[c.startNode];
        ++axis.nodeDegree[c.endNode];
      }
  };
  degrees();
  // A node left with one chain by the cuts: the chain ends at its last chord with no end on the boundary, and runs
  // on from there onto it (the node's centroid and the chords next to it reach across the filled panel, off the
  // curve).
  bool moved = false;
  for (size_t i = 0; i < axis.chains.size(); ++i) {
    auto& c = axis.chains[i];
    if (c.startNode < 0) continue;
    for (int end = 0; end < 2; ++end) {
      const int node = end == 0 ? c.startNode : c.endNode;
      if (node >= static_cast<int>(lostChains.size()) || lostChains[node] == 0 || axis.nodeDegree[node] != 1) continue;
      auto& edges = pointEdges[i];
      if (end == 0) {
        std::reverse(c.points.begin(), c.points.end());
        std::reverse(edges.begin(), edges.end());
      }
      size_t keep = c.points.size() - 1; // the points before the node
      while (keep > 1 && edges[keep - 1] != DomainEdge::None) --keep;
      if (keep >= 2) {
        c.points.resize(keep);
        edges.resize(keep);
        (end == 0 ? c.startNode : c.endNode) = openNode(c.points.back());
        moved = true;
      } else {
        axis.openEnd[node] = 1;
      }
      if (end == 0) {
        std::reverse(c.points.begin(), c.points.end());
        std::reverse(edges.begin(), edges.end());
      }
    }
  }
  if (moved) degrees();
  return axis;
}

} // namespace stylevo
