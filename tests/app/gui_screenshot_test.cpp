// Runs the desktop app headless (`stylevo --screenshot`) under Xvfb with Mesa's software OpenGL and checks the
// PNG really shows the scene: pixel statistics inside and outside the body's silhouette, and the overlay colours
// (anchor strokes, design curves, panels) present in the numbers the scene implies.
#include "core/design/curve_network.h"
#include "core/design/design_io.h"
#include "core/mesh/primitives.h"
#include "core/streamlines/strokes_io.h"
#include "support/cli_run.h"
#include "support/gui_pixels.h"
#include "support/meshes.h"
#include "support/png_image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using stylevo::Body;
using stylevo::FaceSegment;
using stylevo::SurfacePolyline;

bool haveXvfb() {
  return stylevo::test::onPath("xvfb-run");
}

using stylevo::test::Image;
using stylevo::test::loadPng;

int runApp(const std::string& args, const std::string& log) {
  return stylevo::test::runApp(args, log, "1280x800x24");
}

// The colours the app uses (app/gui/viewer.cpp): strokes vivid orange (255, 122, 13), design curves crimson
// (204, 13, 41); both unlit, so their centre pixels keep the colour exactly up to anti-aliasing.
bool isStrokeColor(const unsigned char* p) {
  return p[0] > 225 && p[1] > 95 && p[1] < 150 && p[2] < 45;
}
bool isCurveColor(const unsigned char* p) {
  return p[0] > 175 && p[1] < 40 && p[2] > 20 && p[2] < 70;
}
int difference(const unsigned char* a, const unsigned char* b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}
// The backdrop is a blue-grey vertical gradient: blue is its largest channel.
bool isBackdrop(const unsigned char* p) {
  return p[2] >= p[0] && p[2] + 8 >= p[1] && p[0] < 150;
}

int countPixels(const Image& img, bool (*pred)(const unsigned char*)) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += pred(img.at(x, y)) ? 1 : 0;
  return n;
}

// Cuts the surface with the plane n.x = c into face segments, oriented and ordered by angle around `axis` so
// consecutive segments meet (the intersection point on an edge is computed from its lower-index end, so the two
// faces sharing the edge get the identical point). Only segments whose midpoint passes `keep` are returned.
SurfacePolyline planeSection(const Body& body, const Eigen::Vector3d& n, double c, const Eigen::Vector3d& axis,
                             bool (*keep)(const Eigen::Vector3d&)) {
  struct Piece {
    FaceSegment seg;
    double angle;
  };
  std::vector<Piece> pieces;
  const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
  for (int f = 0; f < body.numFaces(); ++f) {
    std::vector<Eigen::Vector3d> bary;
    std::vector<Eigen::Vector3d> pos;
    for (int k = 0; k < 3; ++k) {
      int i = k, j = (k + 1) % 3;
      if (body.faces()(f, i) > body.faces()(f, j)) std::swap(i, j);
      const double si = n.dot(body.corner(f, i)) - c, sj = n.dot(body.corner(f, j)) - c;
      if ((si < 0) == (sj < 0)) continue;
      const double t = si / (si - sj);
      Eigen::Vector3d b = Eigen::Vector3d::Zero();
      b[i] = 1 - t;
      b[j] = t;
      bary.push_back(b);
      pos.push_back((1 - t) * body.corner(f, i) + t * body.corner(f, j));
    }
    if (bary.size() != 2) continue;
    const Eigen::Vector3d mid = 0.5 * (pos[0] + pos[1]);
    if (!keep(mid)) continue;
    auto angleOf = [&](const Eigen::Vector3d& p) { return std::atan2(p.dot(w), p.dot(u)); };
    double a0 = angleOf(pos[0]), a1 = angleOf(pos[1]);
    FaceSegment s{f, bary[0], bary[1]};
    double d = a1 - a0;
    if (d > M_PI) d -= 2 * M_PI;
    if (d < -M_PI) d += 2 * M_PI;
    if (d < 0) std::swap(s.a, s.b), std::swap(a0, a1);
    pieces.push_back({s, a0});
  }
  std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.angle < b.angle; });
  SurfacePolyline out;
  for (const Piece& p : pieces) out.push_back(p.seg);
  return out;
}

class GuiScreenshotTest : public ::testing::Test {
protected:
  void SetUp() override {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  }
};

// A sphere (the app's --sphere: radius 30 cm, 1.2 cm edges) with one vertical stroke on its front and a design
// with one horizontal ring: the disc, the backdrop around it, the stroke and the curve must all be visible.
TEST_F(GuiScreenshotTest, SphereWithStrokeAndDesign) {
  const Body sphere = stylevo::makeSphere(30.0, 1.2);
  stylevo::StrokeSet strokes;
  stylevo::AnchorStroke stroke;
  stroke.segments = planeSection(sphere, Eigen::Vector3d::UnitX(), 0.0, Eigen::Vector3d::UnitX(),
                                 [](const Eigen::Vector3d& p) { return p.z() > 5.0; });
  ASSERT_GT(stroke.segments.size(), 10u);
  strokes.strokes.push_back(stroke);
  const std::string strokesPath = stylevo::test::outputPath("gui_sphere_strokes.json");
  stylevo::writeStrokes(strokesPath, sphere, strokes);

  stylevo::Design design;
  design.name = "ring";
  const SurfacePolyline ring = planeSection(sphere, Eigen::Vector3d::UnitY(), 8.0, Eigen::Vector3d::UnitY(),
                                            [](const Eigen::Vector3d&) { return true; });
  ASSERT_GT(ring.size(), 20u);
  design.curves = stylevo::CurveNetwork::fromPolylines(sphere, {ring});
  ASSERT_EQ(design.curves.numCurves(), 1);
  const std::string designPath = stylevo::test::outputPath("gui_sphere_design.json");
  stylevo::writeDesign(designPath, design, sphere);

  const std::string png = stylevo::test::outputPath("gui_sphere.png");
  fs::remove(png);
  const std::string log = stylevo::test::outputPath("gui_sphere.log");
  ASSERT_EQ(runApp("--sphere --streamlines " + strokesPath + " --design " + designPath + " --screenshot " + png +
                       " --view front --size 640x480",
                   log),
            0)
      << "see " << log;
  // The app reports what it opened: the ring cuts the sphere into two panels.
  {
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("1 strokes"), std::string::npos) << text;
    EXPECT_NE(text.find("2 panels"), std::string::npos) << text;
  }
  const Image img = loadPng(png);
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 480);

  // Corners are backdrop; opposite corners of a row match (the vignette is symmetric).
  for (auto [x, y] : std::vector<std::pair<int, int>>{{2, 2}, {637, 2}, {2, 477}, {637, 477}})
    EXPECT_TRUE(isBackdrop(img.at(x, y))) << "corner " << x << "," << y;
  EXPECT_LT(difference(img.at(2, 2), img.at(637, 2)), 12);
  // The sphere fills the middle: along the centre row, pixels differ from the backdrop at the row's ends.
  int insideDifferent = 0, inside = 0;
  for (int x = 200; x < 440; ++x) {
    ++inside;
    insideDifferent += difference(img.at(x, 240), img.at(2, 240)) > 40 ? 1 : 0;
  }
  EXPECT_GT(insideDifferent, inside * 8 / 10);
  // The silhouette is a disc: the centre column turns from backdrop to surface and back.
  int columnSurface = 0;
  for (int y = 0; y < img.height; ++y) columnSurface += isBackdrop(img.at(320, y)) ? 0 : 1;
  EXPECT_GT(columnSurface, img.height / 2);
  EXPECT_LT(columnSurface, img.height * 19 / 20);

  // The stroke runs down the front (x = 0): orange pixels in the centre column, a few hundred in all.
  const int strokePixels = countPixels(img, isStrokeColor);
  EXPECT_GT(strokePixels, 400);
  int strokeInColumn = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 310; x < 330; ++x) strokeInColumn += isStrokeColor(img.at(x, y)) ? 1 : 0;
  EXPECT_GT(strokeInColumn, 150);
  // The ring crosses the whole front of the sphere: crimson pixels spread over a wide horizontal band.
  const int curvePixels = countPixels(img, isCurveColor);
  EXPECT_GT(curvePixels, 300);
  int minX = img.width, maxX = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (isCurveColor(img.at(x, y))) minX = std::min(minX, x), maxX = std::max(maxX, x);
  EXPECT_GT(maxX - minX, 200);
  // Two panels (above and below the ring) are coloured differently: sample just above and below the ring.
  int ringY = 0, ringCount = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 280; x < 300; ++x)
      if (isCurveColor(img.at(x, y))) ringY += y, ++ringCount;
  ASSERT_GT(ringCount, 0);
  ringY /= ringCount;
  EXPECT_GT(difference(img.at(290, ringY - 40), img.at(290, ringY + 40)), 30);
}

// Sketching: a drag across the sphere (given as image pixels) becomes a stroke that hugs the surface; the
// stroke colour then shows along the dragged path and nowhere far from it. Half way, as while a stroke is drawn, the
// field of the partial stroke is solved in the background and traced ("stroke preview").
TEST_F(GuiScreenshotTest, SketchedStrokeFollowsTheDrag) {
  const std::string png = stylevo::test::outputPath("gui_sketch.png");
  fs::remove(png);
  const std::string log = stylevo::test::outputPath("gui_sketch.log");
  ASSERT_EQ(
      runApp("--sphere --no-default-design --screenshot " + png + " --size 640x480 --sketch 220,300,320,260,420,300",
             log),
      0)
      << "see " << log;
  {
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("sketched 1 strokes, 1 in all"), std::string::npos) << text;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text, m, std::regex("stroke preview: (\\d+) streamlines"))) << text;
    EXPECT_GT(std::stoi(m[1]), 0);
  }
  const Image img = loadPng(png);
  ASSERT_EQ(img.width, 640);
  int near = 0, far = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (!isStrokeColor(img.at(x, y))) continue;
      // Distance to the dragged polyline (220,300)-(320,260)-(420,300).
      auto segDist = [&](double ax, double ay, double bx, double by) {
        const double dx = bx - ax, dy = by - ay;
        const double t = std::clamp(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
        return std::hypot(x - ax - t * dx, y - ay - t * dy);
      };
      const double d = std::min(segDist(220, 300, 320, 260), segDist(320, 260, 420, 300));
      (d < 12.0 ? near : far) += 1;
    }
  EXPECT_GT(near, 600); // ~220 px of line, several pixels wide
  EXPECT_LT(far, near / 20);
}

// The default run: the generated body with its full-suit domain, the default streamlines and the default
// exemplar design. Checks the body's silhouette: a tall figure in the middle, backdrop around it.
TEST_F(GuiScreenshotTest, DefaultBodyFrontAndBack) {
  for (const std::string view : {"front", "back"}) {
    const std::string png = stylevo::test::outputPath("gui_default_" + view + ".png");
    fs::remove(png);
    const std::string log = stylevo::test::outputPath("gui_default_" + view + ".log");
    ASSERT_EQ(runApp("--screenshot " + png + " --view " + view + " --size 600x800", log), 0) << "see " << log;
    const Image img = loadPng(png);
    ASSERT_EQ(img.width, 600);
    ASSERT_EQ(img.height, 800);
    for (auto [x, y] : std::vector<std::pair<int, int>>{{2, 2}, {597, 2}, {2, 797}, {597, 797}})
      EXPECT_TRUE(isBackdrop(img.at(x, y))) << view << " corner " << x << "," << y;
    // The middle third of the image crosses head, torso and legs (the legs stand apart, so look across the middle
    // third, not only at the centre column): most of the height is body.
    int bodyRows = 0;
    for (int y = 0; y < img.height; ++y) {
      bool any = false;
      for (int x = 200; x <= 400 && !any; x += 4) any = difference(img.at(x, y), img.at(2, y)) > 40;
      bodyRows += any ? 1 : 0;
    }
    EXPECT_GT(bodyRows, img.height * 7 / 10) << view;
    // The figure is narrower than the image: the outer tenth of each row is backdrop on most rows.
    int sideBody = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x : {10, 30, 570, 590}) sideBody += difference(img.at(x, y), img.at(2, y)) > 40 ? 1 : 0;
    EXPECT_LT(sideBody, img.height / 10) << view;
    // The default streamlines (stored or rebuilt from the domain's anatomy) are drawn in the stroke colour.
    {
      std::ifstream in(log);
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_NE(text.find("default streamlines: "), std::string::npos) << text;
    }
    EXPECT_GT(countPixels(img, isStrokeColor), 1000) << view << ": default strokes";
    // The default exemplar design's curves (crimson) cut the suit into panels.
    {
      std::ifstream in(log);
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_NE(text.find("design exemplar chest_yoke"), std::string::npos) << text;
    }
    EXPECT_GT(countPixels(img, isCurveColor), 500) << view << ": exemplar design curves";
    // The head lies outside the full-suit domain: skin-toned pixels (red > green > blue, warm) near the top.
    int skin = 0;
    for (int y = img.height / 20; y < img.height * 3 / 20; ++y)
      for (int x = 0; x < img.width; ++x) {
        const unsigned char* p = img.at(x, y);
        const int r = p[0], g = p[1], b = p[2];
        skin += (r > 120 && r - g >= 8 && r - g <= 50 && g - b >= 4 && g - b <= 40) ? 1 : 0;
      }
    EXPECT_GT(skin, 1500) << view << ": skin outside the garment domain";
  }
}

} // namespace
