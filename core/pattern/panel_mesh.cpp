#include "core/pattern/panel_mesh.h"

#include "core/util/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <unordered_map>

namespace stylevo {
namespace {

using EdgeKey = std::pair<int, int>;
EdgeKey edgeKey(int a, int b) {
  return a < b ? EdgeKey(a, b) : EdgeKey(b, a);
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

struct Adjacency {
  std::vector<std::vector<std::pair<int, double>>> next; // neighbour, edge length
};

Adjacency vertexGraph(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F) {
  Adjacency g;
  g.next.resize(P.rows());
  std::set<EdgeKey> seen;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (!seen.insert(edgeKey(a, b)).second) continue;
      const double len = (P.row(a) - P.row(b)).norm();
      g.next[a].push_back({b, len});
      g.next[b].push_back({a, len});
    }
  return g;
}

// Boundary loops of a manifold mesh (each vertex has at most one outgoing boundary half-edge): ordered vertex
// lists, interior to the left. Returns false when a vertex has two outgoing boundary half-edges.
bool boundaryLoops(int nv, const Eigen::MatrixX3i& F, std::vector<std::vector<int>>& loops) {
  std::set<EdgeKey> directed;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) directed.insert({F(f, k), F(f, (k + 1) % 3)});
  std::vector<int> next(nv, -1);
  for (const auto& [a, b] : directed) {
    if (directed.count({b, a})) continue;
    if (next[a] >= 0) return false;
    next[a] = b;
  }
  std::vector<bool> used(nv, false);
  loops.clear();
  for (int v = 0; v < nv; ++v) {
    if (next[v] < 0 || used[v]) continue;
    std::vector<int> loop;
    for (int x = v; !used[x]; x = next[x]) {
      used[x] = true;
      loop.push_back(x);
      if (next[x] < 0) return false;
    }
    loops.push_back(std::move(loop));
  }
  return true;
}

// Splits vertices into one copy per fan of faces joined across edges that are interior and not in `cuts`
// (local vertex pairs). Throws Error when an edge has more than two faces or two faces disagree on orientation.
void splitFans(PanelMesh& m, const std::set<EdgeKey>& cuts, const std::string& name) {
  const int nf = static_cast<int>(m.faces.rows());
  std::map<EdgeKey, std::vector<std::pair<int, int>>> edgeFaces; // (face, k) of edge k
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) edgeFaces[edgeKey(m.faces(f, k), m.faces(f, (k + 1) % 3))].push_back({f, k});
  std::vector<int> parent(3 * nf);
  std::iota(parent.begin(), parent.end(), 0);
  auto cornerOf = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (m.faces(f, k) == v) return 3 * f + k;
    return -1;
  };
  for (const auto& [key, list] : edgeFaces) {
    if (list.size() > 2) throw Error(name + ": non-manifold edge (" + std::to_string(list.size()) + " faces)");
    if (list.size() < 2 || cuts.count(key)) continue;
    const auto [f, k] = list[0];
    const auto [g, j] = list[1];
    if (m.faces(f, k) == m.faces(g, j)) throw Error(name + ": faces with inconsistent orientation");
    for (int v : {key.first, key.second}) {
      const int a = findRoot(parent, cornerOf(f, v)), b = findRoot(parent, cornerOf(g, v));
      if (a != b) parent[a] = b;
    }
  }
  std::vector<int> newIndex(3 * nf, -1);
  std::vector<int> source;
  Eigen::MatrixX3i faces(nf, 3);
  for (int c = 0; c < 3 * nf; ++c) {
    const int r = findRoot(parent, c);
    if (newIndex[r] < 0) {
      newIndex[r] = static_cast<int>(source.size());
      source.push_back(m.faces(c / 3, c % 3));
    }
    faces(c / 3, c % 3) = newIndex[r];
  }
  Eigen::MatrixX3d positions(source.size(), 3);
  std::vector<int> pointId(source.size()), domainVertex(source.size());
  for (size_t i = 0; i < source.size(); ++i) {
    positions.row(i) = m.positions.row(source[i]);
    pointId[i] = m.pointId[source[i]];
    domainVertex[i] = m.domainVertex[source[i]];
  }
  m.positions = std::move(positions);
  m.faces = std::move(faces);
  m.pointId = std::move(pointId);
  m.domainVertex = std::move(domainVertex);
}

double loopLength(const Eigen::MatrixX3d& P, const std::vector<int>& loop) {
  double len = 0.0;
  for (size_t i = 0; i < loop.size(); ++i) len += (P.row(loop[i]) - P.row(loop[(i + 1) % loop.size()])).norm();
  return len;
}

int eulerCharacteristic(const PanelMesh& m) {
  std::set<EdgeKey> edges;
  for (int f = 0; f < m.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) edges.insert(edgeKey(m.faces(f, k), m.faces(f, (k + 1) % 3)));
  return static_cast<int>(m.positions.rows()) - static_cast<int>(edges.size()) + static_cast<int>(m.faces.rows());
}

} // namespace

void cutToDisc(PanelMesh& m, const std::string& name) {
  if (m.faces.rows() == 0) throw Error(name + ": no faces");
  m.cuts.clear();
  splitFans(m, {}, name);
  std::vector<std::vector<int>> loops;
  if (!boundaryLoops(static_cast<int>(m.positions.rows()), m.faces, loops))
    throw Error(name + ": non-manifold boundary");
  m.loopsBefore = static_cast<int>(loops.size());
  if (loops.empty()) throw Error(name + ": closed surface without boundary, cannot be cut to a disc");
  const int chi = eulerCharacteristic(m);
  const int twoGenus = 2 - static_cast<int>(loops.size()) - chi;
  if (twoGenus != 0)
    throw Error(name + ": has a handle (genus " + std::to_string(twoGenus / 2) + ", " + std::to_string(loops.size()) +
                " boundary loops), cannot be cut to a disc");
  if (loops.size() > 1) {
    // Loop 0: the longest; every other loop joins it (or an earlier cut) along a shortest interior path.
    std::sort(loops.begin(), loops.end(),
              [&](const auto& a, const auto& b) { return loopLength(m.positions, a) > loopLength(m.positions, b); });
    const int nv = static_cast<int>(m.positions.rows());
    const Adjacency g = vertexGraph(m.positions, m.faces);
    std::vector<bool> onBoundary(nv, false), target(nv, false);
    for (const auto& loop : loops)
      for (int v : loop) onBoundary[v] = true;
    for (int v : loops[0]) target[v] = true;
    std::set<EdgeKey> cutEdges;
    for (size_t l = 1; l < loops.size(); ++l) {
      std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
      std::vector<int> from(nv, -1);
      std::vector<bool> source(nv, false);
      using Item = std::pair<double, int>;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
      for (int v : loops[l]) {
        dist[v] = 0.0;
        source[v] = true;
        queue.push({0.0, v});
      }
      int reached = -1;
      while (!queue.empty()) {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > dist[v]) continue;
        if (target[v]) {
          reached = v;
          break;
        }
        if (!source[v] && onBoundary[v]) continue; // paths run through the interior
        for (const auto& [w, len] : g.next[v])
          if (dist[v] + len < dist[w]) {
            dist[w] = dist[v] + len;
            from[w] = v;
            queue.push({dist[w], w});
          }
      }
      if (reached < 0) throw Error(name + ": boundary loop " + std::to_string(l) + " cannot be joined by a cut");
      PanelCutPath path;
      for (int v = reached; v >= 0; v = from[v]) {
        path.points.push_back(m.positions.row(v).transpose());
        target[v] = true;
        if (from[v] >= 0) cutEdges.insert(edgeKey(v, from[v]));
      }
      for (size_t i = 1; i < path.points.size(); ++i) path.length += (path.points[i] - path.points[i - 1]).norm();
      for (int v : loops[l]) target[v] = true;
      m.cuts.push_back(std::move(path));
    }
    splitFans(m, cutEdges, name);
    if (!boundaryLoops(static_cast<int>(m.positions.rows()), m.faces, loops) || loops.size() != 1 ||
        eulerCharacteristic(m) != 1)
      throw Error(name + ": cutting along " + std::to_string(m.cuts.size()) + " paths did not give a disc");
  }
  m.boundary = loops[0];
  // Boundary edges whose global points appear twice on the boundary are the two sides of a cut.
  const int n = static_cast<int>(m.boundary.size());
  std::map<EdgeKey, int> count;
  for (int i = 0; i < n; ++i) ++count[edgeKey(m.pointId[m.boundary[i]], m.pointId[m.boundary[(i + 1) % n]])];
  m.boundaryNeighbour.assign(n, kGarmentEdge);
  for (int i = 0; i < n; ++i)
    if (count[edgeKey(m.pointId[m.boundary[i]], m.pointId[m.boundary[(i + 1) % n]])] > 1)
      m.boundaryNeighbour[i] = kCutEdge;
  m.area = 0.0;
  for (int f = 0; f < m.faces.rows(); ++f) {
    const Eigen::Vector3d a = m.positions.row(m.faces(f, 0)), b = m.positions.row(m.faces(f, 1)),
                          c = m.positions.row(m.faces(f, 2));
    m.area += 0.5 * (b - a).cross(c - a).norm();
  }
}

PanelMeshes extractPanelMeshes(const Body& domain, const DesignField& field, const PanelSet& panels,
                               const DesignFieldOptions& fieldOptions, const std::vector<std::string>& names) {
  if (panels.count() == 0) throw Error("design has no panels (the design field has no positive region)");
  const int nv = domain.numVertices();
  if (field.size() != nv) throw Error("design field: size does not match the domain");
  const auto& P = domain.positions();
  const auto& F = domain.faces();
  const Adjacency g = vertexGraph(P, F);

  // Every vertex joins its nearest panel (distance from the d = 0 contour).
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<int> label(nv, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int v = 0; v < nv; ++v) {
    const int p = panels.vertexPanel[v];
    if (p < 0) continue;
    dist[v] = 0.0;
    label[v] = p;
    for (const auto& [w, len] : g.next[v]) {
      if (panels.vertexPanel[w] >= 0 || field[w] > 0.0) continue;
      const double t = field[v] / (field[v] - field[w]);
      const double d = (1.0 - t) * len;
      if (d < dist[w]) {
        dist[w] = d;
        label[w] = p;
        queue.push({d, w});
      }
    }
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    for (const auto& [w, len] : g.next[v])
      if (d + len < dist[w]) {
        dist[w] = d + len;
        label[w] = label[v];
        queue.push({dist[w], w});
      }
  }

  auto curveDistance = [&](int v) {
    return field[v] < 0.0 ? std::max(0.0, fieldOptions.deltaD * (1.0 + field[v] / fieldOptions.dMin))
                          : fieldOptions.deltaD;
  };
  PanelMeshes out;
  out.points.reserve(nv + nv / 4);
  for (int v = 0; v < nv; ++v) out.points.push_back(P.row(v).transpose());
  std::map<EdgeKey, int> crossingId;
  auto crossing = [&](int a, int b) {
    const auto key = edgeKey(a, b);
    auto it = crossingId.find(key);
    if (it != crossingId.end()) return it->second;
    const int u = key.first, w = key.second;
    // The seam (the design curve, g = 0) between the two sides' distances to it: g = deltaD (1 + d / dMin) in
    // the band (curves_to_field.h), at least deltaD outside it.
    const double gu = curveDistance(u), gw = curveDistance(w);
    const double s = std::clamp(gu + gw > 0.0 ? gu / (gu + gw) : 0.5, 0.1, 0.9);
    out.points.push_back((1.0 - s) * P.row(u).transpose() + s * P.row(w).transpose());
    const int id = static_cast<int>(out.points.size()) - 1;
    crossingId[key] = id;
    return id;
  };
  const int np = panels.count();
  std::vector<std::vector<std::array<int, 3>>> tris(np);
  auto emitPolygon = [&](int p, const std::vector<int>& poly) {
    if (poly.size() == 3) {
      tris[p].push_back({poly[0], poly[1], poly[2]});
      return;
    }
    const double d02 = (out.points[poly[0]] - out.points[poly[2]]).norm();
    const double d13 = (out.points[poly[1]] - out.points[poly[3]]).norm();
    if (d02 <= d13) {
      tris[p].push_back({poly[0], poly[1], poly[2]});
      tris[p].push_back({poly[0], poly[2], poly[3]});
    } else {
      tris[p].push_back({poly[0], poly[1], poly[3]});
      tris[p].push_back({poly[1], poly[2], poly[3]});
    }
  };
  for (int f = 0; f < domain.numFaces(); ++f) {
    const int v[3] = {F(f, 0), F(f, 1), F(f, 2)};
    const int l[3] = {label[v[0]], label[v[1]], label[v[2]]};
    if (l[0] < 0 || l[1] < 0 || l[2] < 0) continue; // unreachable band part: in no panel
    if (l[0] == l[1] && l[1] == l[2]) {
      tris[l[0]].push_back({v[0], v[1], v[2]});
      continue;
    }
    if (l[0] != l[1] && l[1] != l[2] && l[2] != l[0]) {
      const int c01 = crossing(v[0], v[1]), c12 = crossing(v[1], v[2]), c20 = crossing(v[2], v[0]);
      out.points.push_back((out.points[c01] + out.points[c12] + out.points[c20]) / 3.0);
      const int m = static_cast<int>(out.points.size()) - 1;
      emitPolygon(l[0], {v[0], c01, m, c20});
      emitPolygon(l[1], {v[1], c12, m, c01});
      emitPolygon(l[2], {v[2], c20, m, c12});
      continue;
    }
    // Two panels: corner k is alone.
    int k = 0;
    while (l[k] == l[(k + 1) % 3] || l[k] == l[(k + 2) % 3]) ++k;
    const int a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
    const int cab = crossing(a, b), cca = crossing(c, a);
    emitPolygon(l[k], {a, cab, cca});
    emitPolygon(l[(k + 1) % 3], {cab, b, c, cca});
  }

  // Which panels have a face on each global edge.
  std::map<EdgeKey, std::vector<int>> edgePanels;
  for (int p = 0; p < np; ++p)
    for (const auto& t : tris[p])
      for (int k = 0; k < 3; ++k) {
        auto& list = edgePanels[edgeKey(t[k], t[(k + 1) % 3])];
        if (std::find(list.begin(), list.end(), p) == list.end()) list.push_back(p);
      }

  out.panels.resize(np);
  for (int p = 0; p < np; ++p) {
    PanelMesh& m = out.panels[p];
    m.panel = p;
    std::unordered_map<int, int> local;
    std::vector<int> ids;
    m.faces.resize(static_cast<int>(tris[p].size()), 3);
    for (size_t t = 0; t < tris[p].size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int id = tris[p][t][k];
        auto [it, inserted] = local.emplace(id, static_cast<int>(ids.size()));
        if (inserted) ids.push_back(id);
        m.faces(static_cast<int>(t), k) = it->second;
      }
    m.positions.resize(static_cast<int>(ids.size()), 3);
    m.pointId = ids;
    m.domainVertex.resize(ids.size());
    for (size_t i = 0; i < ids.size(); ++i) {
      m.positions.row(static_cast<int>(i)) = out.points[ids[i]].transpose();
      m.domainVertex[i] = ids[i] < nv ? ids[i] : -1;
    }
    cutToDisc(m, "panel " + std::to_string(p) + (p < static_cast<int>(names.size()) ? " (" + names[p] + ")" : ""));
    const int n = static_cast<int>(m.boundary.size());
    for (int i = 0; i < n; ++i) {
      if (m.boundaryNeighbour[i] == kCutEdge) continue;
      const auto& list = edgePanels[edgeKey(m.pointId[m.boundary[i]], m.pointId[m.boundary[(i + 1) % n]])];
      for (int q : list)
        if (q != p) m.boundaryNeighbour[i] = q;
    }
  }
  // Junctions: global points where any panel's boundary changes neighbour (a seam between two panels ends where a
  // third panel or the garment edge meets it).
  std::set<int> junctions;
  for (const PanelMesh& m : out.panels) {
    const int n = static_cast<int>(m.boundary.size());
    for (int i = 0; i < n; ++i)
      if (m.boundaryNeighbour[(i + n - 1) % n] != m.boundaryNeighbour[i]) junctions.insert(m.pointId[m.boundary[i]]);
  }
  for (PanelMesh& m : out.panels) {
    m.boundaryJunction.assign(m.boundary.size(), false);
    for (size_t i = 0; i < m.boundary.size(); ++i)
      m.boundaryJunction[i] = junctions.count(m.pointId[m.boundary[i]]) > 0;
  }
  return out;
}

} // namespace stylevo
