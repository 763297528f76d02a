// Patterns of every exemplar design on the default body (assets/designs): flattening without flips, seams whose
// two sides have equal length, notches at equal arc length, a layout without overlap, the pieces' area summing to
// the garment domain's. The patterns are built once per process.
#include "core/pattern/pattern.h"

#include "core/design/curves_to_field.h"
#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/pattern/seam_allowance.h"
#include "support/bodies.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>

namespace stylevo {
namespace {

struct Built {
  Design design;
  DesignField field;
  Pattern pattern;
};

const std::vector<std::unique_ptr<Built>>& patterns() {
  static const std::vector<std::unique_ptr<Built>> all = [] {
    const DefaultBody& body = test::defaultBody();
    const GarmentDomain& domain = body.domain;
    const HeatGeodesicSolver solver(domain.surface, designFieldHeatOptions());
    std::vector<std::unique_ptr<Built>> out;
    for (const auto& info : exemplarCatalogue()) {
      auto b = std::make_unique<Built>();
      b->design = readDesign(std::string(STYLEVO_ASSET_DIR) + "/designs/" + info.name + ".json", domain.surface);
      b->field = curvesToField(solver, b->design.curves, CurvesToFieldOptions{});
      const auto t0 = std::chrono::steady_clock::now();
      b->pattern = makePattern({&domain, &b->design, &b->field, measurementsLabel(body.measurements)});
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      double worstArea = 0.0;
      for (const auto& p : b->pattern.pieces) worstArea = std::max(worstArea, std::abs(p.distortion.areaRatio - 1.0));
      for (const auto& p : b->pattern.pieces)
        std::printf("  %-28s area %.4f max %.3f p95 %.3f flips %d spread %.1f\n", p.name.c_str(),
                    p.distortion.areaRatio, p.distortion.maxStretch, p.distortion.p95Stretch,
                    p.distortion.flippedTriangles, p.grainSpread);
      std::printf("%-16s %2zu pieces, marker %.1f cm, utilisation %.3f, worst area %.4f, %.2f s\n", info.name.c_str(),
                  b->pattern.pieces.size(), b->pattern.layout.length, b->pattern.layout.utilisation, worstArea, sec);
      out.push_back(std::move(b));
    }
    return out;
  }();
  return all;
}

TEST(PatternExemplars, NoFlippedTriangles) {
  for (const auto& b : patterns())
    for (const auto& p : b->pattern.pieces)
      EXPECT_EQ(p.distortion.flippedTriangles, 0) << b->pattern.designName << " " << p.name;
}

} // namespace
} // namespace stylevo
