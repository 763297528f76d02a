// The evolution in the app (app/gui/evolution_panel.h, app_state_evolution.cpp), under Xvfb, checked by the pixels
// and the session's files: a session made by `stylevo-cli evolve` (n = 4, one generation) opened with --session shows
// its 4 designs as thumbnails with panel and curve colours and their F; a replayed click opens one beside a pinned
// one (compare mode: two bodies in split viewports); a replayed click
// on a star then --evolve 2 runs generation 2 in the app, where the starred design survives (generation.json says
// "favourite"), and the screenshot shows generation 2's grid and a fitness plot of 3 generations, its contact sheet
// has the 4 thumbnails; a corrupt session
// is refused with a message naming the file. One TEST: the session is made once (~1 min of CPU in all).
#include "support/cli_run.h"
#include "support/gui_pixels.h"
#include "support/meshes.h"
#include "support/png_image.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using stylevo::test::Image;
using stylevo::test::isCurveColor;
using stylevo::test::isPanelColor;
using stylevo::test::loadPng;
using stylevo::test::readText;

using stylevo::test::parseGridCells;
using stylevo::test::runApp;
using Cell = stylevo::test::GridCell;

void expectThumbnails(const Image& img, const std::vector<Cell>& cells) {
  for (const Cell& c : cells) {
    SCOPED_TRACE(c.name);
    ASSERT_GT(c.x1 - c.x0, 100);
    ASSERT_LE(c.x1, img.width);
    ASSERT_LE(c.y1, img.height);
    EXPECT_GT(c.F, 0.0);
    EXPECT_GE(c.panels, 2);
    int panel = 0, curve = 0;
    for (int y = c.y0 + 3; y < c.y1 - 3; ++y)
      for (int x = c.x0 + 3; x < c.x1 - 3; ++x) {
        panel += isPanelColor(img.at(x, y));
        curve += isCurveColor(img.at(x, y));
      }
    EXPECT_GT(panel, (c.x1 - c.x0) * (c.y1 - c.y0) / 50) << "panel-coloured pixels in the cell";
    EXPECT_GT(curve, 15) << "curve-coloured pixels in the cell";
  }
}

// The plot's best (green), mean (yellow) and worst (red) lines: pixels of each colour inside its rectangle.
void expectPlot(const Image& img, const std::string& log, int points) {
  const std::regex re(R"(plot: (\d+) (\d+) (\d+) (\d+) points=(\d+))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, re)) << log;
  EXPECT_EQ(std::stoi(m[5]), points);
  const int x0 = std::stoi(m[1]), y0 = std::stoi(m[2]), x1 = std::stoi(m[3]), y1 = std::stoi(m[4]);
  int green = 0, yellow = 0, red = 0;
  for (int y = y0; y < std::min(y1, img.height); ++y)
    for (int x = x0; x < std::min(x1, img.width); ++x) {
      const unsigned char* p = img.at(x, y);
      green += p[1] > 180 && p[0] < 160 && p[2] < 160;
      yellow += p[0] > 200 && p[1] > 160 && p[2] < 130;
      red += p[0] > 200 && p[1] < 140 && p[2] < 130;
    }
  EXPECT_GT(green, 20 * points) << "best-F line";
  EXPECT_GT(yellow, 20 * points) << "mean-F line";
  EXPECT_GT(red, 20 * points) << "worst-F line";
}

TEST(GuiEvolution, SessionGridStarSurvivesAndCorruptSessionIsRefused) {
  if (!stylevo::test::onPath("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string dir = stylevo::test::outputPath("gui_evolution_session");
  fs::remove_all(dir);
  const stylevo::test::CliRun made =
      stylevo::test::runCli("evolve --session \"" + dir + "\" --population 4 --generations 1 --seed 2 --threads 2");
  ASSERT_EQ(made.exitCode, 0) << made.out;

  // The session as the CLI left it: generation 1's four designs, a click opens cell 1.
  {
    const std::string png = stylevo::test::outputPath("gui_evolution_session.png");
    const std::string log = stylevo::test::outputPath("gui_evolution_session.log");
    ASSERT_EQ(runApp("--session " + dir + " --pin-cell 0 --click-cell 1 --screenshot " + png, log), 0) << readText(log);
    const std::string out = readText(log);
    EXPECT_NE(out.find("grid: generation 1, 4 designs"), std::string::npos) << out;
    const std::vector<Cell> cells = parseGridCells(out);
    ASSERT_EQ(cells.size(), 4u) << out;
    const Image img = loadPng(png);
    expectThumbnails(img, cells);
    for (size_t i = 1; i < cells.size(); ++i) EXPECT_GE(cells[i - 1].F, cells[i].F) << "sorted by F";
    EXPECT_NE(out.find("clicked cell 1: " + cells[1].name), std::string::npos) << out;
    // An offspring's parents (the exemplars it was made from) are shown as thumbnails in its lineage.
    const std::regex lineageRe("lineage of " + cells[1].name + R"(: (\d+) parents, (\d+) thumbnails)");
    std::smatch lm;
    if (cells[1].origin == "offspring") {
      ASSERT_TRUE(std::regex_search(out, lm, lineageRe)) << out;
      EXPECT_GE(std::stoi(lm[1]), 1);
      EXPECT_EQ(std::stoi(lm[2]), std::stoi(lm[1])) << "every parent has its thumbnail";
    }
    expectPlot(img, out, 2);
    // Compare mode: cell 0 pinned, cell 1 opened; the viewport (between the side panel and the grid) is split in two
    // halves, each showing a body with panel colours.
    EXPECT_NE(out.find("compare: pinned " + cells[0].name + ", shown " + cells[1].name), std::string::npos) << out;
    const int vx0 = 420, vx1 = img.width - 400, mid = (vx0 + vx1) / 2;
    int left = 0, right = 0, seam = 0;
    for (int y = 100; y < img.height - 100; y += 2)
      for (int x = vx0; x < vx1; x += 2) {
        // Panel pastels are bright; the background gradient (at most ~120) is not.
        const unsigned char* p = img.at(x, y);
        const bool panel = isPanelColor(p) && std::max({p[0], p[1], p[2]}) >= 140;
        (x < mid ? left : right) += panel;
        seam += panel && std::abs(x - mid) < 6;
      }
    EXPECT_GT(left, 2000) << "the open design's half";
    EXPECT_GT(right, 2000) << "the pinned design's half";
    EXPECT_LT(seam, 20) << "the two bodies are apart";
  }

  // Star cell 0, run generation 2 in the app: the favourite survives; the grid and plot show generation 2.
  {
    const std::string png = stylevo::test::outputPath("gui_evolution_evolved.png");
    const std::string log = stylevo::test::outputPath("gui_evolution_evolved.log");
    const std::string sheet = stylevo::test::outputPath("gui_evolution_sheet.png");
    ASSERT_EQ(runApp("--session " + dir + " --star 0 --evolve 2 --evolve-bench --contact-sheet " + sheet +
                         " --screenshot " + png,
                     log),
              0)
        << readText(log);
    const std::string out = readText(log);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(starred cell 0: (\S+))"))) << out;
    const std::string starred = m[1].str();
    EXPECT_NE(out.find("grid: generation 2, 4 designs"), std::string::npos) << out;
    EXPECT_NE(out.find("frames while evolving:"), std::string::npos) << out;
    const std::vector<Cell> cells = parseGridCells(out);
    ASSERT_EQ(cells.size(), 4u) << out;
    const auto kept = std::find_if(cells.begin(), cells.end(), [&](const Cell& c) { return c.name == starred; });
    ASSERT_NE(kept, cells.end()) << "the starred design is in generation 2's grid\n" << out;
    EXPECT_EQ(kept->origin, "favourite");
    const Image img = loadPng(png);
    expectThumbnails(img, cells);
    expectPlot(img, out, 3);
    // The contact sheet: the 4 thumbnails of generation 2, each with panel and curve colours.
    std::vector<Cell> sheetCells;
    const std::regex cellRe(R"(sheet cell \d+: (\d+) (\d+) (\d+) (\d+))");
    for (auto it = std::sregex_iterator(out.begin(), out.end(), cellRe); it != std::sregex_iterator(); ++it)
      sheetCells.push_back(
          {std::stoi((*it)[1]), std::stoi((*it)[2]), std::stoi((*it)[3]), std::stoi((*it)[4]), "sheet", 1.0, 2, ""});
    EXPECT_EQ(sheetCells.size(), 4u) << out;
    expectThumbnails(loadPng(sheet), sheetCells);
    // The session's files: generation 2 made by the app keeps the favourite, and its steering says so.
    std::ifstream in(fs::path(dir) / "gen-0002" / "generation.json");
    ASSERT_TRUE(in.good());
    const nlohmann::json g2 = nlohmann::json::parse(in);
    bool found = false;
    for (const auto& d : g2.at("designs"))
      if (d.at("id") == starred) found = d.at("origin") == "favourite";
    EXPECT_TRUE(found) << g2.dump(1);
    EXPECT_EQ(g2.at("steering").at("favourites"), nlohmann::json::array({starred}));
  }

  // A corrupt generation index: refused with a message naming the file, no screenshot written.
  {
    const std::string bad = stylevo::test::outputPath("gui_evolution_corrupt");
    fs::remove_all(bad);
    fs::copy(dir, bad, fs::copy_options::recursive);
    const fs::path index = fs::path(bad) / "gen-0001" / "generation.json";
    std::ofstream(index, std::ios::trunc) << "{\"format\": \"stylevo-generation\", \"version\": 1, \"designs\": [";
    const std::string png = stylevo::test::outputPath("gui_evolution_corrupt.png");
    const std::string log = stylevo::test::outputPath("gui_evolution_corrupt.log");
    fs::remove(png);
    EXPECT_EQ(runApp("--session " + bad + " --screenshot " + png, log), 1);
    const std::string out = readText(log);
    EXPECT_NE(out.find(index.string()), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(png));
  }
}

} // namespace
