#include "core/design/panels.h"

#include "core/mesh/primitives.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stylevo {
namespace {

// Field |y - c| - 1 per band: negative on bands of half-width 1 cm around the circles y = c_i.
DesignField bandsField(const Body& b, const std::vector<double>& heights) {
  DesignField d(b.numVertices());
  for (int v = 0; v < b.numVertices(); ++v) {
    double m = 1e9;
    for (double c : heights) m = std::min(m, std::abs(b.positions()(v, 1) - c));
    d[v] = m - 1.0;
  }
  return d;
}

TEST(Panels, OneBandOnASphereGivesTwoCapsOfTheAnalyticArea) {
  const double R = 10.0;
  const Body s = makeSphere(R, 0.5);
  const PanelSet p = computePanels(s, bandsField(s, {0.0}));
  ASSERT_EQ(p.count(), 2);
  // Cap above y = 1: area 2 pi R (R - 1); boundary circle of radius sqrt(R^2 - 1).
  const double capArea = 2.0 * M_PI * R * (R - 1.0), rim = 2.0 * M_PI * std::sqrt(R * R - 1.0);
  for (const Panel& panel : p.panels) {
    EXPECT_NEAR(panel.area, capArea, 0.01 * capArea);
    EXPECT_NEAR(panel.boundaryLength, rim, 0.01 * rim);
    EXPECT_NEAR(panel.compactness, rim * rim / capArea, 0.03 * rim * rim / capArea);
  }
  // Panels and band partition the sphere: total panel area + band area = sphere area (band is 2 pi R * 2).
  const double bandArea = 2.0 * M_PI * R * 2.0;
  EXPECT_NEAR(p.panels[0].area + p.panels[1].area + bandArea, s.totalArea(), 0.01 * s.totalArea());
}

TEST(Panels, KBandsGiveKPlusOnePanels) {
  const Body s = makeSphere(10.0, 0.5);
  for (int k = 1; k <= 4; ++k) {
    std::vector<double> h;
    for (int i = 0; i < k; ++i) h.push_back(-7.0 + 14.0 * (i + 0.5) / k);
    const DesignField d = bandsField(s, h);
    const PanelSet p = computePanels(s, d);
    EXPECT_EQ(p.count(), k + 1) << k << " bands";
    for (int v = 0; v < s.numVertices(); ++v) EXPECT_EQ(p.vertexPanel[v] < 0, d[v] <= 0.0);
    // From the components of a field with the same signs (as curvesToField hands them over): the same panels.
    Eigen::VectorXi comp;
    positiveComponents(s, DesignField(3.0 * d), comp);
    const PanelSet q = computePanels(s, d, comp);
    ASSERT_EQ(q.count(), p.count());
    for (int i = 0; i < p.count(); ++i) {
      EXPECT_EQ(q.panels[i].area, p.panels[i].area);
      EXPECT_EQ(q.panels[i].boundaryLength, p.panels[i].boundaryLength);
      EXPECT_EQ(q.panels[i].vertices, p.panels[i].vertices);
    }
    EXPECT_THROW(computePanels(s, d, Eigen::VectorXi(comp.head(3))), Error);
  }
}

TEST(Panels, DomainBoundaryCountsInThePerimeter) {
  // A band around y = 10 on a cylinder of height 20: two tubes of height 9, each bounded by a rim of the band
  // and a boundary circle.
  const double r = 5.0;
  const Body c = makeCylinder(r, 20.0, 0.5);
  const PanelSet p = computePanels(c, bandsField(c, {10.0}));
  ASSERT_EQ(p.count(), 2);
  const double circ = c.totalArea() / 20.0; // the mesh's own circumference
  for (const Panel& panel : p.panels) {
    EXPECT_NEAR(panel.area, 9.0 * circ, 0.01 * 9.0 * circ);
    EXPECT_NEAR(panel.boundaryLength, 2.0 * circ, 0.01 * 2.0 * circ);
  }
}

TEST(Panels, NoBandIsOnePanelAndAllBandIsNone) {
  const Body s = makeSphere(5.0, 0.5);
  EXPECT_EQ(computePanels(s, DesignField::Constant(s.numVertices(), 3.0)).count(), 1);
  EXPECT_EQ(computePanels(s, DesignField::Constant(s.numVertices(), -3.0)).count(), 0);
}

TEST(Panels, BadFieldThrows) {
  const Body s = makeSphere(5.0, 1.0);
  EXPECT_THROW(computePanels(s, DesignField::Zero(3)), Error);
  DesignField d = DesignField::Ones(s.numVertices());
  d[2] = std::nan("");
  EXPECT_THROW(computePanels(s, d), Error);
}

} // namespace
} // namespace stylevo
