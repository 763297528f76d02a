#include "core/design/curve_network.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace stylevo {
namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  double t = l2 > 0.0 ? (p - a).dot(ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boundaryEdges(const Body& body) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  const auto& adj = body.faceAdjacency();
  for (int f = 0; f < body.numFaces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (adj(f, k) < 0) out.emplace_back(body.corner(f, k), body.corner(f, (k + 1) % 3));
  return out;
}

// Uniform grid over 3D segments for nearest-segment queries.
class SegmentGrid {
public:
  SegmentGrid(std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segs, double cell)
      : segs_(std::move(segs)), cell_(cell) {
    for (int i = 0; i < static_cast<int>(segs_.size()); ++i) {
      const Eigen::Vector3d lo = segs_[i].first.cwiseMin(segs_[i].second);
      const Eigen::Vector3d hi = segs_[i].first.cwiseMax(segs_[i].second);
      const Eigen::Vector3i a = cellOf(lo), b = cellOf(hi);
      for (int x = a.x(); x <= b.x(); ++x)
        for (int y = a.y(); y <= b.y(); ++y)
          for (int z = a.z(); z <= b.z(); ++z) cells_[key(x, y, z)].push_back(i);
      if (i == 0) {
        lo_ = a;
        hi_ = b;
      } else {
        lo_ = lo_.cwiseMin(a);
        hi_ = hi_.cwiseMax(b);
      }
    }
  }
  double distance(const Eigen::Vector3d& p) const {
    if (segs_.empty()) return std::numeric_limits<double>::infinity();
    const Eigen::Vector3i c = cellOf(p);
    const Eigen::Vector3i far = (c - lo_).cwiseAbs().cwiseMax((hi_ - c).cwiseAbs());
    const int maxRing = far.maxCoeff() + 1;
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r <= maxRing; ++r) {
      if (best <= (r - 1) * cell_) break;
      for (int x = c.x() - r; x <= c.x() + r; ++x)
        for (int y = c.y() - r; y <= c.y() + r; ++y)
          for (int z = c.z() - r; z <= c.z() + r; ++z) {
            if (std::max({std::abs(x - c.x()), std::abs(y - c.y()), std::abs(z - c.z())}) != r) continue;
            auto it = cells_.find(key(x, y, z));
            if (it == cells_.end()) continue;
            for (int i : it->second) best = std::min(best, pointSegmentDistance(p, segs_[i].first, segs_[i].second));
          }
    }
    return best;
  }

private:
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                           static_cast<int>(std::floor(p.z() / cell_)));
  }
  static std::int64_t key(int x, int y, int z) {
    return (static_cast<std::int64_t>(x + 100000) * 200003 + (y + 100000)) * 200003 + (z + 100000);
  }
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segs_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
  Eigen::Vector3i lo_ = Eigen::Vector3i::Zero(), hi_ = Eigen::Vector3i::Zero();
};

} // namespace

SurfacePolyline reversed(const SurfacePolyline& p) {
  SurfacePolyline r(p.rbegin(), p.rend());
  for (auto& s : r) std::swap(s.a, s.b);
  return r;
}

CurveNetwork CurveNetwork::fromPolylines(const Body& body, const std::vector<SurfacePolyline>& input,
                                         const JunctionGraphOptions& options) {
  std::vector<const SurfacePolyline*> lines;
  for (const auto& p : input)
    if (!p.empty()) lines.push_back(&p);
  const int n = static_cast<int>(lines.size());
  // End e of polyline i is index 2i + e (e = 0 start, 1 end).
  std::vector<Eigen::Vector3d> endPos(2 * n);
  std::vector<SurfacePoint> endPoint(2 * n);
  for (int i = 0; i < n; ++i) {
    endPoint[2 * i] = lines[i]->front().start();
    endPoint[2 * i + 1] = lines[i]->back().end();
    endPos[2 * i] = body.position(endPoint[2 * i]);
    endPos[2 * i + 1] = body.position(endPoint[2 * i + 1]);
  }
  UnionFind uf(2 * n);
  {
    // Spatial hash of the end points for welding.
    const double cell = std::max(options.weldDistance, 1e-9);
    std::unordered_map<std::int64_t, std::vector<int>> grid;
    auto key = [](int x, int y, int z) {
      return (static_cast<std::int64_t>(x + 100000) * 200003 + (y + 100000)) * 200003 + (z + 100000);
    };
    auto cellOf = [&](const Eigen::Vector3d& p) {
      return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell)), static_cast<int>(std::floor(p.y() / cell)),
                             static_cast<int>(std::floor(p.z() / cell)));
    };
    for (int e = 0; e < 2 * n; ++e) {
      const Eigen::Vector3i c = cellOf(endPos[e]);
      for (int x = c.x() - 1; x <= c.x() + 1; ++x)
        for (int y = c.y() - 1; y <= c.y() + 1; ++y)
          for (int z = c.z() - 1; z <= c.z() + 1; ++z) {
            auto it = grid.find(key(x, y, z));
            if (it == grid.end()) continue;
            for (int o : it->second)
              if ((endPos[o] - endPos[e]).norm() <= options.weldDistance) uf.unite(o, e);
          }
      grid[key(c.x(), c.y(), c.z())].push_back(e);
    }
  }
  std::unordered_map<int, std::vector<int>> clusterEnds;
  for (int e = 0; e < 2 * n; ++e) clusterEnds[uf.find(e)].push_back(e);
  auto degree = [&](int e) { return static_cast<int>(clusterEnds[uf.find(e)].size()); };

  const auto bEdges = boundaryEdges(body);
  auto nearBoundary = [&](const Eigen::Vector3d& p) {
    for (const auto& [a, b] : bEdges)
      if (pointSegmentDistance(p, a, b) <= options.boundaryDistance) return true;
    return false;
  };

  CurveNetwork net;
  std::unordered_map<int, int> clusterNode;
  auto nodeFor = [&](int e) {
    const int c = uf.find(e);
    auto it = clusterNode.find(c);
    if (it != clusterNode.end()) return it->second;
    CurveNode node;
    node.point = endPoint[e];
    node.position = endPos[e];
    const int d = degree(e);
    node.kind = d >= 3 ? CurveNodeKind::Junction
                       : (nearBoundary(endPos[e]) ? CurveNodeKind::Boundary : CurveNodeKind::Terminal);
    net.nodes.push_back(node);
    clusterNode[c] = static_cast<int>(net.nodes.size()) - 1;
    return clusterNode[c];
  };

  std::vector<bool> used(n, false);
  // Walks from end e (the end of polyline e/2 lying at the current node) along degree-2 clusters.
  auto walk = [&](int e, bool stopAtStartCluster) {
    Curve curve;
    const int startCluster = uf.find(e);
    int cur = e;
    while (true) {
      const int i = cur / 2;
      used[i] = true;
      const SurfacePolyline piece = (cur % 2 == 0) ? *lines[i] : reversed(*lines[i]);
      curve.segments.insert(curve.segments.end(), piece.begin(), piece.end());
      const int other = (cur % 2 == 0) ? cur + 1 : cur - 1;
      const int c = uf.find(other);
      if (degree(other) != 2 || (stopAtStartCluster && c == startCluster)) {
        if (degree(other) != 2) curve.endNode = nodeFor(other);
        break;
      }
      const auto& ends = clusterEnds[c];
      const int next = ends[0] == other ? ends[1] : ends[0];
      if (used[next / 2]) break; // closed cycle through degree-2 clusters
      cur = next;
    }
    return curve;
  };

  for (int e = 0; e < 2 * n; ++e) {
    if (used[e / 2] || degree(e) == 2) continue;
    const int startNode = nodeFor(e);
    Curve c = walk(e, false);
    c.startNode = startNode;
    net.curves.push_back(std::move(c));
  }
  for (int i = 0; i < n; ++i) {
    if (used[i]) continue;
    Curve c = walk(2 * i, true);
    c.startNode = c.endNode = -1;
    net.curves.push_back(std::move(c));
  }
  for (int ci = 0; ci < static_cast<int>(net.curves.size()); ++ci) {
    const Curve& c = net.curves[ci];
    if (c.startNode >= 0) net.nodes[c.startNode].curves.push_back(ci);
    if (c.endNode >= 0) net.nodes[c.endNode].curves.push_back(ci);
  }
  return net;
}

int CurveNetwork::count(CurveNodeKind kind) const {
  return static_cast<int>(
      std::count_if(nodes.begin(), nodes.end(), [&](const CurveNode& n) { return n.kind == kind; }));
}

SurfacePolyline CurveNetwork::allSegments() const {
  SurfacePolyline out;
  for (const auto& c : curves) out.insert(out.end(), c.segments.begin(), c.segments.end());
  return out;
}

std::vector<SurfacePolyline> CurveNetwork::polylines() const {
  std::vector<SurfacePolyline> out;
  for (const auto& c : curves) out.push_back(c.segments);
  return out;
}

double CurveNetwork::totalLength(const Body& body) const {
  double len = 0.0;
  for (const auto& c : curves)
    for (const auto& s : c.segments) len += (body.position(s.end()) - body.position(s.start())).norm();
  return len;
}

std::vector<Eigen::Vector3d> samplePoints(const Body& body, const CurveNetwork& network, double spacing) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& c : network.curves)
    for (const auto& s : c.segments) {
      const Eigen::Vector3d a = body.position(s.start()), b = body.position(s.end());
      const int k = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
      for (int i = 0; i < k; ++i) pts.push_back(a + (b - a) * (static_cast<double>(i) / k));
      pts.push_back(b);
    }
  return pts;
}

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments3d(const Body& body, const CurveNetwork& network) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  for (const auto& c : network.curves)
    for (const auto& s : c.segments) out.emplace_back(body.position(s.start()), body.position(s.end()));
  return out;
}

CurveDistance curveDistance(const Body& body, const CurveNetwork& from, const CurveNetwork& to, double spacing) {
  CurveDistance d;
  const auto pts = samplePoints(body, from, spacing);
  if (pts.empty()) return d;
  const SegmentGrid grid(segments3d(body, to), 2.0);
  double sum = 0.0;
  for (const auto& p : pts) {
    const double x = grid.distance(p);
    sum += x;
    d.max = std::max(d.max, x);
  }
  d.mean = sum / static_cast<double>(pts.size());
  return d;
}

double hausdorffDistance(const Body& body, const CurveNetwork& a, const CurveNetwork& b, double spacing) {
  return std::max(curveDistance(body, a, b, spacing).max, curveDistance(body, b, a, spacing).max);
}

} // namespace stylevo
