#include "core/streamlines/default_streamlines.h"

#include "core/anatomy/anatomy.h"
#include "core/anatomy/garment_domain.h"
#include "core/mesh/bvh.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/surface_path.h"
#include "core/streamlines/direction_field.h"
#include "core/streamlines/strokes_io.h"
#include "support/bodies.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>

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
  // The same edit by solveEdit (multigrid, no back-substitution of A's factor): measured 5 and 4 CG iterations, mean
  // angle to the full solve 0.24° (the full solve's own distance to a converged one: 0.23° mean), 99% of faces within
  // 2°.
  const DirectionField fastLess = solver.solveEdit(less, field);
  const DirectionField fastRestored = solver.solveEdit(set, fastLess);
  Eigen::VectorXd diff = fieldAngleDifferenceDegrees(fastRestored, field);
  std::printf("solveEdit: %d and %d CG iterations, restored vs full solve: mean %.4f max %.3f deg\n",
              fastLess.iterations, fastRestored.iterations, diff.mean(), diff.maxCoeff());
  EXPECT_LT(fastRestored.maxStrokeErrorDegrees, 1e-6);
  EXPECT_LT(diff.mean(), 0.5);
  std::sort(diff.data(), diff.data() + diff.size());
  EXPECT_LT(diff(diff.size() * 99 / 100), 3.0);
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

// The shared real (scanned) body with its detected anatomy and full-suit domain, or null when it is absent.
struct RealBody {
  explicit RealBody(Body loaded)
      : body(std::move(loaded)), anatomy(detectAnatomy(body)),
        domain(makeGarmentDomain(body, anatomy, GarmentKind::FullSuit)) {}
  Body body;
  Anatomy anatomy;
  GarmentDomain domain;
};
const RealBody* realBody() {
  static const std::unique_ptr<RealBody> real = []() -> std::unique_ptr<RealBody> {
    const std::string path = test::sharedBodyPath();
    if (path.empty()) return nullptr;
    return std::make_unique<RealBody>(loadBody(path).body);
  }();
  return real.get();
}

// Lines running the length of an arm or a leg (upper and lower part).
bool isLimbLine(const std::string& name) {
  return name.find("_arm_") != std::string::npos || name.find("_leg_") != std::string::npos;
}

// Every line present and non-empty, on the surface, of a plausible length, on its own side of the sagittal plane;
// the field solved from them follows each within 2 degrees.
void expectPlausibleLines(const GarmentDomain& domain, const StrokeSet& set, const std::string& label) {
  const Body& surface = domain.surface;
  const std::vector<std::string> names = defaultStreamlineNames();
  ASSERT_EQ(set.strokes.size(), names.size()) << label;
  const FaceBvh bvh(surface);
  const Eigen::Vector4d plane = domain.anatomy.sagittalPlane;
  for (size_t i = 0; i < names.size(); ++i) {
    const AnchorStroke& stroke = set.strokes[i];
    ASSERT_FALSE(stroke.segments.empty()) << label << ": " << names[i];
    double worstDistance = 0.0, wrongSide = 0.0;
    const double side = names[i].rfind("left_", 0) == 0 ? 1.0 : names[i].rfind("right_", 0) == 0 ? -1.0 : 0.0;
    for (const FaceSegment& s : stroke.segments) {
      ASSERT_TRUE(s.face >= 0 && s.face < surface.numFaces()) << label << ": " << names[i];
      for (const SurfacePoint& p : {s.start(), s.end()}) {
        const Eigen::Vector3d x = surface.position(p);
        worstDistance = std::max(worstDistance, bvh.closestPoint(x).distance);
        if (side != 0.0) {
          wrongSide = std::max(wrongSide, -side * (plane.head<3>().dot(x) + plane(3)));
        }
      }
    }
    const double length = strokeLength(surface, stroke);
    EXPECT_LT(worstDistance, 1e-6) << label << ": " << names[i];
    EXPECT_LE(wrongSide, 0.0) << label << ": " << names[i] << " crosses the sagittal plane by " << wrongSide << " cm";
    if (isLimbLine(names[i])) {
      EXPECT_GT(length, 20.0) << label << ": " << names[i];
    }
    // Hamstrings cover the back of the thigh only (about half its length: 17-25 cm on these bodies).
    if (names[i].find("hamstring") != std::string::npos) {
      EXPECT_GT(length, 12.0) << label << ": " << names[i];
    }
    EXPECT_GT(length, 4.0) << label << ": " << names[i];
    EXPECT_LT(length, 150.0) << label << ": " << names[i];
  }
  DirectionFieldSolver solver(surface);
  const DirectionField field = solver.solve(set);
  std::printf("%s: %d faces, %zu strokes, max stroke-face error %.3f deg\n", label.c_str(), surface.numFaces(),
              set.strokes.size(), field.maxStrokeErrorDegrees);
  EXPECT_LT(field.maxStrokeErrorDegrees, 2.0) << label;
}

TEST(DefaultStreamlines, AllLinesOnTheRealBody) {
  const RealBody* real = realBody();
  if (!real) GTEST_SKIP() << "shared body absent";
  const StrokeSet set = defaultStreamlines(real->domain);
  expectPlausibleLines(real->domain, set, "real body");
  // The scanned body is nearly mirror-symmetric (its detected armpits and joints are not exactly): so are the lines.
  const std::vector<std::string> names = defaultStreamlineNames();
  std::map<std::string, double> length;
  for (size_t i = 0; i < names.size(); ++i) length[names[i]] = strokeLength(real->domain.surface, set.strokes[i]);
  for (const std::string& n : names) {
    if (n.rfind("left_", 0) != 0) continue;
    const std::string mirror = "right_" + n.substr(5);
    std::printf("  %-20s left %5.1f cm, right %5.1f cm\n", n.substr(5).c_str(), length[n], length[mirror]);
    EXPECT_NEAR(length[n], length[mirror], 0.15 * length[n] + 2.0) << n;
  }
  // The app's path: the shipped asset is for the default body, so this body gets its own lines.
  EXPECT_EQ(loadDefaultStreamlines(real->domain).strokes.size(), set.strokes.size());
}

TEST(DefaultStreamlines, AllLinesOnGeneratedBodiesOfBothPresets) {
  for (BodyPreset preset : {BodyPreset::Male, BodyPreset::Female})
    for (test::BodySize size : {test::BodySize::Small, test::BodySize::Large}) {
      const DefaultBody& b = test::testBody(preset, size);
      const std::string label = std::string(preset == BodyPreset::Male ? "male" : "female") +
                                (size == test::BodySize::Small ? " small" : " large");
      expectPlausibleLines(b.domain, defaultStreamlines(b.domain), label);
    }
}

} // namespace
} // namespace stylevo
