// Each exemplar survives 10 round trips curves -> field -> curves with the same panel count (issue 5), and
// the committed exemplar files load on the default body.
#include "core/anatomy/body_generator.h"
#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/design/round_trip.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace stylevo {
namespace {

TEST(ExemplarRoundTrips, TenRoundTripsKeepThePanelCount) {
  const DefaultBody body = makeDefaultBody();
  const DesignConverter converter(body.domain.surface);
  for (const Design& d : makeExemplars(body.domain)) {
    SCOPED_TRACE(d.name);
    const RoundTripResult r = runRoundTrips(converter, d.curves, 10);
    ASSERT_EQ(r.steps.size(), 10u);
    for (const auto& s : r.steps) EXPECT_EQ(s.panels, r.panelsBefore) << "after round " << s.round;
    EXPECT_LT(r.steps.back().drift.mean, 1.0);
  }
}

TEST(ExemplarRoundTrips, CommittedFilesLoadOnTheDefaultBody) {
  const std::string dir = std::string(STYLEVO_ASSET_DIR) + "/designs";
  if (!std::filesystem::exists(dir + "/side_seams.json")) GTEST_SKIP() << "no exemplar files in " << dir;
  const DefaultBody body = makeDefaultBody();
  for (const auto& info : exemplarCatalogue()) {
    const std::string p = dir + "/" + info.name + ".json";
    ASSERT_TRUE(std::filesystem::exists(p)) << p;
    const Design d = readDesign(p, body.domain.surface);
    EXPECT_EQ(d.curves.numTerminals(), 0) << p;
  }
}

} // namespace
} // namespace stylevo
