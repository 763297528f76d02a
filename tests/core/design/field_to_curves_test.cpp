#include "core/design/field_to_curves.h"

#include "core/design/curves_to_field.h"
#include "core/design/panels.h"
#include "core/mesh/surface_path.h"
#include "core/util/error.h"
#include "design_fixtures.h"

#include <gtest/gtest.h>

#include <random>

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
  EXPECT_LT(r.hausdorff, 1.0); // measured 0.8 cm: the cuff ends are snapped to the closest boundary point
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
  const DecimationStats st = decimateBand(band.mesh);
  EXPECT_GT(st.interiorBefore, 0);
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
