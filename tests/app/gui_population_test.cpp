// The population grid (app/gui/population_panel.h, thumbnails.h): `stylevo --grid --screenshot` on the default
// body shows the ten exemplars as offscreen-rendered thumbnails, each with panel colours and curve colour inside
// its cell; a replayed click on a thumbnail (--click-cell, through ImGui's input) opens that design in the viewport.
#include "support/cli_run.h"
#include "support/meshes.h"
#include "support/png_image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace {

using stylevo::test::Image;
using stylevo::test::loadPng;

int runApp(const std::string& args, const std::string& log) {
  const std::string cmd =
      std::string("xvfb-run -a -s \"-screen 0 1920x1200x24\" ") + STYLEVO_APP_PATH + " " + args + " > " + log + " 2>&1";
  return std::system(cmd.c_str());
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct Cell {
  int x0, y0, x1, y1;
  std::string name;
  double F;
  int panels;
};

std::vector<Cell> parseCells(const std::string& log) {
  std::vector<Cell> cells;
  const std::regex re(R"(cell \d+: (\d+) (\d+) (\d+) (\d+) (\S+) F=(-?[0-9.]+) panels=(\d+))");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), re); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    cells.push_back(
        {std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]), m[5], std::stod(m[6]), std::stoi(m[7])});
  }
  return cells;
}

// A soft panel colour: saturated enough and not the skin's orange hue (skin is ~23 degrees).
bool isPanelColor(const unsigned char* p) {
  const int mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
  if (mx < 70 || mx - mn < 0.18 * mx) return false;
  double h = 0;
  const double d = mx - mn;
  if (mx == p[0])
    h = 60.0 * std::fmod((p[1] - p[2]) / d + 6.0, 6.0);
  else if (mx == p[1])
    h = 60.0 * ((p[2] - p[0]) / d + 2.0);
  else
    h = 60.0 * ((p[0] - p[1]) / d + 4.0);
  return h < 5.0 || h > 40.0;
}

// The design curves' crimson (204, 13, 41), drawn thin in thumbnails (anti-aliased).
bool isCurveColor(const unsigned char* p) {
  return p[0] > 140 && p[1] < 80 && p[2] < 100 && p[0] - p[1] > 90;
}

TEST(GuiPopulation, GridShowsTheExemplarThumbnailsAndAClickOpensOne) {
  if (!stylevo::test::onPath("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string png = stylevo::test::outputPath("gui_population_grid.png");
  const std::string log = stylevo::test::outputPath("gui_population_grid.log");
  ASSERT_EQ(runApp("--grid --click-cell 2 --screenshot " + png + " --size 1600x1000", log), 0) << "see " << log;
  const std::string out = readText(log);
  EXPECT_NE(out.find("grid: exemplars (S^0), 10 designs"), std::string::npos) << out;
  const std::vector<Cell> cells = parseCells(out);
  ASSERT_EQ(cells.size(), 10u) << out;
  const Image img = loadPng(png);
  ASSERT_EQ(img.width, 1600);
  ASSERT_EQ(img.height, 1000);
  for (const Cell& c : cells) {
    SCOPED_TRACE(c.name);
    ASSERT_GT(c.x1 - c.x0, 100);
    ASSERT_GT(c.y1 - c.y0, 100);
    ASSERT_LE(c.x1, img.width);
    ASSERT_LE(c.y1, img.height);
    EXPECT_GT(c.F, 0.0);
    EXPECT_GE(c.panels, 2);
    int panel = 0, curve = 0;
    for (int y = c.y0 + 3; y < c.y1 - 3; ++y)
      for (int x = c.x0 + 3; x < c.x1 - 3; ++x) {
        const unsigned char* p = img.at(x, y);
        panel += isPanelColor(p);
        curve += isCurveColor(p);
      }
    const int area = (c.x1 - c.x0) * (c.y1 - c.y0);
    EXPECT_GT(panel, area / 50) << "panel-coloured pixels in the cell";
    EXPECT_GT(curve, 15) << "curve-coloured pixels in the cell";
  }
  // Sorted by F (the grid's default order): best first.
  for (size_t i = 1; i < cells.size(); ++i) EXPECT_GE(cells[i - 1].F, cells[i].F);
  // The replayed click on cell 2 opened that design in the viewport.
  const std::regex clicked(R"(clicked cell 2: (\S+))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, clicked)) << out;
  EXPECT_EQ(m[1].str(), cells[2].name);
}

} // namespace
