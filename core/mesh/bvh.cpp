#include "core/mesh/bvh.h"

#include "core/util/error.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace stylevo {
namespace {

constexpr int kLeafSize = 4;
constexpr int kBins = 16;

// The traversals' stack of (node, key): on the call's stack up to kInline entries (the depth-first walk holds at most
// the tree's depth + 1), on the heap beyond. A std::vector reserved on every query cost a malloc and a free per query:
// BM_Regularise set_in_sleeves 37.8 -> 34.0 ms (same run), most of it the branch fits' tangent-plane queries.
class TraversalStack {
public:
  bool empty() const { return size_ == 0; }
  std::pair<int, double> back() const { return size_ <= kInline ? inline_[size_ - 1] : heap_[size_ - 1 - kInline]; }
  void pop_back() {
    if (size_ > kInline) heap_.pop_back();
    --size_;
  }
  void emplace_back(int node, double key) {
    if (size_ < kInline)
      inline_[size_] = {node, key};
    else
      heap_.emplace_back(node, key);
    ++size_;
  }

private:
  static constexpr size_t kInline = 64;
  std::array<std::pair<int, double>, kInline> inline_;
  std::vector<std::pair<int, double>> heap_;
  size_t size_ = 0;
};

struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void grow(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void grow(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool empty() const { return lo(0) > hi(0); }
  double halfArea() const {
    if (empty()) return 0.0;
    const Eigen::Vector3d d = hi - lo;
    return d(0) * d(1) + d(1) * d(2) + d(2) * d(0);
  }
};

// Squared distance from q to the box [lo, hi] (0 inside).
double boxDistance2(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& q) {
  const Eigen::Vector3d d = (lo - q).cwiseMax(q - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5): barycentrics in [0,1]
// summing to one, by Voronoi region of the triangle's features.
Eigen::Vector3d closestBarycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0}; // vertex a
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0}; // vertex b
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) { // edge ab
    const double v = d1 / (d1 - d3);
    return {1.0 - v, v, 0.0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0}; // vertex c
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) { // edge ac
    const double w = d2 / (d2 - d6);
    return {1.0 - w, 0.0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) { // edge bc
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0.0, 1.0 - w, w};
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return {1.0, 0.0, 0.0}; // degenerate triangle: every region test failed numerically
  const double v = vb / sum, w = vc / sum;
  return {1.0 - v - w, v, w};
}

// Clamp to a convex combination (non-negative, sum one).
Eigen::Vector3d clampBarycentric(Eigen::Vector3d b) {
  b = b.cwiseMax(0.0);
  const double s = b.sum();
  if (!(s > 0.0)) return Eigen::Vector3d(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
  return b / s;
}

} // namespace

FaceBvh::FaceBvh(const Body& body) : body_(body) {
  const int nf = body.numFaces();
  if (nf == 0) throw Error(body.name() + ": cannot build a BVH over a mesh with no faces");
  std::vector<Aabb> boxes(nf);
  std::vector<Eigen::Vector3d> centroids(nf);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) boxes[f].grow(body.corner(f, k));
    centroids[f] = 0.5 * (boxes[f].lo + boxes[f].hi);
  }
  faceOrder_.resize(nf);
  for (int f = 0; f < nf; ++f) faceOrder_[f] = f;
  nodes_.reserve(2 * static_cast<size_t>(nf / kLeafSize + 1));

  // Top-down build with an explicit work list; each item is a node whose range is set and must be split or kept.
  nodes_.push_back(Node{});
  nodes_[0].begin = 0;
  nodes_[0].end = nf;
  std::vector<int> work = {0};
  while (!work.empty()) {
    const int ni = work.back();
    work.pop_back();
    const int begin = nodes_[ni].begin, end = nodes_[ni].end;
    Aabb box, cbox;
    for (int i = begin; i < end; ++i) {
      box.grow(boxes[faceOrder_[i]]);
      cbox.grow(centroids[faceOrder_[i]]);
    }
    nodes_[ni].lo = box.lo;
    nodes_[ni].hi = box.hi;
    const int count = end - begin;
    if (count <= kLeafSize) continue;

    // Binned SAH along the centroid box's longest axis; median split when the centroids coincide on it.
    const Eigen::Vector3d extent = cbox.hi - cbox.lo;
    int axis = 0;
    if (extent(1) > extent(axis)) axis = 1;
    if (extent(2) > extent(axis)) axis = 2;
    int mid = begin + count / 2;
    if (extent(axis) > 0.0) {
      std::array<Aabb, kBins> binBox;
      std::array<int, kBins> binCount{};
      const double scale = kBins / extent(axis);
      auto binOf = [&](int f) {
        return std::min(kBins - 1, static_cast<int>((centroids[f](axis) - cbox.lo(axis)) * scale));
      };
      for (int i = begin; i < end; ++i) {
        const int b = binOf(faceOrder_[i]);
        ++binCount[b];
        binBox[b].grow(boxes[faceOrder_[i]]);
      }
      // Sweep: cost of splitting after bin s = A(left) N(left) + A(right) N(right).
      std::array<double, kBins> rightCost{};
      Aabb acc;
      int n = 0;
      for (int s = kBins - 1; s > 0; --s) {
        acc.grow(binBox[s]);
        n += binCount[s];
        rightCost[s - 1] = acc.halfArea() * n;
      }
      acc = Aabb();
      n = 0;
      double bestCost = std::numeric_limits<double>::infinity();
      int bestSplit = -1;
      for (int s = 0; s < kBins - 1; ++s) {
        acc.grow(binBox[s]);
        n += binCount[s];
        if (n == 0 || n == count) continue;
        const double cost = acc.halfArea() * n + rightCost[s];
        if (cost < bestCost) {
          bestCost = cost;
          bestSplit = s;
        }
      }
      if (bestSplit >= 0) {
        auto it = std::partition(faceOrder_.begin() + begin, faceOrder_.begin() + end,
                                 [&](int f) { return binOf(f) <= bestSplit; });
        mid = static_cast<int>(it - faceOrder_.begin());
      }
    }
    if (mid <= begin || mid >= end) {
      mid = begin + count / 2;
      std::nth_element(faceOrder_.begin() + begin, faceOrder_.begin() + mid, faceOrder_.begin() + end,
                       [&](int a, int b) { return centroids[a](axis) < centroids[b](axis); });
    }
    const int left = static_cast<int>(nodes_.size());
    nodes_.push_back(Node{});
    nodes_.push_back(Node{});
    nodes_[left].begin = begin;
    nodes_[left].end = mid;
    nodes_[left + 1].begin = mid;
    nodes_[left + 1].end = end;
    nodes_[ni].left = left;
    nodes_[ni].right = left + 1;
    work.push_back(left + 1);
    work.push_back(left);
  }
}

ClosestPoint FaceBvh::closestPoint(const Eigen::Vector3d& q, double maxDistance) const {
  ClosestPoint best;
  if (!q.allFinite()) throw Error(body_.name() + ": closest-point query at a non-finite position");
  double best2 = std::isfinite(maxDistance) ? maxDistance * maxDistance : std::numeric_limits<double>::infinity();
  bool found = false;
  // Stack of (node, squared distance to its box); the nearer child is pushed last so it is visited first.
  TraversalStack stack;
  stack.emplace_back(0, boxDistance2(nodes_[0].lo, nodes_[0].hi, q));
  while (!stack.empty()) {
    const auto [ni, d2] = stack.back();
    stack.pop_back();
    if (d2 > best2) continue;
    const Node& node = nodes_[ni];
    if (node.left < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const int f = faceOrder_[i];
        const Eigen::Vector3d a = body_.corner(f, 0), b = body_.corner(f, 1), c = body_.corner(f, 2);
        const Eigen::Vector3d bary = closestBarycentric(q, a, b, c);
        const Eigen::Vector3d p = bary(0) * a + bary(1) * b + bary(2) * c;
        const double dist2 = (p - q).squaredNorm();
        if (dist2 < best2 || (!found && dist2 <= best2)) {
          best2 = dist2;
          found = true;
          best.point = SurfacePoint(f, clampBarycentric(bary));
          best.position = p;
        }
      }
      continue;
    }
    const double dl = boxDistance2(nodes_[node.left].lo, nodes_[node.left].hi, q);
    const double dr = boxDistance2(nodes_[node.right].lo, nodes_[node.right].hi, q);
    if (dl <= dr) {
      if (dr <= best2) stack.emplace_back(node.right, dr);
      if (dl <= best2) stack.emplace_back(node.left, dl);
    } else {
      if (dl <= best2) stack.emplace_back(node.left, dl);
      if (dr <= best2) stack.emplace_back(node.right, dr);
    }
  }
  if (found) best.distance = std::sqrt(best2);
  return best;
}

std::optional<RayHit> FaceBvh::intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double tMax) const {
  if (!origin.allFinite() || !dir.allFinite())
    throw Error(body_.name() + ": ray query with a non-finite origin or direction");
  if (dir.squaredNorm() == 0.0) return std::nullopt;
  const Eigen::Vector3d inv(1.0 / dir(0), 1.0 / dir(1), 1.0 / dir(2));
  // Slab test; returns the entry parameter or +inf on a miss.
  auto boxEntry = [&](const Node& n, double tBest) {
    double t0 = 0.0, t1 = tBest;
    for (int k = 0; k < 3; ++k) {
      double a = (n.lo(k) - origin(k)) * inv(k);
      double b = (n.hi(k) - origin(k)) * inv(k);
      if (std::isnan(a) || std::isnan(b)) { // direction component 0 and origin on the slab plane
        if (origin(k) < n.lo(k) || origin(k) > n.hi(k)) return std::numeric_limits<double>::infinity();
        continue;
      }
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      if (t0 > t1) return std::numeric_limits<double>::infinity();
    }
    return t0;
  };

  double tBest = tMax;
  std::optional<RayHit> hit;
  TraversalStack stack;
  const double t0 = boxEntry(nodes_[0], tBest);
  if (std::isinf(t0)) return std::nullopt;
  stack.emplace_back(0, t0);
  while (!stack.empty()) {
    const auto [ni, tEnter] = stack.back();
    stack.pop_back();
    if (tEnter > tBest) continue;
    const Node& node = nodes_[ni];
    if (node.left < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const int f = faceOrder_[i];
        // Möller–Trumbore.
        const Eigen::Vector3d a = body_.corner(f, 0), b = body_.corner(f, 1), c = body_.corner(f, 2);
        const Eigen::Vector3d e1 = b - a, e2 = c - a;
        const Eigen::Vector3d pv = dir.cross(e2);
        const double det = e1.dot(pv);
        const double scale = e1.norm() * e2.norm() * dir.norm();
        if (std::abs(det) <= 1e-14 * scale) continue; // parallel to the face (or degenerate face)
        const double invDet = 1.0 / det;
        const Eigen::Vector3d tv = origin - a;
        const double u = tv.dot(pv) * invDet;
        if (u < 0.0 || u > 1.0) continue;
        const Eigen::Vector3d qv = tv.cross(e1);
        const double v = dir.dot(qv) * invDet;
        if (v < 0.0 || u + v > 1.0) continue;
        const double t = e2.dot(qv) * invDet;
        if (t <= 0.0 || t > tBest) continue;
        tBest = t;
        RayHit h;
        h.point = SurfacePoint(f, clampBarycentric(Eigen::Vector3d(1.0 - u - v, u, v)));
        h.position = body_.position(h.point);
        h.t = t;
        hit = h;
      }
      continue;
    }
    const double tl = boxEntry(nodes_[node.left], tBest);
    const double tr = boxEntry(nodes_[node.right], tBest);
    if (tl <= tr) {
      if (!std::isinf(tr)) stack.emplace_back(node.right, tr);
      if (!std::isinf(tl)) stack.emplace_back(node.left, tl);
    } else {
      if (!std::isinf(tl)) stack.emplace_back(node.left, tl);
      if (!std::isinf(tr)) stack.emplace_back(node.right, tr);
    }
  }
  return hit;
}

} // namespace stylevo
