// Landmarks by hand in the app (issue 14): a loaded body whose anatomy detection fails shows the Anatomy panel with
// the failing landmark and its reason; a replayed click (the landmark's Place button, then the body where it is)
// places it; the body is rebuilt with it. Then a replayed click on "Detect again" rebuilds the body keeping the placed
// landmark where it was put and detecting the other ten; the screenshot, taken after that, shows the garment domain
// and the default streamlines. The landmarks saved from the panel name all eleven, the placed one where it was put.
// Runs the app headless under Xvfb.
#include "core/mesh/mesh_loader.h"
#include "support/bodies.h"
#include "support/body_variants.h"
#include "support/cli_run.h"
#include "support/gui_pixels.h"
#include "support/meshes.h"
#include "support/png_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace stylevo;

std::string point(const Eigen::Vector3d& p) {
  char text[96];
  std::snprintf(text, sizeof text, "%.3f,%.3f,%.3f", p.x(), p.y(), p.z());
  return text;
}

TEST(GuiAnatomy, PlacedLandmarkCompletesTheAnatomy) {
  if (!test::onPath("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  // The default body with its left hand replaced by a 6 cm cone, as a low-poly base mesh may end an arm: the left
  // arm neither narrows before its end nor ends in a flat stump, so the left wrist is not found; everything else is.
  const DefaultBody& d = test::defaultBody();
  const Body body =
      test::withoutRegions(d.body, d.anatomy.vertexRegion, {Region::LeftHand}, true, "left_hand_cone", 6.0);
  const std::string obj = test::outputPath("gui_anatomy_no_left_hand.obj");
  saveObj(body, obj);
  const std::string png = test::outputPath("gui_anatomy_placed.png");
  const std::string savedPath = test::outputPath("gui_anatomy_landmarks.json");
  const std::string log = test::outputPath("gui_anatomy_placed.log");
  fs::remove(png);
  fs::remove(savedPath);
  // The designer clicks the end of the arm, 2 cm up from where the generator's wrist joint is (the cut end): the
  // harness clicks where that point inside the arm is seen, so the click lands on the arm's surface in front of it.
  const Skeleton& sk = d.anatomy.skeleton;
  const Eigen::Vector3d wrist = sk.leftWrist + 2.0 * (sk.leftElbow - sk.leftWrist).normalized();
  const int rc = test::runApp("--body " + obj + " --no-default-design --place-landmark left_wrist=" + point(wrist) +
                                  " --detect-again --save-landmarks " + savedPath + " --screenshot " + png +
                                  " --with-ui --size 960x640",
                              log);
  const std::string out = test::readText(log);
  ASSERT_EQ(rc, 0) << out;
  // not usable: missing (the arm does not narrow) or implausible (found at the elbow: too near the shoulder)
  EXPECT_TRUE(out.find("anatomy before: left_wrist missing") != std::string::npos ||
              out.find("anatomy before: left_wrist implausible") != std::string::npos)
      << out;
  EXPECT_NE(out.find("anatomy before: right_wrist detected"), std::string::npos) << out;
  EXPECT_NE(out.find("placed left_wrist by a click"), std::string::npos) << out;
  EXPECT_NE(out.find("anatomy after: left_wrist placed"), std::string::npos) << out;
  // "Detect again": the body rebuilt, the placed wrist kept as placed, the ten others detected (none missing)
  EXPECT_NE(out.find("detected again: the body rebuilt with 1 placed landmarks"), std::string::npos) << out;
  EXPECT_NE(out.find("anatomy again: left_wrist placed confidence"), std::string::npos) << out;
  for (const std::string& n : landmarkNames()) {
    if (n == "left_wrist") continue;
    EXPECT_NE(out.find("anatomy again: " + n + " detected"), std::string::npos) << n << "\n" << out;
  }
  EXPECT_EQ(out.find("anatomy again: left_wrist missing"), std::string::npos) << out;
  EXPECT_NE(out.find("anatomy complete"), std::string::npos) << out;
  // where the click put the wrist (the harness prints it to 0.1 cm): the saved JSON has it there after Detect again
  Eigen::Vector3d clicked = Eigen::Vector3d::Constant(NAN);
  {
    const size_t at = out.find("placed left_wrist by a click at");
    ASSERT_NE(at, std::string::npos) << out;
    const size_t colon = out.find("): (", at);
    ASSERT_NE(colon, std::string::npos) << out;
    ASSERT_EQ(std::sscanf(out.c_str() + colon + 4, "%lf, %lf, %lf", &clicked.x(), &clicked.y(), &clicked.z()), 3);
  }
  // The screenshot: the garment domain (its boundary loops drawn near-white at the neck, wrists and ankles), the
  // default streamlines' strokes (vivid orange) and their traced streamlines (navy) in the viewport (right of the
  // 420-pixel side panel, above the status bar). Without a domain there are none of the three (the same counts on
  // the app's screenshot of this body before the click: 0, 0, 0).
  const test::Image img = test::loadPng(png);
  ASSERT_EQ(img.width, 960) << out;
  int boundary = 0, strokes = 0, streamlines = 0;
  for (int y = 0; y < img.height - 30; ++y)
    for (int x = 430; x < img.width; ++x) {
      const unsigned char* p = img.at(x, y);
      boundary += p[0] > 225 && p[1] > 225 && p[2] > 230 ? 1 : 0;
      strokes += p[0] > 225 && p[1] > 95 && p[1] < 150 && p[2] < 45 ? 1 : 0;
      // navy (41, 51, 76): bluer than the backdrop's grey gradient ever is (its blue exceeds its red by 9-25)
      streamlines += std::abs(p[0] - 41) <= 8 && std::abs(p[1] - 51) <= 8 && p[2] - p[0] >= 28 ? 1 : 0;
    }
  EXPECT_GT(boundary, 60) << "domain boundary";
  EXPECT_GT(strokes, 1000) << "default strokes";
  EXPECT_GT(streamlines, 1500) << "streamlines";
  // The saved landmarks JSON names all eleven, the left wrist where the click put it.
  const auto saved = readLandmarkPositions(savedPath);
  EXPECT_EQ(saved.size(), 11u);
  ASSERT_TRUE(saved.count("left_wrist"));
  EXPECT_LT((saved.at("left_wrist") - wrist).norm(), 6.0); // on the arm's surface in front of the point clicked at
  EXPECT_LT((saved.at("left_wrist") - clicked).norm(), 0.1) << "Detect again moved the placed wrist";
  // the ten detected ones where the generator put them (the body is the default one but for its left hand)
  for (const std::string& n : landmarkNames()) {
    if (n == "left_wrist") continue;
    ASSERT_TRUE(saved.count(n)) << n;
    EXPECT_LT((saved.at(n) - landmarkByName(d.anatomy.landmarks, n).position).norm(), 3.0) << n;
  }
}

} // namespace
