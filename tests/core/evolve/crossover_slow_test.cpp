// 100 seeded crossovers of exemplar pairs on the default domain: every one is a valid design (closed network, 1-50
// panels, a finite field on the surface) or a reported rejection; never a crash or an empty design.
#include "core/evolve/crossover.h"

#include "core/design/design_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <map>

namespace stylevo {
namespace {

TEST(CrossoverSlow, HundredSeededCrossoversOfExemplarPairsAreValidOrRejected) {
  const std::shared_ptr<const WorkSurface> ws = WorkSurface::build(BodySource::defaultBody());
  CrossoverOptions options;
  options.support = std::make_shared<const CrossoverSupport>(*ws);
  std::vector<Design> exemplars;
  for (const auto& e : std::filesystem::directory_iterator(std::string(STYLEVO_ASSET_DIR) + "/designs"))
    if (e.path().extension() == ".json") exemplars.push_back(readDesign(e.path().string(), ws->surface()));
  std::sort(exemplars.begin(), exemplars.end(), [](const Design& x, const Design& y) { return x.name < y.name; });
  ASSERT_GE(exemplars.size(), 2u);
  for (Design& d : exemplars) d.field = ws->fieldOf(d); // as the engine holds its population

  const int n = static_cast<int>(exemplars.size());
  int ok = 0;
  std::map<std::string, int> rejections;
  double panels = 0.0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    Rng rng(seed);
    const int i = uniformInt(rng, 0, n - 1);
    int j = uniformInt(rng, 0, n - 2);
    if (j >= i) ++j;
    const OperatorResult r =
        crossover(*ws, exemplars[static_cast<size_t>(i)], exemplars[static_cast<size_t>(j)], rng, options);
    SCOPED_TRACE("seed " + std::to_string(seed) + ": " + r.description);
    EXPECT_FALSE(r.description.empty());
    if (!r.ok()) {
      EXPECT_FALSE(r.rejection.empty());
      ++rejections[r.rejection.substr(r.rejection.find(' ') + 1)];
      continue;
    }
    ++ok;
    const Design& c = *r.design;
    EXPECT_TRUE(r.rejection.empty());
    EXPECT_FALSE(c.curves.empty());
    EXPECT_EQ(c.curves.numTerminals(), 0) << "open network";
    EXPECT_GE(r.panels, 1);
    EXPECT_LE(r.panels, options.maxPanels);
    ASSERT_TRUE(c.field.has_value());
    EXPECT_EQ(c.field->size(), ws->surface().numVertices());
    EXPECT_TRUE(c.field->allFinite());
    EXPECT_EQ(c.lineage.parents.size(), 2u);
    panels += r.panels;
  }
  std::cout << ok << " of 100 crossovers valid (mean " << (ok ? panels / ok : 0.0) << " panels)";
  for (const auto& [why, count] : rejections) std::cout << "; " << count << " rejected: ... " << why;
  std::cout << "\n";
  EXPECT_GT(ok, 50);
}

} // namespace
} // namespace stylevo
