#pragma once
// Curve removal (paper §4.2, Eq. 4; ALGORITHMS.md "Patch erosion and curve removal"): the second step of mutation,
// on the curves. Every curve (junction-to-junction piece of the CurveNetwork) is scored by E(C) (Eq. 4,
// FitnessReport::curveScores); the curves are tried worst (highest E) first. A trial removes the curve, joins the two
// curves left at each junction that drops to two curve ends into one, re-routed as a shortest surface path across
// the old junction (the part within straightenRadius of it: "stretched on the surface to avoid sharp corners"), and
// rebuilds the design field and panels of the result. The merged panels are found exactly on that field: every old
// panel maps to the new panel holding most of its vertices, and a new panel that receives two or more old ones
// (P_L and P_R) is a merge. The trial is refused when C(P_new) / C(P_old) > compactnessRatio for any of them
// (C = L^2 / A). Removal stops once the removed length exceeds removalFraction of the total length (so it passes that
// fraction by at most the last curve).
#include "core/design/curve_network.h"
#include "core/design/panels.h"
#include "core/evolve/mutation.h"
#include "core/evolve/stop_token.h"
#include "core/mesh/surface_path.h"
#include "core/streamlines/direction_field.h"
#include "core/work/work_surface.h"

#include <string>
#include <vector>

namespace stylevo {

// A new panel made of several old ones.
struct PanelMerge {
  int newPanel = -1;
  std::vector<int> oldPanels; // >= 2, ascending
  double newCompactness = 0.0;
  std::vector<double> oldCompactness; // per old panel
  double worstRatio = 0.0;            // max over the old panels of newCompactness / oldCompactness
};

// The merges between two panel sets of the same surface (each old panel goes to the new panel with most of its
// vertices; old panels whose vertices are all off the new panels go nowhere).
std::vector<PanelMerge> panelMerges(const PanelSet& before, const PanelSet& after);

// The network without curve `curve`: a junction left with exactly two curve ends (of two different curves) joins them
// into one curve whose part within straightenRadius (arc length, cm) on each side of the old junction is replaced by
// tracer.path between the two cut points. Other curves are unchanged; the junction graph is rebuilt
// (CurveNetwork::fromPolylines). joined (optional) counts the junctions joined.
CurveNetwork removeCurve(const Body& surface, const SurfacePathTracer& tracer, const CurveNetwork& network, int curve,
                         double straightenRadius, int* joined = nullptr);

struct CurveRemovalTrial {
  double score = 0.0;  // E(C), radians
  double length = 0.0; // cm
  bool removed = false;
  double worstRatio = 0.0; // of the merges of the trial (0 when it merged nothing)
  std::vector<PanelMerge> merges;
};

struct CurveRemovalResult {
  CurveNetwork curves;        // after the removals (the input when nothing was removed)
  DesignField field;          // curves -> field of `curves` (the input's field when nothing was removed)
  PanelSet panels;            // of field
  double totalLength = 0.0;   // of the input curves, cm
  double removedLength = 0.0; // cm, sum over the removed curves
  int removed = 0, refused = 0, joined = 0;
  std::vector<CurveRemovalTrial> trials; // in the order tried
};

// curvesField / panels: the design field of `curves` (curves -> field) and its panels. field: the streamline field.
// Checks stop before every trial.
CurveRemovalResult removeCurves(const WorkSurface& ws, const CurveNetwork& curves, const DesignField& curvesField,
                                const PanelSet& panels, const DirectionField& field,
                                const MutationOptions& options = {}, const StopToken& stop = {});

} // namespace stylevo
