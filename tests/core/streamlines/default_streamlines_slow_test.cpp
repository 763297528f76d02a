#include "core/streamlines/default_streamlines.h"

#include "core/mesh/surface_path.h"
#include "core/streamlines/direction_field.h"
#include "core/streamlines/strokes_io.h"
#include "support/bodies.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace stylevo {
namespace {

double strokeLength(const Body& body, const AnchorStroke& s) {
  return polylineLength(body, s.segments);
}

TEST(DefaultStreamlines, LoomisLinesOnTheDefaultBody) {
  const DefaultBody& def = test::defaultBody();
  const Body& surface = def.domain.surface;
  const StrokeSet set = defaultStreamlines(def.domain);
  const std::vector<std::string> names = defaultStreamlineNames();
  ASSERT_EQ(set.strokes.size(), names.size());
  EXPECT_EQ(set.symmetry, FieldSymmetry::Four);
  std::map<std::string, double> length;
  for (size_t i = 0; i < names.size(); ++i) {
    length[names[i]] = strokeLength(surface, set.strokes[i]);
    EXPECT_GT(length[names[i]], 4.0) << names[i];
    for (const FaceSegment& s : set.strokes[i].segments) ASSERT_TRUE(s.face >= 0 && s.face < surface.numFaces());
  }
  // Limb lines run the length of the limb; torso lines are shorter; the body is mirror-symmetric, so are they.
  EXPECT_GT(length["left_arm_outer"], 30.0);
  EXPECT_GT(length["left_leg_front"], 50.0);
  EXPECT_GT(length["front_midline"], 50.0);
  EXPECT_GT(length["back_midline"], 50.0);
  for (const std::string& n : names) {
    if (n.rfind("left_", 0) != 0) continue;
    const std::string mirror = "right_" + n.substr(5);
    EXPECT_NEAR(length[n], length[mirror], 0.05 * length[n] + 0.5) << n;
  }
  // Arm lines stay on the arm, leg lines on the leg: on the body's left side for left lines.
  const Eigen::Vector4d plane = def.domain.anatomy.sagittalPlane;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i].rfind("left_", 0) != 0) continue;
    for (const FaceSegment& s : set.strokes[i].segments)
      EXPECT_GT(plane.head<3>().dot(surface.position(s.start())) + plane(3), 0.0) << names[i];
  }
}

TEST(DefaultStreamlines, FieldFollowsThemWithinTwoDegrees) {
  const DefaultBody& def = test::defaultBody();
  const Body& surface = def.domain.surface;
  const StrokeSet set = defaultStreamlines(def.domain);
  DirectionFieldSolver solver(surface);
  const DirectionField field = solver.solve(set);
  std::printf("default body: %d faces, %zu strokes, %d back-substitutions, max stroke-face error %.3f deg\n",
              surface.numFaces(), set.strokes.size(), field.iterations, field.maxStrokeErrorDegrees);
  EXPECT_LT(field.maxStrokeErrorDegrees, 2.0);
  // An edit (one stroke removed, then put back) from the previous field: fewer solves, same accuracy.
  StrokeSet less = set;
  less.strokes.erase(less.strokes.begin() + 20);
  const DirectionField edited = solver.solveFrom(less, field);
  const DirectionField restored = solver.solveFrom(set, edited);
  std::printf("edit: %d and %d back-substitutions\n", edited.iterations, restored.iterations);
  EXPECT_LT(edited.maxStrokeErrorDegrees, 2.0);
  EXPECT_LT(restored.maxStrokeErrorDegrees, 2.0);
  EXPECT_LT(edited.iterations, field.iterations);
}

TEST(DefaultStreamlines, AssetLoadsOnTheDefaultBodyAndRebuildsOnOthers) {
  const DefaultBody& def = test::defaultBody();
  const StrokeSet rebuilt = defaultStreamlines(def.domain);
  // Written and read back on this body.
  const std::string path = test::outputPath("default_streamlines.json");
  writeStrokes(path, def.domain.surface, rebuilt);
  EXPECT_EQ(readStrokes(path, def.domain.surface).strokes.size(), rebuilt.strokes.size());
  // The shipped asset, when it matches this template, is the same set of lines.
  if (std::filesystem::exists(defaultStreamlinesPath())) {
    const StrokeSet loaded = loadDefaultStreamlines(def.domain);
    EXPECT_EQ(loaded.strokes.size(), rebuilt.strokes.size());
  }
  // Another body: rebuilt from its own landmarks, so the lines follow its size.
  const DefaultBody& small = test::testBody(BodyPreset::Female, test::BodySize::Small);
  const StrokeSet other = loadDefaultStreamlines(small.domain);
  ASSERT_EQ(other.strokes.size(), rebuilt.strokes.size());
  const std::vector<std::string> names = defaultStreamlineNames();
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] != "left_leg_front") continue;
    const double a = strokeLength(def.domain.surface, rebuilt.strokes[i]);
    const double b = strokeLength(small.domain.surface, other.strokes[i]);
    std::printf("left_leg_front: %.1f cm on the default body, %.1f cm on the small female body\n", a, b);
    EXPECT_LT(b, a);
  }
}

} // namespace
} // namespace stylevo
