#include "core/design/fitness.h"

#include "core/mesh/primitives.h"
#include "core/streamlines/streamline_tracer.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

namespace stylevo {
namespace {

constexpr double kPerfect = 10.0 * 2.0 / (1.5 * 2.5066282746310002); // m · 2/(σ√2π), σ = 1.5

// A constant field along `dir` on a flat grid (normal +Y).
DirectionField constantField(const Body& body, const Eigen::Vector3d& dir, int n = 4) {
  DirectionField f;
  f.symmetry = n;
  f.directions = dir.normalized().transpose().replicate(body.numFaces(), 1);
  f.magnitudes = Eigen::VectorXd::Ones(body.numFaces());
  return f;
}

SurfacePoint centroidNear(const Body& body, const Eigen::Vector3d& p) {
  int best = 0;
  double bestD = 1e300;
  for (int f = 0; f < body.numFaces(); ++f) {
    const Eigen::Vector3d c = (body.corner(f, 0) + body.corner(f, 1) + body.corner(f, 2)) / 3.0;
    if ((c - p).squaredNorm() < bestD) bestD = (c - p).squaredNorm(), best = f;
  }
  return SurfacePoint(best, Eigen::Vector3d::Constant(1.0 / 3.0));
}

// A straight curve on the grid at `degrees` from +X (in the XZ plane), of the given length.
SurfacePolyline straightCurve(const Body& grid, const Eigen::Vector3d& from, double degrees, double length) {
  const double a = degrees * M_PI / 180.0;
  const Eigen::Vector3d d(std::cos(a), 0.0, std::sin(a));
  CurveTrace t = traceCurve(
      grid, centroidNear(grid, from), d, [&](int, const Eigen::Vector3d&) { return d; }, length);
  EXPECT_NEAR(t.length, length, 1e-9);
  return t.segments;
}

double sum(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0);
}

TEST(Fitness, SegmentScoreEq1) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  EXPECT_NEAR(segmentAngleScore(x, x), 0.0, 1e-12);
  EXPECT_NEAR(segmentAngleScore(Eigen::Vector3d::UnitZ(), x), 0.0, 1e-12);
  EXPECT_NEAR(segmentAngleScore(Eigen::Vector3d(1, 0, 1), x), M_PI / 4, 1e-12);
  const double t = 20.0 * M_PI / 180.0;
  EXPECT_NEAR(segmentAngleScore(Eigen::Vector3d(std::cos(t), 0, std::sin(t)), x), t, 1e-12);
  EXPECT_NEAR(segmentAngleScore(Eigen::Vector3d(std::cos(M_PI / 2 - t), 0, std::sin(M_PI / 2 - t)), x), t, 1e-12);
  EXPECT_EQ(scoreBin(0.0, 10), 0);
  EXPECT_EQ(scoreBin(M_PI / 4, 10), 9);
  EXPECT_EQ(scoreBin(M_PI / 40 * 2.5, 10), 2);
}

TEST(Fitness, CurvesAlongTheFieldScorePerfect) {
  const Body grid = makeGrid(40, 40, 1.0);
  const DirectionField field = constantField(grid, Eigen::Vector3d::UnitX());
  // Along the field and across it (Eq. (1) scores both 0).
  const std::vector<SurfacePolyline> curves = {straightCurve(grid, {5, 0, 10}, 0.0, 30.0),
                                               straightCurve(grid, {20, 0, 2}, 90.0, 35.0)};
  const FitnessReport r = evaluateFitness(grid, field, curves);
  EXPECT_NEAR(r.F, kPerfect, 1e-9);
  EXPECT_NEAR(r.F, 5.3192, 1e-4);
  ASSERT_EQ(r.histogram.size(), 10u);
  EXPECT_NEAR(r.histogram[0], 1.0, 1e-12);
  EXPECT_NEAR(r.totalLength, 65.0, 1e-9);
  for (double e : r.curveScores) EXPECT_NEAR(e, 0.0, 1e-9);
}

TEST(Fitness, CurvesAtFortyFiveDegreesScoreZero) {
  const Body grid = makeGrid(40, 40, 1.0);
  const DirectionField field = constantField(grid, Eigen::Vector3d::UnitX());
  const std::vector<SurfacePolyline> curves = {straightCurve(grid, {5, 0, 5}, 45.0, 30.0),
                                               straightCurve(grid, {35, 0, 5}, 135.0, 30.0)};
  const FitnessReport r = evaluateFitness(grid, field, curves);
  EXPECT_NEAR(r.F, 0.0, 1e-12);
  EXPECT_NEAR(r.histogram[9], 1.0, 1e-12);
  for (double e : r.curveScores) EXPECT_NEAR(e, M_PI / 4, 1e-9);
}

TEST(Fitness, HandWorkedHistogram) {
  // 3 cm along the field (bin 0) and 1 cm at 10° (E = 10°, bins are 4.5° wide: bin 2). h0 = 0.75, h2 = 0.25.
  // F = 10 · 2/(1.5√(2π)) · (e^0 · |0.75 − 0|₊ + e^{−½(1/1.5)²} · |0 − 0.25|₊ + e^{−½(2/1.5)²} · |0.25 − 0|₊)
  //   = 5.319230 · (0.75 + 0.25 · 0.411112) = 4.536123.
  const Body grid = makeGrid(20, 20, 1.0);
  const DirectionField field = constantField(grid, Eigen::Vector3d::UnitX());
  const std::vector<SurfacePolyline> curves = {straightCurve(grid, {3, 0, 5}, 0.0, 3.0),
                                               straightCurve(grid, {3, 0, 12}, 10.0, 1.0)};
  const FitnessReport r = evaluateFitness(grid, field, curves);
  const std::vector<double> expected = {0.75, 0, 0.25, 0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(r.histogram[i], expected[i], 1e-12) << i;
  EXPECT_NEAR(r.F, 4.536123, 1e-6);
  EXPECT_NEAR(fitnessFromHistogram(expected), 4.536123, 1e-6);
  // A rising histogram gains nothing: |·|₊ truncates.
  EXPECT_NEAR(fitnessFromHistogram({0, 0.5, 0.5, 0, 0, 0, 0, 0, 0, 0}),
              10 * 2 / (1.5 * std::sqrt(2 * M_PI)) * std::exp(-0.5 * (16.0 / 9.0)) * 0.5, 1e-12);
}

TEST(Fitness, PerCurveScoreEq4) {
  // One curve: 2 cm at 0° then 2 cm at 30°: E(C) = (2 · 0 + 2 · 30°) / 4 = 15°.
  const Body grid = makeGrid(20, 20, 1.0);
  const DirectionField field = constantField(grid, Eigen::Vector3d::UnitX());
  SurfacePolyline c = straightCurve(grid, {3, 0, 5}, 0.0, 2.0);
  const double a = 30.0 * M_PI / 180.0;
  const Eigen::Vector3d d(std::cos(a), 0, std::sin(a));
  CurveTrace second = traceCurve(
      grid, c.back().end(), d, [&](int, const Eigen::Vector3d&) { return d; }, 2.0);
  c.insert(c.end(), second.segments.begin(), second.segments.end());
  const SurfacePolyline other = straightCurve(grid, {3, 0, 15}, 40.0, 3.0); // E = π/4 − |π/4 − 40°| = 40°
  const FitnessReport r = evaluateFitness(grid, field, {c, other, {}});
  ASSERT_EQ(r.curveScores.size(), 3u);
  EXPECT_NEAR(r.curveScores[0], 15.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(r.curveScores[1], 40.0 * M_PI / 180.0, 1e-9);
  EXPECT_EQ(r.curveScores[2], 0.0);
  EXPECT_NEAR(r.totalLength, 7.0, 1e-9);
}

TEST(Fitness, HistogramSumsToOneAndRotationInvariantInFourDirectionMode) {
  const Body sphere = makeSphere(20.0, 2.0);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  // A random smooth-ish field: a fixed 3D vector projected into each face.
  DirectionField field;
  field.symmetry = 4;
  field.directions.resize(sphere.numFaces(), 3);
  field.magnitudes = Eigen::VectorXd::Ones(sphere.numFaces());
  DirectionField rotated = field;
  for (int f = 0; f < sphere.numFaces(); ++f) {
    const Eigen::Vector3d n = sphere.faceNormals().row(f).transpose();
    Eigen::Vector3d v(g(rng), g(rng), g(rng));
    v = (v - v.dot(n) * n).normalized();
    field.directions.row(f) = v.transpose();
    rotated.directions.row(f) = n.cross(v).transpose();
  }
  // Random curves: wandering traces.
  std::vector<SurfacePolyline> curves;
  for (int c = 0; c < 8; ++c) {
    Eigen::Vector3d turn(g(rng), g(rng), g(rng));
    CurveTrace t = traceCurve(
        sphere, SurfacePoint(static_cast<int>(rng() % sphere.numFaces()), Eigen::Vector3d::Constant(1.0 / 3.0)), turn,
        [&](int, const Eigen::Vector3d& prev) { return Eigen::Vector3d(prev + 0.3 * turn.normalized()); }, 40.0);
    curves.push_back(t.segments);
  }
  const FitnessReport a = evaluateFitness(sphere, field, curves);
  const FitnessReport b = evaluateFitness(sphere, rotated, curves);
  EXPECT_NEAR(sum(a.histogram), 1.0, 1e-12);
  EXPECT_GT(a.totalLength, 100.0);
  EXPECT_NEAR(a.F, b.F, 1e-9);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(a.histogram[i], b.histogram[i], 1e-9);
  EXPECT_NEAR(sum(a.leftHistogram), 1.0, 1e-12);
  EXPECT_NEAR(sum(a.rightHistogram), 1.0, 1e-12);
}

TEST(Fitness, LeftAndRightHalvesSplitAtThePlane) {
  // Grid x in [0, 60]; plane x = 30 (n = +X: left is x > 30). A curve along the field crosses it; on the left a
  // second curve at 45°.
  const Body grid = makeGrid(60, 20, 1.0);
  const DirectionField field = constantField(grid, Eigen::Vector3d::UnitX());
  FitnessOptions opt;
  opt.sagittalPlane = Eigen::Vector4d(1, 0, 0, -30);
  const SurfacePolyline crossing = straightCurve(grid, {20.5, 0, 5.5}, 0.0, 20.0); // from x = 20.5 to 40.5
  const SurfacePolyline diagonal = straightCurve(grid, {40, 0, 8}, 45.0, 10.0);
  const FitnessReport r = evaluateFitness(grid, field, {crossing, diagonal}, opt);
  EXPECT_NEAR(r.rightF, kPerfect, 1e-9);
  EXPECT_NEAR(r.rightHistogram[0], 1.0, 1e-9);
  // Left: the crossing curve's part beyond x = 30 in bin 0, the 10 cm diagonal in bin 9.
  const double leftPart = grid.position(crossing.front().start()).x() + 20.0 - 30.0;
  EXPECT_NEAR(r.leftHistogram[0], leftPart / (leftPart + 10.0), 1e-9);
  EXPECT_NEAR(r.leftHistogram[9], 10.0 / (leftPart + 10.0), 1e-9);
  EXPECT_NEAR(r.leftF, fitnessFromHistogram(r.leftHistogram), 1e-12);
  EXPECT_LT(r.leftF, r.rightF);
}

TEST(Fitness, BadInput) {
  const Body grid = makeGrid(4, 4, 1.0);
  const DirectionField field = constantField(grid, Eigen::Vector3d::UnitX());
  EXPECT_THROW(evaluateFitness(grid, field, {{FaceSegment{grid.numFaces(), {1, 0, 0}, {0, 1, 0}}}}), Error);
  const Body other = makeGrid(5, 5, 1.0);
  EXPECT_THROW(evaluateFitness(other, field, {}), Error);
  const FitnessReport empty = evaluateFitness(grid, field, {});
  EXPECT_EQ(empty.F, 0.0);
  EXPECT_EQ(empty.histogram.size(), 10u);
}

} // namespace
} // namespace stylevo
