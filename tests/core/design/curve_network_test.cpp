#include "core/design/curve_network.h"

#include "core/design/level_set_curves.h"
#include "design_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stylevo {
namespace {

TEST(LevelSetCurves, EquatorOfSphereIsOneClosedLoopOfTheRightLength) {
  const Body s = makeSphere(10.0, 0.6);
  const auto loops = test::section(s, Eigen::Vector3d::UnitY(), 0.0);
  ASSERT_EQ(loops.size(), 1u);
  const auto net = CurveNetwork::fromPolylines(s, loops);
  ASSERT_EQ(net.numCurves(), 1);
  EXPECT_TRUE(net.curves[0].closed());
  EXPECT_TRUE(net.nodes.empty());
  // Inscribed polygon of a circle of radius ~10: a little shorter than 2 pi R.
  EXPECT_NEAR(net.totalLength(s), 2.0 * M_PI * 10.0, 0.02 * 2.0 * M_PI * 10.0);
  // Every segment point is on the plane.
  for (const auto& seg : net.curves[0].segments) {
    EXPECT_NEAR(s.position(seg.start()).y(), 0.0, 1e-9);
    EXPECT_NEAR(seg.a.sum(), 1.0, 1e-12);
  }
}

TEST(LevelSetCurves, OpenCylinderSectionEndsOnTheBoundary) {
  const Body c = makeCylinder(5.0, 20.0, 0.5);
  // Plane x = 0 cuts the cylinder in two vertical lines from boundary to boundary.
  const auto lines = test::section(c, Eigen::Vector3d::UnitX(), 0.0);
  const auto net = CurveNetwork::fromPolylines(c, lines);
  ASSERT_EQ(net.numCurves(), 2);
  EXPECT_EQ(net.count(CurveNodeKind::Boundary), 4);
  EXPECT_EQ(net.numJunctions(), 0);
  for (const auto& curve : net.curves) {
    CurveNetwork one;
    one.curves.push_back(curve);
    EXPECT_NEAR(one.totalLength(c), 20.0, 0.05);
  }
}

TEST(CurveNetwork, XAndTJunctionsAreFound) {
  const Body s = makeSphere(10.0, 0.6);
  const auto x = CurveNetwork::fromPolylines(s, test::sphereX(s));
  EXPECT_EQ(x.numJunctions(), 2);
  EXPECT_EQ(x.numCurves(), 4);
  for (const auto& n : x.nodes) EXPECT_EQ(n.curves.size(), 4u);
  const auto t = CurveNetwork::fromPolylines(s, test::sphereT(s));
  EXPECT_EQ(t.numJunctions(), 2);
  EXPECT_EQ(t.numCurves(), 3);
  EXPECT_EQ(t.numTerminals(), 0);
  for (const auto& n : t.nodes) EXPECT_EQ(n.curves.size(), 3u);
}

TEST(CurveNetwork, DegreeTwoNodesAreDissolvedAndOpenEndsAreTerminals) {
  const Body s = makeSphere(10.0, 0.6);
  // The northern half of the meridian, cut again at z = 0 into two pieces that meet at the north pole.
  auto half = test::clippedSection(s, Eigen::Vector3d::UnitX(), 0.0, Eigen::Vector3d::UnitY(), 0.0);
  auto pieces = clipPolylines(s, half, planeFunction(s, Eigen::Vector3d::UnitZ(), 0.0));
  pieces = test::concat(pieces, clipPolylines(s, half, planeFunction(s, -Eigen::Vector3d::UnitZ(), 0.0)));
  ASSERT_EQ(pieces.size(), 2u);
  const auto net = CurveNetwork::fromPolylines(s, pieces);
  ASSERT_EQ(net.numCurves(), 1);
  EXPECT_EQ(net.numTerminals(), 2);
  EXPECT_NEAR(net.totalLength(s), M_PI * 10.0, 0.02 * M_PI * 10.0);
}

TEST(CurveNetwork, ReversedPolylineHasSwappedEnds) {
  const Body s = makeSphere(10.0, 0.6);
  const auto loop = test::section(s, Eigen::Vector3d::UnitY(), 3.0)[0];
  const auto r = reversed(loop);
  ASSERT_EQ(r.size(), loop.size());
  EXPECT_EQ(r.front().face, loop.back().face);
  EXPECT_TRUE(r.front().a.isApprox(loop.back().b));
  EXPECT_TRUE(r.back().b.isApprox(loop.front().a));
}

TEST(CurveDistance, ZeroToItselfAndParallelCirclesAtTheirSeparation) {
  const Body c = makeCylinder(5.0, 20.0, 0.5);
  const auto a = CurveNetwork::fromPolylines(c, test::section(c, Eigen::Vector3d::UnitY(), 8.0));
  const auto b = CurveNetwork::fromPolylines(c, test::section(c, Eigen::Vector3d::UnitY(), 10.0));
  EXPECT_NEAR(hausdorffDistance(c, a, a), 0.0, 1e-9);
  const auto d = curveDistance(c, a, b);
  EXPECT_NEAR(d.mean, 2.0, 0.01);
  EXPECT_NEAR(d.max, 2.0, 0.01);
}

} // namespace
} // namespace stylevo
