#include "core/mesh/mesh_cleanup.h"

#include "core/mesh/trimesh.h"
#include "core/util/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace stylevo {
namespace {

using Tri = std::array<int, 3>;

std::uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}
std::uint64_t directedKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Merges vertices within tol of an earlier vertex; returns the map old -> representative (an old index).
// Only vertices on the boundary of the unwelded mesh merge (into any earlier-kept vertex): seams split by
// exporters, STL soups and the importer's copies are open there, while distinct vertices of a closed surface
// that merely touch (lips, fingers against a thigh) must stay apart.
std::vector<int> weld(const std::vector<Eigen::Vector3d>& p, const std::vector<bool>& open, const Eigen::Vector3d& lo,
                      double tol, int& merged) {
  std::vector<int> rep(p.size());
  merged = 0;
  if (!(tol > 0) || std::find(open.begin(), open.end(), true) == open.end()) {
    std::iota(rep.begin(), rep.end(), 0);
    return rep;
  }
  struct CellHash {
    size_t operator()(const std::array<std::int64_t, 3>& c) const {
      std::uint64_t h = 1469598103934665603ull;
      for (auto v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
      return static_cast<size_t>(h);
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, CellHash> grid;
  grid.reserve(p.size());
  const double tol2 = tol * tol;
  auto cellOf = [&](size_t i) {
    std::array<std::int64_t, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = static_cast<std::int64_t>(std::floor((p[i][k] - lo[k]) / tol));
    return c;
  };
  for (size_t i = 0; i < p.size(); ++i) {
    rep[i] = static_cast<int>(i);
    if (!open[i]) grid[cellOf(i)].push_back(static_cast<int>(i));
  }
  for (size_t i = 0; i < p.size(); ++i) {
    if (!open[i]) continue;
    const std::array<std::int64_t, 3> c = cellOf(i);
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int j : it->second)
            if ((p[j] - p[i]).squaredNorm() <= tol2) {
              found = j;
              break;
            }
        }
    if (found >= 0) {
      rep[i] = found;
      ++merged;
    } else {
      rep[i] = static_cast<int>(i);
      grid[c].push_back(static_cast<int>(i));
    }
  }
  return rep;
}

} // namespace

CleanMesh cleanMesh(const PolygonMesh& input, const std::string& source, const CleanupOptions& options) {
  CleanupReport r;
  r.inputVertices = static_cast<int>(input.positions.size());
  r.inputPolygons = static_cast<int>(input.polygons.size());
  if (input.positions.empty()) throw InputError(source, "no vertices");
  if (input.polygons.empty()) throw InputError(source, "no faces");
  const int nv0 = r.inputVertices;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int i = 0; i < nv0; ++i) {
    const Eigen::Vector3d& q = input.positions[i];
    if (!q.allFinite()) throw InputError(source, "vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double diag = (hi - lo).norm();

  // Triangulate (fan) and check indices.
  std::vector<Tri> tris;
  tris.reserve(input.polygons.size());
  for (size_t pi = 0; pi < input.polygons.size(); ++pi) {
    const auto& poly = input.polygons[pi];
    if (poly.size() < 3)
      throw InputError(source, "face " + std::to_string(pi) + " has " + std::to_string(poly.size()) + " corners");
    for (int v : poly)
      if (v < 0 || v >= nv0)
        throw InputError(source, "face " + std::to_string(pi) + " has vertex index " + std::to_string(v) +
                                     " out of range [0, " + std::to_string(nv0) + ")");
    if (poly.size() > 3) ++r.polygonsTriangulated;
    for (size_t k = 1; k + 1 < poly.size(); ++k) tris.push_back({poly[0], poly[k], poly[k + 1]});
  }

  // Weld boundary vertices.
  std::vector<bool> open(input.positions.size(), false);
  {
    std::vector<std::uint64_t> keys;
    keys.reserve(3 * tris.size());
    for (const Tri& t : tris)
      for (int k = 0; k < 3; ++k) keys.push_back(edgeKey(t[k], t[(k + 1) % 3]));
    std::sort(keys.begin(), keys.end());
    for (size_t i = 0; i < keys.size();) {
      size_t j = i;
      while (j < keys.size() && keys[j] == keys[i]) ++j;
      if (j - i == 1) {
        open[keys[i] >> 32] = true;
        open[keys[i] & 0xffffffffu] = true;
      }
      i = j;
    }
    std::vector<bool> used(input.positions.size(), false);
    for (const Tri& t : tris)
      for (int v : t) used[v] = true;
    for (size_t i = 0; i < used.size(); ++i)
      if (!used[i]) open[i] = true;
  }
  std::vector<int> rep = weld(input.positions, open, lo, options.weldTolerance * diag, r.verticesWelded);
  const std::vector<Eigen::Vector3d>& P0 = input.positions;

  // Repeated-vertex, degenerate and duplicate faces.
  {
    std::vector<Tri> kept;
    kept.reserve(tris.size());
    for (Tri t : tris) {
      for (int& v : t) v = rep[v];
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        ++r.repeatedVertexFaces;
        continue;
      }
      const Eigen::Vector3d e0 = P0[t[1]] - P0[t[0]], e1 = P0[t[2]] - P0[t[0]], e2 = P0[t[2]] - P0[t[1]];
      const double maxEdge2 = std::max({e0.squaredNorm(), e1.squaredNorm(), e2.squaredNorm()});
      if (e0.cross(e1).norm() <= 1e-10 * maxEdge2) {
        ++r.degenerateFaces;
        continue;
      }
      kept.push_back(t);
    }
    // Exact duplicate detection by sorting the sorted triples.
    std::vector<std::pair<Tri, int>> sorted(kept.size());
    for (size_t i = 0; i < kept.size(); ++i) {
      Tri s = kept[i];
      std::sort(s.begin(), s.end());
      sorted[i] = {s, static_cast<int>(i)};
    }
    std::sort(sorted.begin(), sorted.end());
    std::vector<bool> drop(kept.size(), false);
    for (size_t i = 1; i < sorted.size(); ++i)
      if (sorted[i].first == sorted[i - 1].first) drop[sorted[i].second] = true;
    tris.clear();
    for (size_t i = 0; i < kept.size(); ++i) {
      if (drop[i])
        ++r.duplicateFaces;
      else
        tris.push_back(kept[i]);
    }
  }
  if (tris.empty()) throw InputError(source, "no usable faces (all degenerate or repeated)");

  // Edge-manifold: greedily keep faces while every edge has at most two.
  {
    std::unordered_map<std::uint64_t, int> count;
    count.reserve(tris.size() * 2);
    std::vector<Tri> kept;
    kept.reserve(tris.size());
    for (const Tri& t : tris) {
      bool ok = true;
      for (int k = 0; k < 3; ++k) ok = ok && count[edgeKey(t[k], t[(k + 1) % 3])] < 2;
      if (!ok) {
        ++r.nonManifoldEdgeFaces;
        continue;
      }
      for (int k = 0; k < 3; ++k) ++count[edgeKey(t[k], t[(k + 1) % 3])];
      kept.push_back(t);
    }
    tris.swap(kept);
  }

  // Consistent orientation per component (BFS across manifold edges), then outward by signed volume.
  const int nf = static_cast<int>(tris.size());
  std::vector<int> faceComp(nf, -1);
  int numComps = 0;
  {
    std::unordered_map<std::uint64_t, std::array<int, 2>> edgeFaces;
    edgeFaces.reserve(tris.size() * 2);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        auto [it, inserted] =
            edgeFaces.try_emplace(edgeKey(tris[f][k], tris[f][(k + 1) % 3]), std::array<int, 2>{f, -1});
        if (!inserted) it->second[1] = f;
      }
    auto hasDirected = [&](const Tri& t, int a, int b) {
      for (int k = 0; k < 3; ++k)
        if (t[k] == a && t[(k + 1) % 3] == b) return true;
      return false;
    };
    std::vector<bool> flip(nf, false);
    std::vector<bool> bad(nf, false);
    std::vector<int> queue;
    for (int seed = 0; seed < nf; ++seed) {
      if (faceComp[seed] >= 0) continue;
      const int c = numComps++;
      faceComp[seed] = c;
      queue.assign(1, seed);
      std::vector<int> members;
      while (!queue.empty()) {
        const int f = queue.back();
        queue.pop_back();
        members.push_back(f);
        Tri tf = tris[f];
        if (flip[f]) std::swap(tf[1], tf[2]);
        for (int k = 0; k < 3; ++k) {
          const int a = tf[k], b = tf[(k + 1) % 3];
          const auto& ef = edgeFaces[edgeKey(a, b)];
          const int g = ef[0] == f ? ef[1] : ef[0];
          if (g < 0) continue;
          // g must run b -> a once oriented.
          const bool gHasAB = hasDirected(tris[g], a, b);
          const bool wantFlip = gHasAB;
          if (faceComp[g] < 0) {
            faceComp[g] = c;
            flip[g] = wantFlip;
            queue.push_back(g);
          } else if (flip[g] != wantFlip && !bad[f] && !bad[g]) {
            bad[g] = true; // Moebius-like: cannot agree with every neighbour
          }
        }
      }
      // Outward: positive signed volume about the component's centroid.
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int f : members)
        for (int v : tris[f]) centroid += P0[v];
      centroid /= 3.0 * static_cast<double>(members.size());
      double vol = 0;
      for (int f : members) {
        Tri t = tris[f];
        if (flip[f]) std::swap(t[1], t[2]);
        vol += (P0[t[0]] - centroid).dot((P0[t[1]] - centroid).cross(P0[t[2]] - centroid));
      }
      if (vol < 0)
        for (int f : members) flip[f] = !flip[f];
    }
    std::vector<Tri> kept;
    kept.reserve(nf);
    for (int f = 0; f < nf; ++f) {
      if (bad[f]) {
        ++r.nonOrientableFaces;
        continue;
      }
      Tri t = tris[f];
      if (flip[f]) {
        std::swap(t[1], t[2]);
        ++r.facesReoriented;
      }
      kept.push_back(t);
    }
    tris.swap(kept);
  }

  // Vertex-manifold: split vertices where several fans meet. Corners are joined across shared edges.
  std::vector<Eigen::Vector3d> P;
  {
    const int n = static_cast<int>(tris.size());
    std::unordered_map<std::uint64_t, int> halfedgeCorner; // directed (a,b) -> corner index 3f+k of a
    halfedgeCorner.reserve(n * 3);
    for (int f = 0; f < n; ++f)
      for (int k = 0; k < 3; ++k) halfedgeCorner[directedKey(tris[f][k], tris[f][(k + 1) % 3])] = 3 * f + k;
    UnionFind uf(static_cast<size_t>(3 * n));
    for (int f = 0; f < n; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = tris[f][k], b = tris[f][(k + 1) % 3];
        auto it = halfedgeCorner.find(directedKey(b, a));
        if (it == halfedgeCorner.end()) continue;
        const int g = it->second / 3, kb = it->second % 3; // corner of b in g; a follows b in g
        const int ka = (kb + 1) % 3;
        uf.unite(3 * f + k, 3 * g + ka);           // corners of a
        uf.unite(3 * f + (k + 1) % 3, 3 * g + kb); // corners of b
      }
    // Assign a vertex to each corner class: the first class of an old vertex keeps its index, further classes
    // (fans of a non-manifold vertex) get copies appended after the input's vertices.
    std::unordered_map<int, int> classVertex;
    std::vector<int> firstClass(P0.size(), -1);
    classVertex.reserve(3 * n);
    std::vector<bool> counted(P0.size(), false);
    P = P0;
    for (int f = 0; f < n; ++f)
      for (int k = 0; k < 3; ++k) {
        const int root = uf.find(3 * f + k);
        const int old = tris[f][k];
        auto it = classVertex.find(root);
        int nvtx;
        if (it != classVertex.end()) {
          nvtx = it->second;
        } else if (firstClass[old] < 0) {
          firstClass[old] = root;
          nvtx = old;
          classVertex.emplace(root, nvtx);
        } else {
          if (!counted[old]) {
            ++r.nonManifoldVertices;
            counted[old] = true;
          }
          nvtx = static_cast<int>(P.size());
          P.push_back(P0[old]);
          classVertex.emplace(root, nvtx);
        }
        tris[f][k] = nvtx;
      }
  }
  // Verify with OpenMesh (the same test Body applies) and drop whatever still cannot be added.
  {
    TriMesh m;
    for (const auto& q : P) m.add_vertex(TriMesh::Point(q[0], q[1], q[2]));
    std::vector<Tri> kept;
    kept.reserve(tris.size());
    for (const Tri& t : tris) {
      // Silence OpenMesh's "complex edge" messages: check the halfedges ourselves first.
      const TriMesh::VertexHandle a(t[0]), b(t[1]), c(t[2]);
      bool ok = true;
      for (auto [u, w] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
        const auto h = m.find_halfedge(u, w);
        if (h.is_valid() && !m.is_boundary(h)) ok = false;
      }
      for (auto u : {a, b, c})
        if (!m.is_boundary(u) && !m.is_isolated(u)) ok = false;
      const auto fh = ok ? m.add_face(a, b, c) : TriMesh::FaceHandle();
      if (!fh.is_valid()) {
        ++r.nonOrientableFaces;
        continue;
      }
      kept.push_back(t);
    }
    tris.swap(kept);
  }
  if (tris.empty()) throw InputError(source, "no usable faces after removing non-manifold ones");

  // Connected components (through shared vertices, which after the split means shared edges).
  std::vector<int> comp(tris.size());
  {
    UnionFind uf(P.size());
    for (const Tri& t : tris) {
      uf.unite(t[0], t[1]);
      uf.unite(t[1], t[2]);
    }
    std::unordered_map<int, int> rootComp;
    std::vector<double> area;
    for (size_t f = 0; f < tris.size(); ++f) {
      const int root = uf.find(tris[f][0]);
      auto [it, inserted] = rootComp.try_emplace(root, static_cast<int>(rootComp.size()));
      if (inserted) area.push_back(0.0);
      comp[f] = it->second;
      const Tri& t = tris[f];
      area[it->second] += 0.5 * (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).norm();
    }
    r.components = static_cast<int>(area.size());
    if (options.keepLargestComponent && r.components > 1) {
      const int best = static_cast<int>(std::max_element(area.begin(), area.end()) - area.begin());
      std::vector<Tri> kept;
      std::vector<bool> keptVertex(P.size(), false);
      for (size_t f = 0; f < tris.size(); ++f) {
        if (comp[f] == best) {
          kept.push_back(tris[f]);
          for (int v : tris[f]) keptVertex[v] = true;
        } else {
          ++r.componentFacesDropped;
        }
      }
      std::vector<bool> droppedVertex(P.size(), false);
      for (size_t f = 0; f < tris.size(); ++f)
        if (comp[f] != best)
          for (int v : tris[f])
            if (!keptVertex[v] && !droppedVertex[v]) {
              droppedVertex[v] = true;
              ++r.componentVerticesDropped;
            }
      tris.swap(kept);
    }
  }

  // Compact the vertex array.
  std::vector<int> newIndex(P.size(), -1);
  for (const Tri& t : tris)
    for (int v : t) newIndex[v] = 0;
  int nv = 0;
  for (int& i : newIndex)
    if (i == 0) i = nv++;
  for (Tri& t : tris)
    for (int& v : t) v = newIndex[v];
  // Input vertices no face ever used (not welded away, not dropped with a component).
  {
    std::vector<bool> referenced(P0.size(), false);
    for (const auto& poly : input.polygons)
      for (int v : poly) referenced[rep[v]] = true;
    for (size_t i = 0; i < P0.size(); ++i)
      if (rep[i] == static_cast<int>(i) && !referenced[i]) ++r.unreferencedVertices;
  }

  CleanMesh out;
  out.positions.resize(nv, 3);
  for (size_t i = 0; i < P.size(); ++i)
    if (newIndex[i] >= 0) out.positions.row(newIndex[i]) = P[i].transpose();
  out.faces.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) out.faces(static_cast<Eigen::Index>(f), k) = tris[f][k];
  out.report = r;
  return out;
}

} // namespace stylevo
