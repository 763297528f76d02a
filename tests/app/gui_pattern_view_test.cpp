// The 2D pattern view (app/gui/pattern_view.h) on the default exemplar and body, one app run with three shots: the
// view shows one connected region of piece colour per panel of the design, a flagged piece (none on chest_yoke
// since the seam-constrained flattening) has a red sew line;
// hovering piece 1 in the view brightens that panel on the body and dims the others (the body pixels that brighten
// had the piece's colour); hovering the body at the chest highlights the piece of that panel in the view and
// nothing else there.
#include "support/cli_run.h"
#include "support/gui_pixels.h"
#include "support/meshes.h"
#include "support/png_image.h"

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

namespace {

using namespace stylevo::test;

struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

struct Piece {
  Rect rect;
  int panel = -1;
  bool flagged = false;
};

double hueOf(double r, double g, double b) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  if (d <= 0.0) return 0.0;
  if (mx == r) return 60.0 * std::fmod((g - b) / d + 6.0, 6.0);
  if (mx == g) return 60.0 * ((b - r) / d + 2.0);
  return 60.0 * ((r - g) / d + 4.0);
}

// A piece's fill in the view: a light panel pastel (the cut line, sew line, ink and the sheet are darker).
bool isPieceFill(const unsigned char* p) {
  return std::max({p[0], p[1], p[2]}) > 185;
}

// Connected regions (4-neighbours) of piece fill inside `r` with at least `minPixels` pixels.
int fillRegions(const Image& im, const Rect& r, int minPixels) {
  const int w = r.x1 - r.x0, h = r.y1 - r.y0;
  std::vector<int> label(static_cast<size_t>(w) * h, -1);
  int regions = 0;
  std::vector<std::pair<int, int>> stack;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (label[static_cast<size_t>(y) * w + x] >= 0 || !isPieceFill(im.at(r.x0 + x, r.y0 + y))) continue;
      int size = 0;
      stack.push_back({x, y});
      label[static_cast<size_t>(y) * w + x] = 0;
      while (!stack.empty()) {
        const auto [cx, cy] = stack.back();
        stack.pop_back();
        ++size;
        const int nx[4] = {cx + 1, cx - 1, cx, cx}, ny[4] = {cy, cy, cy + 1, cy - 1};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
          int& l = label[static_cast<size_t>(ny[k]) * w + nx[k]];
          if (l >= 0 || !isPieceFill(im.at(r.x0 + nx[k], r.y0 + ny[k]))) continue;
          l = 0;
          stack.push_back({nx[k], ny[k]});
        }
      }
      regions += size >= minPixels;
    }
  return regions;
}

int channelSum(const unsigned char* p) {
  return p[0] + p[1] + p[2];
}

TEST(GuiPatternView, PiecesShownAndHoverHighlightsBothWays) {
  if (!onPath("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string png = outputPath("gui_pattern_view.png");
  const std::string stem = png.substr(0, png.size() - 4);
  const std::string log = outputPath("gui_pattern_view.log");
  // 1500 x 900: side panel 0-420, viewport 420-1030, pattern window 1030-1500; (725, 300) is the chest.
  ASSERT_EQ(runApp("--pattern-view --hover-piece 1 --hover-body 725,300 --screenshot " + png + " --size 1500x900", log),
            0)
      << "see " << log;
  const std::string out = readText(log);
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(out, m, std::regex(R"(pattern canvas: (\d+) (\d+) (\d+) (\d+) pieces=(\d+) panels=(\d+))")))
      << out;
  const Rect canvas{std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4])};
  const int pieceCount = std::stoi(m[5]), panels = std::stoi(m[6]);
  EXPECT_EQ(pieceCount, panels);
  ASSERT_GE(panels, 2);
  std::vector<Piece> pieces;
  const std::regex pieceRe(R"(pattern piece \d+: (\d+) (\d+) (\d+) (\d+) panel=(\d+) flagged=(\d))");
  for (auto it = std::sregex_iterator(out.begin(), out.end(), pieceRe); it != std::sregex_iterator(); ++it)
    pieces.push_back({{std::stoi((*it)[1]), std::stoi((*it)[2]), std::stoi((*it)[3]), std::stoi((*it)[4])},
                      std::stoi((*it)[5]),
                      (*it)[6] == "1"});
  ASSERT_EQ(static_cast<int>(pieces.size()), pieceCount) << out;

  const Image base = loadPng(png), hoverPiece = loadPng(stem + "-hover-piece.png"),
              hoverBody = loadPng(stem + "-hover-body.png");
  ASSERT_EQ(base.width, 1500);
  ASSERT_EQ(hoverPiece.width, 1500);
  ASSERT_EQ(hoverBody.width, 1500);
  ASSERT_GT(canvas.x1, canvas.x0 + 100);
  ASSERT_LE(canvas.x1, base.width);
  ASSERT_LE(canvas.y1, base.height);

  // As many pieces as panels: connected regions of piece colour in the view.
  EXPECT_EQ(fillRegions(base, canvas, 40), panels) << "see " << png;
  // A flagged piece's sew line is red.
  for (const Piece& p : pieces) {
    if (!p.flagged) continue;
    int red = 0;
    for (int y = p.rect.y0; y < p.rect.y1; ++y)
      for (int x = p.rect.x0; x < p.rect.x1; ++x) {
        const unsigned char* c = base.at(x, y);
        red += c[0] > 190 && c[1] < 90 && c[2] < 90;
      }
    EXPECT_GT(red, 40) << "flagged piece at " << p.rect.x0 << "," << p.rect.y0;
  }

  // Hover piece 1 in the view: its panel brightens on the body, the others dim.
  ASSERT_TRUE(std::regex_search(
      out, m,
      std::regex(
          R"(hover piece 1 at \d+ \d+: hovered piece (-?\d+), highlighted panel (-?\d+) rgb (\d+) (\d+) (\d+))")))
      << out;
  EXPECT_EQ(std::stoi(m[1]), 1);
  EXPECT_EQ(std::stoi(m[2]), pieces[1].panel);
  const double pieceHue = hueOf(std::stod(m[3]), std::stod(m[4]), std::stod(m[5]));
  const Rect viewport{420, 0, canvas.x0 - 14, 900 - 30};
  int brighter = 0, dimmer = 0;
  double r = 0, g = 0, b = 0;
  for (int y = viewport.y0; y < viewport.y1; ++y)
    for (int x = viewport.x0; x < viewport.x1; ++x) {
      const int before = channelSum(base.at(x, y)), after = channelSum(hoverPiece.at(x, y));
      if (after > before + 30) {
        ++brighter;
        r += base.at(x, y)[0], g += base.at(x, y)[1], b += base.at(x, y)[2];
      }
      dimmer += after < before - 30;
    }
  EXPECT_GT(brighter, 2000) << "see " << stem << "-hover-piece.png";
  EXPECT_GT(dimmer, 2000);
  // The pixels that brightened were the hovered piece's panel: its colour (shaded) before the hover.
  const double hue = hueOf(r, g, b);
  EXPECT_LT(std::min(std::abs(hue - pieceHue), 360.0 - std::abs(hue - pieceHue)), 25.0)
      << "hue " << hue << " vs the piece's " << pieceHue;

  // Hover the body at the chest: the piece of that panel is highlighted in the view, nothing else changes there.
  ASSERT_TRUE(std::regex_search(
      out, m, std::regex(R"(hover body \d+ \d+: face (-?\d+), hovered piece (-?\d+), highlighted panel (-?\d+))")))
      << out;
  ASSERT_GE(std::stoi(m[1]), 0) << "the body is not under (725, 300)";
  const int piece = std::stoi(m[2]);
  ASSERT_GE(piece, 0);
  ASSERT_LT(piece, pieceCount);
  EXPECT_EQ(std::stoi(m[3]), pieces[static_cast<size_t>(piece)].panel);
  int changedInPiece = 0, changedElsewhere = 0, bodyChanged = 0;
  for (int y = canvas.y0; y < canvas.y1; ++y)
    for (int x = canvas.x0; x < canvas.x1; ++x) {
      if (std::abs(channelSum(base.at(x, y)) - channelSum(hoverBody.at(x, y))) <= 30) continue;
      (pieces[static_cast<size_t>(piece)].rect.contains(x, y) ? changedInPiece : changedElsewhere)++;
    }
  for (int y = viewport.y0; y < viewport.y1; ++y)
    for (int x = viewport.x0; x < viewport.x1; ++x)
      bodyChanged += std::abs(channelSum(base.at(x, y)) - channelSum(hoverBody.at(x, y))) > 30;
  EXPECT_GT(changedInPiece, 300) << "see " << stem << "-hover-body.png";
  EXPECT_LE(changedElsewhere, 20); // anti-aliased edges at most
  EXPECT_GT(bodyChanged, 2000);    // the panel is highlighted on the body too
}

} // namespace
