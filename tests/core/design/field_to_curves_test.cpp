#include "core/design/field_to_curves.h"

#include "core/design/curves_to_field.h"
#include "core/design/panels.h"
#include "core/design/round_trip.h"
#include "core/mesh/surface_path.h"
#include "core/util/error.h"
#include "design_fixtures.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <tuple>

namespace stylevo {
namespace {

struct RoundTrip {
  CurveNetwork curves;
  int panelsBefore = 0, panelsAfter = 0;
  double hausdorff = 0.0;
};

RoundTrip roundTrip(const Body& body, const CurveNetwork& net) {
  const HeatGeodesicSolver solver(body, designFieldHeatOptions());
  const FieldToCurves toCurves(body);
  RoundTrip r;
  const DesignField d = curvesToField(solver, net);
  r.panelsBefore = computePanels(body, d).count();
  r.curves = toCurves(d);
  r.panelsAfter = computePanels(body, curvesToField(solver, r.curves)).count();
  r.hausdorff = hausdorffDistance(body, net, r.curves);
  return r;
}

void expectValid(const Body& body, const CurveNetwork& net) {
  for (const auto& c : net.curves) {
    ASSERT_FALSE(c.segments.empty());
    for (size_t i = 0; i < c.segments.size(); ++i) {
      const auto& s = c.segments[i];
      ASSERT_GE(s.face, 0);
      ASSERT_LT(s.face, body.numFaces());
      EXPECT_TRUE(s.a.allFinite() && s.b.allFinite());
      EXPECT_GE(s.a.minCoeff(), -1e-9);
      EXPECT_GE(s.b.minCoeff(), -1e-9);
      EXPECT_NEAR(s.a.sum(), 1.0, 1e-9);
      EXPECT_NEAR(s.b.sum(), 1.0, 1e-9);
      if (i > 0) {
        EXPECT_LT((body.position(c.segments[i - 1].end()) - body.position(s.start())).norm(), 1e-6);
      }
    }
  }
}

TEST(FieldToCurves, RingAroundACylinderSurvivesARoundTrip) {
  const Body c = makeCylinder(5.0, 20.0, 0.5);
  const auto net = CurveNetwork::fromPolylines(c, test::section(c, Eigen::Vector3d::UnitY(), 10.2));
  const RoundTrip r = roundTrip(c, net);
  expectValid(c, r.curves);
  ASSERT_EQ(r.curves.numCurves(), 1);
  EXPECT_TRUE(r.curves.curves[0].closed());
  EXPECT_TRUE(r.curves.nodes.empty());
  EXPECT_EQ(r.panelsBefore, 2);
  EXPECT_EQ(r.panelsAfter, 2);
  EXPECT_LT(r.hausdorff, 0.3);
}

TEST(FieldToCurves, TJunctionsSurviveARoundTrip) {
  const Body s = makeSphere(10.0, 0.6);
  const auto net = CurveNetwork::fromPolylines(s, test::sphereT(s));
  const RoundTrip r = roundTrip(s, net);
  expectValid(s, r.curves);
  EXPECT_EQ(r.curves.numJunctions(), 2);
  EXPECT_EQ(r.curves.numTerminals(), 0);
  EXPECT_EQ(r.curves.numCurves(), 3);
  for (const auto& n : r.curves.nodes) EXPECT_EQ(n.curves.size(), 3u);
  EXPECT_EQ(r.panelsBefore, 3);
  EXPECT_EQ(r.panelsAfter, 3);
  EXPECT_LT(r.hausdorff, 0.3);
}

TEST(FieldToCurves, XJunctionsSurviveARoundTrip) {
  const Body s = makeSphere(10.0, 0.6);
  const auto net = CurveNetwork::fromPolylines(s, test::sphereX(s));
  const RoundTrip r = roundTrip(s, net);
  expectValid(s, r.curves);
  EXPECT_EQ(r.curves.numJunctions(), 2);
  EXPECT_EQ(r.curves.numCurves(), 4);
  for (const auto& n : r.curves.nodes) EXPECT_EQ(n.curves.size(), 4u);
  EXPECT_EQ(r.panelsBefore, 4);
  EXPECT_EQ(r.panelsAfter, 4);
  EXPECT_LT(r.hausdorff, 0.3);
}

// An X of two great circles crossing at 40 / 140 degrees (princess_lines' X at the knee is 40-50 degrees): the equator
// and the plane through the poles' axis turned 50 degrees from x = 0, junctions at (0, 0, +-10). Ten round trips leave
// both junctions where they are, whatever the radius of the distance fit (junctionFitRadius 2-4 cm; 0 is the line fits
// of relocateJunctions alone). Measured: 0.001-0.056 cm after ten trips.
TEST(FieldToCurves, AcuteXJunctionsAreFixedPoints) {
  const Body s = makeSphere(10.0, 0.6);
  const Eigen::Vector3d Y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d n(std::cos(5.0 * M_PI / 18.0), std::sin(5.0 * M_PI / 18.0), 0.0);
  const auto eq = test::section(s, Y, 0.0), tilt = test::section(s, n, 0.0);
  auto pieces = clipPolylines(s, eq, planeFunction(s, n, 0.0));
  pieces = test::concat(pieces, clipPolylines(s, eq, planeFunction(s, -n, 0.0)));
  pieces = test::concat(pieces, clipPolylines(s, tilt, planeFunction(s, Y, 0.0)));
  pieces = test::concat(pieces, clipPolylines(s, tilt, planeFunction(s, -Y, 0.0)));
  const CurveNetwork net = CurveNetwork::fromPolylines(s, pieces);
  ASSERT_EQ(net.numJunctions(), 2);
  const HeatGeodesicSolver solver(s, designFieldHeatOptions());
  for (const double radius : {3.0, 2.0, 4.0, 0.0}) {
    FieldToCurvesOptions o;
    o.junctionFitRadius = radius;
    const FieldToCurves toCurves(s, o);
    CurveNetwork cur = net;
    for (int trip = 1; trip <= 10; ++trip) {
      cur = toCurves(curvesToField(solver, cur));
      ASSERT_EQ(cur.numJunctions(), 2) << "radius " << radius << " trip " << trip;
    }
    for (const auto& node : cur.nodes) {
      if (node.kind != CurveNodeKind::Junction) continue;
      const Eigen::Vector3d target(0.0, 0.0, node.position.z() > 0.0 ? 10.0 : -10.0);
      EXPECT_LT((node.position - target).norm(), 0.1) << "radius " << radius;
    }
    EXPECT_LT(hausdorffDistance(s, net, cur), 0.3) << "radius " << radius;
  }
}

// Twenty round trips of `net` on `body` with `options`, `check(trip, result)` after each: `offset` of the curves after
// the first and the last, and their Hausdorff distance from `net` after the last.
struct TwentyTrips {
  double offset1 = 0.0, offset20 = 0.0, hausdorff20 = 0.0;
};
template <class Offset, class Check>
TwentyTrips twentyTrips(const Body& body, const HeatGeodesicSolver& solver, const CurveNetwork& net,
                        const FieldToCurvesOptions& options, Offset&& offset, Check&& check) {
  const FieldToCurves toCurves(body, options);
  CurveNetwork cur = net;
  TwentyTrips out;
  for (int trip = 1; trip <= 20; ++trip) {
    const FieldToCurvesResult r = toCurves.convert(curvesToField(solver, cur));
    cur = r.curves;
    check(trip, r);
    if (trip == 1) out.offset1 = offset(cur);
  }
  out.offset20 = offset(cur);
  out.hausdorff20 = hausdorffDistance(body, net, cur);
  return out;
}

// Two T junctions whose stem leaves acutely and bends: on a sphere of radius 10 the equator and the northern arc of a
// small circle (radius 7.2 cm, its plane through P = (10, 0, 0) tilted towards the pole), which leaves the equator at
// P and at Q at ~55 degrees and bends away from it. The star of straight segments of fitJunctionsToDistance does not
// fit these junctions' distances and is refused; fitJunctionBranches fits each junction with its branches' first 5 cm
// as curves. Measured after 1 / 20 round trips: the junctions 0.18 / 0.53 cm from the original ones with the branch
// fit (both fitted on the first trip; the star fit takes them later), 1.19 / 1.12 cm without it (the line fits of
// relocateJunctions); the curves' Hausdorff distance after 20 trips 0.41 against 0.48 cm.
TEST(FieldToCurves, JunctionsOfBentBranchesAreFittedWithTheirBranches) {
  const Body s = makeSphere(10.0, 0.6);
  const Eigen::Vector3d Y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, 0.9, 0.5).normalized();
  const double c = n.dot(Eigen::Vector3d(10.0, 0.0, 0.0));
  const auto eq = test::section(s, Y, 0.0);
  auto pieces = clipPolylines(s, eq, planeFunction(s, n, -c));
  pieces = test::concat(pieces, clipPolylines(s, eq, planeFunction(s, -n, c)));
  pieces = test::concat(pieces, clipPolylines(s, test::section(s, n, c), planeFunction(s, Y, 0.0)));
  const CurveNetwork net = CurveNetwork::fromPolylines(s, pieces);
  ASSERT_EQ(net.numJunctions(), 2);
  const HeatGeodesicSolver solver(s, designFieldHeatOptions());
  auto junctionOffset = [&](const CurveNetwork& cur) {
    double worst = 0.0;
    for (const auto& node : cur.nodes) {
      if (node.kind != CurveNodeKind::Junction) continue;
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& e : net.nodes) nearest = std::min(nearest, (node.position - e.position).norm());
      worst = std::max(worst, nearest);
    }
    return worst;
  };
  struct Run {
    int branchFits = 0;
    double offset1 = 0.0, offset20 = 0.0, hausdorff20 = 0.0;
  };
  auto run = [&](double length) {
    FieldToCurvesOptions o;
    o.junctionBranchFitLength = length;
    Run out;
    const TwentyTrips t = twentyTrips(s, solver, net, o, junctionOffset, [&](int trip, const FieldToCurvesResult& r) {
      EXPECT_EQ(r.curves.numJunctions(), 2) << "length " << length << " trip " << trip;
      if (trip == 1) out.branchFits = r.stats.branchFits;
    });
    out.offset1 = t.offset1;
    out.offset20 = t.offset20;
    out.hausdorff20 = t.hausdorff20;
    return out;
  };
  const Run fitted = run(5.0), lines = run(0.0);
  EXPECT_EQ(fitted.branchFits, 2);
  EXPECT_EQ(lines.branchFits, 0);
  EXPECT_LT(fitted.offset1, 0.3);
  EXPECT_LT(fitted.offset20, 0.7);
  EXPECT_LT(fitted.hausdorff20, 0.5);
  EXPECT_GT(lines.offset1, 3.0 * fitted.offset1);
  EXPECT_GT(lines.offset20, 1.5 * fitted.offset20);
}

// On a flat grid (makeGrid: x and z from 0): the line x = p.x from the edge z = 0 up to p and the line z = p.z from p
// to the far edge in x, as polylines: an L with its corner at p.
std::vector<SurfacePolyline> gridL(const Body& g, const Eigen::Vector3d& p) {
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Z = Eigen::Vector3d::UnitZ();
  return test::concat(clipPolylines(g, test::section(g, X, p.x()), planeFunction(g, -Z, p.z())),
                      clipPolylines(g, test::section(g, Z, p.z()), planeFunction(g, X, -p.x())));
}

// A seam with a right-angled corner (an L across a flat 30 x 30 cm grid from the edge z = 0 to the edge x = 30, the
// corner at (8.13, 15.2)): smoothed and fitted as a parabola is fitted, the corner is cut by a little more on every
// round trip; fitted as a corner it stays where it is.
TEST(FieldToCurves, CornersStayCorners) {
  const Body g = makeGrid(30, 30, 1.0);
  const HeatGeodesicSolver solver(g, designFieldHeatOptions());
  const Eigen::Vector3d corner(8.13, 0.0, 15.2);
  const CurveNetwork original = CurveNetwork::fromPolylines(g, gridL(g, corner));
  ASSERT_EQ(original.numCurves(), 1);
  ASSERT_EQ(original.count(CurveNodeKind::Boundary), 2);
  ASSERT_NEAR(polylineLength(g, original.curves[0].segments), corner.z() + 30.0 - corner.x(), 0.01);
  // The distance from the corner to the nearest point of the curves.
  auto cornerOffset = [&](const CurveNetwork& net) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& c : net.curves)
      for (const auto& sg : c.segments) {
        const Eigen::Vector3d a = g.position(sg.start()), ab = g.position(sg.end()) - a;
        const double t = ab.squaredNorm() > 0.0 ? std::clamp((corner - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        nearest = std::min(nearest, (a + t * ab - corner).norm());
      }
    return nearest;
  };
  auto run = [&](double angle) {
    FieldToCurvesOptions o;
    o.cornerFitAngle = angle;
    return twentyTrips(g, solver, original, o, cornerOffset, [&](int trip, const FieldToCurvesResult& r) {
      EXPECT_EQ(r.curves.numCurves(), 1) << angle << " degrees, trip " << trip;
      EXPECT_EQ(r.stats.cornerFits, angle > 0.0 ? 1 : 0) << angle << " degrees, trip " << trip;
    });
  };
  // The corner is found and kept whatever the angle that makes a corner, from 40 to 65 degrees (measured at each:
  // 0.0013 cm from the corner after one trip, 0.010 after 20; Hausdorff distance 0.26 cm). It is a fixed point: with
  // the first solve's penalty on the branches' full second differences, whose component along a branch pulled the
  // corner back towards the smoothed one, it was 0.016 and 0.17 cm.
  const TwentyTrips cut = run(0.0);
  for (const double angle : {40.0, 50.0, 65.0}) {
    const TwentyTrips kept = run(angle);
    EXPECT_LT(kept.offset1, 0.01) << angle;
    EXPECT_LT(kept.offset20, 0.03) << angle;
    EXPECT_LT(kept.hausdorff20, 0.35) << angle;
    EXPECT_GT(cut.offset20, 20.0 * kept.offset20) << angle;
  }
  EXPECT_GT(cut.offset1, 0.3);  // measured 0.46
  EXPECT_GT(cut.offset20, 1.0); // measured 1.33
}

// A T across a flat 30 x 30 cm grid (the line z = 15.2 from edge to edge, the stem x = 8.13 from the edge z = 0 up to
// it) fitted with its branches (fitJunctionBranches; the star fit turned off): a fixed point of round trips. The
// branch to the near edge x = 0 is shorter than the model's reach; the band vertices beyond its far end, where the
// curve goes on to the edge but the model does not, are left out of the fit. Counted, they faded the fit to a third
// (root mean square 0.084 cm for a junction placed exactly): 0.0056 cm off after one trip and 0.12 after 20. Measured
// without them: 0.0000 and 0.0065 cm.
TEST(FieldToCurves, TJunctionFittedWithItsBranchesIsAFixedPoint) {
  const Body g = makeGrid(30, 30, 1.0);
  const HeatGeodesicSolver solver(g, designFieldHeatOptions());
  const Eigen::Vector3d tee(8.13, 0.0, 15.2);
  const CurveNetwork original = CurveNetwork::fromPolylines(
      g, test::concat(gridL(g, tee), clipPolylines(g, test::section(g, Eigen::Vector3d::UnitZ(), tee.z()),
                                                   planeFunction(g, -Eigen::Vector3d::UnitX(), tee.x()))));
  ASSERT_EQ(original.numJunctions(), 1);
  ASSERT_EQ(original.numCurves(), 3);
  auto junctionOffset = [&](const CurveNetwork& net) { return test::nearestJunction(net, tee); };
  FieldToCurvesOptions o;
  o.junctionFitMaxRms = 0.0; // every star fit refused: the branch fit places the junction
  const TwentyTrips t =
      twentyTrips(g, solver, original, o, junctionOffset, [&](int trip, const FieldToCurvesResult& r) {
        EXPECT_EQ(r.curves.numJunctions(), 1) << "trip " << trip;
        EXPECT_EQ(r.stats.branchFits, 1) << "trip " << trip;
      });
  EXPECT_LT(t.offset1, 0.002);
  EXPECT_LT(t.offset20, 0.02);
  EXPECT_LT(t.hausdorff20, 0.35);
}

// A Y across a flat 30 x 30 cm grid whose lower branches bend (princess_lines mutation-14's Y at the lower back): the
// stem x = 15.13 from the junction J = (15.13, 18.2) up to the edge, and on each side a branch 4.5 cm long at 20
// degrees below the horizontal that turns down to the edge z = 0. The star fit (fitJunctionsToDistance) accepts this
// junction on every trip, but its straight chords to the branches' points 3 cm out do not follow the bends and move
// it down by a little on every trip, the branches flattening towards a T. The branch fit, run from the star's place
// on every junction, holds it. Measured after 1 / 20 round trips, junction offset from J: 0.012 / 0.107 cm with the
// branch fit, 0.006 / 0.54 cm with the star fit alone (junctionBranchFitLength 0); the curves' Hausdorff distance
// after 20 trips 0.19 against 0.97 cm.
TEST(FieldToCurves, BentYJunctionIsHeldByTheBranchFitAfterTheStar) {
  const Body g = makeGrid(30, 30, 1.0);
  const HeatGeodesicSolver solver(g, designFieldHeatOptions());
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d J(15.13, 0.0, 18.2);
  const double a = 20.0 * M_PI / 180.0, len = 4.5;
  std::vector<SurfacePolyline> pieces = clipPolylines(g, test::section(g, X, J.x()), planeFunction(g, Z, -J.z()));
  for (const double side : {-1.0, 1.0}) {
    const Eigen::Vector3d d(side * std::cos(a), 0.0, -std::sin(a)), n(std::sin(a), 0.0, side * std::cos(a));
    const Eigen::Vector3d bend = J + len * d;
    const auto slant = clipPolylines(g, test::section(g, n, n.dot(J)), planeFunction(g, d, -d.dot(J)));
    pieces = test::concat(pieces, clipPolylines(g, slant, planeFunction(g, -d, d.dot(J) + len)));
    pieces = test::concat(pieces, clipPolylines(g, test::section(g, X, bend.x()), planeFunction(g, -Z, bend.z())));
  }
  const CurveNetwork original = CurveNetwork::fromPolylines(g, pieces);
  ASSERT_EQ(original.numJunctions(), 1);
  ASSERT_EQ(original.numCurves(), 3);
  auto junctionOffset = [&](const CurveNetwork& net) { return test::nearestJunction(net, J); };
  auto run = [&](double length) {
    FieldToCurvesOptions o;
    o.junctionBranchFitLength = length;
    return twentyTrips(g, solver, original, o, junctionOffset, [&](int trip, const FieldToCurvesResult& r) {
      EXPECT_EQ(r.curves.numJunctions(), 1) << "length " << length << " trip " << trip;
      EXPECT_EQ(r.stats.starFits, 1) << "length " << length << " trip " << trip;
      EXPECT_EQ(r.stats.branchFits, length > 0.0 ? 1 : 0) << "length " << length << " trip " << trip;
    });
  };
  const TwentyTrips fitted = run(5.0), star = run(0.0);
  EXPECT_LT(fitted.offset1, 0.03);
  EXPECT_LT(fitted.offset20, 0.2);
  EXPECT_LT(fitted.hausdorff20, 0.3);
  EXPECT_GT(star.offset20, 3.0 * fitted.offset20);
  EXPECT_GT(star.hausdorff20, 2.0 * fitted.hausdorff20);
}

TEST(FieldToCurves, SeamsRunningIntoTheBoundaryEndOnIt) {
  const Body c = makeCylinder(5.0, 20.0, 0.5);
  // Two vertical seams from cuff to cuff (plane x = 0) and a ring: 4 boundary ends, 4 T junctions, 4 panels.
  // (Planes off the vertex rows and columns, so the crossings are inside faces.)
  const double y0 = 10.2, x0 = 0.13;
  auto lines = test::section(c, Eigen::Vector3d::UnitX(), x0);
  std::vector<SurfacePolyline> pieces = clipPolylines(c, lines, planeFunction(c, Eigen::Vector3d::UnitY(), -y0));
  pieces = test::concat(pieces, clipPolylines(c, lines, planeFunction(c, -Eigen::Vector3d::UnitY(), y0)));
  auto ring = test::section(c, Eigen::Vector3d::UnitY(), y0);
  pieces = test::concat(pieces, clipPolylines(c, ring, planeFunction(c, Eigen::Vector3d::UnitX(), -x0)));
  pieces = test::concat(pieces, clipPolylines(c, ring, planeFunction(c, -Eigen::Vector3d::UnitX(), x0)));
  const auto net = CurveNetwork::fromPolylines(c, pieces);
  ASSERT_EQ(net.count(CurveNodeKind::Boundary), 4);
  ASSERT_EQ(net.numJunctions(), 2);
  const RoundTrip r = roundTrip(c, net);
  expectValid(c, r.curves);
  EXPECT_EQ(r.curves.count(CurveNodeKind::Boundary), 4);
  EXPECT_EQ(r.curves.numJunctions(), 2);
  EXPECT_EQ(r.curves.numTerminals(), 0);
  EXPECT_EQ(r.panelsBefore, 4);
  EXPECT_EQ(r.panelsAfter, 4);
  EXPECT_LT(r.hausdorff, 0.1); // measured 0.005 cm (the ends where their flat ends put them, the curves fitted)
}

// A straight seam meeting the domain boundary at a shallow angle: its band's flat end on the boundary runs from
// delta_d / sin(theta) behind the seam's end (the acute side) to delta_d ahead of it (the obtuse side, where the
// nearest point of the seam is its end), so the middle of the flat end is not where the seam ends. A line across a
// flat 30 x 30 cm grid (1 cm cells) from its edge z = 0 (x = 8.13) at 25 and 40 degrees to the edge x = 30 (at 65 and
// 50 degrees): over ten round trips both ends stay where they were (measured: within 0.001 cm) and the line stays
// straight. Ended at the middle of the flat end (flatEndForward false) the 25 degree end slid 0.5 cm in 3 trips.
TEST(FieldToCurves, ShallowBoundaryEndsStayWhereTheyAre) {
  const Body g = makeGrid(30, 30, 1.0);
  const HeatGeodesicSolver solver(g, designFieldHeatOptions());
  FieldToCurvesOptions middle;
  middle.flatEndForward = false;
  const FieldToCurves toCurves(g), toMiddle(g, middle);
  for (const double deg : {25.0, 40.0}) {
    const double a = deg * M_PI / 180.0;
    const Eigen::Vector3d n(-std::sin(a), 0.0, std::cos(a)), start(8.13, 0.0, 0.0);
    const CurveNetwork original = CurveNetwork::fromPolylines(g, test::section(g, n, n.dot(start)));
    ASSERT_EQ(original.count(CurveNodeKind::Boundary), 2) << deg;
    // The largest distance of an end of `net` from the nearest original end.
    auto endOffset = [&](const CurveNetwork& net) {
      double worst = 0.0;
      for (const auto& node : net.nodes) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& e : original.nodes) nearest = std::min(nearest, (node.position - e.position).norm());
        worst = std::max(worst, nearest);
      }
      return worst;
    };
    CurveNetwork cur = original;
    for (int trip = 1; trip <= 10; ++trip) {
      cur = toCurves(curvesToField(solver, cur));
      ASSERT_EQ(cur.numCurves(), 1) << deg << " degrees, trip " << trip;
      ASSERT_EQ(cur.count(CurveNodeKind::Boundary), 2) << deg << " degrees, trip " << trip;
      EXPECT_LT(endOffset(cur), 0.05) << deg << " degrees, trip " << trip;
    }
    EXPECT_LT(hausdorffDistance(g, original, cur), 0.2) << deg; // measured 0.02 (25 degrees) and 0.14
    if (deg > 30.0) continue;
    cur = original;
    for (int trip = 1; trip <= 3; ++trip) cur = toMiddle(curvesToField(solver, cur));
    EXPECT_GT(endOffset(cur), 0.3) << deg;
  }
}

TEST(FieldToCurves, NoiseGivesNoCrashAndNoDanglingFragments) {
  const Body s = makeSphere(10.0, 0.6);
  const FieldToCurves toCurves(s);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  // Pure noise around a positive mean: only isolated specks go negative.
  DesignField d(s.numVertices());
  for (int v = 0; v < d.size(); ++v) d[v] = 2.5 + noise(rng);
  const auto r = toCurves.convert(d);
  expectValid(s, r.curves);
  for (const auto& c : r.curves.curves) {
    const bool attached = !c.closed() && (r.curves.nodes[c.startNode].kind == CurveNodeKind::Junction ||
                                          r.curves.nodes[c.endNode].kind == CurveNodeKind::Junction);
    if (!attached) {
      EXPECT_GE(polylineLength(s, c.segments), toCurves.options().minFragmentLength);
    }
  }
  // A clean design with noise added keeps its topology.
  const HeatGeodesicSolver solver(s, designFieldHeatOptions());
  const DesignField clean = curvesToField(solver, CurveNetwork::fromPolylines(s, test::sphereX(s)));
  DesignField noisy = clean;
  for (int v = 0; v < d.size(); ++v) noisy[v] += 0.05 * noise(rng);
  const auto rn = toCurves.convert(noisy);
  expectValid(s, rn.curves);
  EXPECT_EQ(rn.curves.numJunctions(), 2);
  EXPECT_EQ(rn.curves.numTerminals(), 0);
}

// A curve ending inside the domain: curves -> field caps its band with a half disc around the end, whose chordal
// axis stops at the terminal triangle's centroid, 0.3-0.8 delta_d beyond it. Ends taken there moved outwards on
// every round trip (0.6 cm in one trip here); placed at the cap's centre (band_caps.h) they stay where they are. A
// free arc of the equator and a spur hanging off it, on a sphere meshed at 1 cm like the bodies, 20 round trips.
TEST(FieldToCurves, FreeEndsStayWhereTheyAreOverRoundTrips) {
  const Body s = makeSphere(12.0, 1.0);
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  // The equator (y = 0) where x >= 0 and z >= -9 (an arc with both ends inside the sphere), and the circle z = 0.13
  // from the equator up to y = 9 (a 10 cm spur with one free end).
  auto arc = clipPolylines(s, test::section(s, Y, 0.0), planeFunction(s, Z, 9.0));
  arc = clipPolylines(s, arc, planeFunction(s, X, 0.0)); // the half with x >= 0
  auto spur = clipPolylines(s, test::section(s, Z, 0.13), planeFunction(s, Y, 0.0));
  spur = clipPolylines(s, clipPolylines(s, spur, planeFunction(s, -Y, 9.0)), planeFunction(s, X, 0.0));
  const CurveNetwork original = CurveNetwork::fromPolylines(s, test::concat(arc, spur));
  auto terminals = [&](const CurveNetwork& net) {
    std::vector<Eigen::Vector3d> out;
    for (const auto& n : net.nodes)
      if (n.kind == CurveNodeKind::Terminal) out.push_back(n.position);
    return out;
  };
  // The spur's foot on the arc is a terminal of the original network (the fixture does not split the arc there);
  // its band joins the arc's, so a round trip makes it a T junction.
  std::vector<Eigen::Vector3d> ends0;
  for (const auto& e : terminals(original))
    if (!(std::abs(e.y()) < 0.5 && std::abs(e.z() - 0.13) < 0.5)) ends0.push_back(e);
  ASSERT_EQ(ends0.size(), 3u);
  auto farthest = [](const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
    double worst = 0.0; // the largest distance from a point of `from` to the nearest of `to`
    for (const auto& a : from) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& b : to) nearest = std::min(nearest, (a - b).norm());
      worst = std::max(worst, nearest);
    }
    return worst;
  };
  const DesignConverter converter(s);
  const CurveNetwork first = converter.toCurves(converter.toField(original));
  const auto ends1 = terminals(first);
  ASSERT_EQ(ends1.size(), 3u);
  EXPECT_LT(farthest(ends0, ends1), 0.6); // measured 0.49 (the arc's lower end, outwards)
  CurveNetwork net = first;
  for (int trip = 2; trip <= 20; ++trip) {
    net = converter.toCurves(converter.toField(net));
    const auto ends = terminals(net);
    ASSERT_EQ(ends.size(), 3u) << "trip " << trip;
    EXPECT_LT(farthest(ends1, ends), 0.35) << "trip " << trip; // measured 0.04 per trip, 0.25 from trip 8 on
  }
  // The ends the chordal axis gives: one more trip from the first one's curves already moves them outwards.
  FieldToCurvesOptions axisEnds;
  axisEnds.fitFreeEnds = false;
  const FieldToCurves raw(s, axisEnds);
  const auto rawEnds = terminals(raw(converter.toField(first)));
  ASSERT_EQ(rawEnds.size(), 3u);
  EXPECT_GT(farthest(ends1, rawEnds), 0.4); // measured 0.59
}

// Panels too small to keep (minPanelArea, removeSmallPanels). A free loop of radius 3.5 cm (its panel's positive
// core ~19 cm^2) beside a T network goes with its panel; one of radius 7 cm (~110 cm^2) stays. A loop of radius 6 cm
// round an X junction cuts four quadrants of ~10 cm^2: they are filled into the band and the four curves meet again.
// With minPanelArea 0 every panel stays.
TEST(FieldToCurves, PanelsTooSmallToKeepAreRemoved) {
  const Body s = makeSphere(12.0, 1.0);
  const HeatGeodesicSolver solver(s, designFieldHeatOptions());
  struct Out {
    FieldToCurvesResult r;
    int loops = 0, panels = 0;
  };
  auto convert = [&](const std::vector<SurfacePolyline>& lines, double minPanelArea) {
    FieldToCurvesOptions options;
    options.minPanelArea = minPanelArea;
    const FieldToCurves toCurves(s, options);
    Out out;
    out.r = toCurves.convert(curvesToField(solver, CurveNetwork::fromPolylines(s, lines)));
    for (const auto& c : out.r.curves.curves) out.loops += c.closed() ? 1 : 0;
    out.panels = computePanels(s, curvesToField(solver, out.r.curves)).count();
    return out;
  };
  auto circle = [&](const Eigen::Vector3d& axis, double radius) {
    return test::section(s, axis, std::sqrt(144.0 - radius * radius));
  };
  const double byDefault = FieldToCurvesOptions{}.minPanelArea;
  const Eigen::Vector3d south = -Eigen::Vector3d::UnitY(), pole = Eigen::Vector3d::UnitZ();
  {
    const Out o = convert(test::concat(test::sphereT(s), circle(south, 3.5)), byDefault);
    EXPECT_EQ(o.r.stats.removedPanels, 1);
    EXPECT_EQ(o.loops, 0);
    EXPECT_EQ(o.r.curves.numJunctions(), 2);
    EXPECT_EQ(o.r.curves.numTerminals(), 0);
    EXPECT_EQ(o.panels, 3);
    const Out kept = convert(test::concat(test::sphereT(s), circle(south, 3.5)), 0.0);
    EXPECT_EQ(kept.loops, 1);
    EXPECT_EQ(kept.panels, 4);
  }
  {
    const Out o = convert(test::concat(test::sphereT(s), circle(south, 7.0)), byDefault);
    EXPECT_EQ(o.r.stats.removedPanels, 0);
    EXPECT_EQ(o.loops, 1);
    EXPECT_EQ(o.panels, 4);
  }
  {
    const Out o = convert(test::concat(test::sphereX(s), circle(pole, 6.0)), byDefault);
    EXPECT_EQ(o.r.stats.removedPanels, 4);
    EXPECT_EQ(o.loops, 0);
    EXPECT_EQ(o.r.curves.numTerminals(), 0);
    EXPECT_LE(o.r.curves.numJunctions(), 3); // the X, or two T junctions where the 14 cm wide blob was
    EXPECT_EQ(o.panels, 4);
    const Out kept = convert(test::concat(test::sphereX(s), circle(pole, 6.0)), 0.0);
    EXPECT_EQ(kept.panels, 8);
  }
}

// A seam 1.63 cm from the domain boundary's edge z = 0 of a flat 30 x 30 cm grid, from edge to edge, and a seam
// from its middle (x = 15.13) up to the edge z = 30 at 90 or 60 degrees to it (a T): the strip between the first seam
// and the edge, ~17 cm^2, is under minPanelArea. Filled into the band (removeSmallPanels), the band runs along the edge
// over the whole strip; taken as a curve, its axis ran midway between the band's far contour and the edge and left a
// thinner strip on every conversion (17.2 -> 12.6 -> 7.9 -> 5.6 cm^2). Cut out (minOpenLength), the strip goes in one
// conversion, the stem runs on onto the edge where its line meets it (measured: 0.004 cm off at 90 degrees, 0.035 at
// 60), and the next conversion keeps it there.
TEST(FieldToCurves, AStripAlongTheBoundaryGoesInOneConversion) {
  const Body g = makeGrid(30, 30, 1.0);
  const HeatGeodesicSolver solver(g, designFieldHeatOptions());
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Z = Eigen::Vector3d::UnitZ();
  const double z0 = 1.63, x0 = 15.13;
  FieldToCurvesOptions off;
  off.axis.minOpenLength = 0.0;
  const FieldToCurves toCurves(g), uncut(g, off);
  for (const double deg : {90.0, 60.0}) {
    const double a = deg * M_PI / 180.0;
    const Eigen::Vector3d foot(x0, 0.0, z0), n(std::sin(a), 0.0, -std::cos(a)); // the stem's line: n.x = n.foot
    const auto line = test::section(g, Z, z0);
    auto pieces = clipPolylines(g, line, planeFunction(g, X, -x0));
    pieces = test::concat(pieces, clipPolylines(g, line, planeFunction(g, -X, x0)));
    pieces = test::concat(pieces, test::clippedSection(g, n, n.dot(foot), Z, z0));
    const DesignField d = curvesToField(solver, CurveNetwork::fromPolylines(g, pieces));
    const PanelSet before = computePanels(g, d);
    ASSERT_EQ(before.count(), 3) << deg;
    const double minArea = toCurves.options().minPanelArea;
    auto smallest = [](const PanelSet& ps) {
      double m = std::numeric_limits<double>::infinity();
      for (const auto& p : ps.panels) m = std::min(m, p.area);
      return m;
    };
    EXPECT_LT(smallest(before), minArea) << deg;
    // Where the stem's line meets the edge z = 0.
    const Eigen::Vector3d target = foot - (z0 / std::tan(a)) * X - z0 * Z;
    const FieldToCurvesResult r = toCurves.convert(d);
    EXPECT_EQ(r.stats.removedPanels, 1) << deg;
    ASSERT_EQ(r.curves.numCurves(), 1) << deg;
    EXPECT_EQ(r.curves.numJunctions(), 0) << deg;
    ASSERT_EQ(r.curves.count(CurveNodeKind::Boundary), 2) << deg;
    auto lowerEnd = [](const CurveNetwork& net) {
      Eigen::Vector3d low(0.0, 0.0, std::numeric_limits<double>::infinity());
      for (const auto& node : net.nodes)
        if (node.position.z() < low.z()) low = node.position;
      return low;
    };
    EXPECT_LT((lowerEnd(r.curves) - target).norm(), 0.05) << deg;
    const DesignField next = curvesToField(solver, r.curves);
    const PanelSet after = computePanels(g, next);
    EXPECT_EQ(after.count(), 2) << deg;
    EXPECT_GE(smallest(after), minArea) << deg;
    // A fixed point: the next conversion keeps the stem and its end.
    const CurveNetwork again = toCurves(next);
    ASSERT_EQ(again.numCurves(), 1) << deg;
    EXPECT_LT((lowerEnd(again) - target).norm(), 0.05) << deg;
    EXPECT_LT(hausdorffDistance(g, r.curves, again), 0.1) << deg;
    // Uncut, the axis along the edge is a curve again and encloses a thinner strip.
    const CurveNetwork thinner = uncut(d);
    EXPECT_EQ(thinner.numJunctions(), 1) << deg;
    const PanelSet left = computePanels(g, curvesToField(solver, thinner));
    EXPECT_EQ(left.count(), 3) << deg;
    EXPECT_LT(smallest(left), smallest(before)) << deg;
  }
}

TEST(FieldToCurves, DegenerateFields) {
  const Body s = makeSphere(5.0, 0.6);
  const FieldToCurves toCurves(s);
  EXPECT_TRUE(toCurves(DesignField::Constant(s.numVertices(), 5.0)).empty());
  // All negative: a band with no boundary has no axis; nothing to extract, and no crash.
  EXPECT_NO_THROW(toCurves(DesignField::Constant(s.numVertices(), -5.0)));
  EXPECT_THROW(toCurves(DesignField::Zero(4)), Error);
  DesignField bad = DesignField::Ones(s.numVertices());
  bad[0] = std::nan("");
  EXPECT_THROW(toCurves(bad), Error);
}

TEST(BandMesh, BoundaryIsTheZeroContour) {
  const Body s = makeSphere(10.0, 0.6);
  DesignField d(s.numVertices());
  for (int v = 0; v < d.size(); ++v) d[v] = std::abs(s.positions()(v, 1)) - 1.0;
  BandMesh band = buildBandMesh(s, d);
  EXPECT_EQ(band.skippedFaces, 0);
  double area = 0.0;
  for (auto fh : band.mesh.faces()) area += band.mesh.calc_face_area(fh);
  EXPECT_NEAR(area, 2.0 * M_PI * 10.0 * 2.0, 0.02 * 2.0 * M_PI * 10.0 * 2.0);
  for (auto vh : band.mesh.vertices()) {
    const auto& p = band.mesh.point(vh);
    if (band.mesh.is_boundary(vh)) {
      // Crossings are kept 0.1 % of an edge away from its corners (no degenerate band triangles).
      EXPECT_NEAR(std::abs(p[1]), 1.0, 1e-3);
      EXPECT_NEAR(interpolate(s, d, band.points[vh.idx()]), 0.0, 1e-3);
    }
  }
  TriMesh uncollected = band.mesh; // decimated below without garbage collection, as field -> curves does
  const DecimationStats st = decimateBand(band.mesh);
  EXPECT_GT(st.interiorBefore, 0);
  {
    // Without the collection the same vertices go and the axis is the same, point for point.
    const DecimationStats su = decimateBand(uncollected, 90.0, /*collectGarbage=*/false);
    EXPECT_EQ(su.interiorBefore, st.interiorBefore);
    EXPECT_EQ(su.interiorAfter, st.interiorAfter);
    EXPECT_EQ(su.flips, st.flips);
    EXPECT_GT(uncollected.n_vertices(), band.mesh.n_vertices()); // the deleted elements are still there
    const ChordalAxis a = chordalAxis(band.mesh), b = chordalAxis(uncollected);
    EXPECT_EQ(a.nodePositions, b.nodePositions);
    ASSERT_EQ(a.chains.size(), b.chains.size());
    for (size_t i = 0; i < a.chains.size(); ++i) EXPECT_EQ(a.chains[i].points, b.chains[i].points);
  }
  EXPECT_LE(st.interiorAfter, st.interiorBefore / 100); // a few blocked collapses are allowed
  // Only contour vertices (almost) remain, and the triangulation still covers the band.
  double after = 0.0;
  for (auto fh : band.mesh.faces()) after += band.mesh.calc_face_area(fh);
  EXPECT_NEAR(after, area, 0.05 * area);
  // After pruning, the axis of a ring-shaped band has no terminal and no junction, and it runs in the middle.
  const ChordalAxis axis = chordalAxis(band.mesh);
  EXPECT_GT(axis.prunedBranches, 0);
  for (size_t n = 0; n < axis.nodeDegree.size(); ++n) EXPECT_TRUE(axis.nodeDegree[n] == 0 || axis.nodeDegree[n] == 2);
  double sum = 0.0;
  int count = 0;
  for (const auto& c : axis.chains)
    for (const auto& p : c.points) {
      sum += std::abs(p.y());
      ++count;
    }
  ASSERT_GT(count, 0);
  EXPECT_LT(sum / count, 0.2);
}

} // namespace
} // namespace stylevo
