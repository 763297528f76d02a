// Each exemplar survives 10 round trips curves -> field -> curves with the same panel count (issue 5), and
// the committed exemplar files load on the default body.
//
// One test per exemplar, so a failure names the recipe.
#include "core/anatomy/body_generator.h"
#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/design/round_trip.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace stylevo {
namespace {

const DefaultBody& defaultBody() {
  static const DefaultBody body = makeDefaultBody();
  return body;
}

const DesignConverter& converter() {
  static const DesignConverter c(defaultBody().domain.surface);
  return c;
}

// Panels of at least 10 cm^2 (twice the noise threshold of PanelOptions). (spiral_legs had wedges of 4-5 cm^2
// between its helix ends and the ankle cuffs, which the round trips closed; its helices now end on the seams.)
PanelOptions designPanels() {
  PanelOptions o;
  o.minArea = 10.0;
  return o;
}

void expectTenRoundTripsKeepThePanelCount(const std::string& name) {
  const Design d = makeExemplar(defaultBody().domain, name);
  const RoundTripResult r = runRoundTrips(converter(), d.curves, 10, {}, designPanels());
  ASSERT_EQ(r.steps.size(), 10u);
  for (const auto& s : r.steps) EXPECT_EQ(s.panels, r.panelsBefore) << name << " after round " << s.round;
  EXPECT_LT(r.steps.back().drift.mean, 1.0) << name;
}

TEST(ExemplarRoundTrips, SideSeams) {
  expectTenRoundTripsKeepThePanelCount("side_seams");
}
TEST(ExemplarRoundTrips, PrincessLines) {
  expectTenRoundTripsKeepThePanelCount("princess_lines");
}
TEST(ExemplarRoundTrips, ChestYoke) {
  expectTenRoundTripsKeepThePanelCount("chest_yoke");
}
TEST(ExemplarRoundTrips, Raglan) {
  expectTenRoundTripsKeepThePanelCount("raglan");
}
TEST(ExemplarRoundTrips, SetInSleeves) {
  expectTenRoundTripsKeepThePanelCount("set_in_sleeves");
}
TEST(ExemplarRoundTrips, SpiralLegs) {
  expectTenRoundTripsKeepThePanelCount("spiral_legs");
}
TEST(ExemplarRoundTrips, ContrastSides) {
  expectTenRoundTripsKeepThePanelCount("contrast_sides");
}
TEST(ExemplarRoundTrips, BackYoke) {
  expectTenRoundTripsKeepThePanelCount("back_yoke");
}
TEST(ExemplarRoundTrips, DiagonalWrap) {
  expectTenRoundTripsKeepThePanelCount("diagonal_wrap");
}
TEST(ExemplarRoundTrips, ZipLine) {
  expectTenRoundTripsKeepThePanelCount("zip_line");
}

TEST(ExemplarRoundTrips, EveryExemplarHasATest) {
  // Guards the list above against a recipe added without its round-trip test.
  EXPECT_EQ(exemplarCatalogue().size(), 10u);
}

TEST(ExemplarRoundTrips, CommittedFilesLoadOnTheDefaultBody) {
  const std::string dir = std::string(STYLEVO_ASSET_DIR) + "/designs";
  if (!std::filesystem::exists(dir + "/side_seams.json")) GTEST_SKIP() << "no exemplar files in " << dir;
  for (const auto& info : exemplarCatalogue()) {
    const std::string p = dir + "/" + info.name + ".json";
    ASSERT_TRUE(std::filesystem::exists(p)) << p;
    const Design d = readDesign(p, defaultBody().domain.surface);
    EXPECT_EQ(d.curves.numTerminals(), 0) << p;
  }
}

} // namespace
} // namespace stylevo
