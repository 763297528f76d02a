// Live measurements in the desktop app (app/gui/viewer.h): `--measure name=value` moves the generated body through
// the same background preview job a dragged slider uses, and `--measure-rebuild` then rebuilds the body as a
// released slider does. Runs the app headless under Xvfb and compares its screenshots with the default body's
// (same camera): the torso is wider at chest height, the legs are not, and the default strokes and the exemplar
// design are still drawn, moved onto the wider chest.
#include "support/cli_run.h"
#include "support/gui_pixels.h"
#include "support/meshes.h"
#include "support/png_image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

using stylevo::test::Image;
using stylevo::test::loadPng;

struct Shot {
  int exitCode = -1;
  std::string log;
  Image image;
};

constexpr int kWidth = 600, kHeight = 800;

Shot shoot(const std::string& args, const std::string& name) {
  const std::string png = stylevo::test::outputPath(name + ".png");
  const std::string log = stylevo::test::outputPath(name + ".log");
  fs::remove(png);
  const int status = std::system(stylevo::test::appCommand(args + " --screenshot " + png + " --view front --size " +
                                                               std::to_string(kWidth) + "x" + std::to_string(kHeight),
                                                           log)
                                     .c_str());
  Shot s;
  if (status != -1 && WIFEXITED(status)) s.exitCode = WEXITSTATUS(status);
  std::ifstream in(log);
  s.log.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  s.image = loadPng(png);
  return s;
}

int difference(const unsigned char* a, const unsigned char* b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}
// Design curves are unlit crimson (204, 13, 41) (app/gui/viewer.cpp), strokes vivid orange (255, 122, 13).
bool isCurveColor(const unsigned char* p) {
  return p[0] > 175 && p[1] < 40 && p[2] > 20 && p[2] < 70;
}
bool isStrokeColor(const unsigned char* p) {
  return p[0] > 225 && p[1] > 95 && p[1] < 150 && p[2] < 45;
}
bool isBody(const Image& img, int x, int y) {
  return difference(img.at(x, y), img.at(2, y)) > 40; // the backdrop is a vertical gradient: compare in the row
}

// The run of body pixels in row y around the image's centre column, [left, right): it may cross gaps of up to 8
// pixels (the dark streamlines beside a stroke look like backdrop), so it is the torso's outline in that row.
std::pair<int, int> centreRun(const Image& img, int y) {
  constexpr int kGap = 8;
  auto bodyNear = [&](int x, int step) {
    for (int k = 0; k <= kGap; ++k)
      if (x + step * k >= 0 && x + step * k < img.width && isBody(img, x + step * k, y)) return true;
    return false;
  };
  int l = img.width / 2, r = img.width / 2;
  while (l > 0 && bodyNear(l - 1, -1)) --l;
  while (r < img.width && bodyNear(r, 1)) ++r;
  return {l, r};
}

int count(const Image& img, bool (*pred)(const unsigned char*)) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += pred(img.at(x, y)) ? 1 : 0;
  return n;
}

// The first integer captured by `pattern` in the log, or -1.
int logNumber(const std::string& log, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex(pattern))) return -1;
  return std::stoi(m[1].str());
}

class GuiLiveMeasurementsTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    if (!stylevo::test::onPath("xvfb-run")) return;
    defaultShot_ = new Shot(shoot("", "gui_live_default"));
  }
  static void TearDownTestSuite() {
    delete defaultShot_;
    defaultShot_ = nullptr;
  }
  void SetUp() override {
    if (!stylevo::test::onPath("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
    ASSERT_EQ(defaultShot_->exitCode, 0) << defaultShot_->log;
    ASSERT_EQ(defaultShot_->image.width, kWidth);
  }

  // The changed body against the default one, same camera: wider somewhere in the upper torso (chest) band, the
  // same width along the legs, and design curves drawn outside the default torso at chest height (the curves
  // moved with the surface).
  static void expectWiderChest(const Image& img, const std::string& what) {
    const Image& base = defaultShot_->image;
    ASSERT_EQ(img.width, kWidth) << what;
    int widest = 0, widestRow = -1, curvesOutside = 0;
    int narrower = 0;
    for (int y = kHeight * 35 / 100; y < kHeight * 42 / 100; ++y) {
      const auto [bl, br] = centreRun(base, y);
      const auto [l, r] = centreRun(img, y);
      // Where an arm touches the torso (the armpit of the wider chest) the run is no torso width.
      if (br - bl > kWidth * 4 / 10 || r - l > kWidth * 4 / 10) continue;
      if ((r - l) - (br - bl) > widest) widest = (r - l) - (br - bl), widestRow = y;
      narrower += (r - l) < (br - bl) - 3 ? 1 : 0;
      for (int x = l; x < r; ++x)
        if ((x < bl || x >= br) && isCurveColor(img.at(x, y))) ++curvesOutside;
    }
    // 98 -> 115 cm of girth is ~5 cm more width; the figure is ~700 px for 175 cm (~4 px / cm).
    EXPECT_GE(widest, 10) << what << ": torso not wider at chest height";
    EXPECT_EQ(narrower, 0) << what << ": torso narrower than the default somewhere at chest height";
    std::cout << what << ": torso " << widest << " px wider at row " << widestRow << ", " << curvesOutside
              << " curve pixels outside the default torso\n";
    EXPECT_GT(curvesOutside, 5) << what << ": no design curve on the widened chest";
    // The legs (thighs to ankles) keep their outline: the outermost body pixels of each row stay put.
    int legRows = 0, legSame = 0;
    for (int y = kHeight * 60 / 100; y < kHeight * 85 / 100; y += 4) {
      auto outline = [&](const Image& im) {
        int l = 0, r = kWidth - 1;
        while (l < r && !isBody(im, l, y)) ++l;
        while (r > l && !isBody(im, r, y)) --r;
        return std::pair<int, int>(l, r);
      };
      const auto [bl, br] = outline(base);
      const auto [l, r] = outline(img);
      ++legRows;
      legSame += std::abs(l - bl) <= 2 && std::abs(r - br) <= 2 ? 1 : 0;
    }
    EXPECT_GE(legSame, legRows * 9 / 10) << what << ": the legs changed";
    // The design and the strokes are still drawn in full.
    const int baseCurves = count(base, isCurveColor), curves = count(img, isCurveColor);
    EXPECT_GT(curves, 500) << what;
    EXPECT_GT(curves, baseCurves * 8 / 10) << what;
    EXPECT_GT(count(img, isStrokeColor), count(base, isStrokeColor) * 8 / 10) << what;
  }

  static Shot* defaultShot_;
};

Shot* GuiLiveMeasurementsTest::defaultShot_ = nullptr;

TEST_F(GuiLiveMeasurementsTest, PreviewWidensTheChestAndMovesTheDesign) {
  const Shot s = shoot("--measure chest=115", "gui_live_chest");
  ASSERT_EQ(s.exitCode, 0) << s.log;
  // The preview came back with its measured value and moved every stroke and design curve of the default scene.
  const int strokes = logNumber(defaultShot_->log, "default streamlines: (\\d+) strokes");
  const int curves = logNumber(defaultShot_->log, "design exemplar chest_yoke[^\\n]*: (\\d+) curves");
  ASSERT_GT(strokes, 0) << defaultShot_->log;
  ASSERT_GT(curves, 0) << defaultShot_->log;
  EXPECT_NE(s.log.find("preview: chest 115.0 (measured 11"), std::string::npos) << s.log;
  EXPECT_EQ(s.log.find("rebuilt"), std::string::npos) << s.log;
  EXPECT_EQ(logNumber(s.log, "moved (\\d+) strokes"), strokes) << s.log;
  EXPECT_EQ(logNumber(s.log, "streamlines, (\\d+) design curves"), curves) << s.log;
  expectWiderChest(s.image, "preview");
}

// A drag in three steps, each one also a release: rebuilds queue behind the running one (newest wins) while
// previews run beside them; at the end the body is rebuilt at the last values with the strokes and the design.
TEST_F(GuiLiveMeasurementsTest, RebuildKeepsStrokesAndDesign) {
  const Shot s =
      shoot("--measure chest=105 --measure chest=110 --measure chest=115 --measure-rebuild", "gui_live_rebuild");
  ASSERT_EQ(s.exitCode, 0) << s.log;
  const int strokes = logNumber(defaultShot_->log, "default streamlines: (\\d+) strokes");
  const int curves = logNumber(defaultShot_->log, "design exemplar chest_yoke[^\\n]*: (\\d+) curves");
  // Same connectivity: the strokes and the open design carry over (not reloaded), and the field is solved again.
  EXPECT_NE(s.log.find("rebuilt: chest 115.0 (measured 11"), std::string::npos) << s.log;
  EXPECT_EQ(logNumber(s.log, "kept (\\d+) strokes"), strokes) << s.log;
  EXPECT_GT(logNumber(s.log, "kept \\d+ strokes, (\\d+) streamlines"), 0) << s.log;
  EXPECT_EQ(logNumber(s.log, "streamlines, (\\d+) design curves \\(exemplar chest_yoke"), curves) << s.log;
  const std::string loaded = "default streamlines: " + std::to_string(strokes) + " strokes";
  EXPECT_EQ(s.log.find(loaded, s.log.find(loaded) + 1), std::string::npos)
      << "the strokes were reloaded instead of carried over:\n"
      << s.log;
  expectWiderChest(s.image, "rebuild");
}

TEST_F(GuiLiveMeasurementsTest, BadMeasureArgumentsFailWithAMessage) {
  for (const auto& [args, words] :
       std::vector<std::pair<std::string, std::string>>{{"--measure girth=100", "unknown measurement 'girth'"},
                                                        {"--measure chest=wide", "'chest=wide' does not give a number"},
                                                        {"--measure chest", "'chest' is not name=value"},
                                                        {"--sphere --measure chest=110", "needs a generated body"},
                                                        {"--measure height=400", "height"}}) {
    const Shot s = shoot(args, "gui_live_bad");
    EXPECT_EQ(s.exitCode, 1) << args << "\n" << s.log;
    EXPECT_NE(s.log.find(words), std::string::npos) << args << "\n" << s.log;
    EXPECT_EQ(s.image.width, 0) << args << ": wrote a screenshot";
  }
}

} // namespace
