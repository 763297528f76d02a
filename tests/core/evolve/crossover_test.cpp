// Crossover (§4.1) on the default body's domain with exemplar parents: the random plan, self-crossover, a fixed
// selection keeping each parent's curves on its regions, rejections, cancellation, determinism.
#include "core/evolve/crossover.h"

#include "core/design/design_io.h"
#include "core/geodesic/heat_geodesics.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <set>

namespace stylevo {
namespace {

class Crossover : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    ws_ = WorkSurface::build(BodySource::defaultBody());
    support_ = std::make_shared<const CrossoverSupport>(*ws_);
  }
  static void TearDownTestSuite() {
    support_.reset();
    ws_.reset();
  }
  static const WorkSurface& ws() { return *ws_; }
  static CrossoverOptions options() {
    CrossoverOptions o;
    o.support = support_;
    return o;
  }
  static Design exemplar(const std::string& name) {
    return readDesign(std::string(STYLEVO_ASSET_DIR) + "/designs/" + name + ".json", ws().surface());
  }
  // The curves of `net` whose segments lie in faces with every corner flagged.
  static CurveNetwork restricted(const CurveNetwork& net, const std::vector<bool>& keep) {
    CurveNetwork out;
    const auto& F = ws().surface().faces();
    for (const Curve& c : net.curves) {
      Curve part;
      for (const FaceSegment& s : c.segments)
        if (keep[static_cast<size_t>(F(s.face, 0))] && keep[static_cast<size_t>(F(s.face, 1))] &&
            keep[static_cast<size_t>(F(s.face, 2))])
          part.segments.push_back(s);
      if (!part.segments.empty()) out.curves.push_back(std::move(part));
    }
    return out;
  }

  static std::shared_ptr<const WorkSurface> ws_;
  static std::shared_ptr<const CrossoverSupport> support_;
};
std::shared_ptr<const WorkSurface> Crossover::ws_;
std::shared_ptr<const CrossoverSupport> Crossover::support_;

TEST_F(Crossover, RandomPlansCoverTheDomainAtThePapersLevels) {
  std::set<int> ks;
  for (bool split : {false, true}) {
    CrossoverOptions o;
    o.splitArms = split;
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
      Rng rng(seed);
      const CrossoverPlan p = drawCrossoverPlan(ws(), rng, o);
      const int parts = split ? 5 : 3;
      EXPECT_GE(p.k, 1);
      EXPECT_LE(p.k, parts - 1);
      ks.insert(p.k);
      int a = 0, b = 0;
      for (int r = 0; r < kRegionCount; ++r) {
        const CrossoverSource s = p.source[static_cast<size_t>(r)];
        EXPECT_EQ(s == CrossoverSource::None, outsideGarment(static_cast<Region>(r))) << regionName(Region(r));
        if (s == CrossoverSource::None) continue;
        a += s == CrossoverSource::A;
        b += s == CrossoverSource::B;
        EXPECT_GE(p.bufferWidth[static_cast<size_t>(r)], 5.0);
        EXPECT_LT(p.bufferWidth[static_cast<size_t>(r)], 15.0);
        // Both arms (legs) are one part at the paper's level: mirror regions share source and buffer.
        const Region m = mirrorRegion(Region(r));
        if (!split || level2(Region(r)) == RegionGroup::UpperBody) {
          EXPECT_EQ(s, p.source[static_cast<size_t>(m)]);
          EXPECT_EQ(p.bufferWidth[static_cast<size_t>(r)], p.bufferWidth[static_cast<size_t>(m)]);
        }
      }
      EXPECT_GT(a, 0) << p.description;
      EXPECT_GT(b, 0) << p.description;
      EXPECT_EQ(p.description.rfind("crossover(k=" + std::to_string(p.k) + ", parts=", 0), 0u) << p.description;
    }
  }
  EXPECT_EQ(ks.size(), 4u); // 1..2 at the paper's level, 1..4 split
}

TEST_F(Crossover, WithItselfReturnsTheDesignWithinRoundTripDrift) {
  const Design a = exemplar("princess_lines");
  const double drift = hausdorffDistance(ws().surface(), ws().converter().toCurves(ws().fieldOf(a)), a.curves);
  for (std::uint64_t seed : {3u, 4u}) {
    Rng rng(seed);
    const OperatorResult r = crossover(ws(), a, a, rng, options());
    ASSERT_TRUE(r.ok()) << r.description << ": " << r.rejection;
    EXPECT_LE(hausdorffDistance(ws().surface(), r.design->curves, a.curves), drift + 0.05) << r.description;
    EXPECT_EQ(r.design->lineage.parents, (std::vector<std::string>{a.name, a.name}));
    EXPECT_EQ(r.design->lineage.operators, std::vector<std::string>{r.description});
    EXPECT_EQ(r.design->curves.numTerminals(), 0);
  }
}

TEST_F(Crossover, FixedSelectionKeepsEachParentsCurvesOnItsRegions) {
  const Design a = exemplar("princess_lines"), b = exemplar("spiral_legs");
  CrossoverSelection sel;
  sel.fromA = {Region::Chest,     Region::Abdomen,         Region::UpperBack,
               Region::LowerBack, Region::LeftShoulderCap, Region::RightShoulderCap};
  sel.fromB = {Region::LeftThigh, Region::LeftLowerLeg, Region::RightThigh, Region::RightLowerLeg};
  sel.bufferWidth = 8.0;
  Rng rng(7);
  const OperatorResult r = crossover(ws(), a, b, sel, rng, options());
  ASSERT_TRUE(r.ok()) << r.rejection;
  EXPECT_EQ(r.description, "crossover(parts=upper_body, rest=legs, buffer=8.0cm)");
  std::vector<std::string> stages;
  for (const OperatorStage& s : r.stages) stages.push_back(s.name);
  EXPECT_EQ(stages, (std::vector<std::string>{"selection", "buffers", "biharmonic", "blend", "regularise"}));
  EXPECT_GE(r.activeSetIterations, 1);

  const CrossoverPlan plan = crossoverPlan(ws(), sel, rng);
  const std::vector<bool> undefined = crossoverBuffers(ws(), plan);
  const auto& regions = ws().surfaceAnatomy().vertexRegion;
  const int n = ws().surface().numVertices();
  for (CrossoverSource src : {CrossoverSource::A, CrossoverSource::B}) {
    const Design& parent = src == CrossoverSource::A ? a : b;
    std::vector<bool> keep(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v)
      keep[static_cast<size_t>(v)] = !undefined[static_cast<size_t>(v)] &&
                                     plan.source[static_cast<size_t>(regions[static_cast<size_t>(v)])] == src;
    const CurveNetwork roundTrip = ws().converter().toCurves(ws().fieldOf(parent));
    const double drift = hausdorffDistance(ws().surface(), roundTrip, parent.curves);
    const CurveNetwork childHere = restricted(r.design->curves, keep), parentHere = restricted(parent.curves, keep);
    // What the extraction does at the buffer edge, on the blended field. Measured: 1.02 cm with one junction branch
    // fit (of 0.05-0.1 cm root mean square, applied in part), 1.21 cm since the branch fits settle (fitted again from
    // their own fits): both on the legs 0.7-0.8 cm from the buffer and 1-1.2 cm from the junction there; elsewhere
    // 0.03 cm.
    constexpr double kBufferEdge = 1.3;
    ASSERT_FALSE(parentHere.empty()) << "test setup: the parent has curves on its regions";
    // On the parent's own regions outside the buffers the child's field is the parent's: its curves are the
    // parent's round-trip curves (to within what the extraction does near the buffer edge) and so lie within the
    // round-trip drift of the parent's; the other parent's curves are far from them (7-16 cm measured).
    EXPECT_LT(curveDistance(ws().surface(), childHere, roundTrip).max, kBufferEdge);
    EXPECT_GT(curveDistance(ws().surface(), childHere, (src == CrossoverSource::A ? b : a).curves).max, drift + 1.0);
    // Since the round trip drifts less (issue 11: one trip's Hausdorff drift 0.6 cm here), the extraction near the
    // buffer edge (kBufferEdge above) dominates: the bound is the larger of the two.
    const double tolerance = std::max(drift + 0.05, kBufferEdge);
    EXPECT_LE(curveDistance(ws().surface(), childHere, parent.curves).max, tolerance);
    EXPECT_LE(curveDistance(ws().surface(), parentHere, r.design->curves).max, tolerance);
  }
}

TEST_F(Crossover, RejectsASelectionWithoutBuffers) {
  const Design a = exemplar("side_seams"), b = exemplar("raglan");
  CrossoverSelection sel;
  for (int r = 0; r < kRegionCount; ++r)
    if (!outsideGarment(Region(r))) sel.fromA.push_back(Region(r));
  Rng rng(1);
  const OperatorResult r = crossover(ws(), a, b, sel, rng, options());
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.rejection, "no undefined vertices");
}

TEST_F(Crossover, RejectsTooManyPanelsAndDesignsOfAnotherSurface) {
  const Design a = exemplar("side_seams"), b = exemplar("raglan");
  CrossoverOptions o = options();
  o.maxPanels = 1;
  Rng rng(2);
  const OperatorResult r = crossover(ws(), a, b, rng, o);
  ASSERT_FALSE(r.ok());
  EXPECT_GT(r.panels, 1);
  EXPECT_EQ(r.rejection, std::to_string(r.panels) + " panels > 1");

  Design bad = a;
  bad.field = DesignField::Zero(10);
  EXPECT_THROW(crossover(ws(), bad, b, rng, options()), Error);
}

TEST_F(Crossover, StopsWhenAsked) {
  const Design a = exemplar("side_seams"), b = exemplar("raglan");
  std::atomic<bool> flag{true};
  Rng rng(1);
  EXPECT_THROW(crossover(ws(), a, b, rng, options(), StopToken(&flag)), Cancelled);
}

TEST_F(Crossover, SameSeedGivesByteIdenticalDesignFiles) {
  const Design a = exemplar("chest_yoke"), b = exemplar("diagonal_wrap");
  std::string first;
  for (int run = 0; run < 2; ++run) {
    Rng rng(11);
    const OperatorResult r = crossover(ws(), a, b, rng, options());
    ASSERT_TRUE(r.ok()) << r.description << ": " << r.rejection;
    const std::string json = designToJson(*r.design, ws().surface()).dump();
    if (run == 0)
      first = json;
    else
      EXPECT_EQ(json, first);
  }
  Rng other(12);
  const OperatorResult r = crossover(ws(), a, b, other, options());
  if (r.ok()) {
    EXPECT_NE(designToJson(*r.design, ws().surface()).dump(), first);
  }
}

} // namespace
} // namespace stylevo
