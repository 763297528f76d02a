#include "core/design/curve_sketch.h"

#include "core/mesh/bvh.h"
#include "core/mesh/surface_path.h"
#include "core/util/error.h"
#include "design_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stylevo {
namespace {

// An open cylinder (radius 5, y in [0, 20]) with the section x = 0: two vertical curves from boundary to boundary,
// at z = +5 and z = -5.
struct CylinderSketch : ::testing::Test {
  Body body = makeCylinder(5.0, 20.0, 0.5);
  FaceBvh bvh{body};
  SurfacePathTracer tracer{body};
  CurveNetwork base = CurveNetwork::fromPolylines(body, test::section(body, Eigen::Vector3d::UnitX(), 0.0));

  SurfacePoint at(double x, double y, double z) const { return bvh.closestPoint(Eigen::Vector3d(x, y, z)).point; }
  // The point on the cylinder at angle `degrees` from +z towards +x, height y.
  SurfacePoint around(double degrees, double y) const {
    const double a = degrees * M_PI / 180.0;
    return at(5.0 * std::sin(a), y, 5.0 * std::cos(a));
  }

  // Every curve's spans join its control points in order, end to start.
  void expectConsistent(const CurveSketch& sketch) const {
    for (const SketchCurve& c : sketch.curves) {
      ASSERT_FALSE(c.points.empty());
      ASSERT_EQ(c.spans.size(), c.points.size() - 1);
      for (size_t i = 0; i < c.spans.size(); ++i) {
        ASSERT_FALSE(c.spans[i].empty());
        EXPECT_NEAR((body.position(c.spans[i].front().start()) - body.position(c.points[i])).norm(), 0.0, 1e-6);
        EXPECT_NEAR((body.position(c.spans[i].back().end()) - body.position(c.points[i + 1])).norm(), 0.0, 1e-6);
      }
    }
  }
};

TEST_F(CylinderSketch, ANetworkSketchedBackIsTheSameNetwork) {
  ASSERT_EQ(base.numCurves(), 2);
  const CurveSketch sketch = sketchFromNetwork(body, base, 6.0);
  ASSERT_EQ(sketch.curves.size(), 2u);
  expectConsistent(sketch);
  for (const SketchCurve& c : sketch.curves) {
    // 20 cm curves at 6 cm spacing: 3 spans (the short last one merged), never re-traced.
    EXPECT_EQ(c.spans.size(), 3u);
  }
  const CurveNetwork again = sketchNetwork(body, sketch);
  EXPECT_EQ(again.numCurves(), 2);
  EXPECT_EQ(again.count(CurveNodeKind::Boundary), 4);
  EXPECT_LT(hausdorffDistance(body, base, again), 1e-9);
}

TEST_F(CylinderSketch, SnapsToPointsThenCurvesThenTheBoundaryWithinTheRadius) {
  const CurveSketch sketch = sketchFromNetwork(body, base, 6.0);
  SnapOptions options;
  options.radius = 1.0;
  // 0.5 cm beside the front curve at mid height: onto the curve, at its x = 0.
  const Snap onCurve = snapPoint(body, sketch, around(5.7, 10.0), options);
  ASSERT_EQ(onCurve.kind, SnapKind::Curve);
  EXPECT_NEAR(onCurve.position.x(), 0.0, 1e-6);
  EXPECT_NEAR(onCurve.position.y(), 10.0, 0.1);
  EXPECT_NEAR(onCurve.distance, 0.5, 0.05);
  EXPECT_NEAR(onCurve.point.bary.sum(), 1.0, 1e-12);
  // Near the curve's lower end (on the boundary): the control point, not the curve or the boundary.
  const Snap onEnd = snapPoint(body, sketch, around(3.0, 0.4), options);
  ASSERT_EQ(onEnd.kind, SnapKind::Point);
  EXPECT_NEAR(onEnd.position.y(), 0.0, 1e-9);
  EXPECT_TRUE(onEnd.index == 0 || onEnd.index + 1 == int(sketch.curves[onEnd.curve].points.size()));
  // Away from the curves, 0.4 cm above the lower rim: the boundary.
  const Snap onRim = snapPoint(body, sketch, around(90.0, 0.4), options);
  ASSERT_EQ(onRim.kind, SnapKind::Boundary);
  EXPECT_NEAR(onRim.position.y(), 0.0, 1e-9);
  EXPECT_NEAR(onRim.distance, 0.4, 0.05);
  // Farther than the radius from everything: the picked point itself.
  const Snap free = snapPoint(body, sketch, around(90.0, 10.0), options);
  EXPECT_EQ(free.kind, SnapKind::None);
  options.boundary = false;
  EXPECT_EQ(snapPoint(body, sketch, around(90.0, 0.4), options).kind, SnapKind::None);
}

TEST_F(CylinderSketch, ACurveDrawnFromOneCurveToTheOtherMakesTwoJunctions) {
  CurveSketch sketch = sketchFromNetwork(body, base, 6.0);
  SnapOptions options;
  const Snap start = snapPoint(body, sketch, around(4.0, 10.0), options);
  ASSERT_EQ(start.kind, SnapKind::Curve);
  int c = appendPoint(sketch, tracer, -1, start.point);
  options.skipCurve = c;
  c = appendPoint(sketch, tracer, c, snapPoint(body, sketch, around(90.0, 11.0), options).point);
  const Snap end = snapPoint(body, sketch, around(176.0, 10.0), options);
  ASSERT_EQ(end.kind, SnapKind::Curve);
  appendPoint(sketch, tracer, c, end.point);
  expectConsistent(sketch);
  const CurveNetwork net = sketchNetwork(body, sketch);
  // The two verticals are split at the T junctions: 4 pieces plus the new curve.
  EXPECT_EQ(net.numJunctions(), 2);
  EXPECT_EQ(net.numCurves(), 5);
  EXPECT_EQ(net.numTerminals(), 0);
  EXPECT_EQ(net.count(CurveNodeKind::Boundary), 4);
  for (const CurveNode& n : net.nodes) {
    if (n.kind == CurveNodeKind::Junction) {
      EXPECT_EQ(n.curves.size(), 3u);
    }
  }
  // The new curve runs half way round, about pi * 5 cm plus the detour to y = 11.
  EXPECT_GT(net.totalLength(body) - base.totalLength(body), M_PI * 5.0);
}

TEST_F(CylinderSketch, MovingAndDeletingPointsKeepTheSpansJoined) {
  CurveSketch sketch;
  int c = appendPoint(sketch, tracer, -1, around(0.0, 5.0));
  c = appendPoint(sketch, tracer, c, around(30.0, 8.0));
  c = appendPoint(sketch, tracer, c, around(60.0, 5.0));
  c = appendPoint(sketch, tracer, c, around(90.0, 8.0));
  expectConsistent(sketch);
  movePoint(sketch, tracer, c, 1, around(30.0, 12.0));
  expectConsistent(sketch);
  EXPECT_NEAR(body.position(sketch.curves[c].points[1]).y(), 12.0, 0.05);
  deletePoint(sketch, tracer, c, 2); // interior: neighbours joined by a new path
  expectConsistent(sketch);
  EXPECT_EQ(sketch.curves[c].points.size(), 3u);
  deletePoint(sketch, tracer, c, 0); // an end: its span goes
  expectConsistent(sketch);
  EXPECT_EQ(sketch.curves[c].points.size(), 2u);
  deletePoint(sketch, tracer, c, 1);
  deletePoint(sketch, tracer, c, 0); // last point: the curve goes
  EXPECT_TRUE(sketch.curves.empty());
  EXPECT_EQ(sketchNetwork(body, sketch).numCurves(), 0);
}

TEST_F(CylinderSketch, BadEditsThrowAndLeaveTheSketchUnchanged) {
  CurveSketch sketch;
  const SurfacePoint p = around(0.0, 5.0);
  const int c = appendPoint(sketch, tracer, -1, p);
  EXPECT_THROW(appendPoint(sketch, tracer, c, p), Error); // the same point twice
  EXPECT_EQ(sketch.curves[c].points.size(), 1u);
  EXPECT_TRUE(sketch.curves[c].spans.empty());
  EXPECT_THROW(appendPoint(sketch, tracer, 3, p), Error);
  EXPECT_THROW(movePoint(sketch, tracer, c, 4, p), Error);
  EXPECT_THROW(deletePoint(sketch, tracer, -1, 0), Error);
  EXPECT_THROW(deleteCurve(sketch, 2), Error);
  EXPECT_EQ(sketch.numPoints(), 1);
  // A one-point curve is not a curve of the network.
  EXPECT_EQ(sketchNetwork(body, sketch).numCurves(), 0);
}

} // namespace
} // namespace stylevo
