#pragma once
// Patch erosion (paper §4.2, Eq. 3; ALGORITHMS.md "Patch erosion and curve removal"): the first step of mutation,
// on the design field. Candidate panels are those with vertices on both sides of the sagittal plane; one or two of
// the largest (by area) are eroded by
//   d'(p) = d(p) - alpha d_max^P (1 - 4 D_c(p) / D_s)   for p in P,
// with d_max^P the panel's largest field value, D_c the geodesic distance to the central vertical trunk line and D_s
// the shoulder width. The field drops where D_c < D_s / 4 (near the midline: with alpha = 1 the panel's middle goes
// negative and a wide front panel splits in two, Fig. 9a) and rises beyond. Vertices off the panel are unchanged.
#include "core/design/design_field.h"
#include "core/design/panels.h"
#include "core/evolve/mutation.h"
#include "core/evolve/rng.h"
#include "core/work/work_surface.h"

#include <vector>

namespace stylevo {

// Indices of the panels with vertices strictly on both sides of the plane n.x + d = 0, largest area first (ties:
// lower index first).
std::vector<int> sagittalPanels(const Body& surface, const PanelSet& panels, const Eigen::Vector4d& plane);

// Eq. (3) on one panel, in place: only panel.vertices change. Requires trunkDistance.size() == field.size() and
// shoulderWidth > 0 (throws Error otherwise).
void erodePanel(DesignField& field, const Panel& panel, double alpha, const Eigen::VectorXd& trunkDistance,
                double shoulderWidth);

struct ErosionResult {
  DesignField field;          // the eroded field (before regularisation)
  std::vector<int> panels;    // eroded panel indices (into the PanelSet passed in); empty when there was no candidate
  std::vector<double> alphas; // alpha of each eroded panel
};

// The random part: erode the largest candidate, or with probability options.twoPanelsProbability the two largest
// (when there are two), each with its own alpha uniform in [alphaMin, alphaMax]. Draws: one bernoulli, then one
// alpha per eroded panel.
ErosionResult erodeRandomPanels(const WorkSurface& ws, const DesignField& field, const PanelSet& panels, Rng& rng,
                                const MutationOptions& options = {});

} // namespace stylevo
