#include "core/streamlines/anchor_stroke.h"

#include "core/mesh/primitives.h"
#include "core/streamlines/direction_field.h"
#include "core/util/error.h"
#include "stroke_helpers.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

namespace stylevo {
namespace {

TEST(AnchorStroke, StrokeFromPickedPointsIsAJoinedSurfacePolyline) {
  const Body sphere = makeSphere(30.0, 1.5);
  const SurfacePathTracer tracer(sphere);
  std::vector<SurfacePoint> picks;
  for (double lon : {0.0, 15.0, 15.0, 30.0, 45.0}) { // one repeated pick: skipped
    const double lo = lon * M_PI / 180.0, la = 20.0 * M_PI / 180.0;
    const Eigen::Vector3d p =
        30.0 * Eigen::Vector3d(std::cos(la) * std::sin(lo), std::sin(la), std::cos(la) * std::cos(lo));
    picks.push_back(test::nearestCentroid(sphere, p));
  }
  const AnchorStroke stroke = strokeFromPoints(tracer, picks);
  ASSERT_FALSE(stroke.segments.empty());
  EXPECT_EQ(stroke.weight, 1.0);
  EXPECT_LT((sphere.position(stroke.segments.front().start()) - sphere.position(picks.front())).norm(), 1e-9);
  EXPECT_LT((sphere.position(stroke.segments.back().end()) - sphere.position(picks.back())).norm(), 1e-9);
  double length = 0.0;
  for (size_t k = 0; k < stroke.segments.size(); ++k) {
    length += (sphere.position(stroke.segments[k].end()) - sphere.position(stroke.segments[k].start())).norm();
    if (k + 1 < stroke.segments.size()) {
      EXPECT_LT((sphere.position(stroke.segments[k].end()) - sphere.position(stroke.segments[k + 1].start())).norm(),
                1e-6);
    }
  }
  // At least the chord, at most a little more than the arc along the latitude (45° of a 28.2 cm circle).
  EXPECT_GT(length, (sphere.position(picks.front()) - sphere.position(picks.back())).norm());
  EXPECT_LT(length, 1.1 * 30.0 * std::cos(20.0 * M_PI / 180.0) * M_PI / 4.0);

  // The field follows it.
  DirectionFieldSolver solver(sphere);
  StrokeSet set;
  set.strokes.push_back(stroke);
  const DirectionField field = solver.solve(set);
  std::printf("stroke: %zu segments, %d solves, max stroke-face error %.3f deg\n", stroke.segments.size(),
              field.iterations, field.maxStrokeErrorDegrees);
  // A face holding a kink (two segments at different angles, at a picked point) gets their length-weighted mean;
  // every face with one segment follows it within 2°.
  std::map<int, int> perFace;
  for (const FaceSegment& s : stroke.segments) ++perFace[s.face];
  for (const FaceSegment& s : stroke.segments) {
    const Eigen::Vector3d t = sphere.position(s.end()) - sphere.position(s.start());
    if (t.norm() > 1e-6 && perFace[s.face] == 1) {
      EXPECT_LT(test::fieldAngleDegrees(field, s.face, t), 2.0);
    }
  }
}

TEST(AnchorStroke, NeedsTwoDistinctValidPoints) {
  const Body sphere = makeIcosphere(10.0, 2);
  const SurfacePathTracer tracer(sphere);
  EXPECT_THROW(strokeFromPoints(tracer, {}), Error);
  EXPECT_THROW(strokeFromPoints(tracer, {SurfacePoint(3, {1, 0, 0}), SurfacePoint(3, {1, 0, 0})}), Error);
  EXPECT_THROW(strokeFromPoints(tracer, {SurfacePoint(3, {1, 0, 0}), SurfacePoint(sphere.numFaces(), {1, 0, 0})}),
               Error);
}

} // namespace
} // namespace stylevo
