#include "core/streamlines/direction_field.h"

#include "core/mesh/primitives.h"
#include "core/util/error.h"
#include "stroke_helpers.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace stylevo {
namespace {

using test::fieldAngleDegrees;
using test::strokeAlong;

Eigen::Vector3d east(const Eigen::Vector3d& p) {
  return Eigen::Vector3d::UnitY().cross(p).normalized();
}
Eigen::Vector3d north(const Eigen::Vector3d& p) {
  return p.cross(east(p)).normalized();
}
Eigen::Vector3d onSphere(double r, double latDeg, double lonDeg) {
  const double la = latDeg * M_PI / 180.0, lo = lonDeg * M_PI / 180.0;
  return r * Eigen::Vector3d(std::cos(la) * std::sin(lo), std::sin(la), std::cos(la) * std::cos(lo));
}

// Largest angle between the field and any stroke segment, over the faces the strokes cross.
double maxStrokeDeviation(const Body& body, const DirectionField& field, const StrokeSet& strokes) {
  double worst = 0.0;
  for (const AnchorStroke& s : strokes.strokes)
    for (const FaceSegment& seg : s.segments) {
      const Eigen::Vector3d t = body.position(seg.end()) - body.position(seg.start());
      if (t.norm() < 1e-9) continue;
      worst = std::max(worst, fieldAngleDegrees(field, seg.face, t));
    }
  return worst;
}

// Three strokes on a body-sized sphere (R = 50 cm) that do not cross: a latitude arc (geodesically curved), a
// meridian arc and a 45° rhumb-line arc.
StrokeSet sphereStrokes(const Body& sphere, FieldSymmetry symmetry) {
  StrokeSet set;
  set.symmetry = symmetry;
  set.strokes.push_back(strokeAlong(sphere, onSphere(50, 40, 0), east, 60.0));
  set.strokes.push_back(strokeAlong(sphere, onSphere(50, -50, 180), north, 60.0));
  set.strokes.push_back(strokeAlong(
      sphere, onSphere(50, -30, 60), [](const Eigen::Vector3d& p) { return (east(p) + north(p)).normalized(); }, 50.0));
  return set;
}

TEST(DirectionField, MatchesStrokesWithinTwoDegreesBothFormulations) {
  const Body sphere = makeSphere(50.0, 2.0);
  for (FieldSymmetry sym : {FieldSymmetry::Four, FieldSymmetry::Two}) {
    FieldOptions opt;
    opt.symmetry = sym;
    DirectionFieldSolver solver(sphere, opt);
    const StrokeSet strokes = sphereStrokes(sphere, sym);
    ASSERT_GT(strokes.strokes[0].segments.size(), 10u);
    for (FieldFormulation form : {FieldFormulation::Guidance, FieldFormulation::Constrained}) {
      const DirectionField field = solver.solve(strokes, form);
      const double dev = maxStrokeDeviation(sphere, field, strokes);
      std::printf("N=%d %s: max stroke deviation %.4f deg (%d back-substitutions)\n", field.symmetry,
                  form == FieldFormulation::Guidance ? "guidance" : "constrained", dev, field.iterations);
      EXPECT_LT(dev, 2.0);
      EXPECT_NEAR(field.maxStrokeErrorDegrees, dev, 2.0);
    }
  }
}

TEST(DirectionField, SingleGuidanceSolveIsLessFaithful) {
  // The plain Knöppel right-hand-side solve (no phase correction) is the baseline the iteration improves on. (A
  // coarser sphere than the other tests': the comparison does not need their resolution.)
  const Body sphere = makeSphere(50.0, 4.0);
  FieldOptions opt;
  opt.maxGuidanceIterations = 0;
  DirectionFieldSolver plain(sphere, opt);
  DirectionFieldSolver iterated(sphere);
  const StrokeSet strokes = sphereStrokes(sphere, FieldSymmetry::Four);
  const double devPlain = maxStrokeDeviation(sphere, plain.solve(strokes), strokes);
  const double devIter = maxStrokeDeviation(sphere, iterated.solve(strokes), strokes);
  std::printf("single guidance solve: %.3f deg, iterated: %.3f deg\n", devPlain, devIter);
  EXPECT_LE(devIter, devPlain + 1e-9);
}

TEST(DirectionField, WarmStartAfterAnEditMatchesAColdSolve) {
  const Body sphere = makeSphere(50.0, 2.0);
  DirectionFieldSolver solver(sphere);
  const StrokeSet all = sphereStrokes(sphere, FieldSymmetry::Four);
  StrokeSet less = all;
  less.strokes.pop_back();
  const DirectionField before = solver.solve(less);
  ASSERT_EQ(before.sources.size(), sphere.numFaces());
  const DirectionField cold = solver.solve(all);
  const DirectionField warm = solver.solveFrom(all, before);
  EXPECT_LT(maxStrokeDeviation(sphere, warm, all), 2.0);
  EXPECT_LE(warm.iterations, cold.iterations);
  // Both are the same hard-constrained interpolant, up to the solver tolerance.
  double worst = 0.0;
  for (int f = 0; f < sphere.numFaces(); ++f)
    if (cold.magnitudes(f) > 0.1) worst = std::max(worst, fieldAngleDegrees(warm, f, cold.direction(f)));
  EXPECT_LT(worst, 5.0);
  // A field from another symmetry (or without sources) falls back to a cold solve.
  EXPECT_EQ(solver.solveFrom(all, DirectionField{}).iterations, cold.iterations);

  // solveEdit (multigrid, no back-substitution) after adding the stroke, after removing it, and from nothing: as close
  // to the guidance solve converged to 0.001° on the stroke faces as the full solve is, and exact on them.
  // The references: the guidance solve and the multigrid both converged tightly (the same interpolant: they agree).
  FieldOptions tight;
  tight.guidanceToleranceDegrees = 0.001;
  tight.maxGuidanceIterations = 400;
  tight.coldEditTolerance = 1e-9;
  tight.edit.absoluteTolerance = 1e-12;
  DirectionFieldSolver reference(sphere, tight);
  const DirectionField exactAll = reference.solve(all), exactLess = reference.solveEdit(less, DirectionField{});
  {
    const Eigen::VectorXd diff = fieldAngleDifferenceDegrees(reference.solveEdit(all, DirectionField{}), exactAll);
    std::printf("converged guidance vs multigrid: %d back-substitutions, mean %.5f max %.4f deg\n", exactAll.iterations,
                diff.mean(), diff.maxCoeff());
    EXPECT_LT(diff.mean(), 1e-3);
    EXPECT_LT(diff.maxCoeff(), 0.5);
  }
  const double fullMean = fieldAngleDifferenceDegrees(cold, exactAll).mean(); // the full solve's own distance
  DirectionField otherSymmetry = before;
  otherSymmetry.symmetry = 2; // ignored as a start
  struct Case {
    const char* what;
    DirectionField field;
    const DirectionField& exact;
  };
  // A stroke moved (the latitude arc 4° south), and a stroke drawn (the app's preview: half of it, then all of it,
  // each edit from the previous one's field).
  StrokeSet moved = all;
  moved.strokes[0] = strokeAlong(sphere, onSphere(50, 36, 0), east, 60.0);
  const DirectionField exactMoved = reference.solveEdit(moved, DirectionField{});
  StrokeSet half = less;
  half.strokes.push_back(all.strokes.back());
  half.strokes.back().segments.resize(all.strokes.back().segments.size() / 2);
  const Case cases[] = {{"add", solver.solveEdit(all, before), exactAll},
                        {"remove", solver.solveEdit(less, exactAll), exactLess},
                        {"move", solver.solveEdit(moved, exactAll), exactMoved},
                        {"draw", solver.solveEdit(all, solver.solveEdit(half, before)), exactAll},
                        {"cold", solver.solveEdit(all, DirectionField{}), exactAll},
                        {"other symmetry", solver.solveEdit(all, otherSymmetry), exactAll}};
  for (const Case& c : cases) {
    const Eigen::VectorXd diff = fieldAngleDifferenceDegrees(c.field, c.exact);
    double confident = 0.0;
    for (int f = 0; f < sphere.numFaces(); ++f)
      if (c.exact.magnitudes(f) > 0.1) confident = std::max(confident, diff(f));
    std::printf("solveEdit %s: %d iterations, angle to the converged field mean %.4f max %.3f (|z| > 0.1: %.3f) deg; "
                "full solve: mean %.4f\n",
                c.what, c.field.iterations, diff.mean(), diff.maxCoeff(), confident, fullMean);
    // A third of the strokes added at once is a large edit: reduced 33-fold it is as close as the full solve.
    EXPECT_LT(diff.mean(), fullMean + 0.1) << c.what;
    EXPECT_LT(confident, 2.0) << c.what;
    EXPECT_LT(c.field.maxStrokeErrorDegrees, 1e-6) << c.what;
    const std::string what = c.what;
    EXPECT_LT(maxStrokeDeviation(sphere, c.field,
                                 what == "remove" ? less
                                 : what == "move" ? moved
                                                  : all),
              2.0)
        << c.what;
  }
}

TEST(DirectionField, CylinderLengthwiseStrokeGivesLengthwiseField) {
  const Body cyl = makeCylinder(8.0, 40.0, 1.0);
  for (FieldSymmetry sym : {FieldSymmetry::Four, FieldSymmetry::Two}) {
    FieldOptions opt;
    opt.symmetry = sym;
    DirectionFieldSolver solver(cyl, opt);
    StrokeSet set;
    set.symmetry = sym;
    set.strokes.push_back(strokeAlong(
        cyl, Eigen::Vector3d(8, 5, 0), [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitY(); }, 30.0));
    ASSERT_GT(set.strokes[0].segments.size(), 20u);
    for (FieldFormulation form : {FieldFormulation::Guidance, FieldFormulation::Constrained}) {
      const DirectionField field = solver.solve(set, form);
      double worst = 0.0;
      for (int f = 0; f < cyl.numFaces(); ++f)
        worst = std::max(worst, fieldAngleDegrees(field, f, Eigen::Vector3d::UnitY()));
      EXPECT_LT(worst, 2.0) << "N=" << field.symmetry;
    }
  }
}

TEST(DirectionField, VerticalAndHorizontalStrokesDoNotBlendDiagonally) {
  // Grid in the XZ plane: a stroke along Z at x = 15 and one along X at x = 35..45. In 4-direction mode both are
  // the same power-field value, so the field stays axis-aligned everywhere, also between them.
  const Body grid = makeGrid(60, 30, 1.0);
  DirectionFieldSolver solver(grid);
  StrokeSet set;
  set.strokes.push_back(strokeAlong(
      grid, Eigen::Vector3d(15, 0, 3), [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitZ(); }, 24.0));
  set.strokes.push_back(strokeAlong(
      grid, Eigen::Vector3d(35, 0, 15), [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitX(); }, 10.0));
  for (FieldFormulation form : {FieldFormulation::Guidance, FieldFormulation::Constrained}) {
    const DirectionField field = solver.solve(set, form);
    double worst = 0.0;
    for (int f = 0; f < grid.numFaces(); ++f)
      worst = std::max(worst, fieldAngleDegrees(field, f, Eigen::Vector3d::UnitX()));
    EXPECT_LT(worst, 2.0);
    // Between the strokes the field is confident (no cancellation into a singularity).
    const Eigen::Vector3d mid(25.5, 0, 15.5);
    const int f = grid.vertexPoint(test::nearestVertex(grid, mid)).face;
    EXPECT_GT(field.magnitudes(f), 0.2);
  }
  // In 2-direction mode the same strokes disagree (a line field cannot hold both), so the field between them must
  // pass through a low-confidence zone.
  FieldOptions two;
  two.symmetry = FieldSymmetry::Two;
  DirectionFieldSolver lineSolver(grid, two);
  set.symmetry = FieldSymmetry::Two;
  const DirectionField lines = lineSolver.solve(set, FieldFormulation::Constrained);
  double minMag = 1.0;
  for (int f = 0; f < grid.numFaces(); ++f) {
    const Eigen::Vector3d c = test::faceCentroid(grid, f);
    if (c.x() > 17 && c.x() < 33 && std::abs(c.z() - 15) < 3) minMag = std::min(minMag, lines.magnitudes(f));
  }
  EXPECT_LT(minMag, 0.2);
}

TEST(DirectionField, EmptyStrokesAndBadInput) {
  const Body sphere = makeIcosphere(5.0, 2);
  DirectionFieldSolver solver(sphere);
  const DirectionField field = solver.solve(StrokeSet{});
  EXPECT_EQ(field.numFaces(), sphere.numFaces());
  EXPECT_DOUBLE_EQ(field.magnitudes.maxCoeff(), 0.0);
  for (int f = 0; f < sphere.numFaces(); ++f) EXPECT_NEAR(field.direction(f).norm(), 1.0, 1e-12);
  StrokeSet bad;
  bad.strokes.push_back(AnchorStroke{{FaceSegment{sphere.numFaces(), {1, 0, 0}, {0, 1, 0}}}, 1.0});
  EXPECT_THROW(solver.solve(bad), Error);
  bad.strokes[0].segments[0].face = 0;
  bad.strokes[0].weight = -1.0;
  EXPECT_THROW(solver.solve(bad), Error);
  FieldOptions o;
  o.smoothnessLength = 0.0;
  EXPECT_THROW(DirectionFieldSolver(sphere, o), Error);
}

TEST(DirectionField, DirectionsAreUnitTangents) {
  const Body sphere = makeSphere(50.0, 3.0);
  DirectionFieldSolver solver(sphere);
  const DirectionField field = solver.solve(sphereStrokes(sphere, FieldSymmetry::Four));
  for (int f = 0; f < sphere.numFaces(); ++f) {
    EXPECT_NEAR(field.direction(f).norm(), 1.0, 1e-9);
    EXPECT_NEAR(field.direction(f).dot(sphere.faceNormals().row(f).transpose()), 0.0, 1e-9);
    EXPECT_GE(field.magnitudes(f), 0.0);
    EXPECT_LE(field.magnitudes(f), 1.0);
  }
}

} // namespace
} // namespace stylevo
