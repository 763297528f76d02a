#include "core/anatomy/mesh_slice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace stylevo::anatomy_detail {

Eigen::MatrixX3i faceAdjacency(const Eigen::MatrixX3i& faces) {
  const int nf = static_cast<int>(faces.rows());
  Eigen::MatrixX3i adj = Eigen::MatrixX3i::Constant(nf, 3, -1);
  std::unordered_map<std::uint64_t, int> half; // directed edge (a,b) -> f*3+k
  half.reserve(static_cast<size_t>(nf) * 3);
  auto key = [](int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); };
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) half[key(faces(f, k), faces(f, (k + 1) % 3))] = f * 3 + k;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      auto it = half.find(key(faces(f, (k + 1) % 3), faces(f, k)));
      if (it != half.end()) adj(f, k) = it->second / 3;
    }
  return adj;
}

VertexGraph vertexGraph(int numVertices, const Eigen::MatrixX3i& faces) {
  std::vector<std::vector<int>> nb(static_cast<size_t>(numVertices));
  for (int f = 0; f < faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = faces(f, k), b = faces(f, (k + 1) % 3);
      nb[static_cast<size_t>(a)].push_back(b);
      nb[static_cast<size_t>(b)].push_back(a);
    }
  VertexGraph g;
  g.start.assign(static_cast<size_t>(numVertices) + 1, 0);
  for (int i = 0; i < numVertices; ++i) {
    auto& v = nb[static_cast<size_t>(i)];
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    g.start[static_cast<size_t>(i) + 1] = g.start[static_cast<size_t>(i)] + static_cast<int>(v.size());
  }
  g.adj.reserve(static_cast<size_t>(g.start.back()));
  for (auto& v : nb) g.adj.insert(g.adj.end(), v.begin(), v.end());
  return g;
}

namespace {

// Crossing point of edge k of face f (sd: signed distances, >= 0 counts as positive), and its barycentrics.
Eigen::Vector3d edgeBary(const Eigen::MatrixX3i& F, const std::vector<double>& sd, int f, int k) {
  int a = F(f, k), b = F(f, (k + 1) % 3);
  double da = sd[static_cast<size_t>(a)], db = sd[static_cast<size_t>(b)];
  double t = da / (da - db);
  t = std::clamp(t, 0.0, 1.0);
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();
  bary[k] = 1.0 - t;
  bary[(k + 1) % 3] = t;
  return bary;
}

bool crosses(const Eigen::MatrixX3i& F, const std::vector<double>& sd, int f, int k) {
  bool pa = sd[static_cast<size_t>(F(f, k))] >= 0.0, pb = sd[static_cast<size_t>(F(f, (k + 1) % 3))] >= 0.0;
  return pa != pb;
}

Eigen::Vector3d baryPos(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F, int f, const Eigen::Vector3d& b) {
  return b[0] * P.row(F(f, 0)).transpose() + b[1] * P.row(F(f, 1)).transpose() + b[2] * P.row(F(f, 2)).transpose();
}

} // namespace

HeightIndex heightIndex(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F, double bin) {
  HeightIndex h;
  h.bin = bin;
  if (P.rows() == 0 || F.rows() == 0) {
    h.start.assign(2, 0);
    return h;
  }
  h.y0 = P.col(1).minCoeff() - bin;
  const int bins = static_cast<int>(std::floor((P.col(1).maxCoeff() - h.y0) / bin)) + 2;
  auto range = [&](int f) {
    double lo = P(F(f, 0), 1), hi = lo;
    for (int k = 1; k < 3; ++k) {
      lo = std::min(lo, P(F(f, k), 1));
      hi = std::max(hi, P(F(f, k), 1));
    }
    return std::pair<int, int>(static_cast<int>(std::floor((lo - h.y0) / bin)),
                               static_cast<int>(std::floor((hi - h.y0) / bin)));
  };
  h.start.assign(static_cast<size_t>(bins) + 1, 0);
  for (int f = 0; f < F.rows(); ++f) {
    auto [b0, b1] = range(f);
    for (int b = b0; b <= b1; ++b) h.start[static_cast<size_t>(b) + 1]++;
  }
  for (int b = 0; b < bins; ++b) h.start[static_cast<size_t>(b) + 1] += h.start[static_cast<size_t>(b)];
  h.faces.resize(static_cast<size_t>(h.start.back()));
  std::vector<int> fill(h.start.begin(), h.start.end() - 1);
  for (int f = 0; f < F.rows(); ++f) {
    auto [b0, b1] = range(f);
    for (int b = b0; b <= b1; ++b) h.faces[static_cast<size_t>(fill[static_cast<size_t>(b)]++)] = f;
  }
  return h;
}

std::vector<SliceLoop> slice(const MeshArrays& m, const Eigen::Vector3d& n, double c) {
  const auto& P = *m.positions;
  const auto& F = *m.faces;
  const auto& A = *m.adjacency;
  const int nf = static_cast<int>(F.rows());
  std::vector<double> sd(static_cast<size_t>(P.rows()));
  // Faces that can cross the plane. With a height index and a horizontal plane, only the faces of c's bin: every
  // face a loop walks through crosses the plane, so it is among them, and only their vertices need a distance.
  std::vector<int> candidates;
  const bool indexed = m.heights && n == Eigen::Vector3d::UnitY();
  if (indexed) {
    const HeightIndex& h = *m.heights;
    const long b = static_cast<long>(std::floor((c - h.y0) / h.bin));
    if (b >= 0 && b + 1 < static_cast<long>(h.start.size()))
      candidates.assign(h.faces.begin() + h.start[static_cast<size_t>(b)],
                        h.faces.begin() + h.start[static_cast<size_t>(b) + 1]);
    for (int f : candidates)
      for (int k = 0; k < 3; ++k) sd[static_cast<size_t>(F(f, k))] = P(F(f, k), 1) - c;
  } else {
    for (int i = 0; i < P.rows(); ++i) sd[static_cast<size_t>(i)] = P.row(i).dot(n) - c;
  }
  std::vector<char> visited(static_cast<size_t>(nf), 0);
  std::vector<SliceLoop> loops;
  auto crossedEdges = [&](int f, int out[2]) {
    int cnt = 0;
    for (int k = 0; k < 3; ++k)
      if (crosses(F, sd, f, k)) {
        if (cnt < 2) out[cnt] = k;
        ++cnt;
      }
    return cnt;
  };
  const int numStarts = indexed ? static_cast<int>(candidates.size()) : nf;
  for (int si = 0; si < numStarts; ++si) {
    const int f0 = indexed ? candidates[static_cast<size_t>(si)] : si;
    if (visited[static_cast<size_t>(f0)]) continue;
    int e[2];
    if (crossedEdges(f0, e) != 2) continue;
    // Walk forward from f0 leaving by e[1]; if the walk hits a boundary, walk backward from f0 by e[0] too.
    auto walk = [&](int fStart, int exitEdge, std::vector<int>& faces, std::vector<std::pair<int, int>>& exits) {
      int f = fStart, k = exitEdge;
      while (true) {
        visited[static_cast<size_t>(f)] = 1;
        faces.push_back(f);
        exits.emplace_back(f, k);
        int g = A(f, k);
        if (g < 0) return false; // open
        if (g == fStart) return true;
        if (visited[static_cast<size_t>(g)]) return false;
        int ge[2];
        if (crossedEdges(g, ge) != 2) return false;
        // the entry edge of g is the one whose neighbour is f
        int entry = -1;
        for (int kk = 0; kk < 3; ++kk)
          if (A(g, kk) == f && crosses(F, sd, g, kk)) entry = kk;
        if (entry < 0) return false;
        k = (ge[0] == entry) ? ge[1] : ge[0];
        f = g;
      }
    };
    std::vector<int> fwdFaces;
    std::vector<std::pair<int, int>> fwdExits;
    bool closed = walk(f0, e[1], fwdFaces, fwdExits);
    SliceLoop loop;
    loop.closed = closed;
    std::vector<int> faces;
    std::vector<std::pair<int, int>> pts; // (face, edge) of each point
    if (closed) {
      // point 0 = entry of f0 (edge e[0]), then exits
      pts.emplace_back(f0, e[0]);
      for (size_t i = 0; i + 1 < fwdExits.size(); ++i) pts.push_back(fwdExits[i]);
      // faces[k] between pts[k] and pts[k+1]: f0, then ... ; the last exit returns to point 0
      faces = fwdFaces;
      // pts has fwdExits.size() points; faces has the same count (closing face is the last)
    } else {
      std::vector<int> bwdFaces;
      std::vector<std::pair<int, int>> bwdExits;
      visited[static_cast<size_t>(f0)] = 0;
      walk(f0, e[0], bwdFaces, bwdExits);
      // backward part reversed (excluding f0 duplicate), then forward
      for (size_t i = bwdExits.size(); i-- > 0;) pts.push_back(bwdExits[i]);
      for (auto& x : fwdExits) pts.push_back(x);
      for (size_t i = bwdFaces.size(); i-- > 1;) faces.push_back(bwdFaces[i]);
      for (int x : fwdFaces) faces.push_back(x);
    }
    for (auto& [f, k] : pts) {
      Eigen::Vector3d b = edgeBary(F, sd, f, k);
      loop.points.push_back(baryPos(P, F, f, b));
      loop.where.emplace_back(f, b);
    }
    loop.faces = faces;
    if (loop.points.size() >= 2) loops.push_back(std::move(loop));
  }
  return loops;
}

SurfacePolyline loopPolyline(const MeshArrays& m, const SliceLoop& loop, int i, int j) {
  const auto& F = *m.faces;
  const auto& P = *m.positions;
  SurfacePolyline out;
  const int n = static_cast<int>(loop.points.size());
  auto baryIn = [&](int face, const Eigen::Vector3d& x) {
    // x lies on an edge of face: barycentrics by least squares on the triangle
    Eigen::Vector3d a = P.row(F(face, 0)), b = P.row(F(face, 1)), c = P.row(F(face, 2));
    Eigen::Vector3d v0 = b - a, v1 = c - a, v2 = x - a;
    double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
    double den = d00 * d11 - d01 * d01;
    double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
    Eigen::Vector3d r(1 - v - w, v, w);
    r = r.cwiseMax(0.0);
    return Eigen::Vector3d(r / r.sum());
  };
  int k = i;
  int guard = 0;
  while (k != j && guard++ <= n) {
    int k1 = (k + 1) % n;
    if (!loop.closed && k1 == 0) break;
    int face = loop.faces[static_cast<size_t>(k)];
    FaceSegment s;
    s.face = face;
    s.a = baryIn(face, loop.points[static_cast<size_t>(k)]);
    s.b = baryIn(face, loop.points[static_cast<size_t>(k1)]);
    out.push_back(s);
    k = k1;
  }
  return out;
}

double hullPerimeter(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& n) {
  if (pts.size() < 3) return 0.0;
  Eigen::Vector3d e1, e2;
  perpendicularBasis(n, e1, e2);
  std::vector<Eigen::Vector2d> q;
  q.reserve(pts.size());
  for (auto& p : pts) q.emplace_back(p.dot(e1), p.dot(e2));
  std::sort(q.begin(), q.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * q.size());
  size_t k = 0;
  for (size_t i = 0; i < q.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], q[i]) <= 0) --k;
    h[k++] = q[i];
  }
  for (size_t i = q.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], q[i - 1]) <= 0) --k;
    h[k++] = q[i - 1];
  }
  h.resize(k - 1);
  double len = 0.0;
  for (size_t i = 0; i < h.size(); ++i) len += (h[(i + 1) % h.size()] - h[i]).norm();
  return len;
}

bool loopEncloses(const SliceLoop& loop, const Eigen::Vector3d& n, const Eigen::Vector3d& p) {
  if (!loop.closed || loop.points.size() < 3) return false;
  Eigen::Vector3d e1, e2;
  perpendicularBasis(n, e1, e2);
  double px = p.dot(e1), py = p.dot(e2);
  double wind = 0.0;
  const size_t m = loop.points.size();
  for (size_t i = 0; i < m; ++i) {
    const auto& a = loop.points[i];
    const auto& b = loop.points[(i + 1) % m];
    double ax = a.dot(e1) - px, ay = a.dot(e2) - py, bx = b.dot(e1) - px, by = b.dot(e2) - py;
    wind += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  }
  return std::abs(wind) > M_PI;
}

int loopAround(const std::vector<SliceLoop>& loops, const Eigen::Vector3d& n, const Eigen::Vector3d& p) {
  int best = -1;
  double bestArea = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < loops.size(); ++i) {
    if (!loopEncloses(loops[i], n, p)) continue;
    // innermost enclosing loop: the smallest hull
    double a = hullPerimeter(loops[i].points, n);
    if (a < bestArea) {
      bestArea = a;
      best = static_cast<int>(i);
    }
  }
  if (best >= 0) return best;
  double bestD = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < loops.size(); ++i)
    for (auto& q : loops[i].points) {
      double d = (q - p).squaredNorm();
      if (d < bestD) {
        bestD = d;
        best = static_cast<int>(i);
      }
    }
  return best;
}

std::vector<int> floodFill(const VertexGraph& g, int seed, const std::function<bool(int)>& keep) {
  std::vector<int> out;
  if (seed < 0 || !keep(seed)) return out;
  std::vector<char> seen(g.start.size() - 1, 0);
  out.push_back(seed);
  seen[static_cast<size_t>(seed)] = 1;
  for (size_t h = 0; h < out.size(); ++h) {
    int v = out[h];
    for (int e = g.start[static_cast<size_t>(v)]; e < g.start[static_cast<size_t>(v) + 1]; ++e) {
      int w = g.adj[static_cast<size_t>(e)];
      if (!seen[static_cast<size_t>(w)] && keep(w)) {
        seen[static_cast<size_t>(w)] = 1;
        out.push_back(w);
      }
    }
  }
  return out;
}

int nearestVertex(const Eigen::MatrixX3d& P, const Eigen::Vector3d& p, const std::function<bool(int)>& keep) {
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  for (int i = 0; i < P.rows(); ++i) {
    if (keep && !keep(i)) continue;
    double d = (P.row(i).transpose() - p).squaredNorm();
    if (d < bd) {
      bd = d;
      best = i;
    }
  }
  return best;
}

Eigen::Vector3d baryOf(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F, int f, const Eigen::Vector3d& x) {
  Eigen::Vector3d a = P.row(F(f, 0)), b = P.row(F(f, 1)), c = P.row(F(f, 2));
  Eigen::Vector3d v0 = b - a, v1 = c - a, v2 = x - a;
  double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
  double den = d00 * d11 - d01 * d01;
  if (std::abs(den) < 1e-300) return Eigen::Vector3d(1.0 / 3, 1.0 / 3, 1.0 / 3);
  double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  Eigen::Vector3d r = Eigen::Vector3d(1 - v - w, v, w).cwiseMax(0.0);
  return r / r.sum();
}

void perpendicularBasis(const Eigen::Vector3d& n, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  Eigen::Vector3d a = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  e1 = (a - a.dot(n) * n).normalized();
  e2 = n.cross(e1);
}

} // namespace stylevo::anatomy_detail
