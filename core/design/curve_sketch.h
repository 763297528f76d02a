#pragma once
// A styling design drawn by hand (the app's drawing tool): curves through control points on the garment domain's
// surface, consecutive control points joined by surface paths (SurfacePathTracer::path). A value type, so an editor
// keeps its undo / redo history as copies. The network it stands for is built by `sketchNetwork`: every curve with
// two or more points, split where a curve's end lies on another curve or two curves cross (splitAtJunctions), then
// the junction graph (CurveNetwork::fromPolylines; split pieces shorter than the weld distance — a curve split right
// beside its own end, where another end was welded to it — are dropped) — so a point snapped onto a curve makes a T
// junction, one snapped onto a curve end or junction joins there, and one snapped onto the domain boundary makes a
// Boundary end.
//
// Snapping is by distance on the surface's 3D positions (cm); the app turns its few-pixel tolerance into cm at the
// picked point's depth. Priority: a control point (a curve end or junction first), then the nearest point on a
// curve, then the domain boundary.
#include "core/design/curve_network.h"
#include "core/mesh/body.h"
#include "core/mesh/surface_path.h"

#include <vector>

namespace stylevo {

struct SketchCurve {
  std::vector<SurfacePoint> points;   // control points (>= 1)
  std::vector<SurfacePolyline> spans; // spans[i] joins points[i] and points[i + 1] (points.size() - 1 of them)
};

struct CurveSketch {
  std::vector<SketchCurve> curves;

  int numPoints() const;
};

enum class SnapKind {
  None,     // the picked point itself
  Point,    // a control point of a curve (`curve`, `index`)
  Curve,    // a point on a curve's span (`curve`, span `index`)
  Boundary, // a point on the domain boundary
};

struct Snap {
  SnapKind kind = SnapKind::None;
  SurfacePoint point;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int curve = -1, index = -1;
  double distance = 0.0; // cm from the picked point
};

struct SnapOptions {
  double radius = 1.0;  // cm: targets farther than this are not snapped to
  int skipCurve = -1;   // a curve whose spans are not snapped to (the one being drawn, for its own interior)
  bool boundary = true; // snap to the domain boundary
};

// Where a picked surface point lands with snapping.
Snap snapPoint(const Body& surface, const CurveSketch& sketch, const SurfacePoint& picked,
               const SnapOptions& options = {});

// A sketch of a drawn design's network: each curve split into control points about `spacing` cm apart along it
// (at segment joints, so the spans are the curve's own segments: nothing is re-traced), its ends at its nodes.
CurveSketch sketchFromNetwork(const Body& surface, const CurveNetwork& network, double spacing = 6.0);

// Edits. Each re-traces only the spans next to the points it changes; throw Error when a path cannot be traced (the
// sketch is then unchanged).
// Appends a control point to curve `curve`, or starts a new curve with it when curve < 0; returns the curve index.
int appendPoint(CurveSketch& sketch, const SurfacePathTracer& tracer, int curve, const SurfacePoint& point);
void movePoint(CurveSketch& sketch, const SurfacePathTracer& tracer, int curve, int index, const SurfacePoint& point);
// Removes a control point (its neighbours are joined by a new path); a curve left with no point is removed.
void deletePoint(CurveSketch& sketch, const SurfacePathTracer& tracer, int curve, int index);
void deleteCurve(CurveSketch& sketch, int curve);

// The whole curve as one polyline (its spans concatenated); empty for a curve with one point.
SurfacePolyline curvePolyline(const SketchCurve& curve);

struct SketchNetworkOptions {
  double junctionTolerance = 0.05; // cm: a curve end this close to another curve splits it there (a T junction)
  JunctionGraphOptions graph;
};

// The curve network of the sketch (see the header comment). Curves with one point are left out.
CurveNetwork sketchNetwork(const Body& surface, const CurveSketch& sketch, const SketchNetworkOptions& options = {});

} // namespace stylevo
