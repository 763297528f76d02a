// Paths between surface points as face-coupled segments.
// - Straight walk: in each face head for the target's position projected into the face's plane, crossing edges (and
//   vertices) until the face holding the target is reached.
// - Shortest path: A* on the vertex graph (Euclidean heuristic) from a's corners to b's corners gives a corridor of
//   faces around the edge path; the corridor is unfolded into the plane and the funnel algorithm (Lee & Preparata;
//   Mononen's "simple stupid funnel") pulls the path taut inside it. Where the taut path wraps around an interior
//   vertex whose angle on the far side is below pi, the corridor is re-routed around that side and the funnel run
//   again (each re-route shortens the path), so the result is a locally shortest polyline on the surface, through
//   vertices only where a geodesic may pass (saddles, boundary corners).
#include "core/mesh/surface_path.h"

#include "core/util/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>

namespace stylevo {
namespace {

constexpr double kZero = 1e-12;

Eigen::Vector3d clampBary(Eigen::Vector3d b) {
  for (int k = 0; k < 3; ++k)
    if (b(k) < kZero) b(k) = 0.0;
  const double s = b.sum();
  return s > 0 ? Eigen::Vector3d(b / s) : Eigen::Vector3d(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
}

int cornerOf(const Body& body, int f, int v) {
  for (int k = 0; k < 3; ++k)
    if (body.faces()(f, k) == v) return k;
  return -1;
}

// p expressed in face g (same point), when p lies on a vertex or edge g shares with p's face.
std::optional<Eigen::Vector3d> inFace(const Body& body, const SurfacePoint& p, int g) {
  if (p.face == g) return p.bary;
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (p.bary(k) <= kZero) continue;
    const int c = cornerOf(body, g, body.faces()(p.face, k));
    if (c < 0) return std::nullopt;
    b(c) = p.bary(k);
  }
  return clampBary(b);
}

// Barycentric direction (sums to 0) of the 3D vector d projected into face f's plane.
Eigen::Vector3d baryDirection(const Body& body, int f, const Eigen::Vector3d& d) {
  const Eigen::Vector3d c0 = body.corner(f, 0);
  const Eigen::Vector3d e1 = body.corner(f, 1) - c0, e2 = body.corner(f, 2) - c0;
  Eigen::Matrix2d g;
  g << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
  const Eigen::Vector2d rhs(e1.dot(d), e2.dot(d));
  const Eigen::Vector2d x = g.ldlt().solve(rhs);
  return Eigen::Vector3d(-x(0) - x(1), x(0), x(1));
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a(0) * b(1) - a(1) * b(0);
}

// Angle of face f at its corner k.
double cornerAngle(const Body& body, int f, int k) {
  const Eigen::Vector3d p = body.corner(f, k);
  const Eigen::Vector3d a = body.corner(f, (k + 1) % 3) - p, b = body.corner(f, (k + 2) % 3) - p;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double totalAngle(const Body& body, int v) {
  double sum = 0.0;
  for (auto fh : body.mesh().vf_range(TriMesh::VertexHandle(v)))
    sum += cornerAngle(body, fh.idx(), cornerOf(body, fh.idx(), v));
  return sum;
}

// Next face around vertex v from face f: dir +1 crosses f's edge leaving v, -1 the edge entering v; -1 on a boundary.
int rotate(const Body& body, int f, int v, int dir) {
  const int k = cornerOf(body, f, v);
  return body.faceAdjacency()(f, dir > 0 ? k : (k + 2) % 3);
}

// Faces strictly after f around v up to the first one satisfying pred (inclusive), going the shorter way; empty
// optional when neither way reaches one.
template <class Pred>
std::optional<std::vector<int>> rotateUntil(const Body& body, int f, int v, Pred pred, int forbidDir = 0) {
  const int degree = static_cast<int>(body.mesh().valence(TriMesh::VertexHandle(v))) + 1;
  std::optional<std::vector<int>> best;
  for (int dir : {+1, -1}) {
    if (dir == forbidDir) continue;
    std::vector<int> faces;
    int g = f;
    for (int step = 0; step < degree; ++step) {
      g = rotate(body, g, v, dir);
      if (g < 0 || g == f) break;
      faces.push_back(g);
      if (pred(g)) {
        if (!best || faces.size() < best->size()) best = faces;
        break;
      }
    }
  }
  return best;
}

struct Portal {
  Eigen::Vector2d left, right;
  int leftVertex = -1, rightVertex = -1;
};

struct Apex {
  Eigen::Vector2d p;
  int portal = 0;  // index in the portal list (0 = start, n + 1 = end)
  int vertex = -1; // mesh vertex, -1 for the end points
};

// Funnel algorithm over portals[0] = (A, A), ..., portals.back() = (B, B) in a counter-clockwise plane frame.
std::vector<Apex> funnel(const std::vector<Portal>& portals, double eps) {
  std::vector<Apex> path;
  auto same = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).squaredNorm() <= eps * eps; };
  Eigen::Vector2d apex = portals[0].left, left = portals[0].left, right = portals[0].right;
  int apexIndex = 0, leftIndex = 0, rightIndex = 0;
  int apexVertex = -1, leftVertex = -1, rightVertex = -1;
  path.push_back({apex, 0, -1});
  const int n = static_cast<int>(portals.size());
  for (int i = 1; i < n; ++i) {
    const Portal& pt = portals[i];
    // Right side: r must be left of (or on) apex->right to tighten, and must not cross apex->left.
    if (cross2(right - apex, pt.right - apex) >= 0.0) {
      if (same(apex, right) || cross2(left - apex, pt.right - apex) < 0.0) {
        right = pt.right;
        rightIndex = i;
        rightVertex = pt.rightVertex;
      } else {
        apex = left;
        apexIndex = leftIndex;
        apexVertex = leftVertex;
        path.push_back({apex, apexIndex, apexVertex});
        left = right = apex;
        leftIndex = rightIndex = apexIndex;
        leftVertex = rightVertex = apexVertex;
        i = apexIndex;
        continue;
      }
    }
    if (cross2(left - apex, pt.left - apex) <= 0.0) {
      if (same(apex, left) || cross2(right - apex, pt.left - apex) > 0.0) {
        left = pt.left;
        leftIndex = i;
        leftVertex = pt.leftVertex;
      } else {
        apex = right;
        apexIndex = rightIndex;
        apexVertex = rightVertex;
        path.push_back({apex, apexIndex, apexVertex});
        left = right = apex;
        leftIndex = rightIndex = apexIndex;
        leftVertex = rightVertex = apexVertex;
        i = apexIndex;
        continue;
      }
    }
  }
  path.push_back({portals.back().left, n - 1, -1});
  // Drop repeated apexes (the funnel can emit the same vertex twice when a portal starts at the apex).
  std::vector<Apex> out;
  for (const Apex& a : path)
    if (out.empty() || !same(out.back().p, a.p)) out.push_back(a);
  if (out.size() == 1) out.push_back(path.back());
  return out;
}

class StripSolver {
public:
  StripSolver(const Body& body, const SurfacePoint& a, const SurfacePoint& b) : body_(body), a_(a), b_(b) {}

  // Shortens the corridor `strip` (face sequence from a.face to b.face, consecutive faces sharing an edge).
  SurfacePolyline solve(std::vector<int> strip) {
    const double h = body_.meanEdgeLength();
    std::vector<bool> noReroute(body_.numVertices(), false);
    const int maxIterations = 20 * static_cast<int>(strip.size()) + 200;
    bool laidOut = false; // portals_ and path_ are those of the current strip
    for (int iter = 0; iter < maxIterations; ++iter) {
      removeBacktracks(strip);
      unfold(strip);
      path_ = funnel(portals_, 1e-12 * h);
      laidOut = true;
      // The vertex where the path wraps with the smallest angle on its far side, if below pi.
      int worst = -1;
      double worstAngle = M_PI - 1e-9;
      for (size_t k = 1; k + 1 < path_.size(); ++k) {
        const int v = path_[k].vertex;
        if (v < 0 || body_.boundaryVertices()[v] || noReroute[v]) continue;
        const Eigen::Vector2d in = path_[k - 1].p - path_[k].p, out = path_[k + 1].p - path_[k].p;
        const double gamma = std::atan2(std::abs(cross2(in, out)), in.dot(out)); // plane angle, [0, pi]
        const double farSide = totalAngle(body_, v) - (2.0 * M_PI - gamma);
        if (farSide < worstAngle) {
          worstAngle = farSide;
          worst = static_cast<int>(k);
        }
      }
      if (worst < 0) break;
      if (!reroute(strip, path_[worst])) noReroute[path_[worst].vertex] = true;
      laidOut = false;
    }
    if (!laidOut) { // the last iteration re-routed: lay the final strip out (segments() reads portals_ and path_)
      removeBacktracks(strip);
      unfold(strip);
      path_ = funnel(portals_, 1e-12 * h);
    }
    return segments(strip);
  }

private:
  static void removeBacktracks(std::vector<int>& strip) {
    bool changed = true;
    while (changed) {
      changed = false;
      for (size_t i = 0; i + 2 < strip.size(); ++i) {
        if (strip[i] == strip[i + 2]) {
          strip.erase(strip.begin() + static_cast<long>(i) + 1, strip.begin() + static_cast<long>(i) + 3);
          changed = true;
          break;
        }
      }
    }
  }

  // Lays the strip out in the plane: corners2d_[i] holds face strip[i]'s corners; portals_ the shared edges.
  void unfold(const std::vector<int>& strip) {
    const int n = static_cast<int>(strip.size());
    corners2d_.assign(n, {});
    {
      const int f = strip[0];
      const Eigen::Vector3d p0 = body_.corner(f, 0), p1 = body_.corner(f, 1), p2 = body_.corner(f, 2);
      const Eigen::Vector3d e = p1 - p0;
      const double l = e.norm();
      const Eigen::Vector3d ex = e / l;
      const Eigen::Vector3d q = p2 - p0;
      const double qx = q.dot(ex);
      corners2d_[0][0] = Eigen::Vector2d(0, 0);
      corners2d_[0][1] = Eigen::Vector2d(l, 0);
      corners2d_[0][2] = Eigen::Vector2d(qx, (q - qx * ex).norm());
    }
    portals_.clear();
    Portal start;
    start.left = start.right = bary2d(0, *inFace(body_, a_, strip[0]));
    portals_.push_back(start);
    for (int i = 0; i + 1 < n; ++i) {
      const int f = strip[i], g = strip[i + 1];
      // Shared edge: corners of f that are corners of g.
      int fk[2], m = 0, third = -1;
      for (int k = 0; k < 3; ++k) {
        if (cornerOf(body_, g, body_.faces()(f, k)) >= 0 && m < 2)
          fk[m++] = k;
        else
          third = k;
      }
      const Eigen::Vector2d u = corners2d_[i][fk[0]], w = corners2d_[i][fk[1]], t = corners2d_[i][third];
      const int uv = body_.faces()(f, fk[0]), wv = body_.faces()(f, fk[1]);
      // Place g's corners: two shared, the third across the edge from t.
      for (int k = 0; k < 3; ++k) {
        const int vid = body_.faces()(g, k);
        if (vid == uv) {
          corners2d_[i + 1][k] = u;
        } else if (vid == wv) {
          corners2d_[i + 1][k] = w;
        } else {
          const Eigen::Vector3d x3 = body_.positions().row(vid).transpose();
          const double d1 = (x3 - body_.positions().row(uv).transpose()).norm();
          const double d2 = (x3 - body_.positions().row(wv).transpose()).norm();
          const Eigen::Vector2d e = w - u;
          const double l = e.norm();
          const double along = (d1 * d1 - d2 * d2 + l * l) / (2.0 * l);
          const double height = std::sqrt(std::max(0.0, d1 * d1 - along * along));
          Eigen::Vector2d perp(-e(1) / l, e(0) / l);
          if (perp.dot(t - u) > 0.0) perp = -perp;
          corners2d_[i + 1][k] = u + along * e / l + height * perp;
        }
      }
      Portal p;
      const Eigen::Vector2d mid = 0.5 * (u + w), forward = mid - t;
      if (cross2(forward, u - mid) > 0.0) {
        p.left = u;
        p.leftVertex = uv;
        p.right = w;
        p.rightVertex = wv;
      } else {
        p.left = w;
        p.leftVertex = wv;
        p.right = u;
        p.rightVertex = uv;
      }
      portals_.push_back(p);
    }
    Portal end;
    end.left = end.right = bary2d(n - 1, *inFace(body_, b_, strip[n - 1]));
    portals_.push_back(end);
  }

  Eigen::Vector2d bary2d(int i, const Eigen::Vector3d& b) const {
    return b(0) * corners2d_[i][0] + b(1) * corners2d_[i][1] + b(2) * corners2d_[i][2];
  }

  // Re-routes the corridor around the other side of the apex's vertex; false when that is impossible.
  bool reroute(std::vector<int>& strip, const Apex& apex) {
    const int v = apex.vertex;
    // Portal j (1..n-1) lies between strip[j-1] and strip[j].
    int i = apex.portal - 1, j = apex.portal;
    if (i < 0 || j >= static_cast<int>(strip.size())) return false;
    while (i > 0 && cornerOf(body_, strip[i - 1], v) >= 0) --i;
    while (j + 1 < static_cast<int>(strip.size()) && cornerOf(body_, strip[j + 1], v) >= 0) ++j;
    if (cornerOf(body_, strip[i], v) < 0 || cornerOf(body_, strip[j], v) < 0 || i == j) return false;
    // Direction from strip[i] towards strip[i+1] around v: go the other way.
    const int towards = rotate(body_, strip[i], v, +1) == strip[i + 1] ? +1 : -1;
    const int target = strip[j];
    auto other = rotateUntil(
        body_, strip[i], v, [&](int g) { return g == target; }, towards);
    if (!other) return false;
    std::vector<int> next(strip.begin(), strip.begin() + i + 1);
    next.insert(next.end(), other->begin(), other->end()); // ends with target
    next.insert(next.end(), strip.begin() + j + 1, strip.end());
    strip.swap(next);
    return true;
  }

  // Face segments of the funnel path through the strip.
  SurfacePolyline segments(const std::vector<int>& strip) const {
    const int n = static_cast<int>(strip.size());
    // Crossing of portal j (1..n-1): fraction along the shared edge from leftVertex to rightVertex.
    std::vector<double> frac(n, 0.0);
    size_t leg = 1;
    for (int j = 1; j < n; ++j) {
      while (leg + 1 < path_.size() && path_[leg].portal < j) ++leg;
      const Portal& pt = portals_[j];
      double u;
      if (path_[leg].portal == j && path_[leg].vertex >= 0) {
        u = path_[leg].vertex == pt.leftVertex ? 0.0 : 1.0;
      } else {
        const Eigen::Vector2d s = path_[leg - 1].p, e = path_[leg].p;
        const Eigen::Vector2d d = e - s, q = pt.right - pt.left;
        const double denom = cross2(d, q);
        if (std::abs(denom) <= 1e-300)
          u = (pt.left - s).norm() < (pt.right - s).norm() ? 0.0 : 1.0;
        else
          u = cross2(s - pt.left, d) / cross2(q, d);
        u = std::clamp(u, 0.0, 1.0);
        if (u < kZero) u = 0.0;
        if (u > 1.0 - kZero) u = 1.0;
      }
      frac[j] = u;
    }
    auto crossing = [&](int j, int face) { // portal j's crossing in barycentrics of `face`
      Eigen::Vector3d b = Eigen::Vector3d::Zero();
      b(cornerOf(body_, face, portals_[j].leftVertex)) += 1.0 - frac[j];
      b(cornerOf(body_, face, portals_[j].rightVertex)) += frac[j];
      return b;
    };
    SurfacePolyline out;
    const double tiny = 1e-12 * body_.meanEdgeLength();
    for (int i = 0; i < n; ++i) {
      FaceSegment s;
      s.face = strip[i];
      s.a = i == 0 ? *inFace(body_, a_, strip[0]) : crossing(i, strip[i]);
      s.b = i == n - 1 ? *inFace(body_, b_, strip[n - 1]) : crossing(i + 1, strip[i]);
      if ((body_.position(s.start()) - body_.position(s.end())).norm() <= tiny) continue;
      out.push_back(s);
    }
    return out;
  }

  const Body& body_;
  SurfacePoint a_, b_;
  std::vector<std::array<Eigen::Vector2d, 3>> corners2d_;
  std::vector<Portal> portals_;
  std::vector<Apex> path_;
};

void checkPoint(const Body& body, const SurfacePoint& p, const char* which) {
  if (p.face < 0 || p.face >= body.numFaces())
    throw Error(body.name() + ": surface path " + which + " point has face " + std::to_string(p.face) +
                " out of range [0, " + std::to_string(body.numFaces()) + ")");
  if (!p.bary.allFinite() || p.bary.minCoeff() < -1e-9 || std::abs(p.bary.sum() - 1.0) > 1e-6)
    throw Error(body.name() + ": surface path " + which + " point has invalid barycentric coordinates");
}

SurfacePoint normalised(const SurfacePoint& p) {
  return SurfacePoint(p.face, clampBary(p.bary));
}

// The faces holding p: its own, and for a point on an edge the face across it, on a vertex every face around it.
std::vector<int> holdingFaces(const Body& body, const SurfacePoint& p) {
  std::vector<int> faces = {p.face};
  int zeros = 0, nonzero = -1;
  for (int k = 0; k < 3; ++k) {
    if (p.bary(k) <= kZero)
      ++zeros;
    else
      nonzero = k;
  }
  if (zeros == 2) {
    for (auto fh : body.mesh().vf_range(TriMesh::VertexHandle(body.faces()(p.face, nonzero))))
      if (fh.idx() != p.face) faces.push_back(fh.idx());
  } else if (zeros == 1) {
    for (int k = 0; k < 3; ++k)
      if (p.bary((k + 2) % 3) <= kZero && body.faceAdjacency()(p.face, k) >= 0)
        faces.push_back(body.faceAdjacency()(p.face, k));
  }
  return faces;
}

// p in the face among `faces` that has corner v, preferring one that also has corner w (the path's next vertex):
// where the corridor of a path through v should start. p itself when none has v.
SurfacePoint startFace(const Body& body, const SurfacePoint& p, const std::vector<int>& faces, int v, int w) {
  std::optional<SurfacePoint> withV;
  for (int f : faces) {
    if (cornerOf(body, f, v) < 0) continue;
    const auto in = inFace(body, p, f);
    if (!in) continue;
    if (w >= 0 && cornerOf(body, f, w) >= 0) return SurfacePoint(f, *in);
    if (!withV) withV = SurfacePoint(f, *in);
  }
  return withV ? *withV : p;
}

// The corridor starts in a's face and ends in b's; when a (or b) lies on an edge or a vertex, the taut path may
// leave through that face and come back past the point in a face that also holds it (a hairpin of up to a face's
// size). Such a detour is cut: from a straight to where the path last is in a face holding a (one segment inside that
// convex face, shorter by the triangle inequality), and the same at b's end.
SurfacePolyline shortcutEnds(const Body& body, const SurfacePoint& a, const SurfacePoint& b, SurfacePolyline path) {
  for (int j = static_cast<int>(path.size()) - 1; j > 0; --j) {
    if (auto in = inFace(body, a, path[j].face)) {
      path[j].a = *in;
      path.erase(path.begin(), path.begin() + j);
      break;
    }
  }
  for (int j = 0; j + 1 < static_cast<int>(path.size()); ++j) {
    if (auto in = inFace(body, b, path[j].face)) {
      path[j].b = *in;
      path.erase(path.begin() + j + 1, path.end());
      break;
    }
  }
  return path;
}

} // namespace

SurfacePathTracer::SurfacePathTracer(const Body& body, SurfacePathOptions options) : body_(body), options_(options) {}

SurfacePolyline SurfacePathTracer::path(const SurfacePoint& a, const SurfacePoint& b) const {
  checkPoint(body_, a, "start");
  checkPoint(body_, b, "end");
  const double dist = (body_.position(a) - body_.position(b)).norm();
  if (dist < options_.nearDistance * body_.meanEdgeLength()) {
    if (auto walk = straightWalk(a, b)) return *walk;
  }
  return shortestPath(a, b);
}

std::optional<SurfacePolyline> SurfacePathTracer::straightWalk(const SurfacePoint& a0, const SurfacePoint& b0) const {
  checkPoint(body_, a0, "start");
  checkPoint(body_, b0, "end");
  const SurfacePoint a = normalised(a0), b = normalised(b0);
  const Eigen::Vector3d target = body_.position(b);
  const double tiny = 1e-12 * body_.meanEdgeLength();
  SurfacePolyline out;
  if ((body_.position(a) - target).norm() <= tiny) return out;

  // Candidate faces for a point on a vertex or an edge: all faces holding it.
  auto facesHolding = [&](const SurfacePoint& p) { return holdingFaces(body_, p); };
  // Enter one of `faces` at point p heading for the target: the face where the direction points inside.
  struct State {
    int face = -1;
    Eigen::Vector3d bary, dir;
  };
  auto enter = [&](const SurfacePoint& p, const std::vector<int>& faces, int exclude) -> std::optional<State> {
    const Eigen::Vector3d x = body_.position(p);
    std::optional<State> best;
    double bestScore = -std::numeric_limits<double>::infinity();
    for (int g : faces) {
      if (g == exclude) continue;
      const auto bg = inFace(body_, p, g);
      if (!bg) continue;
      const Eigen::Vector3d db = baryDirection(body_, g, target - x);
      // Feasible when no zero coordinate decreases; score: the smallest such rate (prefer pointing well inside).
      double score = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k)
        if ((*bg)(k) <= kZero) score = std::min(score, db(k));
      if (score < -1e-12 * db.cwiseAbs().maxCoeff()) continue;
      if (score > bestScore) {
        bestScore = score;
        best = State{g, *bg, db};
      }
    }
    return best;
  };

  const std::vector<int> targetFaces = facesHolding(b);
  auto holdsTarget = [&](int f) { return std::find(targetFaces.begin(), targetFaces.end(), f) != targetFaces.end(); };
  auto finish = [&](int f, const Eigen::Vector3d& from) {
    FaceSegment s;
    s.face = f;
    s.a = from;
    s.b = *inFace(body_, b, f);
    if ((body_.position(s.start()) - body_.position(s.end())).norm() > tiny) out.push_back(s);
    return out;
  };

  // Start: a face holding a that holds b too, or one where the direction to b points inside.
  for (int f : facesHolding(a))
    if (holdsTarget(f)) return finish(f, *inFace(body_, a, f));
  std::optional<State> st = enter(a, facesHolding(a), -1);
  const double startDistance = (body_.position(a) - target).norm();
  for (int steps = 0; st && steps < options_.maxWalkFaces; ++steps) {
    const int f = st->face;
    if (holdsTarget(f)) return finish(f, st->bary);
    // Exit: the first coordinate reaching zero along the direction.
    const Eigen::Vector3d& p = st->bary;
    const Eigen::Vector3d& db = st->dir;
    double s = std::numeric_limits<double>::infinity();
    int exitK = -1;
    for (int k = 0; k < 3; ++k) {
      if (db(k) >= 0.0 || p(k) <= kZero) continue;
      const double sk = -p(k) / db(k);
      if (sk < s) {
        s = sk;
        exitK = k;
      }
    }
    if (exitK < 0) return std::nullopt; // direction vanished (target straight above or below the face)
    Eigen::Vector3d q = p + s * db;
    q(exitK) = 0.0;
    q = clampBary(q);
    FaceSegment seg;
    seg.face = f;
    seg.a = p;
    seg.b = q;
    if ((body_.position(seg.start()) - body_.position(seg.end())).norm() > tiny) out.push_back(seg);
    const SurfacePoint here(f, q);
    if ((body_.position(here) - target).norm() > 1.5 * startDistance + 2.0 * body_.meanEdgeLength())
      return std::nullopt; // wandering off
    st = enter(here, facesHolding(here), f);
  }
  return std::nullopt;
}

namespace {

SurfacePolyline reversedPath(SurfacePolyline p) {
  std::reverse(p.begin(), p.end());
  for (FaceSegment& s : p) std::swap(s.a, s.b);
  return p;
}

// The shortest path from a to b along the corridor of faces the A* vertex path runs through, pulled taut.
SurfacePolyline corridorPath(const Body& body, const SurfacePoint& a0, const SurfacePoint& b0) {
  SurfacePoint a = normalised(a0), b = normalised(b0);
  const Eigen::Vector3d pa = body.position(a), pb = body.position(b);
  const double tiny = 1e-12 * body.meanEdgeLength();
  if ((pa - pb).norm() <= tiny) return {};
  // A point on an edge or a vertex is in several faces: the search starts from the corners of all of them and ends
  // at the corners of all of b's, and the corridor then starts and ends in the faces the path actually leaves by.
  const std::vector<int> facesA = holdingFaces(body, a), facesB = holdingFaces(body, b);
  for (int f : facesA)
    if (auto in = inFace(body, b, f)) {
      FaceSegment s;
      s.face = f;
      s.a = *inFace(body, a, f);
      s.b = *in;
      return {s};
    }
  // A* over vertices from a's corners to b's corners; heuristic |x - pb| (consistent).
  const int nv = body.numVertices();
  std::vector<double> g(nv, std::numeric_limits<double>::infinity());
  std::vector<int> parent(nv, -1);
  std::vector<char> closed(nv, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto pos = [&](int v) { return Eigen::Vector3d(body.positions().row(v).transpose()); };
  for (int f : facesA)
    for (int k = 0; k < 3; ++k) {
      const int v = body.faces()(f, k);
      const double d = (pos(v) - pa).norm();
      if (d < g[v]) {
        g[v] = d;
        open.emplace(d + (pos(v) - pb).norm(), v);
      }
    }
  auto cornerOfB = [&](int v) {
    for (int f : facesB)
      if (cornerOf(body, f, v) >= 0) return true;
    return false;
  };
  double goalCost = std::numeric_limits<double>::infinity();
  int goal = -1;
  while (!open.empty()) {
    const auto [fcost, v] = open.top();
    open.pop();
    if (closed[v]) continue;
    if (fcost >= goalCost) break;
    closed[v] = 1;
    if (cornerOfB(v)) {
      const double total = g[v] + (pos(v) - pb).norm();
      if (total < goalCost) {
        goalCost = total;
        goal = v;
      }
    }
    for (auto vh : body.mesh().vv_range(TriMesh::VertexHandle(v))) {
      const int w = vh.idx();
      if (closed[w]) continue;
      const double gw = g[v] + (pos(w) - pos(v)).norm();
      if (gw < g[w]) {
        g[w] = gw;
        parent[w] = v;
        open.emplace(gw + (pos(w) - pb).norm(), w);
      }
    }
  }
  if (goal < 0)
    throw Error(body.name() + ": no surface path between faces " + std::to_string(a.face) + " and " +
                std::to_string(b.face) + " (different connected components)");
  std::vector<int> verts;
  for (int v = goal; v >= 0; v = parent[v]) verts.push_back(v);
  std::reverse(verts.begin(), verts.end());
  a = startFace(body, a, facesA, verts.front(), verts.size() > 1 ? verts[1] : -1);
  b = startFace(body, b, facesB, verts.back(), verts.size() > 1 ? verts[verts.size() - 2] : -1);

  // Corridor: rotate around each path vertex from the current face to one holding the next path vertex (or b's face).
  std::vector<int> strip = {a.face};
  for (size_t k = 0; k < verts.size(); ++k) {
    const int v = verts[k];
    const int cur = strip.back();
    const bool last = k + 1 == verts.size();
    auto done = [&](int f) { return last ? f == b.face : cornerOf(body, f, verts[k + 1]) >= 0; };
    if (done(cur)) continue;
    auto fan = rotateUntil(body, cur, v, done);
    if (!fan)
      throw Error(body.name() + ": surface path corridor broken around vertex " + std::to_string(v) +
                  " (non-manifold mesh?)");
    strip.insert(strip.end(), fan->begin(), fan->end());
  }
  // A corridor that passes through further faces holding a (a point on an edge or vertex) starts at the last of them,
  // and ends at the first face holding b: the point then lies inside its end face, never on a portal of the strip.
  size_t first = 0, last = strip.size() - 1;
  while (first < last && inFace(body, a, strip[first + 1])) ++first;
  while (last > first && inFace(body, b, strip[last - 1])) --last;
  a = SurfacePoint(strip[first], *inFace(body, a, strip[first]));
  b = SurfacePoint(strip[last], *inFace(body, b, strip[last]));
  if (first == last) {
    FaceSegment s;
    s.face = a.face;
    s.a = a.bary;
    s.b = b.bary;
    return {s};
  }
  strip = std::vector<int>(strip.begin() + first, strip.begin() + last + 1);
  StripSolver solver(body, a, b);
  return shortcutEnds(body, a, b, solver.solve(strip));
}

} // namespace

SurfacePolyline SurfacePathTracer::shortestPath(const SurfacePoint& a0, const SurfacePoint& b0) const {
  checkPoint(body_, a0, "start");
  checkPoint(body_, b0, "end");
  // From a point on an edge or a vertex the corridor's first faces may go round it the long way (a path up to a few
  // per cent longer, measured on a sphere), while a corridor that ends at such a point is tight: a path from one is
  // traced from the other end and reversed, and between two such points both ways are traced and the shorter kept.
  if (holdingFaces(body_, normalised(a0)).size() > 1) {
    SurfacePolyline back = reversedPath(corridorPath(body_, b0, a0));
    if (holdingFaces(body_, normalised(b0)).size() == 1) return back;
    SurfacePolyline forward = corridorPath(body_, a0, b0);
    return polylineLength(body_, forward) <= polylineLength(body_, back) ? forward : back;
  }
  return corridorPath(body_, a0, b0);
}

double polylineLength(const Body& body, const SurfacePolyline& segments) {
  double len = 0.0;
  for (const FaceSegment& s : segments) len += (body.position(s.start()) - body.position(s.end())).norm();
  return len;
}

SurfacePolyline joinPoints(const SurfacePathTracer& tracer, const std::vector<SurfacePoint>& points) {
  SurfacePolyline out;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const SurfacePolyline piece = tracer.path(points[i], points[i + 1]);
    out.insert(out.end(), piece.begin(), piece.end());
  }
  return out;
}

} // namespace stylevo
