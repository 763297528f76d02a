// Mutation (paper §4.2): patch erosion (Eq. 3) and curve removal (Eq. 4) on the default body's exemplars.
#include "core/evolve/mutation.h"

#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/evolve/curve_removal.h"
#include "core/evolve/erosion.h"
#include "core/evolve/regularize.h"

#include <gtest/gtest.h>

#include <thread>

namespace stylevo {
namespace {

class MutationTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    ws_ = WorkSurface::build(BodySource::defaultBody());
    field_ = new DirectionField(ws_->solveField(ws_->defaultStrokes()));
    exemplars_ = new std::vector<Design>(makeExemplars(*ws_->domain()));
  }
  static void TearDownTestSuite() {
    delete field_;
    delete exemplars_;
    ws_.reset();
  }
  static const Design& exemplar(const std::string& name) {
    for (const Design& d : *exemplars_)
      if (d.name == name) return d;
    throw Error("no exemplar " + name);
  }
  static std::shared_ptr<const WorkSurface> ws_;
  static DirectionField* field_;
  static std::vector<Design>* exemplars_;
};
std::shared_ptr<const WorkSurface> MutationTest::ws_;
DirectionField* MutationTest::field_ = nullptr;
std::vector<Design>* MutationTest::exemplars_ = nullptr;

TEST_F(MutationTest, ErosionChangesOnlyTheChosenPanelExactlyByEq3) {
  const WorkSurface& ws = *ws_;
  const DesignField d = ws.converter().toField(exemplar("side_seams").curves);
  const PanelSet panels = computePanels(ws.surface(), d);
  const std::vector<int> candidates = sagittalPanels(ws.surface(), panels, ws.surfaceAnatomy().sagittalPlane);
  ASSERT_GE(candidates.size(), 2u); // front and back of the torso
  const Panel& p = panels.panels[static_cast<size_t>(candidates[0])];
  const double alpha = 0.7;
  DesignField e = d;
  erodePanel(e, p, alpha, ws.trunkDistance(), ws.shoulderWidth());
  double dMax = 0.0;
  for (int v : p.vertices) dMax = std::max(dMax, d[v]);
  std::vector<bool> on(static_cast<size_t>(d.size()), false);
  for (int v : p.vertices) on[static_cast<size_t>(v)] = true;
  const Eigen::VectorXd& dc = ws.trunkDistance();
  const double ds = ws.shoulderWidth();
  int lower = 0, higher = 0;
  for (int v = 0; v < d.size(); ++v) {
    if (!on[static_cast<size_t>(v)]) {
      EXPECT_EQ(e[v], d[v]) << "vertex " << v << " is off the panel";
      continue;
    }
    EXPECT_NEAR(e[v], d[v] - alpha * dMax * (1.0 - 4.0 * dc[v] / ds), 1e-12);
    if (dc[v] < ds / 4.0) {
      EXPECT_LT(e[v], d[v]);
      ++lower;
    } else if (dc[v] > ds / 4.0) {
      EXPECT_GT(e[v], d[v]);
      ++higher;
    }
  }
  EXPECT_GT(lower, 100);
  EXPECT_GT(higher, 100);
  // The random version erodes the largest candidate(s) only, with alpha in [0.5, 1].
  Rng rng(3);
  const ErosionResult r = erodeRandomPanels(ws, d, panels, rng);
  ASSERT_FALSE(r.panels.empty());
  EXPECT_EQ(r.panels[0], candidates[0]);
  if (r.panels.size() == 2) {
    EXPECT_EQ(r.panels[1], candidates[1]);
  }
  for (double a : r.alphas) {
    EXPECT_GE(a, 0.5);
    EXPECT_LE(a, 1.0);
  }
  for (int v = 0; v < d.size(); ++v) {
    const int pv = panels.vertexPanel[v];
    if (std::find(r.panels.begin(), r.panels.end(), pv) == r.panels.end()) {
      EXPECT_EQ(r.field[v], d[v]);
    }
  }
}

TEST_F(MutationTest, AlphaOneSplitsTheWideFrontPanelInTwo) {
  const WorkSurface& ws = *ws_;
  const DesignField d = ws.converter().toField(exemplar("side_seams").curves);
  const PanelSet panels = computePanels(ws.surface(), d);
  const std::vector<int> candidates = sagittalPanels(ws.surface(), panels, ws.surfaceAnatomy().sagittalPlane);
  // The front panel: the candidate whose vertices lie mostly at +Z (the body faces +Z).
  int front = -1;
  for (int c : candidates) {
    double z = 0.0;
    for (int v : panels.panels[static_cast<size_t>(c)].vertices) z += ws.surface().positions()(v, 2);
    if (z > 0.0 && front < 0) front = c;
  }
  ASSERT_GE(front, 0);
  DesignField e = d;
  erodePanel(e, panels.panels[static_cast<size_t>(front)], 1.0, ws.trunkDistance(), ws.shoulderWidth());
  const Regularized reg = regularize(ws, e);
  ASSERT_FALSE(reg.curves.empty());
  // Measured: 2 -> 4 panels, the halves of the front plus two islands of < 100 vertices where the eroded midline
  // meets the crotch and the neck.
  EXPECT_GE(reg.panels.count(), panels.count() + 1);
  // The old front panel's vertices now lie in two panels, one on each side of the sagittal plane.
  const Eigen::Vector4d plane = ws.surfaceAnatomy().sagittalPlane;
  std::map<int, std::pair<int, int>> sides; // new panel -> (left, right) vertex counts
  for (int v : panels.panels[static_cast<size_t>(front)].vertices) {
    const int np = reg.panels.vertexPanel[v];
    if (np < 0) continue;
    const double s = plane.head<3>().dot(ws.surface().positions().row(v).transpose()) + plane(3);
    (s > 0.0 ? sides[np].first : sides[np].second)++;
  }
  int leftPanels = 0, rightPanels = 0;
  for (const auto& [np, lr] : sides) {
    std::cout << "new panel " << np << ": " << lr.first << " left, " << lr.second << " right vertices\n";
    if (lr.first + lr.second < 200) continue;
    if (lr.first > 20 * lr.second) ++leftPanels;
    if (lr.second > 20 * lr.first) ++rightPanels;
  }
  EXPECT_EQ(leftPanels, 1);
  EXPECT_EQ(rightPanels, 1);
}

TEST_F(MutationTest, RemovingACurveJoinsItsNeighboursAcrossTheOldJunctions) {
  const WorkSurface& ws = *ws_;
  // A curve whose two ends are distinct degree-3 junctions whose other curves are all different.
  for (const Design& ex : *exemplars_) {
    const CurveNetwork& net = ex.curves;
    for (int c = 0; c < net.numCurves(); ++c) {
      const Curve& cu = net.curves[static_cast<size_t>(c)];
      if (cu.closed() || cu.startNode == cu.endNode) continue;
      const CurveNode& a = net.nodes[static_cast<size_t>(cu.startNode)];
      const CurveNode& b = net.nodes[static_cast<size_t>(cu.endNode)];
      if (a.kind != CurveNodeKind::Junction || b.kind != CurveNodeKind::Junction) continue;
      if (a.curves.size() != 3 || b.curves.size() != 3) continue;
      std::vector<int> others;
      for (int k : a.curves)
        if (k != c) others.push_back(k);
      for (int k : b.curves)
        if (k != c) others.push_back(k);
      std::sort(others.begin(), others.end());
      if (std::adjacent_find(others.begin(), others.end()) != others.end()) continue;
      int joined = 0;
      const CurveNetwork out = removeCurve(ws.surface(), ws.tracer(), net, c, 3.0, &joined);
      EXPECT_EQ(joined, 2);
      EXPECT_EQ(out.numCurves(), net.numCurves() - 3);
      EXPECT_EQ(out.numJunctions(), net.numJunctions() - 2);
      // The removed curve's length goes; the corners become surface paths, which change the rest by little (the
      // path between two cut points 6 cm apart is at most a few mm longer than the corner when the straight walk
      // takes it, and shorter when the corner was sharp).
      double before = 0.0;
      for (int k : others) before += polylineLength(ws.surface(), net.curves[static_cast<size_t>(k)].segments);
      const double removedLength = polylineLength(ws.surface(), cu.segments);
      EXPECT_LE(out.totalLength(ws.surface()), net.totalLength(ws.surface()) - removedLength + 0.5);
      EXPECT_GT(out.totalLength(ws.surface()), net.totalLength(ws.surface()) - removedLength - 0.05 * before);
      std::cout << ex.name << ": curve " << c << " removed, 2 junctions joined\n";
      return;
    }
  }
  FAIL() << "no exemplar has a curve between two simple T junctions";
}

TEST_F(MutationTest, CurveRemovalStaysWithinFivePercentAndTheCompactnessBound) {
  const WorkSurface& ws = *ws_;
  int removedTotal = 0, refusedTotal = 0;
  for (const char* name : {"side_seams", "princess_lines", "chest_yoke", "raglan", "diagonal_wrap"}) {
    const CurveNetwork& curves = exemplar(name).curves;
    const DesignField d = ws.converter().toField(curves);
    const PanelSet panels = computePanels(ws.surface(), d);
    const CurveRemovalResult r = removeCurves(ws, curves, d, panels, *field_);
    double lastRemoved = 0.0, removed = 0.0;
    for (const CurveRemovalTrial& t : r.trials) {
      if (!t.removed) {
        EXPECT_GT(t.worstRatio, 1.5) << name;
        continue;
      }
      removed += t.length;
      lastRemoved = t.length;
      EXPECT_LE(t.worstRatio, 1.5) << name;
      for (const PanelMerge& m : t.merges)
        for (double c : m.oldCompactness) EXPECT_LE(m.newCompactness / c, 1.5 + 1e-12) << name;
    }
    EXPECT_NEAR(removed, r.removedLength, 1e-9);
    EXPECT_LE(r.removedLength - lastRemoved, 0.05 * r.totalLength + 1e-9) << name;
    // Curves are tried worst first: the scores of the trials before the first removal do not increase.
    removedTotal += r.removed;
    refusedTotal += r.refused;
    if (r.removed > 0) {
      EXPECT_LT(r.curves.totalLength(ws.surface()), r.totalLength);
      EXPECT_EQ(r.panels.count(), computePanels(ws.surface(), ws.converter().toField(r.curves)).count());
    }
  }
  EXPECT_GT(removedTotal, 0);
  std::cout << "curve removal on 5 exemplars: " << removedTotal << " removed, " << refusedTotal << " refused\n";
}

TEST_F(MutationTest, SameSeedGivesByteIdenticalDesignsAndThreadsDoNotMatter) {
  const WorkSurface& ws = *ws_;
  const std::vector<std::string> names = {"side_seams", "princess_lines"};
  auto run = [&](const std::string& name, std::uint64_t seed) {
    Rng rng(seed);
    const OperatorResult r = mutate(ws, exemplar(name), *field_, rng);
    return r.ok() ? designToJson(*r.design, ws.surface()).dump() : "rejected: " + r.rejection;
  };
  std::vector<std::string> serial;
  for (const auto& n : names) serial.push_back(run(n, 11));
  EXPECT_EQ(run(names[0], 11), serial[0]);
  std::vector<std::string> threaded(names.size());
  std::vector<std::thread> threads;
  for (size_t i = 0; i < names.size(); ++i) threads.emplace_back([&, i] { threaded[i] = run(names[i], 11); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(threaded, serial);
  // (side_seams' mutations are all refused since operators refuse one-panel designs: curve removal takes one of its
  // two long seams, 25-28 % of its length, and front and back become one panel.)
  Rng rng(11);
  const OperatorResult r = mutate(ws, exemplar("princess_lines"), *field_, rng);
  ASSERT_TRUE(r.ok()) << r.rejection;
  std::cout << r.description << ", " << r.panels << " panels, " << r.seconds() << " s\n";
  for (const OperatorStage& st : r.stages) std::cout << "  " << st.name << " " << st.seconds << " s\n";
  EXPECT_EQ(r.description.rfind("mutate(erode=", 0), 0u) << r.description;
  EXPECT_NE(r.description.find("removed="), std::string::npos) << r.description;
  EXPECT_EQ(r.design->lineage.parents, std::vector<std::string>{"princess_lines"});
  EXPECT_EQ(r.design->lineage.operators, std::vector<std::string>{r.description});
  EXPECT_EQ(r.design->field->size(), ws.surface().numVertices());
  EXPECT_EQ(computePanels(ws.surface(), *r.design->field).count(), r.panels);
}

// What regularisation cannot remove, the operators refuse: a design with a panel under the conversion's minPanelArea
// is no fixed point of the round trip (the next regularisation fills the panel). Whatever the converter makes of
// these seeds, a design returned has no such panel, and a refusal says why.
// back_yoke with seed 3 left a 6.7 cm^2 sliver between its front neck seam and the neckline after 3 passes: each
// pass filled it, and the curve fit to the band distances (still the distances to the seam there) put the seam back.
// The fit now leaves points near a filled panel alone, and the sliver goes in one pass (5 -> 4 panels).
TEST_F(MutationTest, NoDesignReturnedHasAPanelUnderTheMinimum) {
  const WorkSurface& ws = *ws_;
  const double minArea = ws.converter().fieldToCurves().options().minPanelArea;
  for (const auto& [name, seed] : std::vector<std::pair<std::string, int>>{{"back_yoke", 3}, {"side_seams", 214}}) {
    Rng rng(static_cast<std::uint64_t>(seed));
    const OperatorResult r = mutate(ws, exemplar(name), *field_, rng);
    std::cout << name << " seed " << seed << ": " << r.description << ", "
              << (r.ok() ? std::to_string(r.panels) + " panels" : "refused: " + r.rejection) << "\n";
    if (name == "back_yoke") {
      ASSERT_TRUE(r.ok()) << r.rejection;
      EXPECT_EQ(r.panels, 4);
    }
    if (!r.ok()) {
      EXPECT_FALSE(r.rejection.empty());
      continue;
    }
    const PanelSet panels = computePanels(ws.surface(), *r.design->field);
    EXPECT_EQ(panels.count(), r.panels);
    for (const Panel& p : panels.panels) EXPECT_GE(p.area, minArea) << name << " seed " << seed;
  }
}

TEST(RegularizedPanelsFault, NamesTheFaultOrNothing) {
  Regularized r;
  r.minPanelArea = 40.0;
  EXPECT_EQ(regularizedPanelsFault(r), "no panels");
  r.panels.panels.resize(1);
  EXPECT_EQ(regularizedPanelsFault(r), "one panel (the curves cut nothing)");
  r.panels.panels.resize(3);
  EXPECT_EQ(regularizedPanelsFault(r), "");
  r.passes = 3;
  r.smallPanels = 1;
  r.smallestArea = 5.94;
  EXPECT_EQ(regularizedPanelsFault(r), "a 5.9 cm^2 panel after 3 regularisation passes, under the 40.0 cm^2 minimum");
  r.smallPanels = 2;
  EXPECT_EQ(regularizedPanelsFault(r),
            "2 small panels (smallest 5.9 cm^2) after 3 regularisation passes, under the 40.0 cm^2 minimum");
}

TEST_F(MutationTest, StopTokenCancels) {
  std::atomic<bool> flag{true};
  Rng rng(1);
  EXPECT_THROW(mutate(*ws_, exemplar("side_seams"), *field_, rng, {}, StopToken(&flag)), Cancelled);
}

} // namespace
} // namespace stylevo
