#include "core/streamlines/streamline_tracer.h"

#include "core/mesh/primitives.h"
#include "stroke_helpers.h"

#include <gtest/gtest.h>

#include <random>

namespace stylevo {
namespace {

// Field whose representative in each face is `dir` projected into the face (magnitude 1).
DirectionField projectedField(const Body& body, const std::function<Eigen::Vector3d(int)>& dir, int n = 4) {
  DirectionField field;
  field.symmetry = n;
  field.directions.resize(body.numFaces(), 3);
  field.magnitudes = Eigen::VectorXd::Ones(body.numFaces());
  for (int f = 0; f < body.numFaces(); ++f) {
    const Eigen::Vector3d nrm = body.faceNormals().row(f).transpose();
    Eigen::Vector3d d = dir(f);
    field.directions.row(f) = (d - d.dot(nrm) * nrm).normalized().transpose();
  }
  return field;
}

void expectConnected(const Body& body, const SurfacePolyline& line) {
  for (size_t k = 0; k < line.size(); ++k) {
    EXPECT_GE(line[k].a.minCoeff(), -1e-12);
    EXPECT_NEAR(line[k].a.sum(), 1.0, 1e-9);
    EXPECT_NEAR(line[k].b.sum(), 1.0, 1e-9);
    if (k + 1 < line.size()) {
      EXPECT_LT((body.position(line[k].end()) - body.position(line[k + 1].start())).norm(), 1e-9);
    }
  }
}

TEST(StreamlineTracer, LengthwiseFieldOnCylinderGivesEvenVerticalLinesToTheBoundary) {
  const Body cyl = makeCylinder(8.0, 30.0, 1.0);
  const DirectionField field = projectedField(cyl, [](int) { return Eigen::Vector3d::UnitY(); });
  TraceOptions opt;
  opt.separation = 3.0;
  const std::vector<SurfacePolyline> lines = traceStreamlines(cyl, field, opt);
  ASSERT_GT(lines.size(), 8u);
  std::vector<std::pair<Eigen::Vector3d, size_t>> points;
  for (size_t i = 0; i < lines.size(); ++i) {
    expectConnected(cyl, lines[i]);
    for (const FaceSegment& s : lines[i]) {
      const Eigen::Vector3d d = cyl.position(s.end()) - cyl.position(s.start());
      if (d.norm() > 1e-6) {
        EXPECT_GT(std::abs(d.normalized().y()), std::cos(3.0 * M_PI / 180.0));
      }
      points.emplace_back(cyl.position(s.start()), i);
    }
    // Vertical lines run from boundary to boundary.
    const double y0 = cyl.position(lines[i].front().start()).y(), y1 = cyl.position(lines[i].back().end()).y();
    EXPECT_NEAR(std::min(y0, y1), 0.0, 1e-6);
    EXPECT_NEAR(std::max(y0, y1), 30.0, 1e-6);
  }
  // Lines keep their distance; every face is near some line (seeds are spread evenly).
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = i + 1; j < points.size(); ++j)
      if (points[i].second != points[j].second) {
        EXPECT_GT((points[i].first - points[j].first).norm(), 0.5 * opt.stopRatio * opt.separation);
      }
  double worst = 0.0;
  for (int f = 0; f < cyl.numFaces(); ++f) {
    double best = 1e300;
    for (const auto& p : points) best = std::min(best, (p.first - test::faceCentroid(cyl, f)).norm());
    worst = std::max(worst, best);
  }
  EXPECT_LT(worst, 2.0 * opt.separation);
}

TEST(StreamlineTracer, FollowsTheContinuingBranchOfAFourDirectionField) {
  // Each face stores X or Z at random: the same 4-direction field, so every line must still be straight.
  const Body grid = makeGrid(30, 30, 1.0);
  std::mt19937 rng(3);
  std::vector<int> pick(grid.numFaces());
  for (int& p : pick) p = static_cast<int>(rng() % 4);
  const Eigen::Vector3d axes[4] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitX(),
                                   -Eigen::Vector3d::UnitZ()};
  const DirectionField field = projectedField(grid, [&](int f) { return axes[pick[f]]; });
  const std::vector<SurfacePolyline> lines = traceStreamlines(grid, field);
  ASSERT_GT(lines.size(), 5u);
  for (const SurfacePolyline& line : lines) {
    expectConnected(grid, line);
    const Eigen::Vector3d first = (grid.position(line.back().end()) - grid.position(line.front().start())).normalized();
    for (const FaceSegment& s : line) {
      const Eigen::Vector3d d = grid.position(s.end()) - grid.position(s.start());
      if (d.norm() > 1e-6) {
        EXPECT_GT(d.normalized().dot(first), 1.0 - 1e-9);
      }
    }
  }
}

TEST(StreamlineTracer, StopsWhereTheFieldIsUndecided) {
  const Body cyl = makeCylinder(8.0, 30.0, 1.0);
  DirectionField field = projectedField(cyl, [](int) { return Eigen::Vector3d::UnitY(); });
  for (int f = 0; f < cyl.numFaces(); ++f)
    if (test::faceCentroid(cyl, f).y() > 15.0) field.magnitudes(f) = 0.0;
  const std::vector<SurfacePolyline> lines = traceStreamlines(cyl, field);
  ASSERT_FALSE(lines.empty());
  for (const SurfacePolyline& line : lines)
    for (const FaceSegment& s : line) EXPECT_GE(field.magnitudes(s.face), TraceOptions{}.minConfidence);
}

TEST(StreamlineTracer, TraceCurveCrossesVerticesAndStopsAtBoundary) {
  // Along the grid diagonal every exit is through a vertex.
  const Body grid = makeGrid(10, 10, 1.0);
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0, 1).normalized();
  const CurveTrace t = traceCurve(
      grid, grid.vertexPoint(test::nearestVertex(grid, {1, 0, 1})), d, [&](int, const Eigen::Vector3d&) { return d; },
      100.0);
  EXPECT_EQ(t.stop, CurveTrace::Stop::Boundary);
  EXPECT_NEAR(t.length, 9.0 * std::sqrt(2.0), 1e-9);
  expectConnected(grid, t.segments);
}

} // namespace
} // namespace stylevo
