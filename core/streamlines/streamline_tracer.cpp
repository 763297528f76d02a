#include "core/streamlines/streamline_tracer.h"

#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

namespace stylevo {
namespace {

// Barycentric velocity of a 3D tangent v in face f: Σ db_i p_i = v (projected), Σ db_i = 0.
Eigen::Vector3d baryVelocity(const Body& body, int f, const Eigen::Vector3d& v) {
  const Eigen::Vector3d p0 = body.corner(f, 0);
  const Eigen::Vector3d a = body.corner(f, 1) - p0, b = body.corner(f, 2) - p0;
  const double aa = a.dot(a), ab = a.dot(b), bb = b.dot(b);
  const double det = aa * bb - ab * ab;
  if (!(std::abs(det) > 0.0)) return Eigen::Vector3d::Zero();
  const double va = v.dot(a), vb = v.dot(b);
  const double d1 = (bb * va - ab * vb) / det, d2 = (aa * vb - ab * va) / det;
  return Eigen::Vector3d(-d1 - d2, d1, d2);
}

// Uniform hash grid of points for "too close to another line" queries; cell = the largest query radius.
class PointGrid {
public:
  explicit PointGrid(double cell) : cell_(cell) {}
  void add(const Eigen::Vector3d& p) { cells_[key(cellOf(p))].push_back(p); }
  bool near(const Eigen::Vector3d& p, double radius) const {
    const Eigen::Vector3i c = cellOf(p);
    const double r2 = radius * radius;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (const Eigen::Vector3d& q : it->second)
            if ((q - p).squaredNorm() < r2) return true;
        }
    return false;
  }

private:
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                           static_cast<int>(std::floor(p.z() / cell_)));
  }
  static std::int64_t key(const Eigen::Vector3i& c) {
    return (static_cast<std::int64_t>(c.x() & 0x1fffff) << 42) | (static_cast<std::int64_t>(c.y() & 0x1fffff) << 21) |
           static_cast<std::int64_t>(c.z() & 0x1fffff);
  }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<Eigen::Vector3d>> cells_;
};

// Time to the exit of face f from bary b along v (inf when v does not leave), and the corner that reaches 0.
double exitTime(const Body& body, int f, const Eigen::Vector3d& b, const Eigen::Vector3d& v, Eigen::Vector3d& db,
                int& hit) {
  db = baryVelocity(body, f, v);
  double t = std::numeric_limits<double>::infinity();
  hit = -1;
  for (int i = 0; i < 3; ++i) {
    if (db(i) < -1e-14) {
      const double ti = std::max(0.0, b(i)) / -db(i);
      if (ti < t) t = ti, hit = i;
    }
  }
  return t;
}

// Barycentrics in face g of a point of face f that lies on their shared vertices (0 when it does not).
Eigen::Vector3d transferBary(const Body& body, int f, const Eigen::Vector3d& b, int g) {
  Eigen::Vector3d bg = Eigen::Vector3d::Zero();
  for (int j = 0; j < 3; ++j)
    for (int m = 0; m < 3; ++m)
      if (body.faces()(g, j) == body.faces()(f, m)) bg(j) = b(m);
  return bg;
}

SurfacePolyline reversed(const SurfacePolyline& line) {
  SurfacePolyline out;
  out.reserve(line.size());
  for (auto it = line.rbegin(); it != line.rend(); ++it) {
    FaceSegment s = *it;
    std::swap(s.a, s.b);
    out.push_back(s);
  }
  return out;
}

} // namespace

CurveTrace traceCurve(const Body& body, const SurfacePoint& start, const Eigen::Vector3d& direction,
                      const DirectionChooser& chooser, double maxLength, const StopTest& stop) {
  if (start.face < 0 || start.face >= body.numFaces()) throw Error("traceCurve: start face out of range");
  CurveTrace out;
  int f = start.face;
  Eigen::Vector3d b = start.bary;
  Eigen::Vector3d previous = direction;
  const int maxFaces = 20 * body.numFaces() + 16;
  int relocations = 0;
  for (int step = 0; step < maxFaces; ++step) {
    const Eigen::Vector3d n = body.faceNormals().row(f).transpose();
    Eigen::Vector3d v = chooser(f, previous);
    v -= v.dot(n) * n;
    if (!(v.norm() > 1e-12)) {
      out.stop = CurveTrace::Stop::Chooser;
      return out;
    }
    v.normalize();
    Eigen::Vector3d db;
    int hit = -1;
    double t = exitTime(body, f, b, v, db, hit);
    if (hit < 0 || !(t > 1e-12)) {
      // On an edge or a vertex with the direction pointing out of f: continue in the incident face it enters.
      bool moved = false;
      if (relocations < 2) {
        std::vector<int> candidates;
        for (int i = 0; i < 3; ++i) {
          if (b(i) > 1.0 - 1e-9)
            for (auto fh : body.mesh().vf_range(TriMesh::VertexHandle(body.faces()(f, i))))
              candidates.push_back(fh.idx());
          if (b(i) < 1e-9 && body.faceAdjacency()(f, (i + 1) % 3) >= 0)
            candidates.push_back(body.faceAdjacency()(f, (i + 1) % 3));
        }
        for (int g : candidates) {
          if (g == f) continue;
          const Eigen::Vector3d bg = transferBary(body, f, b, g);
          if (std::abs(bg.sum() - 1.0) > 1e-6) continue;
          const Eigen::Vector3d ng = body.faceNormals().row(g).transpose();
          Eigen::Vector3d vg = chooser(g, previous);
          vg -= vg.dot(ng) * ng;
          if (!(vg.norm() > 1e-12)) continue;
          Eigen::Vector3d dbg;
          int hg = -1;
          const double tg = exitTime(body, g, bg, vg.normalized(), dbg, hg);
          if (hg >= 0 && tg > 1e-12 && std::isfinite(tg)) {
            f = g;
            b = bg / bg.sum();
            moved = true;
            break;
          }
        }
      }
      if (moved) {
        ++relocations;
        continue;
      }
      out.stop = CurveTrace::Stop::Stuck;
      return out;
    }
    relocations = 0;
    bool last = false;
    if (out.length + t >= maxLength) {
      t = maxLength - out.length;
      last = true;
    }
    Eigen::Vector3d b2 = b + t * db;
    if (!last) b2(hit) = 0.0;
    b2 = b2.cwiseMax(0.0);
    b2 /= b2.sum();
    out.segments.push_back(FaceSegment{f, b, b2});
    out.length += t;
    previous = v;
    if (last) {
      out.stop = CurveTrace::Stop::MaxLength;
      return out;
    }
    if (stop && stop(body.position(SurfacePoint(f, b2)), out.length)) {
      out.stop = CurveTrace::Stop::StopTest;
      return out;
    }
    const int edge = (hit + 1) % 3; // edge opposite corner `hit`
    const int g = body.faceAdjacency()(f, edge);
    if (g < 0) {
      out.stop = CurveTrace::Stop::Boundary;
      return out;
    }
    Eigen::Vector3d bg = transferBary(body, f, b2, g);
    bg /= bg.sum();
    f = g;
    b = bg;
  }
  out.stop = CurveTrace::Stop::MaxLength;
  return out;
}

Eigen::Vector3d fieldBranch(const Body& body, const DirectionField& field, int f, const Eigen::Vector3d& previous) {
  const Eigen::Vector3d d = field.direction(f);
  const Eigen::Vector3d n = body.faceNormals().row(f).transpose();
  const Eigen::Vector3d perp = n.cross(d);
  Eigen::Vector3d best = d;
  double bestDot = -2.0;
  for (int k = 0; k < field.symmetry; ++k) {
    const double a = 2.0 * M_PI * k / field.symmetry;
    const Eigen::Vector3d c = std::cos(a) * d + std::sin(a) * perp;
    if (c.dot(previous) > bestDot) bestDot = c.dot(previous), best = c;
  }
  return best;
}

std::vector<SurfacePolyline> traceStreamlines(const Body& body, const DirectionField& field,
                                              const TraceOptions& options) {
  if (field.numFaces() != body.numFaces())
    throw Error("traceStreamlines: field has " + std::to_string(field.numFaces()) + " faces, body " + body.name() +
                " has " + std::to_string(body.numFaces()));
  if (!(options.separation > 0.0)) throw Error("traceStreamlines: separation must be positive");
  const double sep = options.separation;
  const double stopRadius = options.stopRatio * sep;
  PointGrid grid(sep);
  std::mt19937_64 rng(options.seed);
  std::discrete_distribution<int> pickFace(body.faceAreas().data(), body.faceAreas().data() + body.numFaces());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int candidates = static_cast<int>(std::ceil(2.0 * body.totalArea() / (sep * sep))) + 1;

  auto chooser = [&](int f, const Eigen::Vector3d& prev) -> Eigen::Vector3d {
    if (field.magnitudes(f) < options.minConfidence) return Eigen::Vector3d::Zero();
    return fieldBranch(body, field, f, prev);
  };

  std::vector<SurfacePolyline> lines;
  for (int c = 0; c < candidates; ++c) {
    const int f = pickFace(rng);
    double r1 = std::sqrt(unit(rng)), r2 = unit(rng);
    const SurfacePoint seed(f, Eigen::Vector3d(1.0 - r1, r1 * (1.0 - r2), r1 * r2));
    const Eigen::Vector3d p = body.position(seed);
    if (field.magnitudes(f) < options.minConfidence || grid.near(p, sep)) continue;

    // Points of this line with their signed arc length from the seed: a line may not run back into itself.
    std::vector<std::pair<Eigen::Vector3d, double>> own;
    auto makeStop = [&](double sign) {
      return [&, sign](const Eigen::Vector3d& q, double arc) {
        if (grid.near(q, stopRadius)) return true;
        const double s = sign * arc;
        for (const auto& [o, os] : own)
          if (std::abs(os - s) > 3.0 * sep && (o - q).squaredNorm() < stopRadius * stopRadius) return true;
        own.emplace_back(q, s);
        return false;
      };
    };
    const Eigen::Vector3d d = field.direction(f);
    own.emplace_back(p, 0.0);
    CurveTrace fwd = traceCurve(body, seed, d, chooser, options.maxLength, makeStop(1.0));
    CurveTrace bwd = traceCurve(body, seed, -d, chooser, options.maxLength, makeStop(-1.0));
    if (fwd.length + bwd.length < options.minLength) continue;
    SurfacePolyline line = reversed(bwd.segments);
    line.insert(line.end(), fwd.segments.begin(), fwd.segments.end());
    for (const FaceSegment& s : line) {
      grid.add(body.position(s.start()));
      grid.add(body.position(s.end()));
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

} // namespace stylevo
