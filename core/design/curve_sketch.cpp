#include "core/design/curve_sketch.h"

#include "core/design/exemplars.h"
#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stylevo {

namespace {

using Vec3 = Eigen::Vector3d;

// Closest point of segment ab to p as the parameter t in [0, 1].
double closestParameter(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  return l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
}

void checkCurve(const CurveSketch& sketch, int curve) {
  if (curve < 0 || curve >= static_cast<int>(sketch.curves.size()))
    throw Error("curve sketch: no curve " + std::to_string(curve));
}

void checkPoint(const CurveSketch& sketch, int curve, int index) {
  checkCurve(sketch, curve);
  if (index < 0 || index >= static_cast<int>(sketch.curves[curve].points.size()))
    throw Error("curve sketch: curve " + std::to_string(curve) + " has no point " + std::to_string(index));
}

// A path between two control points; Error when they are the same point (nothing to join).
SurfacePolyline trace(const SurfacePathTracer& tracer, const SurfacePoint& a, const SurfacePoint& b) {
  SurfacePolyline path = tracer.path(a, b);
  if (path.empty()) throw Error("curve sketch: two consecutive points are the same point");
  return path;
}

} // namespace

int CurveSketch::numPoints() const {
  int n = 0;
  for (const SketchCurve& c : curves) n += static_cast<int>(c.points.size());
  return n;
}

Snap snapPoint(const Body& surface, const CurveSketch& sketch, const SurfacePoint& picked, const SnapOptions& options) {
  Snap snap;
  snap.point = picked;
  snap.position = surface.position(picked);
  const Vec3 p = snap.position;

  // Control points: curve ends first (they are where junctions form), then interior points.
  for (int pass = 0; pass < 2 && snap.kind == SnapKind::None; ++pass) {
    double best = options.radius;
    for (int c = 0; c < static_cast<int>(sketch.curves.size()); ++c) {
      const auto& points = sketch.curves[c].points;
      for (int i = 0; i < static_cast<int>(points.size()); ++i) {
        const bool end = i == 0 || i + 1 == static_cast<int>(points.size());
        if (end != (pass == 0)) continue;
        const Vec3 q = surface.position(points[i]);
        const double d = (q - p).norm();
        if (d <= best) {
          best = d;
          snap = Snap{SnapKind::Point, points[i], q, c, i, d};
        }
      }
    }
  }
  if (snap.kind != SnapKind::None) return snap;

  // Spans of curves: the nearest point on any segment.
  double best = options.radius;
  for (int c = 0; c < static_cast<int>(sketch.curves.size()); ++c) {
    if (c == options.skipCurve) continue;
    const auto& spans = sketch.curves[c].spans;
    for (int s = 0; s < static_cast<int>(spans.size()); ++s)
      for (const FaceSegment& seg : spans[s]) {
        const Vec3 a = surface.position(seg.start()), b = surface.position(seg.end());
        const double t = closestParameter(p, a, b);
        const Vec3 q = a + t * (b - a);
        const double d = (q - p).norm();
        if (d <= best) {
          best = d;
          snap = Snap{SnapKind::Curve, SurfacePoint(seg.face, seg.a + t * (seg.b - seg.a)), q, c, s, d};
        }
      }
  }
  if (snap.kind != SnapKind::None || !options.boundary) return snap;

  // Boundary edges: edge k of face f runs from corner k to corner k + 1.
  const Eigen::MatrixX3i& adjacency = surface.faceAdjacency();
  for (int f = 0; f < surface.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      if (adjacency(f, k) >= 0) continue;
      const int k1 = (k + 1) % 3;
      const Vec3 a = surface.corner(f, k), b = surface.corner(f, k1);
      const double t = closestParameter(p, a, b);
      const Vec3 q = a + t * (b - a);
      const double d = (q - p).norm();
      if (d <= best) {
        best = d;
        Eigen::Vector3d bary = Eigen::Vector3d::Zero();
        bary[k] = 1.0 - t;
        bary[k1] = t;
        snap = Snap{SnapKind::Boundary, SurfacePoint(f, bary), q, -1, -1, d};
      }
    }
  return snap;
}

CurveSketch sketchFromNetwork(const Body& surface, const CurveNetwork& network, double spacing) {
  CurveSketch sketch;
  for (const Curve& curve : network.curves) {
    if (curve.segments.empty()) continue;
    SketchCurve out;
    out.points.push_back(curve.segments.front().start());
    SurfacePolyline span;
    double length = 0.0;
    const int n = static_cast<int>(curve.segments.size());
    for (int k = 0; k < n; ++k) {
      const FaceSegment& seg = curve.segments[k];
      span.push_back(seg);
      length += (surface.position(seg.end()) - surface.position(seg.start())).norm();
      if (k + 1 == n || length >= spacing) {
        out.points.push_back(seg.end());
        out.spans.push_back(std::move(span));
        span.clear();
        length = 0.0;
      }
    }
    // A short last span is merged into the one before it, so the spacing holds at the curve's end too.
    const int spans = static_cast<int>(out.spans.size());
    if (spans >= 2) {
      double last = 0.0;
      for (const FaceSegment& seg : out.spans.back())
        last += (surface.position(seg.end()) - surface.position(seg.start())).norm();
      if (last < 0.5 * spacing) {
        SurfacePolyline tail = std::move(out.spans.back());
        out.spans.pop_back();
        out.spans.back().insert(out.spans.back().end(), tail.begin(), tail.end());
        out.points.erase(out.points.end() - 2);
      }
    }
    sketch.curves.push_back(std::move(out));
  }
  return sketch;
}

int appendPoint(CurveSketch& sketch, const SurfacePathTracer& tracer, int curve, const SurfacePoint& point) {
  if (curve < 0) {
    SketchCurve c;
    c.points.push_back(point);
    sketch.curves.push_back(std::move(c));
    return static_cast<int>(sketch.curves.size()) - 1;
  }
  checkCurve(sketch, curve);
  SketchCurve& c = sketch.curves[curve];
  SurfacePolyline span = trace(tracer, c.points.back(), point);
  c.points.push_back(point);
  c.spans.push_back(std::move(span));
  return curve;
}

void movePoint(CurveSketch& sketch, const SurfacePathTracer& tracer, int curve, int index, const SurfacePoint& point) {
  checkPoint(sketch, curve, index);
  SketchCurve& c = sketch.curves[curve];
  // Trace both new spans before changing anything.
  SurfacePolyline before, after;
  if (index > 0) before = trace(tracer, c.points[index - 1], point);
  if (index + 1 < static_cast<int>(c.points.size())) after = trace(tracer, point, c.points[index + 1]);
  c.points[index] = point;
  if (index > 0) c.spans[index - 1] = std::move(before);
  if (index + 1 < static_cast<int>(c.points.size())) c.spans[index] = std::move(after);
}

void deletePoint(CurveSketch& sketch, const SurfacePathTracer& tracer, int curve, int index) {
  checkPoint(sketch, curve, index);
  SketchCurve& c = sketch.curves[curve];
  const int n = static_cast<int>(c.points.size());
  if (n == 1) {
    deleteCurve(sketch, curve);
    return;
  }
  if (index == 0) {
    c.spans.erase(c.spans.begin());
  } else if (index == n - 1) {
    c.spans.pop_back();
  } else {
    SurfacePolyline joined = trace(tracer, c.points[index - 1], c.points[index + 1]);
    c.spans[index - 1] = std::move(joined);
    c.spans.erase(c.spans.begin() + index);
  }
  c.points.erase(c.points.begin() + index);
}

void deleteCurve(CurveSketch& sketch, int curve) {
  checkCurve(sketch, curve);
  sketch.curves.erase(sketch.curves.begin() + curve);
}

SurfacePolyline curvePolyline(const SketchCurve& curve) {
  SurfacePolyline out;
  for (const SurfacePolyline& span : curve.spans) out.insert(out.end(), span.begin(), span.end());
  return out;
}

CurveNetwork sketchNetwork(const Body& surface, const CurveSketch& sketch, const SketchNetworkOptions& options) {
  std::vector<SurfacePolyline> lines;
  for (const SketchCurve& c : sketch.curves) {
    SurfacePolyline line = curvePolyline(c);
    if (!line.empty()) lines.push_back(std::move(line));
  }
  // A split within the junction tolerance of a curve's own end (where another curve's end was welded to it) leaves a
  // stub shorter than the weld distance: dropped, the piece beside it still ends within the weld distance of the node.
  std::vector<SurfacePolyline> pieces = splitAtJunctions(surface, lines, options.junctionTolerance);
  pieces.erase(
      std::remove_if(pieces.begin(), pieces.end(),
                     [&](const SurfacePolyline& p) { return polylineLength(surface, p) < options.graph.weldDistance; }),
      pieces.end());
  return CurveNetwork::fromPolylines(surface, pieces, options.graph);
}

} // namespace stylevo
