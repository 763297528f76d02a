#include "core/design/band_mesh.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

namespace stylevo {
namespace {

using VH = TriMesh::VertexHandle;

Eigen::Vector3d toEigen(const TriMesh::Point& p) {
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

double angleAt(const Eigen::Vector3d& apex, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = a - apex, v = b - apex;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

} // namespace

BandMesh buildBandMesh(const Body& body, const DesignField& field) {
  BandMesh band;
  const auto& F = body.faces();
  const int nv = body.numVertices();
  auto negative = [&](int v) { return field[v] < 0.0; };
  std::vector<int> vertexIndex(nv, -1);
  std::map<std::pair<int, int>, int> crossingIndex;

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
  auto crossing = [&](int f, int k) {
    const int a = F(f, k), b = F(f, (k + 1) % 3);
    const auto key = std::minmax(a, b);
    auto it = crossingIndex.find(key);
    if (it != crossingIndex.end()) return it->second;
    // t along a -> b; clamped away from the corners so no band triangle degenerates.
    const double t = std::clamp(field[a] / (field[a] - field[b]), 1e-3, 1.0 - 1e-3);
    Eigen::Vector3d bary = Eigen::Vector3d::Zero();
    bary[k] = 1.0 - t;
    bary[(k + 1) % 3] = t;
    const Eigen::Vector3d p = (1.0 - t) * body.positions().row(a).transpose() + t * body.positions().row(b).transpose();
    const int idx = addPoint(p, SurfacePoint(f, bary));
    crossingIndex[key] = idx;
    return idx;
  };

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
    std::vector<std::array<int, 3>> tris;
    if (m == 3) {
      tris.push_back({poly[0], poly[1], poly[2]});
    } else {
      auto P = [&](int i) { return toEigen(band.mesh.point(VH(poly[i]))); };
      if ((P(0) - P(2)).norm() <= (P(1) - P(3)).norm()) {
        tris.push_back({poly[0], poly[1], poly[2]});
        tris.push_back({poly[0], poly[2], poly[3]});
      } else {
        tris.push_back({poly[0], poly[1], poly[3]});
        tris.push_back({poly[1], poly[2], poly[3]});
      }
    }
    for (const auto& t : tris) {
      const auto fh = band.mesh.add_face(VH(t[0]), VH(t[1]), VH(t[2]));
      if (!fh.is_valid()) ++band.skippedFaces;
    }
  }
  return band;
}

namespace {

// Delaunay flips: an interior edge whose opposite angles sum to more than pi is flipped when the flip keeps
// both triangles facing the same way as before. Returns the number of flips.
int delaunayFlips(TriMesh& mesh) {
  int total = 0;
  for (int pass = 0; pass < 20; ++pass) {
    int flips = 0;
    for (auto eh : mesh.edges()) {
      if (mesh.is_boundary(eh)) continue;
      const auto h0 = mesh.halfedge_handle(eh, 0), h1 = mesh.halfedge_handle(eh, 1);
      const Eigen::Vector3d a = toEigen(mesh.point(mesh.from_vertex_handle(h0)));
      const Eigen::Vector3d b = toEigen(mesh.point(mesh.to_vertex_handle(h0)));
      const Eigen::Vector3d c = toEigen(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h0))));
      const Eigen::Vector3d d = toEigen(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h1))));
      if (angleAt(c, a, b) + angleAt(d, b, a) <= M_PI + 1e-9) continue;
      if (!mesh.is_flip_ok(eh)) continue;
      // Before: (a, b, c) and (b, a, d); after: (a, d, c) and (b, c, d).
      const Eigen::Vector3d nOld = (b - a).cross(c - a) + (a - b).cross(d - b);
      const Eigen::Vector3d n1 = (d - a).cross(c - a), n2 = (c - b).cross(d - b);
      if (n1.dot(nOld) <= 0.0 || n2.dot(nOld) <= 0.0) continue;
      mesh.flip(eh);
      ++flips;
    }
    total += flips;
    if (flips == 0) break;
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

DecimationStats decimateBand(TriMesh& mesh, double maxNormalDeviationDeg) {
  DecimationStats stats;
  size_t nBoundary = 0;
  for (auto vh : mesh.vertices()) {
    if (mesh.is_isolated(vh)) {
      mesh.delete_vertex(vh, false);
      continue;
    }
    const bool b = mesh.is_boundary(vh);
    mesh.status(vh).set_locked(b);
    if (b)
      ++nBoundary;
    else
      ++stats.interiorBefore;
  }
  mesh.garbage_collection();
  stats.interiorAfter = stats.interiorBefore;
  // Rounds of decimation and Delaunay flips: a flip often makes a blocked collapse legal again.
  for (int round = 0; round < 6; ++round) {
    if (stats.interiorAfter > 0) {
      mesh.update_face_normals();
      using Decimater = OpenMesh::Decimater::DecimaterT<TriMesh>;
      Decimater decimater(mesh);
      OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
      OpenMesh::Decimater::ModNormalFlippingT<TriMesh>::Handle flipping;
      decimater.add(quadric);
      decimater.add(flipping);
      decimater.module(quadric).unset_max_err();
      decimater.module(flipping).set_max_normal_deviation(maxNormalDeviationDeg);
      decimater.initialize();
      decimater.decimate_to(nBoundary);
      mesh.garbage_collection();
      stats.interiorAfter = countInterior(mesh);
    }
    const int flips = delaunayFlips(mesh);
    stats.flips += flips;
    if (stats.interiorAfter == 0 || flips == 0) break;
  }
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
  Eigen::Vector3d mid(int f, int k) const { return 0.5 * (P[tri[f][k]] + P[tri[f][(k + 1) % 3]]); }
  Eigen::Vector3d centroid(int f) const { return (P[tri[f][0]] + P[tri[f][1]] + P[tri[f][2]]) / 3.0; }
};

AxisMesh axisMesh(const TriMesh& mesh) {
  AxisMesh m;
  for (auto vh : mesh.vertices()) {
    m.P.push_back(toEigen(mesh.point(vh)));
    m.boundary.push_back(mesh.is_boundary(vh));
  }
  std::vector<int> faceIndex(mesh.n_faces(), -1);
  for (auto fh : mesh.faces()) {
    if (mesh.status(fh).deleted()) continue;
    faceIndex[fh.idx()] = static_cast<int>(m.tri.size());
    m.tri.push_back({0, 0, 0});
  }
  m.oppFace.assign(m.tri.size(), {-1, -1, -1});
  m.oppEdge.assign(m.tri.size(), {-1, -1, -1});
  m.type.assign(m.tri.size(), 0);
  // Halfedge -> (face, k).
  std::map<int, std::pair<int, int>> halfedgeSlot;
  for (auto fh : mesh.faces()) {
    const int f = faceIndex[fh.idx()];
    if (f < 0) continue;
    int k = 0;
    for (auto h : mesh.fh_range(fh)) {
      if (k < 3) {
        m.tri[f][k] = mesh.from_vertex_handle(h).idx();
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
      auto it = halfedgeSlot.find(oh.idx());
      if (!mesh.is_boundary(oh) && it != halfedgeSlot.end()) {
        m.oppFace[f][k] = it->second.first;
        m.oppEdge[f][k] = it->second.second;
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

ChordalAxis chordalAxis(const TriMesh& decimatedBand, const ChordalAxisOptions& options) {
  const AxisMesh m = axisMesh(decimatedBand);
  const int nf = static_cast<int>(m.tri.size());
  ChordalAxis axis;
  for (int f = 0; f < nf; ++f) {
    if (m.type[f] == 0) ++axis.junctionTriangles;
    if (m.type[f] == 1) ++axis.sleeveTriangles;
    if (m.type[f] == 2) ++axis.terminalTriangles;
    if (m.type[f] == 3) ++axis.isolatedTriangles;
  }
  auto isKey = [&](int f) { return m.type[f] == 0 || m.type[f] == 2; };

  struct RawChain {
    int a = -1, b = -1; // key triangles (-1: closed S loop)
    std::vector<Eigen::Vector3d> mids;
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
  axis.nodeDegree.assign(sum.size(), 0);
  for (const auto& c : chains) {
    if (!c.alive) continue;
    ChordalAxis::Chain out;
    if (c.a >= 0) {
      out.startNode = nodeOf[findRoot(parent, c.a)];
      out.endNode = nodeOf[findRoot(parent, c.b)];
      ++axis.nodeDegree[out.startNode];
      ++axis.nodeDegree[out.endNode];
      out.points.push_back(axis.nodePositions[out.startNode]);
      out.points.insert(out.points.end(), c.mids.begin(), c.mids.end());
      out.points.push_back(axis.nodePositions[out.endNode]);
    } else {
      out.points = c.mids;
    }
    axis.chains.push_back(std::move(out));
  }
  return axis;
}

} // namespace stylevo
