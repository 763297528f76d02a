// Template quality (template_quality.h). Standard local remeshing moves (e.g. Botsch & Kobbelt 2004, "A remeshing
// approach to multiresolution modeling": collapse, flip, tangential relaxation), each done on an element and its
// mirror image at once so that the template stays exactly mirror-symmetric, with the cut loops as constraints.
#include "core/anatomy/template_quality.h"

#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace stylevo::anatomy_detail {

namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

Vec3 mirrorX(const Vec3& p) {
  return Vec3(-p.x(), p.y(), p.z());
}

uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

// Angle at p of the triangle (p, q, r), radians.
double angleAt(const Vec3& p, const Vec3& q, const Vec3& r) {
  const Vec3 u = q - p, v = r - p;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

double minAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
  return std::min({angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b)});
}

double maxAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
  return std::max({angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b)});
}

// Twice the area times the unit normal.
Vec3 areaNormal(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b - a).cross(c - a);
}

double cosBetween(const Vec3& u, const Vec3& v) {
  const double d = u.norm() * v.norm();
  return d > 0 ? u.dot(v) / d : -1.0;
}

// Mutable triangle mesh with vertex -> face incidences, the mirror map and the loop constraints.
class TemplateImprover {
public:
  TemplateImprover(TemplateMesh& m, const ShapeParams& s, const TemplateQualityOptions& o)
      : m_(m), s_(s), o_(o), P_(m.positions), F_(m.faces) {
    const int nv = static_cast<int>(P_.size());
    vAlive_.assign(static_cast<size_t>(nv), 1);
    fAlive_.assign(F_.size(), 1);
    vf_.resize(static_cast<size_t>(nv));
    for (size_t f = 0; f < F_.size(); ++f)
      for (int v : F_[f]) vf_[static_cast<size_t>(v)].push_back(static_cast<int>(f));
    findMirror();
    loopOf_.assign(static_cast<size_t>(nv), -1);
    for (size_t l = 0; l < m.loops.size(); ++l) {
      const auto& loop = m.loops[l];
      for (size_t i = 0; i < loop.size(); ++i) {
        int v = loop[i];
        int& lo = loopOf_[static_cast<size_t>(v)];
        lo = lo == -1 ? static_cast<int>(l) : -2;
        int w = loop[(i + 1) % loop.size()];
        if (!isEdge(v, w)) throw Error("template quality: loop " + std::to_string(l) + " is not an edge loop");
        loopEdges_.insert(edgeKey(v, w));
      }
    }
    loopSize_.resize(m.loops.size());
    for (size_t l = 0; l < m.loops.size(); ++l) loopSize_[l] = static_cast<int>(m.loops[l].size());
  }

  void run() {
    symmetrizeConnectivity();
    for (int r = 0; r < o_.rounds; ++r) {
      collapsePass();
      flipPass();
      for (int i = 0; i < o_.smoothIterations; ++i) smoothPass();
      flipPass();
    }
    if (asymmetricEdges() > 0) throw Error("template quality: the connectivity is not mirror-symmetric");
    finish();
  }

private:
  TemplateMesh& m_;
  const ShapeParams& s_;
  const TemplateQualityOptions& o_;
  std::vector<Vec3>& P_;
  std::vector<std::array<int, 3>>& F_;
  std::vector<char> vAlive_, fAlive_;
  std::vector<std::vector<int>> vf_;
  std::vector<int> mirror_;
  std::vector<int> loopOf_; // -1 none, loop index, -2 on several loops (fixed)
  std::vector<int> loopSize_;
  std::unordered_set<uint64_t> loopEdges_;

  void findMirror() {
    auto q = [](double x) { return static_cast<long long>(std::llround(x * 1e6)); };
    auto key = [&](const Vec3& p) {
      return std::to_string(q(p.x())) + "," + std::to_string(q(p.y())) + "," + std::to_string(q(p.z()));
    };
    std::unordered_map<std::string, int> byPos;
    byPos.reserve(P_.size() * 2);
    for (size_t i = 0; i < P_.size(); ++i) byPos[key(P_[i])] = static_cast<int>(i);
    mirror_.assign(P_.size(), -1);
    for (size_t i = 0; i < P_.size(); ++i) {
      auto it = byPos.find(key(mirrorX(P_[i])));
      if (it == byPos.end()) throw Error("template quality: vertex " + std::to_string(i) + " has no mirror vertex");
      mirror_[i] = it->second;
    }
    for (size_t i = 0; i < P_.size(); ++i) {
      if (mirror_[static_cast<size_t>(mirror_[i])] != static_cast<int>(i))
        throw Error("template quality: the mirror map is not an involution at vertex " + std::to_string(i));
      if (mirror_[i] == static_cast<int>(i)) P_[i].x() = 0.0;
    }
  }

  // Edges whose mirror image is not an edge.
  int asymmetricEdges() const {
    int n = 0;
    for (size_t f = 0; f < F_.size(); ++f) {
      if (!fAlive_[f]) continue;
      for (int e = 0; e < 3; ++e) {
        const int a = F_[f][static_cast<size_t>(e)], b = F_[f][static_cast<size_t>((e + 1) % 3)];
        if (!isEdge(mirror_[static_cast<size_t>(a)], mirror_[static_cast<size_t>(b)])) ++n;
      }
    }
    return n;
  }
  bool mid(int v) const { return mirror_[static_cast<size_t>(v)] == v; }
  int loopOf(int v) const { return loopOf_[static_cast<size_t>(v)]; }
  bool isLoopEdge(int a, int b) const { return loopEdges_.count(edgeKey(a, b)) > 0; }

  bool isEdge(int a, int b) const {
    for (int f : vf_[static_cast<size_t>(a)]) {
      const auto& t = F_[static_cast<size_t>(f)];
      if (t[0] == b || t[1] == b || t[2] == b) return true;
    }
    return false;
  }

  // The two faces of edge (a, b): f1 has a -> b, f2 has b -> a; c, d their third vertices.
  bool edgeFaces(int a, int b, int& f1, int& f2, int& c, int& d) const {
    f1 = f2 = -1;
    int n = 0;
    for (int f : vf_[static_cast<size_t>(a)]) {
      const auto& t = F_[static_cast<size_t>(f)];
      for (int k = 0; k < 3; ++k) {
        if (t[static_cast<size_t>(k)] != a) continue;
        const int next = t[static_cast<size_t>((k + 1) % 3)], prev = t[static_cast<size_t>((k + 2) % 3)];
        if (next == b) {
          f1 = f;
          c = prev;
          ++n;
        } else if (prev == b) {
          f2 = f;
          d = next;
          ++n;
        }
      }
    }
    return n == 2 && f1 >= 0 && f2 >= 0;
  }

  Vec3 loopNormal(int l, bool onMid) const {
    Vec3 n = m_.planes[static_cast<size_t>(l)].head<3>();
    if (onMid) n.x() = 0.0;
    return n.normalized();
  }

  // Onto the implicit surface, keeping the vertex's constraints (its loop plane, x = 0).
  Vec3 project(Vec3 p, int loop, bool onMid, int iterations = 3) const {
    if (loop == -2) return p;
    if (loop < 0) {
      p = projectToSurface(s_, p, iterations);
      if (onMid) p.x() = 0.0;
      return p;
    }
    const Eigen::Vector4d& pl = m_.planes[static_cast<size_t>(loop)];
    const Vec3 n = loopNormal(loop, onMid);
    auto onPlane = [&](Vec3& q) {
      q -= (pl.head<3>().dot(q) + pl[3]) * pl.head<3>();
      if (onMid) q.x() = 0.0;
    };
    onPlane(p);
    for (int it = 0; it < iterations; ++it) {
      const double f = bodyField(s_, p);
      Vec3 g = fieldGradient(s_, p);
      if (onMid) g.x() = 0.0;
      g -= g.dot(n) * n;
      const double g2 = g.squaredNorm();
      if (g2 < 1e-12) break;
      p -= (f / g2) * g;
      onPlane(p);
    }
    return p;
  }

  void setPosition(int v, const Vec3& p) {
    P_[static_cast<size_t>(v)] = p;
    const int w = mirror_[static_cast<size_t>(v)];
    if (w == v)
      P_[static_cast<size_t>(v)].x() = 0.0;
    else
      P_[static_cast<size_t>(w)] = mirrorX(p);
  }

  // ---------------------------------------------------------------------------------------------------------
  // Collapses: merges (removed -> kept) applied together (an edge and its mirror).
  struct Merge {
    int removed, kept;
  };

  // Whether vertex b may be merged into a at a's position (a's constraints include b's), or the two at a point
  // satisfying both (same constraints).
  bool constraintsAllow(int a, int b, bool& samePlace) const {
    const int la = loopOf(a), lb = loopOf(b);
    if (lb == -2) return false;
    if (lb >= 0 && !(la == lb && isLoopEdge(a, b) && loopSize_[static_cast<size_t>(lb)] > 8)) return false;
    if (mid(b) && !mid(a)) return false;
    samePlace = la == lb && mid(a) == mid(b);
    if (samePlace && la >= 0 && mid(a)) return false; // two fixed points
    return true;
  }

  int rankOf(int v) const {
    const int l = loopOf(v);
    return (l == -2 ? 4 : (l >= 0 ? 2 : 0)) + (mid(v) ? 1 : 0);
  }

  bool tryCollapse(int a, int b) {
    if (!vAlive_[static_cast<size_t>(a)] || !vAlive_[static_cast<size_t>(b)]) return false;
    int f1, f2, c, d;
    if (!edgeFaces(a, b, f1, f2, c, d)) return false;
    if (rankOf(a) < rankOf(b)) std::swap(a, b);
    const int ma = mirror_[static_cast<size_t>(a)], mb = mirror_[static_cast<size_t>(b)];
    std::vector<Merge> merges;
    Vec3 pos;
    bool crossing = false;
    if (b == ma) {
      // an edge across the sagittal plane: its midpoint (x = 0) becomes a vertex on it
      const int l = loopOf(a);
      if (l == -2 || (l >= 0 && !isLoopEdge(a, b))) return false;
      if (l >= 0 && std::abs(m_.planes[static_cast<size_t>(l)].x()) > 1e-12) return false;
      Vec3 q = 0.5 * (P_[static_cast<size_t>(a)] + P_[static_cast<size_t>(b)]);
      q.x() = 0.0;
      pos = project(q, l, true);
      merges.push_back({b, a});
      crossing = true;
    } else {
      bool samePlace = false;
      if (!constraintsAllow(a, b, samePlace)) return false;
      if (samePlace)
        pos = project(0.5 * (P_[static_cast<size_t>(a)] + P_[static_cast<size_t>(b)]), loopOf(a), mid(a));
      else
        pos = P_[static_cast<size_t>(a)];
      merges.push_back({b, a});
      if (edgeKey(ma, mb) != edgeKey(a, b)) merges.push_back({mb, ma});
    }
    std::vector<std::pair<int, Vec3>> moved{{a, pos}};
    if (!crossing && ma != a) moved.push_back({ma, mirrorX(pos)});
    if (!validMerge(merges, moved)) return false;
    applyMerge(merges, moved);
    if (crossing) {
      mirror_[static_cast<size_t>(a)] = a;
      P_[static_cast<size_t>(a)].x() = 0.0;
    }
    return true;
  }

  int remap(int v, const std::vector<Merge>& merges) const {
    for (const Merge& g : merges)
      if (g.removed == v) return g.kept;
    return v;
  }

  std::vector<int> affectedFaces(const std::vector<Merge>& merges) const {
    std::vector<int> fs;
    for (const Merge& g : merges) {
      fs.insert(fs.end(), vf_[static_cast<size_t>(g.removed)].begin(), vf_[static_cast<size_t>(g.removed)].end());
      fs.insert(fs.end(), vf_[static_cast<size_t>(g.kept)].begin(), vf_[static_cast<size_t>(g.kept)].end());
    }
    std::sort(fs.begin(), fs.end());
    fs.erase(std::unique(fs.begin(), fs.end()), fs.end());
    return fs;
  }

  bool validMerge(const std::vector<Merge>& merges, const std::vector<std::pair<int, Vec3>>& moved) const {
    auto posOf = [&](int v) -> const Vec3& {
      for (const auto& mv : moved)
        if (mv.first == v) return mv.second;
      return P_[static_cast<size_t>(v)];
    };
    std::vector<int> kept;
    for (const Merge& g : merges) kept.push_back(g.kept);
    std::sort(kept.begin(), kept.end());
    kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
    const std::vector<int> fs = affectedFaces(merges);
    std::vector<std::array<int, 3>> newFaces;
    std::vector<int> newFrom;
    std::unordered_map<int, int> lostFaces; // vertex -> faces it loses
    double oldWorst = kPi, newWorst = kPi, oldMax = 0, newMax = 0;
    for (int f : fs) {
      const auto& t = F_[static_cast<size_t>(f)];
      const std::array<int, 3> n{remap(t[0], merges), remap(t[1], merges), remap(t[2], merges)};
      const Vec3 &p0 = P_[static_cast<size_t>(t[0])], &p1 = P_[static_cast<size_t>(t[1])],
                 &p2 = P_[static_cast<size_t>(t[2])];
      oldWorst = std::min(oldWorst, minAngle(p0, p1, p2));
      oldMax = std::max(oldMax, maxAngle(p0, p1, p2));
      if (n[0] == n[1] || n[1] == n[2] || n[0] == n[2]) {
        for (int v : t) lostFaces[v]++;
        continue;
      }
      newFaces.push_back(n);
      newFrom.push_back(f);
    }
    // valence of the vertices around the deleted faces
    for (const auto& [v, lost] : lostFaces) {
      if (remap(v, merges) != v) continue;
      if (std::find(kept.begin(), kept.end(), v) != kept.end()) continue;
      if (static_cast<int>(vf_[static_cast<size_t>(v)].size()) - lost < 3) return false;
    }
    // each kept vertex: one closed fan of at least 3 faces
    for (int k : kept) {
      std::unordered_map<int, int> next;
      int first = -1, count = 0;
      for (const auto& t : newFaces)
        for (int i = 0; i < 3; ++i)
          if (t[static_cast<size_t>(i)] == k) {
            const int x = t[static_cast<size_t>((i + 1) % 3)], y = t[static_cast<size_t>((i + 2) % 3)];
            if (!next.emplace(x, y).second) return false;
            if (first < 0) first = x;
            ++count;
          }
      if (count < 3) return false;
      int x = first, steps = 0;
      do {
        auto it = next.find(x);
        if (it == next.end()) return false;
        x = it->second;
        ++steps;
      } while (x != first && steps <= count);
      if (steps != count || x != first) return false;
    }
    // geometry: no folds, no long edges, no worse triangles, no face lying in a cut plane
    const double maxLen = 1.6 * o_.edgeLength;
    for (size_t i = 0; i < newFaces.size(); ++i) {
      const auto& n = newFaces[i];
      const auto& t = F_[static_cast<size_t>(newFrom[i])];
      const Vec3 &q0 = posOf(n[0]), &q1 = posOf(n[1]), &q2 = posOf(n[2]);
      const Vec3 nNew = areaNormal(q0, q1, q2);
      const Vec3 nOld =
          areaNormal(P_[static_cast<size_t>(t[0])], P_[static_cast<size_t>(t[1])], P_[static_cast<size_t>(t[2])]);
      if (cosBetween(nNew, nOld) < 0.6) return false;
      for (int e = 0; e < 3; ++e)
        if ((posOf(n[static_cast<size_t>(e)]) - posOf(n[static_cast<size_t>((e + 1) % 3)])).norm() > maxLen)
          return false;
      newWorst = std::min(newWorst, minAngle(q0, q1, q2));
      newMax = std::max(newMax, maxAngle(q0, q1, q2));
      const int l = loopOf(n[0]);
      if (l >= 0 && loopOf(n[1]) == l && loopOf(n[2]) == l) return false;
    }
    if (newWorst < oldWorst && newWorst < 20 * kDeg) return false;
    if (newMax > oldMax && newMax > 130 * kDeg) return false;
    return true;
  }

  void removeIncidence(int v, int f) {
    auto& l = vf_[static_cast<size_t>(v)];
    auto it = std::find(l.begin(), l.end(), f);
    if (it != l.end()) l.erase(it);
  }

  void applyMerge(const std::vector<Merge>& merges, const std::vector<std::pair<int, Vec3>>& moved) {
    const std::vector<int> fs = affectedFaces(merges);
    for (int f : fs) {
      auto& t = F_[static_cast<size_t>(f)];
      const std::array<int, 3> n{remap(t[0], merges), remap(t[1], merges), remap(t[2], merges)};
      if (n == t) continue;
      if (n[0] == n[1] || n[1] == n[2] || n[0] == n[2]) {
        fAlive_[static_cast<size_t>(f)] = 0;
        for (int v : t) removeIncidence(v, f);
        continue;
      }
      for (int i = 0; i < 3; ++i)
        if (n[static_cast<size_t>(i)] != t[static_cast<size_t>(i)]) vf_[static_cast<size_t>(n[i])].push_back(f);
      t = n;
    }
    for (const Merge& g : merges) {
      const int r = g.removed, k = g.kept;
      if (loopOf(r) >= 0) {
        // r's loop edges go to k (the collapsed edge r-k itself disappears)
        std::vector<int> nbs;
        for (int f : vf_[static_cast<size_t>(k)])
          for (int v : F_[static_cast<size_t>(f)])
            if (v != k && loopEdges_.count(edgeKey(r, v))) nbs.push_back(v);
        loopEdges_.erase(edgeKey(r, k));
        for (int v : nbs) {
          loopEdges_.erase(edgeKey(r, v));
          loopEdges_.insert(edgeKey(k, v));
        }
        loopSize_[static_cast<size_t>(loopOf(r))]--;
      }
      vf_[static_cast<size_t>(r)].clear();
      vAlive_[static_cast<size_t>(r)] = 0;
    }
    for (const auto& mv : moved) P_[static_cast<size_t>(mv.first)] = mv.second;
  }

  void collapsePass() {
    const double L = o_.edgeLength;
    struct Cand {
      double len;
      int a, b;
    };
    std::vector<Cand> cands;
    std::unordered_set<uint64_t> seen;
    for (size_t f = 0; f < F_.size(); ++f) {
      if (!fAlive_[f]) continue;
      const auto& t = F_[f];
      const Vec3 &p0 = P_[static_cast<size_t>(t[0])], &p1 = P_[static_cast<size_t>(t[1])],
                 &p2 = P_[static_cast<size_t>(t[2])];
      const bool needle = minAngle(p0, p1, p2) < 12 * kDeg;
      for (int e = 0; e < 3; ++e) {
        const int a = t[static_cast<size_t>(e)], b = t[static_cast<size_t>((e + 1) % 3)];
        const double len = (P_[static_cast<size_t>(a)] - P_[static_cast<size_t>(b)]).norm();
        const bool shortest =
            len <= (P_[static_cast<size_t>(t[static_cast<size_t>((e + 2) % 3)])] - P_[static_cast<size_t>(a)]).norm() &&
            len <= (P_[static_cast<size_t>(t[static_cast<size_t>((e + 2) % 3)])] - P_[static_cast<size_t>(b)]).norm();
        if (len < o_.collapseBelow * L || (needle && shortest && len < 0.7 * L))
          if (seen.insert(edgeKey(a, b)).second) cands.push_back({len, a, b});
      }
    }
    std::sort(cands.begin(), cands.end(), [](const Cand& x, const Cand& y) { return x.len < y.len; });
    for (const Cand& c : cands) {
      if (!vAlive_[static_cast<size_t>(c.a)] || !vAlive_[static_cast<size_t>(c.b)]) continue;
      tryCollapse(c.a, c.b);
    }
  }

  // ---------------------------------------------------------------------------------------------------------
  // Flips.
  bool flipWanted(int a, int b, int c, int d) const {
    const Vec3 &pa = P_[static_cast<size_t>(a)], &pb = P_[static_cast<size_t>(b)], &pc = P_[static_cast<size_t>(c)],
               &pd = P_[static_cast<size_t>(d)];
    return angleAt(pc, pa, pb) + angleAt(pd, pb, pa) > kPi + 1e-6;
  }

  bool flipAllowed(int a, int b, int c, int d) const {
    if (isLoopEdge(a, b) || c == d || isEdge(c, d)) return false;
    if (vf_[static_cast<size_t>(a)].size() <= 3 || vf_[static_cast<size_t>(b)].size() <= 3) return false;
    const int l = loopOf(c);
    if (l >= 0 && loopOf(d) == l && (loopOf(a) == l || loopOf(b) == l)) return false;
    const Vec3 &pa = P_[static_cast<size_t>(a)], &pb = P_[static_cast<size_t>(b)], &pc = P_[static_cast<size_t>(c)],
               &pd = P_[static_cast<size_t>(d)];
    const Vec3 n1 = areaNormal(pa, pb, pc), n2 = areaNormal(pb, pa, pd);
    const Vec3 m1 = areaNormal(pc, pa, pd), m2 = areaNormal(pd, pb, pc);
    const double before = cosBetween(n1, n2), after = cosBetween(m1, m2);
    if (after < std::min(before - 0.05, 0.8)) return false;
    const Vec3 avg = n1.normalized() + n2.normalized();
    if (cosBetween(m1, avg) < 0.5 || cosBetween(m2, avg) < 0.5) return false;
    return true;
  }

  void doFlip(int a, int b, int f1, int f2, int c, int d) {
    F_[static_cast<size_t>(f1)] = {c, a, d};
    F_[static_cast<size_t>(f2)] = {d, b, c};
    removeIncidence(a, f2);
    removeIncidence(b, f1);
    vf_[static_cast<size_t>(c)].push_back(f2);
    vf_[static_cast<size_t>(d)].push_back(f1);
  }

  void undoFlip(int a, int b, int f1, int f2, int c, int d) {
    F_[static_cast<size_t>(f1)] = {a, b, c};
    F_[static_cast<size_t>(f2)] = {b, a, d};
    vf_[static_cast<size_t>(a)].push_back(f2);
    vf_[static_cast<size_t>(b)].push_back(f1);
    removeIncidence(c, f2);
    removeIncidence(d, f1);
  }

  bool tryFlip(int a, int b) {
    int f1, f2, c, d;
    if (!edgeFaces(a, b, f1, f2, c, d)) return false;
    if (!flipWanted(a, b, c, d) || !flipAllowed(a, b, c, d)) return false;
    const int ma = mirror_[static_cast<size_t>(a)], mb = mirror_[static_cast<size_t>(b)];
    doFlip(a, b, f1, f2, c, d);
    if (edgeKey(ma, mb) == edgeKey(a, b)) {
      // a self-mirror edge: its two faces are each other's mirror images, so the flip is symmetric
      const int mc = mirror_[static_cast<size_t>(c)];
      if (mc == d) return true;
      undoFlip(a, b, f1, f2, c, d);
      return false;
    }
    int g1, g2, e1, e2;
    const int mc = mirror_[static_cast<size_t>(c)], md = mirror_[static_cast<size_t>(d)];
    if (edgeFaces(ma, mb, g1, g2, e1, e2) && g1 != f1 && g1 != f2 && g2 != f1 && g2 != f2 &&
        ((e1 == md && e2 == mc) || (e1 == mc && e2 == md)) && flipAllowed(ma, mb, e1, e2)) {
      doFlip(ma, mb, g1, g2, e1, e2);
      return true;
    }
    undoFlip(a, b, f1, f2, c, d);
    return false;
  }

  void flipPass() {
    for (int sweep = 0; sweep < 8; ++sweep) {
      int flips = 0;
      for (size_t f = 0; f < F_.size(); ++f) {
        if (!fAlive_[f]) continue;
        for (int e = 0; e < 3; ++e) {
          const auto& t = F_[f];
          const int a = t[static_cast<size_t>(e)], b = t[static_cast<size_t>((e + 1) % 3)];
          if (a > b) continue;
          const uint64_t k = edgeKey(a, b);
          const uint64_t mk = edgeKey(mirror_[static_cast<size_t>(a)], mirror_[static_cast<size_t>(b)]);
          if (mk < k) continue; // the mirror edge is the canonical one
          if (tryFlip(a, b)) ++flips;
        }
      }
      if (flips == 0) break;
    }
  }

  // The input's quads split along different diagonals on the two sides (ties of mirrored lengths): flip the
  // less Delaunay one of each pair so that the connectivity is mirror-symmetric too.
  void symmetrizeConnectivity() {
    for (size_t f = 0; f < F_.size(); ++f) {
      if (!fAlive_[f]) continue;
      for (int e = 0; e < 3; ++e) {
        const int a = F_[f][static_cast<size_t>(e)], b = F_[f][static_cast<size_t>((e + 1) % 3)];
        const int ma = mirror_[static_cast<size_t>(a)], mb = mirror_[static_cast<size_t>(b)];
        if (isEdge(ma, mb)) continue;
        int f1, f2, c, d, g1, g2, x, y;
        if (!edgeFaces(a, b, f1, f2, c, d) || isLoopEdge(a, b)) continue;
        const int mc = mirror_[static_cast<size_t>(c)], md = mirror_[static_cast<size_t>(d)];
        if (!edgeFaces(mc, md, g1, g2, x, y) || isLoopEdge(mc, md)) continue;
        if (!((x == ma && y == mb) || (x == mb && y == ma))) continue;
        auto sum = [&](int p, int q, int r, int t) {
          return angleAt(P_[static_cast<size_t>(r)], P_[static_cast<size_t>(p)], P_[static_cast<size_t>(q)]) +
                 angleAt(P_[static_cast<size_t>(t)], P_[static_cast<size_t>(q)], P_[static_cast<size_t>(p)]);
        };
        const double here = sum(a, b, c, d), there = sum(mc, md, x, y);
        if (here > there || (here == there && edgeKey(a, b) < edgeKey(mc, md)))
          doFlip(a, b, f1, f2, c, d);
        else
          doFlip(mc, md, g1, g2, x, y);
      }
    }
  }

  // ---------------------------------------------------------------------------------------------------------
  // Tangential smoothing: each vertex towards the area-weighted centroid of its faces (loop vertices towards the
  // middle of their loop neighbours, along the plane's section of the surface), projected back onto the surface.
  void smoothPass() {
    const size_t nv = P_.size();
    std::vector<Vec3> Q = P_;
    std::vector<char> movedV(nv, 0);
    // only around faces short of the goal (the relaxed surface nets are fine elsewhere): their vertices and the
    // vertices' neighbours
    std::vector<char> bad(nv, 0), active(nv, 0);
    for (size_t f = 0; f < F_.size(); ++f) {
      if (!fAlive_[f]) continue;
      const auto& t = F_[f];
      const Vec3 &p0 = P_[static_cast<size_t>(t[0])], &p1 = P_[static_cast<size_t>(t[1])],
                 &p2 = P_[static_cast<size_t>(t[2])];
      if (minAngle(p0, p1, p2) < o_.smoothBelowDeg * kDeg || maxAngle(p0, p1, p2) > o_.smoothAboveDeg * kDeg)
        for (int v : t) {
          bad[static_cast<size_t>(v)] = 1;
          bad[static_cast<size_t>(mirror_[static_cast<size_t>(v)])] = 1;
        }
    }
    for (size_t f = 0; f < F_.size(); ++f) {
      if (!fAlive_[f]) continue;
      const auto& t = F_[f];
      if (bad[static_cast<size_t>(t[0])] || bad[static_cast<size_t>(t[1])] || bad[static_cast<size_t>(t[2])])
        for (int v : t) active[static_cast<size_t>(std::min(v, mirror_[static_cast<size_t>(v)]))] = 1;
    }
    for (size_t vi = 0; vi < nv; ++vi) {
      const int v = static_cast<int>(vi);
      if (!vAlive_[vi] || !active[vi] || mirror_[vi] < v) continue; // the mirror vertex is the canonical one
      const int l = loopOf(v);
      const bool onMid = mid(v);
      if (l == -2 || (l >= 0 && onMid)) continue;
      Vec3 c = Vec3::Zero(), nrm = Vec3::Zero();
      double wsum = 0;
      std::vector<int> loopNb;
      for (int f : vf_[vi]) {
        const auto& t = F_[static_cast<size_t>(f)];
        const Vec3 &p0 = P_[static_cast<size_t>(t[0])], &p1 = P_[static_cast<size_t>(t[1])],
                   &p2 = P_[static_cast<size_t>(t[2])];
        const Vec3 an = areaNormal(p0, p1, p2);
        const double a = an.norm();
        c += a * (p0 + p1 + p2) / 3.0;
        wsum += a;
        nrm += an;
        if (l >= 0)
          for (int w : t)
            if (w != v && isLoopEdge(v, w) && std::find(loopNb.begin(), loopNb.end(), w) == loopNb.end())
              loopNb.push_back(w);
      }
      if (wsum <= 0 || nrm.squaredNorm() <= 0) continue;
      nrm.normalize();
      const Vec3 p = P_[vi];
      Vec3 d = c / wsum - p;
      if (l >= 0) {
        if (loopNb.size() != 2) continue;
        const Vec3 target = 0.5 * (P_[static_cast<size_t>(loopNb[0])] + P_[static_cast<size_t>(loopNb[1])]);
        Vec3 t = m_.planes[static_cast<size_t>(l)].head<3>().cross(nrm);
        if (t.squaredNorm() < 1e-12) continue;
        t.normalize();
        d = (0.5 * (target - p) + 0.5 * d).dot(t) * t;
      } else {
        d -= d.dot(nrm) * nrm;
        if (onMid) d.x() = 0.0;
      }
      Q[vi] = project(p + 0.8 * d, l, onMid, 2);
      movedV[vi] = 1;
    }
    // undo moves that fold a face
    for (int attempt = 0; attempt < 3; ++attempt) {
      bool any = false;
      for (size_t f = 0; f < F_.size(); ++f) {
        if (!fAlive_[f]) continue;
        const auto& t = F_[f];
        auto q = [&](int v) {
          const int w = mirror_[static_cast<size_t>(v)];
          return w < v ? mirrorX(Q[static_cast<size_t>(w)]) : Q[static_cast<size_t>(v)];
        };
        const Vec3 nNew = areaNormal(q(t[0]), q(t[1]), q(t[2]));
        const Vec3 nOld =
            areaNormal(P_[static_cast<size_t>(t[0])], P_[static_cast<size_t>(t[1])], P_[static_cast<size_t>(t[2])]);
        if (cosBetween(nNew, nOld) > 0.5) continue;
        for (int v : t) {
          const int w = std::min(v, mirror_[static_cast<size_t>(v)]);
          if (movedV[static_cast<size_t>(w)]) {
            Q[static_cast<size_t>(w)] = P_[static_cast<size_t>(w)];
            movedV[static_cast<size_t>(w)] = 0;
            any = true;
          }
        }
      }
      if (!any) break;
    }
    for (size_t vi = 0; vi < nv; ++vi)
      if (movedV[vi]) setPosition(static_cast<int>(vi), Q[vi]);
  }

  // ---------------------------------------------------------------------------------------------------------
  void finish() {
    // exact mirror positions
    for (size_t v = 0; v < P_.size(); ++v) {
      if (!vAlive_[v]) continue;
      const int w = mirror_[v];
      if (w == static_cast<int>(v))
        P_[v].x() = 0.0;
      else if (w < static_cast<int>(v))
        P_[v] = mirrorX(P_[static_cast<size_t>(w)]);
    }
    for (size_t v = 0; v < P_.size(); ++v) {
      const int l = loopOf_[v];
      if (!vAlive_[v] || l < 0) continue;
      const Eigen::Vector4d& pl = m_.planes[static_cast<size_t>(l)];
      if (std::abs(pl.head<3>().dot(P_[v]) + pl[3]) > 1e-6)
        throw Error("template quality: a vertex of loop " + std::to_string(l) + " left its plane (internal error)");
    }
    std::vector<int> newId(P_.size(), -1);
    std::vector<Vec3> P;
    for (size_t v = 0; v < P_.size(); ++v)
      if (vAlive_[v]) {
        newId[v] = static_cast<int>(P.size());
        P.push_back(P_[v]);
      }
    std::vector<std::array<int, 3>> F;
    for (size_t f = 0; f < F_.size(); ++f)
      if (fAlive_[f]) {
        const auto& t = F_[f];
        F.push_back(
            {newId[static_cast<size_t>(t[0])], newId[static_cast<size_t>(t[1])], newId[static_cast<size_t>(t[2])]});
      }
    for (size_t l = 0; l < m_.loops.size(); ++l) {
      std::vector<int> loop;
      for (int v : m_.loops[l])
        if (vAlive_[static_cast<size_t>(v)]) loop.push_back(v);
      for (size_t i = 0; i < loop.size(); ++i)
        if (!isLoopEdge(loop[i], loop[(i + 1) % loop.size()]) || !isEdge(loop[i], loop[(i + 1) % loop.size()]))
          throw Error("template quality: loop " + std::to_string(l) + " lost an edge (internal error)");
      for (int& v : loop) v = newId[static_cast<size_t>(v)];
      m_.loops[l] = std::move(loop);
    }
    P_ = std::move(P);
    F_ = std::move(F);
  }
};

} // namespace

MeshQuality measureMeshQuality(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F) {
  MeshQuality q;
  q.vertices = static_cast<int>(P.rows());
  q.faces = static_cast<int>(F.rows());
  q.minAngle = 180;
  q.maxAngle = 0;
  q.minEdge = 1e9;
  int below10 = 0, below20 = 0;
  std::unordered_map<uint64_t, double> cot;
  cot.reserve(static_cast<size_t>(F.rows()) * 2);
  double edgeSum = 0;
  int edgeCount = 0;
  for (int f = 0; f < F.rows(); ++f) {
    double lo = kPi;
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3), c = F(f, (k + 2) % 3);
      const Vec3 pa = P.row(a).transpose(), pb = P.row(b).transpose(), pc = P.row(c).transpose();
      const double ang = angleAt(pc, pa, pb); // opposite edge (a, b)
      lo = std::min(lo, ang);
      q.maxAngle = std::max(q.maxAngle, ang / kDeg);
      cot[edgeKey(a, b)] += std::cos(ang) / std::max(std::sin(ang), 1e-300);
      if (a < b) {
        const double len = (pa - pb).norm();
        q.minEdge = std::min(q.minEdge, len);
        q.maxEdge = std::max(q.maxEdge, len);
        edgeSum += len;
        ++edgeCount;
      }
    }
    q.minAngle = std::min(q.minAngle, lo / kDeg);
    below10 += lo < 10 * kDeg;
    below20 += lo < 20 * kDeg;
  }
  q.shareBelow10 = F.rows() ? static_cast<double>(below10) / F.rows() : 0;
  q.shareBelow20 = F.rows() ? static_cast<double>(below20) / F.rows() : 0;
  q.meanEdge = edgeCount ? edgeSum / edgeCount : 0;
  q.minCotanSum = 1e300;
  for (const auto& entry : cot) {
    const double s = entry.second;
    q.minCotanSum = std::min(q.minCotanSum, s);
    if (s < 0) ++q.negativeCotanEdges;
  }
  return q;
}

void improveTemplateQuality(TemplateMesh& m, const ShapeParams& shape, const TemplateQualityOptions& options) {
  if (m.planes.size() != m.loops.size()) throw Error("template quality: one plane per loop is needed");
  TemplateImprover(m, shape, options).run();
}

} // namespace stylevo::anatomy_detail
