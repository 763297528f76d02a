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
#include "core/evolve/bounded_biharmonic.h"
#include "core/evolve/crossover_support.h"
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
  // Level 3: probability of taking a part whole ("no further decomposition"); otherwise a random portion of its
  // regions (mirror pairs kept together when both sides are one part) and the rest of the part left unselected.
  double wholePartProbability = 0.5;
  // When set (built once per surface, shared), the bounded biharmonic problem is solved on its coarse domain and
  // interpolated back; when null, on the full domain with ws.biLaplacian() (exact, several times slower).
  std::shared_ptr<const CrossoverSupport> support;
  BoundedBiharmonicOptions biharmonic; // bounds 0..1
  // The regularised child's curves with a free end (bands ending inside a panel where the blend fades one parent
  // into the other) are removed and the field rebuilt, so every child is a closed network (removeOpenCurves);
  // false: such a child is rejected ("open network").
  bool closeNetwork = true;
};

// A fixed selection instead of a random one (tests, the CLI's --parts): level-3 regions taken from A (w = 0) and from
// B (w = 1); regions in neither get unselectedWeight. Buffers are still drawn from rng unless bufferWidth > 0.
struct CrossoverSelection {
  std::vector<Region> fromA, fromB;
  double bufferWidth = 0.0; // cm; 0 = random in [bufferMin, bufferMax]
};

// Where each level-3 region's confidence comes from, and the buffer width of the part it belongs to.
enum class CrossoverSource : signed char { None = -1, A = 0, B = 1, Unselected = 2 };
struct CrossoverPlan {
  std::vector<CrossoverSource> source; // kRegionCount; None for regions without a vertex on the domain
  std::vector<double> bufferWidth;     // kRegionCount, cm
  int k = 0;                           // level-2 parts taken from A (random plans)
  std::string description;             // e.g. "crossover(k=1, parts=upper_body, rest=arms+legs[left_thigh], ...)"
};

// The random choices of a crossover (paper §4.1): k of the level-2 parts present on the domain from A, the rest from
// B, a level-3 portion or the whole of each, one buffer width per part.
CrossoverPlan drawCrossoverPlan(const WorkSurface& ws, Rng& rng, const CrossoverOptions& options = {});
// A fixed selection (buffers still drawn from rng unless selection.bufferWidth > 0).
CrossoverPlan crossoverPlan(const WorkSurface& ws, const CrossoverSelection& selection, Rng& rng,
                            const CrossoverOptions& options = {});
// #V of ws.surface(): the vertices left undefined, i.e. within their part's buffer width of a boundary between
// regions of different sources (WorkSurface::distanceToSelectionBoundary).
std::vector<bool> crossoverBuffers(const WorkSurface& ws, const CrossoverPlan& plan);
// The prescribed confidence of a defined vertex of region r: 0 (A), 1 (B), unselectedWeight.
double crossoverPrescribed(const CrossoverPlan& plan, Region r, const CrossoverOptions& options);

struct CrossoverWeights {
  Eigen::VectorXd w;  // #V of ws.surface(), in [0, 1]
  int unknowns = 0;   // undefined vertices of the system solved (the coarse one with options.support)
  int iterations = 0; // active-set solves
  bool converged = false;
};
// The bounded biharmonic fill of the undefined vertices (options.support: on the coarse domain, then interpolated to
// the undefined vertices; defined vertices keep their prescribed value exactly).
CrossoverWeights crossoverWeights(const WorkSurface& ws, const CrossoverPlan& plan, const std::vector<bool>& undefined,
                                  const CrossoverOptions& options = {});

// Throws Error for designs of another surface; returns a rejection (no design) for: no undefined vertices, an empty
// result, one panel (curves that cut nothing), a panel under minPanelArea left by regularisation
// (regularizedPanelsFault), too many panels. Checks stop between stages (throws Cancelled).
OperatorResult crossover(const WorkSurface& ws, const Design& a, const Design& b, Rng& rng,
                         const CrossoverOptions& options = {}, const StopToken& stop = {});
OperatorResult crossover(const WorkSurface& ws, const Design& a, const Design& b, const CrossoverSelection& selection,
                         Rng& rng, const CrossoverOptions& options = {}, const StopToken& stop = {});

} // namespace stylevo
