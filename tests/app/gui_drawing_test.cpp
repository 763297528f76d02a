// The styling-curve drawing tool (app/gui/curve_drawing.h, draw_panel.h) driven by replayed left clicks in the
// viewport, through the same gesture code as the mouse: on the default body with the princess_lines exemplar open, a
// curve clicked from one front princess line, across the chest, to the other snaps onto both (two T junctions), the
// front panel is cut in two, and the saved design reloads (stylevo-cli score) with the same junctions and F. The same
// run makes the drawn design's size run (S, M, L, XL side by side in the Size run window).
// The click positions are found in a first screenshot of the exemplar: the crimson curve pixels on a chest row.
#include "support/cli_run.h"
#include "support/gui_pixels.h"
#include "support/meshes.h"
#include "support/png_image.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <string>
#include <vector>

namespace {

using stylevo::test::Image;
using stylevo::test::isCurveColor;
using stylevo::test::loadPng;
using stylevo::test::readText;
using stylevo::test::runApp;

// Runs of curve-coloured pixels on row y between x0 and x1: their centres.
std::vector<int> curveRuns(const Image& img, int y, int x0, int x1) {
  std::vector<int> centres;
  int start = -1;
  for (int x = x0; x <= x1; ++x) {
    const bool c = x < x1 && isCurveColor(img.at(x, y));
    if (c && start < 0) start = x;
    if (!c && start >= 0) centres.push_back((start + x - 1) / 2), start = -1;
  }
  return centres;
}

TEST(GuiDrawing, ClickedCurveSnapsOntoTwoCurvesTheSavedDesignScoresTheSameAndSizesRun) {
  if (!stylevo::test::onPath("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string base = stylevo::test::outputPath("gui_drawing_base.png");
  const std::string png = stylevo::test::outputPath("gui_drawing.png");
  const std::string log = stylevo::test::outputPath("gui_drawing.log");
  const std::string saved = stylevo::test::outputPath("gui_drawing_design.json");
  const std::string common = "--exemplar princess_lines --with-ui --size 1600x1000 ";
  ASSERT_EQ(runApp(common + "--screenshot " + base, log), 0) << "see " << log;
  const std::regex panelsRe(R"(design exemplar princess_lines: (\d+) curves, (\d+) panels)");
  std::smatch m;
  std::string out = readText(log);
  ASSERT_TRUE(std::regex_search(out, m, panelsRe)) << out;
  const int baseCurves = std::stoi(m[1]), basePanels = std::stoi(m[2]);

  // The front princess lines either side of the viewport's centre line (the body's midline in the front view).
  const Image img = loadPng(base);
  ASSERT_EQ(img.width, 1600);
  const int centre = 420 + (1600 - 420) / 2; // the side panel is 420 px wide
  int row = -1, left = -1, right = -1;
  for (int y = 320; y < 460 && row < 0; y += 4) {
    int l = -1, r = -1;
    for (int x : curveRuns(img, y, centre - 150, centre + 150)) {
      if (x < centre - 15) l = x; // the nearest run left of the centre
      if (x > centre + 15 && r < 0) r = x;
    }
    if (l >= 0 && r >= 0) row = y, left = l, right = r;
  }
  ASSERT_GE(row, 0) << "no chest row with a princess line each side of the centre in " << base;

  // Each click 4 px off a line, inside the 8 px snap tolerance; the middle one a little higher.
  const std::string clicks = std::to_string(left + 4) + "," + std::to_string(row) + "," + std::to_string(centre) + "," +
                             std::to_string(row - 20) + "," + std::to_string(right - 4) + "," + std::to_string(row);
  ASSERT_EQ(runApp(common + "--draw " + clicks + " --save-drawn " + saved + " --size-run --screenshot " + png, log), 0)
      << "see " << log;
  out = readText(log);
  const std::regex startRe(
      R"(drawing started: (\d+) sketch curves, \d+ points; network (\d+) curves, (\d+) junctions)");
  ASSERT_TRUE(std::regex_search(out, m, startRe)) << out;
  const int startSketch = std::stoi(m[1]), startJunctions = std::stoi(m[3]);
  EXPECT_EQ(std::stoi(m[2]), baseCurves) << "an unedited drawing is the design's own network";
  const std::regex drawnRe(R"(drawn design: (\d+) sketch curves, (\d+) points; network (\d+) curves, (\d+) junctions, )"
                           R"((\d+) free ends, (\d+) boundary ends, (\d+) panels, F (-?[0-9.]+))");
  ASSERT_TRUE(std::regex_search(out, m, drawnRe)) << out;
  EXPECT_EQ(std::stoi(m[1]), startSketch + 1) << "one curve drawn";
  const int junctions = std::stoi(m[4]), freeEnds = std::stoi(m[5]), panels = std::stoi(m[7]);
  const double F = std::stod(m[8]);
  EXPECT_EQ(junctions, startJunctions + 2) << "both ends snapped onto a princess line: " << out;
  EXPECT_EQ(freeEnds, 0);
  EXPECT_EQ(panels, basePanels + 1) << "the front panel is cut in two";
  EXPECT_GT(F, 0.0);

  // The saved design reloads on the same body with the same junction graph and F.
  const auto score = stylevo::test::runCli("score " + saved);
  ASSERT_EQ(score.exitCode, 0) << score.out;
  const nlohmann::json j = nlohmann::json::parse(score.out.substr(score.out.find('{')));
  EXPECT_EQ(j.at("junctions").get<int>(), junctions);
  EXPECT_EQ(j.at("free_ends").get<int>(), 0);
  EXPECT_NEAR(j.at("F").get<double>(), F, 1e-4);
  // The file says it is the drawn design, with the F it was scored with.
  const nlohmann::json file = nlohmann::json::parse(readText(saved));
  EXPECT_EQ(file.at("name").get<std::string>(), "drawn");
  EXPECT_NEAR(file.at("fitness").get<double>(), F, 1e-4);

  // The drawing tool's sketch lines (cyan) are on the screenshot, on the chest row between the two lines.
  const Image drawn = loadPng(png);
  ASSERT_EQ(drawn.width, 1600);
  int cyan = 0;
  for (int y = row - 40; y <= row + 20; ++y)
    for (int x = left - 10; x <= right + 10; ++x) {
      const unsigned char* p = drawn.at(x, y);
      cyan += p[2] > 170 && p[1] > 150 && p[0] < 120;
    }
  EXPECT_GT(cyan, 40) << "drawing overlay pixels near the chest in " << png;

  // The size run of the drawn design (the Size run window): S, M, L, XL side by side, each thumbnail with panel
  // colours; the same panels at every size, F re-scored on each body, and size M is the default body itself.
  const std::regex cellRe(R"(size cell (\S+): (\d+) (\d+) (\d+) (\d+) F=(-?[0-9.]+) panels=(\d+) height=([0-9.]+))");
  std::vector<std::smatch> sizes;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), cellRe); it != std::sregex_iterator(); ++it)
    sizes.push_back(*it);
  ASSERT_EQ(sizes.size(), 4u) << out;
  for (size_t i = 0; i < sizes.size(); ++i) {
    const std::smatch& c = sizes[i];
    SCOPED_TRACE(c[1].str());
    EXPECT_EQ(std::stoi(c[7]), panels) << "the drawn design's panels at every size";
    EXPECT_GT(std::stod(c[6]), 0.0);
    if (i > 0) {
      EXPECT_GT(std::stod(c[8]), std::stod(sizes[i - 1][8]));
    }
    const int x0 = std::stoi(c[2]), y0 = std::stoi(c[3]), x1 = std::stoi(c[4]), y1 = std::stoi(c[5]);
    ASSERT_GT(x1 - x0, 100);
    ASSERT_LE(x1, drawn.width);
    ASSERT_LE(y1, drawn.height);
    int panelPixels = 0;
    for (int y = y0 + 2; y < y1 - 2; ++y)
      for (int x = x0 + 2; x < x1 - 2; ++x) panelPixels += stylevo::test::isPanelColor(drawn.at(x, y));
    EXPECT_GT(panelPixels, (x1 - x0) * (y1 - y0) / 40) << "panel colours in the thumbnail";
  }
  EXPECT_EQ(sizes[1][1].str(), "M");
  EXPECT_NEAR(std::stod(sizes[1][6]), F, 1e-4) << "size M is the default body the design was drawn on";
}

} // namespace
