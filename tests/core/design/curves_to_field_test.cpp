#include "core/design/curves_to_field.h"

#include "core/design/panels.h"
#include "core/util/error.h"
#include "design_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace stylevo {
namespace {

TEST(CurvesToField, NegativeExactlyOnTheBandAndWithinRange) {
  const Body s = makeSphere(10.0, 0.6);
  const HeatGeodesicSolver solver(s, designFieldHeatOptions());
  const DesignFieldOptions opt;
  const auto net = CurveNetwork::fromPolylines(s, test::sphereT(s));
  Eigen::VectorXd g;
  const DesignField d = curvesToField(solver, net, opt, &g);
  ASSERT_EQ(d.size(), s.numVertices());
  EXPECT_GE(d.minCoeff(), -opt.dMin - 1e-12);
  EXPECT_LE(d.maxCoeff(), opt.dMax + 1e-12);
  for (int v = 0; v < s.numVertices(); ++v) EXPECT_EQ(d[v] < 0.0, g[v] < opt.deltaD) << "vertex " << v;
  // Each patch peaks at dMax; the band's negative values are g scaled linearly into [-dMin, 0).
  PanelSet panels = computePanels(s, d);
  ASSERT_EQ(panels.count(), 3);
  for (const Panel& p : panels.panels) {
    double peak = 0.0;
    for (int v : p.vertices) peak = std::max(peak, d[v]);
    EXPECT_NEAR(peak, opt.dMax, 1e-12);
  }
  for (int v = 0; v < s.numVertices(); ++v)
    if (d[v] < 0.0) {
      EXPECT_NEAR(d[v], (std::max(g[v], 0.0) - opt.deltaD) * opt.dMin / opt.deltaD, 1e-9);
    }
  // The curves run along the trough: interpolated at curve points the field is below -dMin / 2 (heat distance < 0.5
  // cm).
  for (const auto& seg : net.allSegments()) {
    EXPECT_LT(interpolate(s, d, seg.start()), -0.5 * opt.dMin);
  }
}

// Near the curves the band holds the exact distance to them, junctions included: the heat distance alone is <= 0 up to
// ~0.5 cm from a junction (it is what the trough clamps), and kept wherever it was smaller it swelled the band there.
TEST(CurvesToField, BandHoldsTheExactDistanceNearJunctions) {
  const Body s = makeSphere(10.0, 0.6);
  const HeatGeodesicSolver solver(s, designFieldHeatOptions());
  const DesignFieldOptions opt;
  const auto net = CurveNetwork::fromPolylines(s, test::sphereX(s));
  Eigen::VectorXd g;
  curvesToField(solver, net, opt, &g);
  const auto segs = segments3d(s, net);
  int checked = 0;
  for (int v = 0; v < s.numVertices(); ++v) {
    const Eigen::Vector3d p = s.positions().row(v).transpose();
    double exact = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : segs) {
      const Eigen::Vector3d ab = b - a;
      const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      exact = std::min(exact, (a + t * ab - p).norm());
    }
    if (exact >= 0.85 * opt.deltaD) continue; // crossed long edges pull their ends to 0.9 deltaD
    EXPECT_NEAR(g[v], exact, 1e-9) << "vertex " << v;
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(CurvesToField, KDisjointLoopsOnASphereGiveKPlusOnePanels) {
  const Body s = makeSphere(10.0, 0.6);
  const HeatGeodesicSolver solver(s, designFieldHeatOptions());
  for (int k = 1; k <= 5; ++k) {
    std::vector<SurfacePolyline> loops;
    for (int i = 0; i < k; ++i)
      loops = test::concat(loops, test::section(s, Eigen::Vector3d::UnitY(), -8.0 + 16.0 * (i + 0.5) / k));
    const auto net = CurveNetwork::fromPolylines(s, loops);
    ASSERT_EQ(net.numCurves(), k);
    Eigen::VectorXi comp;
    const DesignField d = curvesToField(solver, net, CurvesToFieldOptions{}, nullptr, &comp);
    EXPECT_EQ(computePanels(s, d).count(), k + 1) << k << " loops";
    // The components handed over are the scaled field's own.
    Eigen::VectorXi own;
    positiveComponents(s, d, own);
    EXPECT_EQ(comp, own);
  }
}

TEST(CurvesToField, OpenSurfaceSideSeamsMakeTwoPanels) {
  const Body c = makeCylinder(5.0, 20.0, 0.5);
  const HeatGeodesicSolver solver(c, designFieldHeatOptions());
  const auto net = CurveNetwork::fromPolylines(c, test::section(c, Eigen::Vector3d::UnitX(), 0.0));
  EXPECT_EQ(computePanels(c, curvesToField(solver, net)).count(), 2);
}

TEST(CurvesToField, EmptyNetworkThrows) {
  const Body s = makeSphere(5.0, 1.0);
  const HeatGeodesicSolver solver(s, designFieldHeatOptions());
  EXPECT_THROW(curvesToField(solver, CurveNetwork{}), Error);
}

} // namespace
} // namespace stylevo
