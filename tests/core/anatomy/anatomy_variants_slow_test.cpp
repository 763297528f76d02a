// Anatomy detection on generated bodies handed over as other tools would: arms re-posed from 20 degrees to a T-pose,
// rotated to other axis conventions (facing -Z or +X, Z up), decimated to a 5 cm base mesh or subdivided to 0.3 cm
// and then remeshed to the work scale as a loaded body is (LoadOptions::remeshToWorkScale), male and female; cut
// open or capped at the neck, wrists or ankles (without head, hands or feet), and the shared real bodies so cut
// (the A-pose capped flat at the neck and ankles, the T-pose open there)
// (their landmarks detected whole are the reference; skipped when absent), whose full-suit domains must still
// have their 5 loops. A T-pose without head and feet (shorter than its span) lying along Z is saved to an OBJ
// and loaded through loadBody, which must stand it up as detection would. Every
// landmark must come back within 3 cm of where the generator put it (carried through the variant) and pass the
// plausibility checks against the body's height; corrupted landmarks must fail with an error naming them.
//
// The variants are built once for the executable (one ctest entry, tests/CMakeLists.txt): the generated bodies,
// the re-posing, decimation, subdivision and remeshing take most of its time.
#include "core/anatomy/anatomy.h"
#include "core/anatomy/anatomy_report.h"
#include "core/anatomy/garment_domain.h"
#include "core/anatomy/landmark_check.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/remesh.h"
#include "core/util/error.h"
#include "support/bodies.h"
#include "support/body_variants.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace stylevo {
namespace {

const auto convention = test::axisConvention; // rotations to other axis conventions
const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();

// The loader's remeshing of a body outside the work scale (mesh_loader.cpp: RemeshOptions with the target edge).
Body toWorkScale(const Body& b) {
  RemeshOptions ro;
  ro.targetEdge = 1.0;
  return remesh(b, ro);
}

struct Case {
  std::string name;
  test::BodyVariant variant;
  Eigen::Vector3d up, front; // the body's frame after the rotation
  bool open = false;         // cut open somewhere: the full-suit domain is checked too
  bool skip = false;         // a shared real body that is absent
  std::string loadedUp = {}; // saved to a file and loaded (loadBody): the file axis the loader must stand up
  double heightBySpan = 0;   // then: the body's height over its arm span as saved
};

// The variants in the order cases() builds them (test names without building anything).
const std::vector<std::string>& caseNames() {
  static const std::vector<std::string> n = {
      "male_arms20_facing_-z", "male_arms60_z_up", "male_tpose_facing_+x", "male_decimated_5cm_remeshed",
      "female_arms30_facing_-z", "female_arms45_z_up", "female_tpose_z_up_facing_+x", "female_decimated_5cm_remeshed",
      "male_subdivided_0.3cm_remeshed", "female_decimated_5cm_kept",
      // cut open (or capped) where a tool leaves a part off
      "male_feet_open_facing_-z", "female_feet_capped_z_up", "male_tpose_head_feet_open_loaded",
      "female_arms30_wrists_open", "male_hands_capped_z_up_facing_+x", "female_tpose_head_hands_feet_open",
      // the shared real bodies (skipped when absent), cut open the same way
      "real_a_pose_head_feet_capped", "real_t_pose_neck_feet_open_z_up"};
  return n;
}

const std::vector<Region> kHead = {Region::Head, Region::Neck}, kHands = {Region::LeftHand, Region::RightHand},
                          kFeet = {Region::LeftFoot, Region::RightFoot};
std::vector<Region> join(std::initializer_list<std::vector<Region>> parts) {
  std::vector<Region> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

struct RealBody {
  Body body;
  Anatomy anatomy;
};
// The shared real body at `file` (../shared/bodies) and its anatomy, or nothing when absent.
std::optional<RealBody> realBody(const std::string& file) {
  const std::string path = std::string(STYLEVO_SHARED_BODIES_DIR) + "/" + file;
  if (!std::ifstream(path).good()) return std::nullopt;
  LoadedBody l = loadBody(path);
  Anatomy a = detectAnatomy(l.body);
  return RealBody{std::move(l.body), std::move(a)};
}

// Every variant, built on first use.
const std::vector<Case>& cases() {
  static const std::vector<Case> all = [] {
    std::vector<Case> v;
    auto add = [&](const std::string& name, test::BodyVariant b, const Eigen::Matrix3d& R) {
      v.push_back({name, test::rotated(b.body, b.landmarks, R, name), R.col(1), R.col(2)});
    };
    const Eigen::Matrix3d faceMinusZ = convention(-X, Y, -Z), facePlusX = convention(-Z, Y, X),
                          zUp = convention(X, Z, -Y), zUpFacePlusX = convention(Y, Z, X);
    std::optional<Body> femaleCoarse, maleWork;
    for (BodyPreset p : {BodyPreset::Male, BodyPreset::Female}) {
      const DefaultBody& src = test::testBody(p);
      const std::string pn = presetName(p);
      const bool male = p == BodyPreset::Male;
      add(pn + (male ? "_arms20_facing_-z" : "_arms30_facing_-z"),
          test::armsAt(src.body, src.anatomy, male ? 20.0 : 30.0), faceMinusZ);
      add(pn + (male ? "_arms60_z_up" : "_arms45_z_up"), test::armsAt(src.body, src.anatomy, male ? 60.0 : 45.0), zUp);
      add(pn + (male ? "_tpose_facing_+x" : "_tpose_z_up_facing_+x"), test::armsAt(src.body, src.anatomy, 90.0),
          male ? facePlusX : zUpFacePlusX);
      // a 5 cm base mesh (about 850 vertices), remeshed to 1 cm on loading (the female's also kept as it is, below)
      Body coarse = test::decimated(src.body, 850);
      Body work = toWorkScale(coarse);
      add(pn + "_decimated_5cm_remeshed", {work.copy(), src.anatomy.landmarks}, male ? zUpFacePlusX : facePlusX);
      if (!male) femaleCoarse.emplace(std::move(coarse));
      if (male) maleWork.emplace(std::move(work));
    }
    // a 0.34 cm mesh (the male's 1 cm work mesh above, every triangle split into 9: half the faces of splitting the
    // generated body's, at the same scale), remeshed to 1 cm on loading; and a 5 cm mesh kept as it is
    const DefaultBody& male = test::testBody(BodyPreset::Male);
    add("male_subdivided_0.3cm_remeshed", {toWorkScale(test::subdivided(*maleWork, 3)), male.anatomy.landmarks},
        faceMinusZ);
    add("female_decimated_5cm_kept", {std::move(*femaleCoarse), test::testBody(BodyPreset::Female).anatomy.landmarks},
        zUp);
    // the body without some of its parts (cut off along the generator's own cut loops), open or capped flat
    auto cut = [&](const std::string& name, const Anatomy& src, const test::BodyVariant& b,
                   const std::vector<Region>& removed, bool capped, const Eigen::Matrix3d& R) {
      add(name, {test::withoutRegions(b.body, src.vertexRegion, removed, capped, name), b.landmarks}, R);
      v.back().open = !capped; // (a capped stump's cut is an ordinary one: the domain is checked on open bodies)
    };
    const DefaultBody& female = test::testBody(BodyPreset::Female);
    const test::BodyVariant maleAsIs{male.body.copy(), male.anatomy.landmarks},
        femaleAsIs{female.body.copy(), female.anatomy.landmarks};
    cut("male_feet_open_facing_-z", male.anatomy, maleAsIs, kFeet, false, faceMinusZ);
    cut("female_feet_capped_z_up", female.anatomy, femaleAsIs, kFeet, true, zUp);
    // shorter than its arm span (by a fifth) and lying along Z, facing +X, saved and loaded as a file: the loader
    // stands it up by the rule detection uses (chooseUpAxis), and the landmarks go where the loader's transform
    // takes them
    cut("male_tpose_head_feet_open_loaded", male.anatomy, test::armsAt(male.body, male.anatomy, 90.0),
        join({kHead, kFeet}), false, zUpFacePlusX);
    {
      Case& c = v.back();
      const Eigen::Vector3d ext =
          c.variant.body.positions().colwise().maxCoeff() - c.variant.body.positions().colwise().minCoeff();
      c.heightBySpan = ext.z() / ext.y();
      const std::string path = test::outputPath(c.name + ".obj");
      saveObj(c.variant.body, path);
      LoadedBody l = loadBody(path);
      const Eigen::Matrix3d& R = l.report.normalization.rotation;
      for (const auto& n : landmarkNames()) {
        Landmark& x = landmarkByName(c.variant.landmarks, n);
        x.position = l.report.normalization.scale * R * x.position;
      }
      c.variant.body = std::move(l.body);
      c.loadedUp = l.report.normalization.upAxis;
      c.up = R * c.up;
      c.front = R * c.front;
    }
    cut("female_arms30_wrists_open", female.anatomy, test::armsAt(female.body, female.anatomy, 30.0), kHands, false,
        Eigen::Matrix3d::Identity());
    cut("male_hands_capped_z_up_facing_+x", male.anatomy, maleAsIs, kHands, true, zUpFacePlusX);
    cut("female_tpose_head_hands_feet_open", female.anatomy, test::armsAt(female.body, female.anatomy, 90.0),
        join({kHead, kHands, kFeet}), false, Eigen::Matrix3d::Identity());
    // the real bodies: the landmarks detected on them whole are the reference
    int real = 0;
    for (const char* file : {"garmentcode_mean_male.obj", "garmentcode_mean_all_tpose.obj"}) {
      const std::string name = caseNames()[v.size()];
      if (std::optional<RealBody> r = realBody(file)) {
        const test::BodyVariant whole{r->body.copy(), r->anatomy.landmarks};
        if (real == 0) // capped flat at the neck: the cap tilts like the neck's end (headlessNeck keeps off it)
          cut(name, r->anatomy, whole, join({kHead, kFeet}), true, Eigen::Matrix3d::Identity());
        else
          cut(name, r->anatomy, whole, join({kHead, kFeet}), false, zUp);
      } else {
        v.push_back({name, {male.body.copy(), male.anatomy.landmarks}, Y, Z, true, true});
      }
      ++real;
    }
    return v;
  }();
  return all;
}

class AnatomyVariants : public ::testing::TestWithParam<int> {};

TEST_P(AnatomyVariants, LandmarksComeBackPlausible) {
  const Case& c = cases()[static_cast<size_t>(GetParam())];
  ASSERT_EQ(c.name, caseNames()[static_cast<size_t>(GetParam())]);
  SCOPED_TRACE(c.name);
  const Body& b = c.variant.body;
  if (c.skip) GTEST_SKIP() << "../shared/bodies is absent";
  Anatomy a;
  ASSERT_NO_THROW(a = detectAnatomy(b)) << c.name;
  if (!c.loadedUp.empty()) {
    // the loader stood it up (+Z became +Y) although its span is the longest extent by a fifth (more than the old
    // 20 % rule let compete)
    EXPECT_EQ(c.loadedUp, "+Z");
    EXPECT_LT(c.heightBySpan, 0.8);
    EXPECT_GT(c.up.y(), 0.99);
    std::printf("%s: height / span %.3f as saved, loaded with +Z up\n", c.name.c_str(), c.heightBySpan);
  }
  EXPECT_GT(a.up.dot(c.up), 0.99);
  EXPECT_GT(a.front.dot(c.front), 0.99);
  double worst = 0;
  for (const auto& n : landmarkNames()) {
    const double e = (landmarkByName(a.landmarks, n).position - landmarkByName(c.variant.landmarks, n).position).norm();
    worst = std::max(worst, e);
    EXPECT_LT(e, 3.0) << n << " detected at " << landmarkByName(a.landmarks, n).position.transpose()
                      << ", generated at " << landmarkByName(c.variant.landmarks, n).position.transpose();
  }
  double lowest = 1.0;
  for (const LandmarkCheck& k : checkLandmarks(b, a)) {
    EXPECT_TRUE(k.plausible) << k.name << ": " << k.fault;
    EXPECT_GE(k.confidence, 0.0);
    EXPECT_LE(k.confidence, 1.0);
    lowest = std::min(lowest, k.confidence);
  }
  // D_s within the plausible range and close to the generated one
  const double H = (b.positions() * a.up).maxCoeff() - (b.positions() * a.up).minCoeff();
  const double dsWant = (c.variant.landmarks.leftShoulder.position - c.variant.landmarks.rightShoulder.position).norm();
  EXPECT_NEAR(a.shoulderWidth, dsWant, 3.0);
  const double stature = a.stature > 0 ? a.stature : H; // a body without head or feet: its estimated stature
  EXPECT_GT(a.shoulderWidth, 0.18 * stature);
  EXPECT_LT(a.shoulderWidth, 0.27 * stature);
  // a body cut open: the garment domain's cuts run inside its openings (the full suit's 5 loops, not the holes)
  int loops = -1;
  if (c.open) {
    try {
      loops = countBoundaryLoops(makeGarmentDomain(b, a, GarmentKind::FullSuit).surface);
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
    EXPECT_EQ(loops, 5);
  }
  std::printf("%-38s %6d vertices, mean edge %.2f cm: worst landmark %.2f cm, lowest confidence %.2f, D_s %.1f cm, "
              "stature %.1f cm, domain loops %d\n",
              c.name.c_str(), b.numVertices(), b.meanEdgeLength(), worst, lowest, a.shoulderWidth, stature, loops);
}

INSTANTIATE_TEST_SUITE_P(Bodies, AnatomyVariants, ::testing::Range(0, 18), [](const ::testing::TestParamInfo<int>& i) {
  std::string n = caseNames()[static_cast<size_t>(i.param)];
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

// Landmarks given by hand go through the same checks: each corruption fails with an error naming the landmark.
TEST(AnatomyVariantsPlausibility, CorruptedLandmarksAreNamed) {
  const DefaultBody& src = test::testBody(BodyPreset::Male);
  struct Corruption {
    const char* expect;
    std::function<void(Landmarks&)> apply;
  };
  const std::vector<Corruption> corruptions = {
      // the A-pose: the shoulder points pulled in to the armpits (D_s 0.15 x the height)
      {"left_shoulder",
       [](Landmarks& l) {
         l.leftShoulder.position.x() = 0.65 * l.leftShoulder.position.x();
         l.rightShoulder.position.x() = 0.65 * l.rightShoulder.position.x();
       }},
      {"crotch", [](Landmarks& l) { l.crotch.position.y() -= 25.0; }},            // at the knees
      {"right_armpit", [](Landmarks& l) { l.rightArmpit.position.y() += 30.0; }}, // above the shoulder
      {"left_armpit", [](Landmarks& l) { l.leftArmpit.position.y() -= 25.0; }},   // under the chest line
      {"right_wrist", [](Landmarks& l) { l.rightWrist = l.rightArmpit; }},        // not at the arm's end
      {"left_wrist", [&](Landmarks& l) { l.leftWrist.position = src.anatomy.skeleton.leftElbow; }}, // at the elbow
      {"left_ankle", [](Landmarks& l) { l.leftAnkle.position.y() += 40.0; }},                       // at the knee
  };
  for (const Corruption& c : corruptions) {
    SCOPED_TRACE(c.expect);
    Landmarks l = src.anatomy.landmarks;
    c.apply(l);
    const std::vector<LandmarkCheck> checks = checkLandmarks(src.body, src.anatomy, l);
    bool named = false;
    for (const auto& k : checks)
      if (k.name == c.expect) {
        named = true;
        EXPECT_FALSE(k.plausible);
        EXPECT_EQ(k.confidence, 0.0);
      }
    EXPECT_TRUE(named);
    // detection itself refuses them (each refusal runs the frame and skeleton estimates: one is enough)
    if (&c != &corruptions[0]) continue;
    AnatomyOptions o;
    o.landmarks = PartialLandmarks::of(l);
    try {
      detectAnatomy(src.body, o);
      ADD_FAILURE() << "expected an Error naming " << c.expect;
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.expect), std::string::npos) << what;
      EXPECT_NE(what.find("implausible"), std::string::npos) << what;
    }
  }
  // the generated landmarks themselves pass, every one with a high confidence
  for (const auto& k : checkLandmarks(src.body, src.anatomy)) {
    EXPECT_TRUE(k.plausible) << k.name << ": " << k.fault;
    EXPECT_GT(k.confidence, 0.5) << k.name;
  }
  // and the report carries the checks
  const nlohmann::json j = anatomyReportJson(src.body, src.anatomy);
  for (const auto& n : landmarkNames()) EXPECT_TRUE(j["landmark_checks"][n]["plausible"].get<bool>()) << n;
}

} // namespace
} // namespace stylevo
