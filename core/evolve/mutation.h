#pragma once
// Mutation (paper §4.2; ALGORITHMS.md "Patch erosion and curve removal"): patch erosion on the design field, then
// curve removal on the curves, each followed by regularisation.
// - Patch erosion, Eq. (3): one or two of the largest panels that cross the sagittal plane;
//   d'(p) = d(p) - alpha d_max^P (1 - 4 D_c(p) / D_s) on that panel, alpha uniform in [alphaMin, alphaMax].
// - Curve removal, Eq. (4): curves (junction-to-junction pieces) scored by E(C), removed worst first; a removal whose
//   merged panel has C(P_new)/C(P_L) or C(P_new)/C(P_R) > compactnessRatio (C = L^2/A) is refused; stops once the
//   removed length exceeds removalFraction of the total. The curves that met a removed one at a junction are
//   straightened across the old junction (joined into one and re-routed by a surface path near it).
// Each step is regularised (regularize.h: curves with a free end and panels too small to keep are taken out); a
// result with fewer than two panels (its curves cut nothing) or with a panel under minPanelArea that regularisation
// could not remove is rejected (regularizedPanelsFault).
#include "core/design/design.h"
#include "core/evolve/operator_result.h"
#include "core/evolve/rng.h"
#include "core/evolve/stop_token.h"
#include "core/streamlines/direction_field.h"
#include "core/work/work_surface.h"

namespace stylevo {

struct MutationOptions {
  double alphaMin = 0.5; // Eq. (3): alpha uniform in [alphaMin, alphaMax] (Table 1)
  double alphaMax = 1.0;
  double twoPanelsProbability = 0.5; // erode the two largest crossing panels instead of the largest one
  double compactnessRatio = 1.5;     // §4.2: refuse a removal whose merged panel is less compact by more than this
  double removalFraction = 0.05;     // §4.2: stop once the removed length exceeds this fraction of the total
  double straightenRadius = 3.0;     // cm: the part of the joined curves within this distance of the old junction is
                                     // re-routed as a surface path
  bool erosion = true;               // run patch erosion
  bool curveRemoval = true;          // run curve removal
};

// field: the streamline direction field (for Eq. 4). Checks stop between stages (throws Cancelled).
OperatorResult mutate(const WorkSurface& ws, const Design& design, const DirectionField& field, Rng& rng,
                      const MutationOptions& options = {}, const StopToken& stop = {});

} // namespace stylevo
