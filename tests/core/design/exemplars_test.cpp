// Exemplars on the default body's full-suit domain: closed networks, panel counts, symmetry, design files.
#include "core/design/exemplars.h"

#include "core/anatomy/body_generator.h"
#include "core/design/design_io.h"
#include "core/design/level_set_curves.h"
#include "core/design/round_trip.h"
#include "core/mesh/primitives.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stylevo {
namespace {

const DefaultBody& defaultBody() {
  static const DefaultBody body = makeDefaultBody();
  return body;
}

TEST(Exemplars, TenClosedNetworksWithAtMostFiftyPanels) {
  const GarmentDomain& domain = defaultBody().domain;
  const std::vector<Design> designs = makeExemplars(domain);
  ASSERT_EQ(designs.size(), 10u);
  const HeatGeodesicSolver solver(domain.surface, designFieldHeatOptions());
  for (size_t i = 0; i < designs.size(); ++i) {
    const Design& d = designs[i];
    SCOPED_TRACE(d.name);
    EXPECT_EQ(d.name, exemplarCatalogue()[i].name);
    EXPECT_FALSE(d.curves.empty());
    EXPECT_EQ(d.curves.numTerminals(), 0) << "not a closed network";
    for (const auto& c : d.curves.curves)
      for (const auto& s : c.segments) {
        ASSERT_GE(s.face, 0);
        ASSERT_LT(s.face, domain.surface.numFaces());
      }
    const int panels = computePanels(domain.surface, curvesToField(solver, d.curves, CurvesToFieldOptions{})).count();
    EXPECT_GE(panels, 2);
    EXPECT_LE(panels, 50);
  }
}

TEST(Exemplars, SymmetricWhereIntended) {
  const GarmentDomain& domain = defaultBody().domain;
  for (const auto& info : exemplarCatalogue()) {
    SCOPED_TRACE(info.name);
    const Design d = makeExemplar(domain, info.name);
    const CurveDistance m = mirrorDistance(domain.surface, domain.anatomy.sagittalPlane, d.curves);
    if (info.symmetric)
      EXPECT_LT(m.max, 0.5);
    else
      EXPECT_GT(m.max, 2.0);
  }
}

TEST(Exemplars, DifferentFromEachOther) {
  const GarmentDomain& domain = defaultBody().domain;
  const std::vector<Design> designs = makeExemplars(domain);
  for (size_t i = 0; i < designs.size(); ++i)
    for (size_t j = i + 1; j < designs.size(); ++j)
      EXPECT_GT(hausdorffDistance(domain.surface, designs[i].curves, designs[j].curves, 1.0), 5.0)
          << designs[i].name << " vs " << designs[j].name;
}

TEST(Exemplars, SurviveTheDesignFile) {
  const GarmentDomain& domain = defaultBody().domain;
  for (const Design& d : makeExemplars(domain)) {
    const std::string p = test::outputPath("exemplar_" + d.name + ".json");
    writeDesign(p, d, domain.surface);
    const Design r = readDesign(p, domain.surface);
    EXPECT_EQ(r.curves.numCurves(), d.curves.numCurves()) << d.name;
    EXPECT_EQ(r.curves.numJunctions(), d.curves.numJunctions()) << d.name;
    EXPECT_LT(hausdorffDistance(domain.surface, r.curves, d.curves), 1e-6) << d.name;
  }
}

// A curve that zig-zags across a seam (the seam x = 5 cm on a flat 10 cm grid; the curve crosses it on a slant, with a
// wiggle of 4 mm near the crossing, as a plane section along the armpit's crease did on the real bodies) crosses it
// once after crossOnce, keeps its ends and stays where it was away from the crossing; a clean crossing is left as it
// is, segment for segment.
TEST(Exemplars, CrossOnceMakesOneCrossingOfAZigZag) {
  const Body grid = makeGrid(50, 50, 0.2);
  Eigen::VectorXd seam(grid.numVertices()), zigzag(grid.numVertices()), slant(grid.numVertices());
  for (int v = 0; v < grid.numVertices(); ++v) {
    const double x = grid.positions()(v, 0), z = grid.positions()(v, 2) - 5.0;
    seam[v] = x - 5.0;
    slant[v] = x - (5.0 + 0.1 * z);
    zigzag[v] = slant[v] - 0.4 * std::sin(2.0 * M_PI * z) * std::exp(-z * z / 0.64);
  }
  auto crossings = [&](const SurfacePolyline& p) {
    int n = 0;
    for (const FaceSegment& s : p) {
      const double h0 = (grid.position(s.start()) - Eigen::Vector3d(5, 0, 0)).x();
      const double h1 = (grid.position(s.end()) - Eigen::Vector3d(5, 0, 0)).x();
      n += (h0 >= 0.0) != (h1 >= 0.0) ? 1 : 0;
    }
    return n;
  };
  const std::vector<SurfacePolyline> in = levelSetCurves(grid, zigzag), clean = levelSetCurves(grid, slant);
  ASSERT_EQ(in.size(), 1u);
  ASSERT_EQ(clean.size(), 1u);
  EXPECT_GE(crossings(in[0]), 3) << "the wiggle crosses the seam several times";
  EXPECT_EQ(crossings(clean[0]), 1);

  const std::vector<SurfacePolyline> out = crossOnce(grid, in, seam);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(crossings(out[0]), 1);
  for (size_t k = 0; k + 1 < out[0].size(); ++k)
    ASSERT_LT((grid.position(out[0][k].end()) - grid.position(out[0][k + 1].start())).norm(), 1e-9) << "joined";
  EXPECT_LT((grid.position(out[0].front().start()) - grid.position(in[0].front().start())).norm(), 1e-9);
  EXPECT_LT((grid.position(out[0].back().end()) - grid.position(in[0].back().end())).norm(), 1e-9);
  // Away from the crossing (more than 3 cm along z from it) the curve is where it was.
  for (const FaceSegment& s : out[0]) {
    const Eigen::Vector3d q = grid.position(s.start());
    if (std::abs(q.z() - 5.0) > 3.0) {
      EXPECT_LT(std::abs(q.x() - (5.0 + 0.1 * (q.z() - 5.0))), 0.01);
    }
  }

  const std::vector<SurfacePolyline> same = crossOnce(grid, clean, seam);
  ASSERT_EQ(same.size(), 1u);
  ASSERT_EQ(same[0].size(), clean[0].size());
  for (size_t k = 0; k < same[0].size(); ++k) {
    EXPECT_EQ(same[0][k].face, clean[0][k].face);
    EXPECT_EQ(same[0][k].a, clean[0][k].a);
    EXPECT_EQ(same[0][k].b, clean[0][k].b);
  }
}

} // namespace
} // namespace stylevo
