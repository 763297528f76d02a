// Fitness refuses inputs it cannot score (issue 10, "fix on the way"): a segment in a face whose field direction is
// zero or NaN (it used to count as perfectly aligned, bin 0), and a field with no strokes at all (DirectionField of
// an empty StrokeSet: every confidence 0).
#include "core/design/fitness.h"

#include "core/mesh/primitives.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace stylevo {
namespace {

DirectionField constantField(const Body& body) {
  DirectionField f;
  f.directions = Eigen::RowVector3d(1, 0, 0).replicate(body.numFaces(), 1);
  f.magnitudes = Eigen::VectorXd::Ones(body.numFaces());
  return f;
}

// One segment across face f, from corner 0 to the middle of the opposite edge.
std::vector<SurfacePolyline> segmentIn(int f) {
  return {{FaceSegment{f, {1, 0, 0}, {0, 0.5, 0.5}}}};
}

std::string messageOf(const Body& body, const DirectionField& field, const std::vector<SurfacePolyline>& curves) {
  try {
    evaluateFitness(body, field, curves);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FitnessRefusal, ZeroOrNanDirectionInACrossedFaceIsAnErrorNamingTheFace) {
  const Body grid = makeGrid(6, 6, 1.0);
  DirectionField field = constantField(grid);
  EXPECT_NO_THROW(evaluateFitness(grid, field, segmentIn(7)));
  field.directions.row(7).setZero();
  const std::string zero = messageOf(grid, field, segmentIn(7));
  EXPECT_NE(zero.find("face 7"), std::string::npos) << zero;
  field.directions.row(7).setConstant(std::numeric_limits<double>::quiet_NaN());
  const std::string nan = messageOf(grid, field, segmentIn(7));
  EXPECT_NE(nan.find("face 7"), std::string::npos) << nan;
  // A bad direction in a face no curve crosses is not an error.
  const FitnessReport r = evaluateFitness(grid, field, segmentIn(8));
  EXPECT_GT(r.totalLength, 0.0);
}

TEST(FitnessRefusal, FieldWithoutStrokesIsAnError) {
  const Body grid = makeGrid(6, 6, 1.0);
  DirectionField field = constantField(grid);
  field.magnitudes.setZero(); // what DirectionFieldSolver::solve gives for an empty stroke set
  const std::string msg = messageOf(grid, field, segmentIn(3));
  EXPECT_NE(msg.find("no strokes"), std::string::npos) << msg;
  EXPECT_THROW(evaluateFitness(grid, field, {}), Error);
  // The real thing: the solver's field of an empty stroke set.
  const DirectionField none = DirectionFieldSolver(grid).solve(StrokeSet{});
  EXPECT_THROW(evaluateFitness(grid, none, segmentIn(3)), Error);
  // One face with confidence is enough to score.
  field.magnitudes[0] = 1.0;
  EXPECT_NO_THROW(evaluateFitness(grid, field, segmentIn(3)));
}

} // namespace
} // namespace stylevo
