// The population grid (app/gui/population_panel.h, thumbnails.h): `stylevo --grid --screenshot` on the default
// body shows the ten exemplars as offscreen-rendered thumbnails, each with panel colours and curve colour inside
// its cell; a replayed click on a thumbnail (--click-cell, through ImGui's input) opens that design in the viewport.
#include "support/cli_run.h"
#include "support/gui_pixels.h"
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
using stylevo::test::isCurveColor;
using stylevo::test::isPanelColor;
using stylevo::test::loadPng;
using stylevo::test::readText;

using stylevo::test::parseGridCells;
using stylevo::test::runApp;
using Cell = stylevo::test::GridCell;

TEST(GuiPopulation, GridShowsTheExemplarThumbnailsAndAClickOpensOne) {
  if (!stylevo::test::onPath("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string png = stylevo::test::outputPath("gui_population_grid.png");
  const std::string log = stylevo::test::outputPath("gui_population_grid.log");
  ASSERT_EQ(runApp("--grid --click-cell 2 --screenshot " + png + " --size 1600x1000", log), 0) << "see " << log;
  const std::string out = readText(log);
  EXPECT_NE(out.find("grid: exemplars (S^0), 10 designs"), std::string::npos) << out;
  const std::vector<Cell> cells = parseGridCells(out);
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
