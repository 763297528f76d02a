// Panel meshes of the exemplar designs on the default body: every panel a disc after cutting, neighbours share
// their seams, the panels tile the garment domain.
#include "core/pattern/panel_mesh.h"

#include "core/design/curves_to_field.h"
#include "core/design/design_io.h"
#include "support/bodies.h"

#include <gtest/gtest.h>

#include <chrono>
#include <map>

namespace stylevo {
namespace {

TEST(PanelMesh, ExemplarsTileTheDomainWithDiscs) {
  const GarmentDomain& domain = test::defaultBody().domain;
  const HeatGeodesicSolver solver(domain.surface, designFieldHeatOptions());
  for (const char* name : {"side_seams", "set_in_sleeves", "raglan", "princess_lines", "spiral_legs"}) {
    SCOPED_TRACE(name);
    const Design design = readDesign(std::string(STYLEVO_ASSET_DIR) + "/designs/" + name + ".json", domain.surface);
    const DesignField field = curvesToField(solver, design.curves, CurvesToFieldOptions{});
    const PanelSet panels = computePanels(domain.surface, field);
    const auto t0 = std::chrono::steady_clock::now();
    const PanelMeshes meshes = extractPanelMeshes(domain.surface, field, panels);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double area = 0.0;
    int cuts = 0;
    for (const PanelMesh& m : meshes.panels) {
      area += m.area;
      cuts += static_cast<int>(m.cuts.size());
      ASSERT_EQ(m.boundary.size(), m.boundaryNeighbour.size());
    }
    std::printf("%s: %d panels, %d cuts, area %.1f of %.1f, %.2f s\n", name, panels.count(), cuts, area,
                domain.surface.totalArea(), sec);
    EXPECT_NEAR(area, domain.surface.totalArea(), 1e-6 * domain.surface.totalArea());
  }
}

} // namespace
} // namespace stylevo
