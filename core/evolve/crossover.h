#pragma once
// Crossover (paper §4.1; ALGORITHMS.md "Bounded biharmonic blend"): a confidence w per vertex of the domain, 0 where
// the child takes design A, 1 where it takes B. Random selection in the region hierarchy of Anatomy (level 1 the
// body; level 2 arms, upper body, legs; level 3 the finer regions, "no further decomposition" being one choice):
// k level-2 parts from A, the rest from B, then at level 3 random portions or the whole part; regions left
// unselected get w = 0.5 (the curves of A and B superimpose there). Each selected part keeps a buffer of random
// width along its boundary undefined; a bounded biharmonic problem (min w^T Q w, Q = L M^-1 L, 0 <= w <= 1 enforced
// by an active set) fills the undefined vertices; d_C = (1 - w) d_A + w d_B, regularised; a result with more than
// maxPanels panels is rejected.
#include "core/design/design.h"
#include "core/evolve/operator_result.h"
#include "core/evolve/rng.h"
#include "core/evolve/stop_token.h"
#include "core/work/work_surface.h"

namespace stylevo {

struct CrossoverOptions {
  double bufferMin = 5.0;        // cm: buffer width drawn uniformly in [bufferMin, bufferMax] (Table 1: 5-15 cm)
  double bufferMax = 15.0;       // cm
  int maxPanels = 50;            // §3.1 step 1: results with more panels are discarded
  double unselectedWeight = 0.5; // w on regions neither part selected
  bool splitArms = false; // level 2 with each arm and leg its own part (RegionGroup) instead of the paper's three
};

// A fixed selection instead of a random one (tests, the CLI's --parts): level-3 regions taken from A (w = 0) and from
// B (w = 1); regions in neither get unselectedWeight. Buffers are still drawn from rng unless bufferWidth > 0.
struct CrossoverSelection {
  std::vector<Region> fromA, fromB;
  double bufferWidth = 0.0; // cm; 0 = random in [bufferMin, bufferMax]
};

// Throws Error for designs of another surface; returns a rejection (no design) for: no undefined vertices, an empty
// result, too many panels. Checks stop between stages (throws Cancelled).
OperatorResult crossover(const WorkSurface& ws, const Design& a, const Design& b, Rng& rng,
                         const CrossoverOptions& options = {}, const StopToken& stop = {});
OperatorResult crossover(const WorkSurface& ws, const Design& a, const Design& b, const CrossoverSelection& selection,
                         Rng& rng, const CrossoverOptions& options = {}, const StopToken& stop = {});

} // namespace stylevo
