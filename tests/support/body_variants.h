#pragma once
// Variants of a body for anatomy-detection tests, as other tools would hand them over: arms re-posed to another
// angle (smoothly skinned about the shoulder joints), rotated to another axis convention, decimated to a coarse
// base mesh or subdivided to a fine one. Each keeps the landmarks it was made from where they went (re-posing
// carries them as surface points, rotation moves them, decimation and subdivision leave them in place: the
// surface stays within a few millimetres). Header-only; links core_anatomy (OpenMesh's decimater via core_mesh).
#include "core/anatomy/anatomy.h"
#include "core/mesh/body.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace stylevo::test {

struct BodyVariant {
  Body body;
  Landmarks landmarks; // where the source's landmarks are on this body (positions; surface points on re-posed ones)
};

inline bool isArmRegion(Region r, bool left) {
  return left ? (r == Region::LeftUpperArm || r == Region::LeftForearm || r == Region::LeftHand)
              : (r == Region::RightUpperArm || r == Region::RightForearm || r == Region::RightHand);
}

// Edge-path distance inside one arm from the arm's boundary with the rest of the body.
inline std::vector<double> armRootDistance(const Body& b, const std::vector<Region>& reg, bool left) {
  const int nv = b.numVertices();
  std::vector<std::vector<int>> nb(static_cast<size_t>(nv));
  for (int f = 0; f < b.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int u = b.faces()(f, k), v = b.faces()(f, (k + 1) % 3);
      nb[static_cast<size_t>(u)].push_back(v);
      nb[static_cast<size_t>(v)].push_back(u);
    }
  std::vector<double> d(static_cast<size_t>(nv), INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (int v = 0; v < nv; ++v) {
    if (!isArmRegion(reg[static_cast<size_t>(v)], left)) continue;
    for (int w : nb[static_cast<size_t>(v)])
      if (!isArmRegion(reg[static_cast<size_t>(w)], left)) {
        d[static_cast<size_t>(v)] = 0;
        q.emplace(0.0, v);
        break;
      }
  }
  while (!q.empty()) {
    auto [dv, v] = q.top();
    q.pop();
    if (dv > d[static_cast<size_t>(v)]) continue;
    for (int w : nb[static_cast<size_t>(v)]) {
      if (!isArmRegion(reg[static_cast<size_t>(w)], left)) continue;
      const double dw = dv + (b.positions().row(v) - b.positions().row(w)).norm();
      if (dw < d[static_cast<size_t>(w)]) {
        d[static_cast<size_t>(w)] = dw;
        q.emplace(dw, w);
      }
    }
  }
  return d;
}

// Each arm turned about its shoulder joint (about the front axis) until the shoulder -> wrist axis is `degrees`
// from hanging straight down (90 = T-pose). The weight ramps smoothly from 0 at the arm's boundary with the torso
// to 1 at `ramp` cm into the arm (along the surface); the angle is blended, so the arm keeps its girth while the
// armpit opens or closes. The landmarks ride along as surface points.
inline BodyVariant armsAt(const Body& b, const Anatomy& anatomy, double degrees, double ramp = 12.0) {
  const auto& reg = anatomy.vertexRegion;
  Eigen::MatrixX3d P = b.positions();
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const Eigen::Vector3d js = left ? anatomy.skeleton.leftShoulder : anatomy.skeleton.rightShoulder;
    const Eigen::Vector3d wr = left ? anatomy.skeleton.leftWrist : anatomy.skeleton.rightWrist;
    const Eigen::Vector3d d = (wr - js).normalized();
    const double now = std::atan2(std::abs(d.x()), -d.y());
    const double turn = (degrees * M_PI / 180.0 - now) * (left ? 1.0 : -1.0); // counter-clockwise lifts the left
    const std::vector<double> dist = armRootDistance(b, reg, left);
    for (int v = 0; v < b.numVertices(); ++v) {
      if (!isArmRegion(reg[static_cast<size_t>(v)], left)) continue;
      const double t = std::clamp(dist[static_cast<size_t>(v)] / ramp, 0.0, 1.0);
      const double w = t * t * (3.0 - 2.0 * t);
      const Eigen::Vector3d r = b.positions().row(v).transpose() - js;
      P.row(v) = (js + Eigen::AngleAxisd(w * turn, Eigen::Vector3d::UnitZ()) * r).transpose();
    }
  }
  BodyVariant out{b.withPositions(P, b.name() + "_arms" + std::to_string(static_cast<int>(degrees))),
                  anatomy.landmarks};
  for (const auto& n : landmarkNames()) {
    Landmark& l = landmarkByName(out.landmarks, n);
    l.position = out.body.position(l.point);
  }
  return out;
}

// The body and its landmarks rotated (rows of R: where x, y, z go).
inline BodyVariant rotated(const Body& b, const Landmarks& l, const Eigen::Matrix3d& R, const std::string& tag) {
  Eigen::MatrixX3d P = b.positions() * R.transpose();
  BodyVariant out{b.withPositions(P, b.name() + "_" + tag), l};
  for (const auto& n : landmarkNames()) {
    Landmark& x = landmarkByName(out.landmarks, n);
    x.position = R * x.position;
  }
  return out;
}

// Quadric edge-collapse decimation (no normal flips) down to `vertices` vertices.
inline Body decimated(const Body& b, int vertices) {
  TriMesh m = b.mesh();
  m.request_vertex_status();
  m.request_edge_status();
  m.request_face_status();
  m.request_face_normals();
  m.update_face_normals();
  using Decimater = OpenMesh::Decimater::DecimaterT<TriMesh>;
  Decimater dec(m);
  OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<TriMesh>::Handle flips;
  dec.add(quadric);
  dec.add(flips);
  dec.module(quadric).unset_max_err();
  dec.initialize();
  dec.decimate_to(static_cast<size_t>(vertices));
  m.garbage_collection();
  Eigen::MatrixX3d P(static_cast<int>(m.n_vertices()), 3);
  for (auto v : m.vertices()) {
    const auto p = m.point(v);
    P.row(v.idx()) << p[0], p[1], p[2];
  }
  Eigen::MatrixX3i F(static_cast<int>(m.n_faces()), 3);
  for (auto f : m.faces()) {
    int k = 0;
    for (auto v : m.fv_range(f)) F(f.idx(), k++) = v.idx();
  }
  return Body(std::move(P), std::move(F), b.name() + "_decimated");
}

// Every triangle split into n x n (edges into n equal parts, flat): the same surface at 1/n of the edge length.
inline Body subdivided(const Body& b, int n) {
  const auto& P0 = b.positions();
  const auto& F0 = b.faces();
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(static_cast<size_t>(P0.rows() + F0.rows() * (n * n)));
  for (int i = 0; i < P0.rows(); ++i) pts.push_back(P0.row(i).transpose());
  std::map<std::pair<int, int>, int> edgeStart; // (lo, hi) -> index of its first interior point (from lo)
  auto edgePoint = [&](int a, int c, int k) {   // k-th of n-1 interior points from a to c
    const int lo = std::min(a, c), hi = std::max(a, c);
    auto it = edgeStart.find({lo, hi});
    if (it == edgeStart.end()) {
      const int s = static_cast<int>(pts.size());
      for (int j = 1; j < n; ++j)
        pts.push_back(P0.row(lo).transpose() + (static_cast<double>(j) / n) * (P0.row(hi) - P0.row(lo)).transpose());
      it = edgeStart.emplace(std::make_pair(lo, hi), s).first;
    }
    const int j = a == lo ? k : n - k;
    return it->second + j - 1;
  };
  std::vector<Eigen::Vector3i> faces;
  faces.reserve(static_cast<size_t>(F0.rows() * n * n));
  for (int f = 0; f < F0.rows(); ++f) {
    const int A = F0(f, 0), B = F0(f, 1), C = F0(f, 2);
    // grid index (i, j): point A + i/n (B - A) + j/n (C - A), i + j <= n
    std::vector<int> id(static_cast<size_t>((n + 1) * (n + 1)), -1);
    auto at = [&](int i, int j) -> int& { return id[static_cast<size_t>(i * (n + 1) + j)]; };
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const int k = n - i - j;
        int v;
        if (i == 0 && j == 0)
          v = A;
        else if (i == n)
          v = B;
        else if (j == n)
          v = C;
        else if (j == 0)
          v = edgePoint(A, B, i);
        else if (i == 0)
          v = edgePoint(A, C, j);
        else if (k == 0)
          v = edgePoint(B, C, j);
        else {
          v = static_cast<int>(pts.size());
          pts.push_back(P0.row(A).transpose() + (static_cast<double>(i) / n) * (P0.row(B) - P0.row(A)).transpose() +
                        (static_cast<double>(j) / n) * (P0.row(C) - P0.row(A)).transpose());
        }
        at(i, j) = v;
      }
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        faces.emplace_back(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j + 1 < n) faces.emplace_back(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
  Eigen::MatrixX3d P(static_cast<int>(pts.size()), 3);
  for (size_t i = 0; i < pts.size(); ++i) P.row(static_cast<int>(i)) = pts[i].transpose();
  Eigen::MatrixX3i F(static_cast<int>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i) F.row(static_cast<int>(i)) = faces[i].transpose();
  return Body(std::move(P), std::move(F), b.name() + "_subdivided");
}

// The body without the vertices of the `removed` level-3 regions (`regions`: one per vertex), as a tool that exports
// no hands or feet, or a body cut at the neck, would hand it over. Each hole left is closed by a fan around its
// centroid when `close` (a capped stump), else left open (a boundary loop).
inline Body withoutRegions(const Body& b, const std::vector<Region>& regions, const std::vector<Region>& removed,
                           bool close, const std::string& tag) {
  auto gone = [&](int v) {
    return std::find(removed.begin(), removed.end(), regions[static_cast<size_t>(v)]) != removed.end();
  };
  const auto& F0 = b.faces();
  std::vector<Eigen::Vector3i> faces;
  for (int f = 0; f < F0.rows(); ++f)
    if (!gone(F0(f, 0)) && !gone(F0(f, 1)) && !gone(F0(f, 2))) faces.push_back(F0.row(f).transpose());
  std::vector<Eigen::Vector3d> pts;
  for (int v = 0; v < b.numVertices(); ++v) pts.push_back(b.positions().row(v).transpose());
  if (close) {
    // boundary edges u -> v of the kept faces (no face has v -> u); each hole is one loop of them
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : faces)
      for (int k = 0; k < 3; ++k) directed[{t[k], t[(k + 1) % 3]}] = 1;
    std::map<int, int> next;
    for (const auto& [e, one] : directed)
      if (!directed.count({e.second, e.first})) next[e.first] = e.second;
    while (!next.empty()) {
      std::vector<int> loop;
      int u = next.begin()->first;
      while (next.count(u)) {
        loop.push_back(u);
        const int v = next[u];
        next.erase(u);
        u = v;
      }
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int v : loop) c += pts[static_cast<size_t>(v)];
      pts.push_back(c / static_cast<double>(loop.size()));
      const int ci = static_cast<int>(pts.size()) - 1;
      for (size_t k = 0; k < loop.size(); ++k) faces.emplace_back(loop[(k + 1) % loop.size()], loop[k], ci);
    }
  }
  // drop the unreferenced vertices
  std::vector<int> index(pts.size(), -1);
  int n = 0;
  for (const auto& t : faces)
    for (int k = 0; k < 3; ++k)
      if (index[static_cast<size_t>(t[k])] < 0) index[static_cast<size_t>(t[k])] = n++;
  Eigen::MatrixX3d P(n, 3);
  for (size_t v = 0; v < pts.size(); ++v)
    if (index[v] >= 0) P.row(index[v]) = pts[v].transpose();
  Eigen::MatrixX3i F(static_cast<int>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) F(static_cast<int>(f), k) = index[static_cast<size_t>(faces[f][k])];
  return Body(std::move(P), std::move(F), b.name() + "_" + tag);
}

} // namespace stylevo::test
