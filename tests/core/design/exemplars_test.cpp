// Exemplars on the default body's full-suit domain: closed networks, panel counts, symmetry, design files.
#include "core/design/exemplars.h"

#include "core/anatomy/body_generator.h"
#include "core/design/design_io.h"
#include "core/design/round_trip.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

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

} // namespace
} // namespace stylevo
