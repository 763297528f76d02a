// Marker layout by shapes: two right triangles interlock (one turned by 180 degrees) where their bounding boxes
// would stack; pieces stay on the sheet, apart by the gap, grain vertical.
#include "core/pattern/pattern_layout.h"

#include "core/pattern/seam_allowance.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

namespace stylevo {
namespace {

PatternPiece pieceOf(const std::vector<Eigen::Vector2d>& outline) {
  PatternPiece p;
  p.name = "piece";
  p.sewLine = p.cutLine = outline;
  p.cutArea = p.area2d = polygonArea(outline);
  p.cutMin = p.cutMax = outline[0];
  for (const auto& q : outline) {
    p.cutMin = p.cutMin.cwiseMin(q);
    p.cutMax = p.cutMax.cwiseMax(q);
  }
  p.grainFrom = Eigen::Vector2d(20.0, 10.0);
  p.grainTo = Eigen::Vector2d(20.0, 40.0);
  return p;
}

// Distance from q to the segment a b.
double segmentDistance(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - q).norm();
}

TEST(PatternLayout, TrianglesInterlockWhereBoxesStack) {
  const std::vector<Eigen::Vector2d> triangle{{0.0, 0.0}, {100.0, 0.0}, {0.0, 100.0}};
  std::vector<PatternPiece> pieces{pieceOf(triangle), pieceOf(triangle)};
  std::vector<PatternPiece> boxes = pieces;
  const PatternLayout byBox = layoutPiecesByBox(boxes, 101.0, 1.0);
  EXPECT_NEAR(byBox.length, 201.0, 1e-9);
  LayoutOptions options;
  options.sheetWidth = 101.0;
  options.gap = 1.0;
  const PatternLayout layout = layoutPieces(pieces, options);
  // Interlocked: the turned triangle's hypotenuse runs along the first one's, a gap (at most gap + 2 cells on the
  // grid, measured along the columns) apart: the marker is about 100 + (gap + 1) * sqrt(2) long.
  EXPECT_LT(layout.length, 104.0);
  EXPECT_GE(layout.length, 100.0);
  EXPECT_NE(pieces[0].turned, pieces[1].turned);
  EXPECT_NEAR(layout.utilisation, 10000.0 / (101.0 * layout.length), 1e-9);
  // On the sheet, apart by the gap (vertex-to-edge distances both ways), grain vertical.
  std::vector<Eigen::Vector2d> placed[2];
  for (int i = 0; i < 2; ++i) {
    for (const auto& q : pieces[i].cutLine) {
      placed[i].push_back(q + pieces[i].offset);
      EXPECT_GE(placed[i].back().x(), -1e-9);
      EXPECT_LE(placed[i].back().x(), 101.0 + 1e-9);
      EXPECT_GE(placed[i].back().y(), -1e-9);
    }
    const Eigen::Vector2d g = pieces[i].grainTo - pieces[i].grainFrom;
    EXPECT_NEAR(g.x(), 0.0, 1e-9);
    EXPECT_NEAR(std::abs(g.y()), 30.0, 1e-9);
  }
  for (int i = 0; i < 2; ++i)
    for (const auto& q : placed[i])
      for (size_t k = 0; k < 3; ++k)
        EXPECT_GE(segmentDistance(q, placed[1 - i][k], placed[1 - i][(k + 1) % 3]), options.gap - 1e-9);
}

TEST(PatternLayout, PieceWiderThanTheSheetIsRefused) {
  std::vector<PatternPiece> pieces{pieceOf({{0.0, 0.0}, {200.0, 0.0}, {200.0, 10.0}, {0.0, 10.0}})};
  EXPECT_THROW(layoutPieces(pieces, LayoutOptions{}), Error);
}

} // namespace
} // namespace stylevo
