// curvesToField on a surface with a component that holds no curve (issue 10, "fix on the way"): the heat distance is
// +inf there, and the patch scaling must give that component a defined value instead of inf * 0 = NaN.
#include "core/design/curves_to_field.h"

#include "core/design/panels.h"
#include "design_fixtures.h"

#include <gtest/gtest.h>

#include <limits>

namespace stylevo {
namespace {

// Two disjoint spheres of radius 10: the first at the origin, the second moved 50 cm along +X.
Body twoSpheres() {
  const Body s = makeSphere(10.0, 1.0);
  const int nv = s.numVertices(), nf = s.numFaces();
  Eigen::MatrixX3d P(2 * nv, 3);
  Eigen::MatrixX3i F(2 * nf, 3);
  P.topRows(nv) = s.positions();
  P.bottomRows(nv) = s.positions().rowwise() + Eigen::RowVector3d(50.0, 0.0, 0.0);
  F.topRows(nf) = s.faces();
  F.bottomRows(nf) = s.faces().array() + nv;
  return Body(P, F, "two spheres");
}

TEST(CurvesToFieldComponents, ComponentWithoutCurvesIsOnePanelAtDMax) {
  const Body body = twoSpheres();
  const int half = body.numVertices() / 2;
  const HeatGeodesicSolver solver(body, designFieldHeatOptions());
  // The equator of the first sphere only (the section y = 0 restricted to x < 25).
  const auto net = CurveNetwork::fromPolylines(
      body, test::clippedSection(body, Eigen::Vector3d::UnitY(), 0.0, -Eigen::Vector3d::UnitX(), -25.0));
  ASSERT_FALSE(net.empty());
  Eigen::VectorXd g;
  const DesignFieldOptions opt;
  const DesignField d = curvesToField(solver, net, opt, &g);
  ASSERT_TRUE(std::isinf(g[half])) << "the heat distance on the second sphere is expected to be +inf";
  ASSERT_TRUE(d.allFinite());
  for (int v = half; v < body.numVertices(); ++v) EXPECT_EQ(d[v], opt.dMax) << "vertex " << v;
  // The first sphere keeps its two hemispheres peaking at dMax; the second is a third panel.
  const PanelSet panels = computePanels(body, d);
  ASSERT_EQ(panels.count(), 3);
  for (const Panel& p : panels.panels) {
    double peak = 0.0;
    for (int v : p.vertices) peak = std::max(peak, d[v]);
    EXPECT_NEAR(peak, opt.dMax, 1e-12);
  }
  EXPECT_EQ(panels.vertexPanel[half], panels.vertexPanel[body.numVertices() - 1]);
}

TEST(CurvesToFieldComponents, ScalingInfiniteDistanceIsDefined) {
  const Body s = makeSphere(10.0, 1.0);
  const Eigen::VectorXd inf = Eigen::VectorXd::Constant(s.numVertices(), std::numeric_limits<double>::infinity());
  const DesignField d = scaleDesignField(s, inf);
  EXPECT_TRUE(d.allFinite());
  EXPECT_EQ(d.minCoeff(), DesignFieldOptions{}.dMax);
  EXPECT_EQ(d.maxCoeff(), DesignFieldOptions{}.dMax);
}

} // namespace
} // namespace stylevo
