#include "core/anatomy/cut_loops.h"

#include "core/anatomy/mesh_slice.h"
#include "core/util/error.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

namespace stylevo::anatomy_detail {

CutMesh CutMesh::fromArrays(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F) {
  CutMesh m;
  m.positions.resize(static_cast<size_t>(P.rows()));
  for (int i = 0; i < P.rows(); ++i) m.positions[static_cast<size_t>(i)] = P.row(i).transpose();
  m.faces.resize(static_cast<size_t>(F.rows()));
  for (int f = 0; f < F.rows(); ++f) m.faces[static_cast<size_t>(f)] = {F(f, 0), F(f, 1), F(f, 2)};
  m.faceParent.resize(static_cast<size_t>(F.rows()));
  for (int f = 0; f < F.rows(); ++f) m.faceParent[static_cast<size_t>(f)] = f;
  m.vertexOrigin.resize(static_cast<size_t>(P.rows()));
  for (int i = 0; i < P.rows(); ++i) m.vertexOrigin[static_cast<size_t>(i)] = i;
  m.vertexParentFace.assign(static_cast<size_t>(P.rows()), -1);
  return m;
}

Eigen::MatrixX3d CutMesh::positionMatrix() const {
  Eigen::MatrixX3d P(static_cast<int>(positions.size()), 3);
  for (size_t i = 0; i < positions.size(); ++i) P.row(static_cast<int>(i)) = positions[i].transpose();
  return P;
}

Eigen::MatrixX3i CutMesh::faceMatrix() const {
  Eigen::MatrixX3i F(static_cast<int>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) F.row(static_cast<int>(f)) << faces[f][0], faces[f][1], faces[f][2];
  return F;
}

std::vector<int> insertCutLoop(CutMesh& m, const Eigen::Vector4d& plane, const Eigen::Vector3d& anchor, double snapTol,
                               bool move, const std::string& name) {
  const Eigen::Vector3d n = plane.head<3>();
  const double d0 = plane[3];
  Eigen::MatrixX3d P = m.positionMatrix();
  Eigen::MatrixX3i F = m.faceMatrix();
  Eigen::MatrixX3i A = faceAdjacency(F);
  MeshArrays arr{&P, &F, &A};
  std::vector<SliceLoop> loops = slice(arr, n, -d0);
  int li = loopAround(loops, n, anchor);
  if (li < 0) throw Error("cut " + name + ": the cut plane does not meet the body");
  const SliceLoop& loop = loops[static_cast<size_t>(li)];
  if (!loop.closed) throw Error("cut " + name + ": the section around the anchor is not a closed loop");
  std::set<int> band(loop.faces.begin(), loop.faces.end());
  const int nv0 = static_cast<int>(m.positions.size());
  std::vector<double> sd(static_cast<size_t>(nv0));
  for (int i = 0; i < nv0; ++i) sd[static_cast<size_t>(i)] = n.dot(m.positions[static_cast<size_t>(i)]) + d0;
  std::vector<char> zero(static_cast<size_t>(nv0), 0);
  std::set<int> bandVerts;
  for (int f : band)
    for (int k = 0; k < 3; ++k) bandVerts.insert(m.faces[static_cast<size_t>(f)][static_cast<size_t>(k)]);
  // snap the nearest vertices first, never making a face lie entirely in the plane
  std::map<int, std::vector<int>> incident;
  for (size_t f = 0; f < m.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      int v = m.faces[f][static_cast<size_t>(k)];
      if (bandVerts.count(v)) incident[v].push_back(static_cast<int>(f));
    }
  std::vector<int> order(bandVerts.begin(), bandVerts.end());
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(sd[static_cast<size_t>(a)]) < std::abs(sd[static_cast<size_t>(b)]); });
  for (int v : order) {
    double s = sd[static_cast<size_t>(v)];
    if (std::abs(s) >= snapTol) break;
    bool ok = true;
    for (int f : incident[v]) {
      int z = 0;
      for (int k = 0; k < 3; ++k) {
        int w = m.faces[static_cast<size_t>(f)][static_cast<size_t>(k)];
        if (w != v && zero[static_cast<size_t>(w)]) ++z;
      }
      if (z == 2) ok = false;
    }
    if (!ok) {
      // cannot join the loop without a face lying in the plane: push it clear of the plane instead (no sliver)
      if (move) {
        const double target = s >= 0 ? snapTol : -snapTol;
        m.positions[static_cast<size_t>(v)] += (target - s) * n;
        sd[static_cast<size_t>(v)] = target;
      }
      continue;
    }
    if (move) m.positions[static_cast<size_t>(v)] -= s * n;
    sd[static_cast<size_t>(v)] = 0.0;
    zero[static_cast<size_t>(v)] = 1;
  }
  auto sgn = [&](int v) {
    if (v >= static_cast<int>(sd.size())) return 0;
    double s = sd[static_cast<size_t>(v)];
    return s > 0 ? 1 : (s < 0 ? -1 : 0);
  };
  std::map<std::pair<int, int>, int> splitOf;
  auto splitVertex = [&](int a, int b, int parentFace) {
    auto key = std::minmax(a, b);
    auto it = splitOf.find(key);
    if (it != splitOf.end()) return it->second;
    double da = sd[static_cast<size_t>(a)], db = sd[static_cast<size_t>(b)];
    double t = da / (da - db);
    Eigen::Vector3d p = m.positions[static_cast<size_t>(a)] +
                        t * (m.positions[static_cast<size_t>(b)] - m.positions[static_cast<size_t>(a)]);
    int id = static_cast<int>(m.positions.size());
    m.positions.push_back(p);
    m.vertexOrigin.push_back(-1);
    m.vertexParentFace.push_back(parentFace);
    sd.push_back(0.0);
    zero.push_back(1);
    splitOf[key] = id;
    return id;
  };
  std::vector<std::array<int, 3>> added;
  std::vector<int> addedParent;
  std::vector<int> touched; // faces to check for the loop edges
  for (int f : band) {
    auto tri = m.faces[static_cast<size_t>(f)];
    int cross[3];
    int count = 0;
    for (int k = 0; k < 3; ++k) {
      int a = tri[static_cast<size_t>(k)], b = tri[static_cast<size_t>((k + 1) % 3)];
      cross[k] = sgn(a) * sgn(b) < 0;
      count += cross[k];
    }
    const int parent = m.faceParent[static_cast<size_t>(f)];
    if (count == 0) {
      touched.push_back(f);
      continue;
    }
    if (count == 1) {
      int k = cross[0] ? 0 : (cross[1] ? 1 : 2);
      int v0 = tri[static_cast<size_t>(k)], v1 = tri[static_cast<size_t>((k + 1) % 3)],
          v2 = tri[static_cast<size_t>((k + 2) % 3)];
      int mm = splitVertex(v0, v1, parent);
      m.faces[static_cast<size_t>(f)] = {v0, mm, v2};
      added.push_back({mm, v1, v2});
      addedParent.push_back(parent);
    } else {
      // the lone vertex is shared by the two crossed edges: the uncrossed edge is k0, lone = corner (k0+2)%3
      int k0 = !cross[0] ? 0 : (!cross[1] ? 1 : 2);
      int lone = (k0 + 2) % 3;
      int v0 = tri[static_cast<size_t>(lone)], v1 = tri[static_cast<size_t>((lone + 1) % 3)],
          v2 = tri[static_cast<size_t>((lone + 2) % 3)];
      int m1 = splitVertex(v0, v1, parent), m2 = splitVertex(v2, v0, parent);
      m.faces[static_cast<size_t>(f)] = {v0, m1, m2};
      const auto& P1 = m.positions;
      if ((P1[static_cast<size_t>(m1)] - P1[static_cast<size_t>(v2)]).norm() <
          (P1[static_cast<size_t>(v1)] - P1[static_cast<size_t>(m2)]).norm()) {
        added.push_back({m1, v1, v2});
        added.push_back({m1, v2, m2});
      } else {
        added.push_back({m1, v1, m2});
        added.push_back({v1, v2, m2});
      }
      addedParent.push_back(parent);
      addedParent.push_back(parent);
    }
    touched.push_back(f);
  }
  for (size_t i = 0; i < added.size(); ++i) {
    touched.push_back(static_cast<int>(m.faces.size()));
    m.faces.push_back(added[i]);
    m.faceParent.push_back(addedParent[i]);
  }
  // faces around zero vertices (snapped ones may have faces outside the band)
  std::set<int> zeroSet;
  for (size_t v = 0; v < zero.size(); ++v)
    if (zero[v]) zeroSet.insert(static_cast<int>(v));
  std::set<int> check(touched.begin(), touched.end());
  for (size_t f = 0; f < m.faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      if (zeroSet.count(m.faces[f][static_cast<size_t>(k)]) && m.vertexOrigin.size()) check.insert(static_cast<int>(f));
  // side of each face; loop edges separate a positive and a negative face
  std::map<std::pair<int, int>, int> edgeSides; // bit 1: positive face, bit 2: negative face
  for (int f : check) {
    const auto& t = m.faces[static_cast<size_t>(f)];
    int side = 0;
    for (int k = 0; k < 3; ++k) {
      int s = sgn(t[static_cast<size_t>(k)]);
      if (s != 0) {
        if (side != 0 && side != s) throw Error("cut " + name + ": a face still straddles the plane");
        side = s;
      }
    }
    if (side == 0) throw Error("cut " + name + ": a face lies in the cut plane");
    for (int k = 0; k < 3; ++k) {
      int a = t[static_cast<size_t>(k)], b = t[static_cast<size_t>((k + 1) % 3)];
      if (sgn(a) == 0 && sgn(b) == 0) edgeSides[std::minmax(a, b)] |= side > 0 ? 1 : 2;
    }
  }
  std::map<int, std::vector<int>> nb;
  for (auto& [e, s] : edgeSides)
    if (s == 3) {
      nb[e.first].push_back(e.second);
      nb[e.second].push_back(e.first);
    }
  if (nb.empty()) throw Error("cut " + name + ": no loop edges");
  for (auto& [v, l] : nb)
    if (l.size() != 2) throw Error("cut " + name + ": the loop is not simple at vertex " + std::to_string(v));
  std::vector<int> out;
  int start = nb.begin()->first, prev = -1, cur = start;
  do {
    out.push_back(cur);
    const auto& l = nb[cur];
    int next = l[0] != prev ? l[0] : l[1];
    prev = cur;
    cur = next;
  } while (cur != start && out.size() <= nb.size());
  if (out.size() != nb.size()) throw Error("cut " + name + ": the loop edges form more than one loop");
  return out;
}

} // namespace stylevo::anatomy_detail
