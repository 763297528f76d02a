// Garment domains cut from the default body: open manifolds with the expected boundary loops, maps back to the
// body, regions restricted to the domain.
#include "core/anatomy/garment_domain.h"
#include "core/util/error.h"
#include "support/bodies.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace stylevo {
namespace {

void expectConnectedRegions(const GarmentDomain& d) {
  for (auto& [r, sizes] : test::regionConnectivity(d.surface, d.anatomy.vertexRegion)) {
    EXPECT_FALSE(outsideGarment(r)) << regionName(r) << " inside " << garmentKindName(d.kind);
    EXPECT_EQ(sizes.second, sizes.first) << regionName(r) << " is not connected in " << garmentKindName(d.kind);
  }
}

std::set<Region> regionsOf(const GarmentDomain& d) {
  return std::set<Region>(d.anatomy.vertexRegion.begin(), d.anatomy.vertexRegion.end());
}

TEST(GarmentDomain, EveryKindIsAnOpenManifoldWithItsBoundaryLoops) {
  const DefaultBody& b = test::defaultBody();
  for (GarmentKind k : {GarmentKind::FullSuit, GarmentKind::Shorty, GarmentKind::RashGuard, GarmentKind::Leggings}) {
    SCOPED_TRACE(garmentKindName(k));
    GarmentDomain d = makeGarmentDomain(b.body, b.anatomy, k);
    EXPECT_TRUE(d.surface.hasBoundary());
    EXPECT_EQ(countBoundaryLoops(d.surface), static_cast<int>(garmentCuts(k).size()));
    EXPECT_LT(d.surface.numVertices(), b.body.numVertices());
    EXPECT_GT(d.surface.totalArea(), 0.2 * b.body.totalArea());
    // maps back to the body
    ASSERT_EQ(d.vertexToBody.size(), static_cast<size_t>(d.surface.numVertices()));
    for (int v = 0; v < d.surface.numVertices(); ++v) {
      int bv = d.vertexToBody[static_cast<size_t>(v)];
      ASSERT_GE(bv, 0); // generated bodies are cut along template edge loops
      EXPECT_EQ(d.bodyToVertex[static_cast<size_t>(bv)], v);
      EXPECT_EQ((d.surface.positions().row(v) - b.body.positions().row(bv)).norm(), 0.0);
    }
    for (int f = 0; f < d.surface.numFaces(); ++f) {
      int bf = d.faceToBody[static_cast<size_t>(f)];
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(d.vertexToBody[static_cast<size_t>(d.surface.faces()(f, c))], b.body.faces()(bf, c));
    }
    // a domain point maps to the same place on the body
    SurfacePoint p(d.surface.numFaces() / 2, Eigen::Vector3d(0.2, 0.3, 0.5));
    EXPECT_LT((b.body.position(d.toBody(b.body, p)) - d.surface.position(p)).norm(), 1e-9);
    expectConnectedRegions(d);
    // the boundary: every boundary vertex lies on one of the kind's cut loops
    std::set<int> loopVerts;
    for (CutName c : garmentCuts(k))
      for (int v : b.anatomy.cut(c).edgeLoop) loopVerts.insert(v);
    for (int v = 0; v < d.surface.numVertices(); ++v)
      if (d.surface.boundaryVertices()[static_cast<size_t>(v)]) {
        EXPECT_TRUE(loopVerts.count(d.vertexToBody[static_cast<size_t>(v)]));
      }
  }
}

TEST(GarmentDomain, KindsCoverTheRightRegions) {
  const DefaultBody& b = test::defaultBody();
  std::set<Region> full = regionsOf(b.domain);
  std::string names;
  for (Region r : full) names += regionName(r) + " ";
  EXPECT_EQ(full.size(), 14u) << names; // all 20 but head, neck, hands, feet
  std::set<Region> legs = regionsOf(makeGarmentDomain(b.body, b.anatomy, GarmentKind::Leggings));
  EXPECT_TRUE(legs.count(Region::LeftLowerLeg) && legs.count(Region::RightThigh));
  EXPECT_FALSE(legs.count(Region::Chest) || legs.count(Region::LeftUpperArm));
  std::set<Region> rash = regionsOf(makeGarmentDomain(b.body, b.anatomy, GarmentKind::RashGuard));
  EXPECT_TRUE(rash.count(Region::LeftForearm) && rash.count(Region::Chest));
  EXPECT_FALSE(rash.count(Region::LeftThigh) || rash.count(Region::LeftLowerLeg));
  std::set<Region> shorty = regionsOf(makeGarmentDomain(b.body, b.anatomy, GarmentKind::Shorty));
  EXPECT_TRUE(shorty.count(Region::LeftUpperArm) && shorty.count(Region::LeftThigh));
  EXPECT_FALSE(shorty.count(Region::LeftForearm) || shorty.count(Region::LeftLowerLeg));
}

TEST(GarmentDomain, RestrictedAnatomyStaysConsistent) {
  const DefaultBody& b = test::defaultBody();
  const GarmentDomain& d = b.domain;
  const Body& s = d.surface;
  // exact mirror inside the domain
  ASSERT_EQ(d.anatomy.mirrorVertex.size(), static_cast<size_t>(s.numVertices()));
  for (int v = 0; v < s.numVertices(); ++v) {
    int m = d.anatomy.mirrorVertex[static_cast<size_t>(v)];
    ASSERT_GE(m, 0);
    EXPECT_EQ(d.anatomy.mirrorVertex[static_cast<size_t>(m)], v);
    Eigen::Vector3d p = s.positions().row(v).transpose(), q = s.position(d.anatomy.mirror[static_cast<size_t>(v)]);
    EXPECT_LT((Eigen::Vector3d(-p.x(), p.y(), p.z()) - q).norm(), 1e-9);
  }
  // midlines kept, on the domain
  EXPECT_GT(d.anatomy.frontMidline.size(), 20u);
  EXPECT_GT(d.anatomy.backMidline.size(), 20u);
  for (const auto& seg : d.anatomy.frontMidline) EXPECT_NEAR(s.position(seg.start()).x(), 0.0, 1e-3);
  // landmarks on the domain near the body's
  for (const auto& n : landmarkNames())
    EXPECT_LT(
        (landmarkByName(d.anatomy.landmarks, n).position - landmarkByName(b.anatomy.landmarks, n).position).norm(), 1.0)
        << n;
  EXPECT_EQ(d.anatomy.shoulderWidth, b.anatomy.shoulderWidth);
}

TEST(GarmentDomain, NamesRoundTrip) {
  for (GarmentKind k : {GarmentKind::FullSuit, GarmentKind::Shorty, GarmentKind::RashGuard, GarmentKind::Leggings})
    EXPECT_EQ(parseGarmentKind(garmentKindName(k)), k);
  EXPECT_THROW(parseGarmentKind("bikini"), Error);
}

} // namespace
} // namespace stylevo
