// Bad input to the desktop app ends in a clear message naming the argument or file and the fault, a non-zero exit
// and no screenshot: never a crash. Runs the app headless under Xvfb like gui_screenshot_test.
#include "core/design/curve_network.h"
#include "core/design/design_io.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/primitives.h"
#include "support/cli_run.h"
#include "support/gui_pixels.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

bool haveXvfb() {
  return stylevo::test::onPath("xvfb-run");
}

struct AppRun {
  int exitCode = -1; // the app's exit status; -1 when it did not exit normally (a crash)
  std::string output;
};

AppRun runApp(const std::string& args, const std::string& name) {
  const std::string log = stylevo::test::outputPath(name + ".log");
  const int status = std::system(stylevo::test::appCommand(args, log).c_str());
  AppRun r;
  if (status != -1 && WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  std::ifstream in(log);
  r.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

class GuiErrorsTest : public ::testing::Test {
protected:
  void SetUp() override {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  }
  // Runs the app expecting failure: exit code 1 (not a crash), the words in the output, no PNG.
  void expectFailure(const std::string& args, const std::string& name, const std::vector<std::string>& words) {
    const std::string png = stylevo::test::outputPath(name + ".png");
    fs::remove(png);
    const AppRun r = runApp(args + " --screenshot " + png + " --size 320x240", name);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    for (const std::string& w : words)
      EXPECT_NE(r.output.find(w), std::string::npos) << "missing '" << w << "' in\n" << r.output;
    EXPECT_FALSE(fs::exists(png)) << name;
  }
};

TEST_F(GuiErrorsTest, MalformedArguments) {
  expectFailure("--sphere --size 12x", "gui_err_size", {"--size", "12x"});
  expectFailure("--sphere --view diagonal", "gui_err_view", {"--view", "diagonal"});
  expectFailure("--sphere --sketch 10,20,30", "gui_err_sketch", {"--sketch", "10,20,30"});
  expectFailure("--sphere --frobnicate", "gui_err_unknown", {"--frobnicate"});
}

TEST_F(GuiErrorsTest, MissingAndMalformedBodyFiles) {
  const std::string missing = stylevo::test::outputPath("gui_err_no_such_body.obj");
  fs::remove(missing);
  expectFailure("--body " + missing, "gui_err_missing_body", {missing});
  const std::string garbage = stylevo::test::outputPath("gui_err_garbage.obj");
  writeText(garbage, "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
  expectFailure("--body " + garbage, "gui_err_garbage_body", {garbage});
}

TEST_F(GuiErrorsTest, BadLandmarksFile) {
  // The landmarks JSON of a loaded body (--landmarks; the Anatomy panel's Load reads the same way): a landmark name
  // that does not exist is refused naming the file and the landmark.
  const std::string body = stylevo::test::outputPath("gui_err_landmarks_body.obj");
  stylevo::saveObj(stylevo::makeSphere(20.0, 3.0), body);
  const std::string bad = stylevo::test::outputPath("gui_err_landmarks.json");
  writeText(bad, R"({"units":"cm","landmarks":{"left_elbow":[0,1,2]}})");
  expectFailure("--body " + body + " --landmarks " + bad, "gui_err_bad_landmarks", {bad, "left_elbow"});
}

TEST_F(GuiErrorsTest, StrokesAndDesignsForAnotherBody) {
  // Files made on a coarser sphere than the app's (--sphere is radius 30 cm, 1.2 cm edges): wrong fingerprint.
  const stylevo::Body other = stylevo::makeSphere(30.0, 3.0);
  const std::string strokes = stylevo::test::outputPath("gui_err_other_strokes.json");
  writeText(strokes, "{\"format\": \"stylevo-streamlines\", \"version\": 1}");
  expectFailure("--sphere --streamlines " + strokes, "gui_err_bad_strokes", {strokes});

  stylevo::Design design;
  stylevo::SurfacePolyline seg{{0, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}};
  design.curves = stylevo::CurveNetwork::fromPolylines(other, {seg});
  const std::string designPath = stylevo::test::outputPath("gui_err_other_design.json");
  stylevo::writeDesign(designPath, design, other);
  expectFailure("--sphere --design " + designPath, "gui_err_other_design", {designPath});
}

} // namespace
