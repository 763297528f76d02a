// Stability of regularisation (issue 11): curves -> field -> curves repeated on the exemplars of the default body.
// - all ten over three round trips: junction and panel counts kept, and a regularised design is near a fixed point
//   (the change of trip 2 from trip 1, and of trip 3 from trip 2, at most 0.02 cm on average: the issue's goal);
// - all ten over 100 round trips: counts kept, drift bounded (the issue's goal, or tighter where measured lower);
// - the flat-end trim radius (factor and floor) does not change the result (the factor alone used to pass only in
//   2.25-3x).
// Panels are counted from 10 cm^2 (twice PanelOptions' noise threshold). (spiral_legs' 4-5 cm^2 wedges at the ankle
// cuffs, which closed on the first trip, are gone from its recipe: no exemplar has a panel under 40 cm^2.)
#include "core/anatomy/body_generator.h"
#include "core/design/exemplars.h"
#include "core/design/round_trip.h"
#include "design_fixtures.h"

#include <gtest/gtest.h>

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

PanelOptions designPanels() {
  PanelOptions o;
  o.minArea = 10.0;
  return o;
}

void expectHundredRoundTrips(const std::string& name, double maxMean, double maxMax) {
  const Design d = makeExemplar(defaultBody().domain, name);
  const RoundTripResult r = runRoundTrips(converter(), d.curves, 100, {}, designPanels());
  ASSERT_EQ(r.steps.size(), 100u) << name;
  for (const auto& s : r.steps) {
    EXPECT_EQ(s.panels, r.panelsBefore) << name << " after round " << s.round;
    EXPECT_EQ(s.junctions, d.curves.numJunctions()) << name << " after round " << s.round;
  }
  std::printf("%s: 100 trips, drift mean %.3f cm, max %.3f cm\n", name.c_str(), r.steps.back().drift.mean,
              r.steps.back().drift.max);
  EXPECT_LE(r.steps.back().drift.mean, maxMean) << name;
  EXPECT_LE(r.steps.back().drift.max, maxMax) << name;
}

// Measured after 100 trips (mean / max, cm; default body, from the committed design files): diagonal_wrap 0.134 / 1.53,
// back_yoke 0.121 / 1.75, raglan 0.132 / 1.65 (before: 0.210 / 4.03, 0.102 / 0.74, 0.141 / 1.14, with its junctions
// moving 2-3 cm). With the exact distance in the band at junctions (curves_to_field.h): back_yoke 0.090 / 0.79 (goal
// met), raglan 0.119 / 1.28 (its largest distances 1.5-2 cm from the armpit X, which still wanders by ~0.5 cm).
// princess_lines' acute X at the knee split into two Ts within 30 trips.
// With the curve points fitted to the band's distances (fitCurveToDistance) and boundary ends at the forward side of
// their flat ends: diagonal_wrap 0.047 / 0.92, back_yoke 0.053 / 0.43, raglan 0.085 / 1.63 (its max 1.2-1.3 cm from
// the armpit X, which jitters by 0.1-0.17 cm a trip: 1.17-1.39 over trips 10-100 from the design file); princess_lines'
// knee X no longer splits (4 -> 4 junctions, 0.054 / 0.75 after 100 trips).
// With the junctions the star fit refuses fitted together with their branches' first 5 cm (fitJunctionBranches):
// raglan 0.062 / 0.86 (the goal; was 0.085 / 1.63), princess_lines 0.041 / 0.47, diagonal_wrap and back_yoke the same.
// With each branch fit repeated from its own fit until it settles (junctionBranchFitPasses): raglan 0.053 / 0.51,
// set_in_sleeves 0.062 / 0.54 (was 0.068 / 0.87), spiral_legs 0.075 / 0.65, the others within 0.02 cm of their maxima.
TEST(RoundTripStability, DiagonalWrapHundredTrips) {
  expectHundredRoundTrips("diagonal_wrap", 0.07, 1.1);
}
TEST(RoundTripStability, BackYokeHundredTrips) {
  expectHundredRoundTrips("back_yoke", 0.07, 0.6);
}
TEST(RoundTripStability, RaglanHundredTrips) {
  expectHundredRoundTrips("raglan", 0.08, 1.0); // the issue's goal
}
TEST(RoundTripStability, PrincessLinesHundredTrips) {
  expectHundredRoundTrips("princess_lines", 0.06, 0.7); // its knee X split before the curve fit
}
// The other six at the issue's goal (mean <= 0.15, max <= 1.0 cm), so that all ten are checked over 100 trips.
// Measured: side_seams 0.044 / 0.30, chest_yoke 0.044 / 0.38, zip_line 0.043 / 0.33, contrast_sides 0.062 / 0.62,
// set_in_sleeves 0.068 / 0.95 (its armpit X wanders: 0.92-1.19 over trips 10-100), spiral_legs 0.078 / 0.65 (0.54
// from its design file). About 20 s.
TEST(RoundTripStability, OtherSixExemplarsHundredTrips) {
  for (const char* name : {"side_seams", "chest_yoke", "zip_line", "contrast_sides", "set_in_sleeves", "spiral_legs"})
    expectHundredRoundTrips(name, 0.15, 1.0);
}

TEST(RoundTripStability, RegularisedDesignsAreNearAFixedPoint) {
  const Body& body = defaultBody().domain.surface;
  for (const auto& info : exemplarCatalogue()) {
    const Design d = makeExemplar(defaultBody().domain, info.name);
    const int panels = computePanels(body, converter().toField(d.curves), designPanels()).count();
    std::vector<CurveNetwork> trips = {d.curves};
    for (int r = 1; r <= 3; ++r) {
      trips.push_back(converter().toCurves(converter().toField(trips.back())));
      EXPECT_EQ(computePanels(body, converter().toField(trips.back()), designPanels()).count(), panels) << info.name;
      EXPECT_EQ(trips.back().numJunctions(), d.curves.numJunctions()) << info.name;
    }
    const double second = curveDistance(body, trips[2], trips[1]).mean;
    const double third = curveDistance(body, trips[3], trips[2]).mean;
    std::printf("%s: trip 2 vs 1 %.4f cm, trip 3 vs 2 %.4f cm\n", info.name.c_str(), second, third);
    // Measured (design files, with the scalable heat queries and split X junctions merged): trip 2 vs trip 1
    // 0.007-0.017 cm, trip 3 vs trip 2 0.006-0.013 (before the stable round trip: 0.031-0.044 and 0.015-0.037);
    // spiral_legs 0.028 and 0.021 with its 20 junctions kept (before: 0.025 and 0.033, with 24-28 junctions). With the
    // exact distance in the band at junctions: 0.003-0.013 and 0.003-0.009, spiral_legs 0.017 and 0.011; with its
    // helices from seam to seam (no ankle wedges), spiral_legs 0.0025 and 0.0026.
    const double bound = 0.02;
    EXPECT_LE(second, bound) << info.name;
    EXPECT_LE(third, bound) << info.name;
  }
}

// raglan's two armpit X junctions, where the axis' junction sits 1-1.5 cm from the branch fit's: 20 round trips after
// the first leave every junction within 0.35 cm of where the first put it, and the curves within 0.3 cm of it. With one
// branch fit per trip (junctionBranchFitPasses 1, the model seeded from the axis alone) the armpit junctions moved 1.38
// and 1.24 cm in those 20 trips and the curves 0.83 cm; fitted again from their own fits, 0.17 and 0.16 cm, 0.17 cm
// (measured from the committed design file; from makeExemplar the curves 0.18 cm).
TEST(RoundTripStability, RaglanArmpitJunctionsStayPut) {
  const Body& body = defaultBody().domain.surface;
  const Design d = makeExemplar(defaultBody().domain, "raglan");
  CurveNetwork first = converter().toCurves(converter().toField(d.curves)), last = first;
  for (int r = 0; r < 20; ++r) last = converter().toCurves(converter().toField(last));
  ASSERT_EQ(last.numJunctions(), first.numJunctions());
  for (const CurveNode& n : first.nodes) {
    if (n.kind != CurveNodeKind::Junction) continue;
    EXPECT_LE(test::nearestJunction(last, n.position), 0.35) << "the junction at " << n.position.transpose();
  }
  const CurveDistance drift = curveDistance(body, last, first);
  std::printf("raglan: 20 trips after the first, drift mean %.3f cm, max %.3f cm\n", drift.mean, drift.max);
  EXPECT_LE(drift.max, 0.3);
}

// Designs whose seams run into cuffs and hems (flat band ends at the domain boundary): five round trips with the trim
// factor at 0, 1.5, 2.5 (the default) and 4, and with the 3 cm floor at 0, 1.5 and 4.5, give the same curves within
// the trip-to-trip noise. With the factor alone (no floor) 1.5 slid a seam end 3.5 cm along its cuff.
TEST(RoundTripStability, FlatEndTrimRadiusDoesNotMatter) {
  const Body& body = defaultBody().domain.surface;
  for (const std::string name : {"side_seams", "raglan"}) {
    const Design d = makeExemplar(defaultBody().domain, name);
    std::vector<CurveNetwork> results;
    for (const auto& [factor, floor] : std::vector<std::pair<double, double>>{
             {2.5, 3.0}, {0.0, 3.0}, {1.5, 3.0}, {4.0, 3.0}, {2.5, 0.0}, {1.5, 0.0}, {2.5, 1.5}, {2.5, 4.5}}) {
      FieldToCurvesOptions o;
      o.flatEndTrim = factor;
      o.flatEndTrimMin = floor;
      const DesignConverter c(body, CurvesToFieldOptions{}, o);
      const RoundTripResult r = runRoundTrips(c, d.curves, 5, {}, designPanels());
      ASSERT_EQ(r.steps.size(), 5u) << name;
      EXPECT_EQ(r.steps.back().panels, r.panelsBefore) << name << " factor " << factor << " floor " << floor;
      EXPECT_EQ(r.steps.back().junctions, d.curves.numJunctions())
          << name << " factor " << factor << " floor " << floor;
      EXPECT_LE(r.steps.back().drift.max, 1.5) << name << " factor " << factor << " floor " << floor;
      results.push_back(r.steps.back().curves);
    }
    for (size_t i = 1; i < results.size(); ++i)
      EXPECT_LE(hausdorffDistance(body, results[i], results[0]), 1.0) << name << " setting #" << i;
  }
}

} // namespace
} // namespace stylevo
