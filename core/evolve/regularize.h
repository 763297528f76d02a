#pragma once
// Regularisation (paper §4.1, last paragraph): a field made by an operator goes through field -> curves -> field, so
// every design the operators return is a consistent pair of curves and a design field scaled patch by patch.
// Two things the round trip cannot keep are taken out here, so that an operator's design is close to a fixed point
// of the next regularisations (measured on 25 mutated exemplars, 100 round trips each: before, 9 kept their panel
// count and curves drifted up to 22 cm):
// - curves with a free end (removeOpenCurves; the paper's designs are closed networks, and a curve ending inside a
//   panel separates nothing): crossover leaves them where one parent's band fades into the other's field, patch
//   erosion where it eats into a band;
// - panels smaller than the conversion's minPanelArea: field -> curves fills them into the band, but the curves it
//   gives can enclose a smaller one again, so the conversion is repeated (at most maxPasses in all) until none is
//   left. A panel still under minPanelArea after maxPasses is reported (smallPanels), and the operators refuse the
//   design (regularizedPanelsFault): the next regularisation would fill that panel, so the design is no fixed point.
//   Measured on 25 mutated exemplars, 100 round trips each: 7 of the 8 that lost a panel carried a 5-8 cm^2 one in
//   the design the operator returned.
#include "core/design/design.h"
#include "core/design/panels.h"
#include "core/work/work_surface.h"

#include <string>

namespace stylevo {

struct RegularizeOptions {
  bool closeNetwork = true; // remove the curves with a free end (false: leave them, e.g. to reject the design)
  int maxPasses = 3;        // field -> curves -> field conversions at most, while a panel under minPanelArea is left
};

struct Regularized {
  CurveNetwork curves;
  DesignField field; // empty (size 0) when the curves are empty
  PanelSet panels;   // of field (empty set when the curves are empty)
  int passes = 0;
  int smallPanels = 0;       // panels under the conversion's minPanelArea left after the last pass
  double smallestArea = 0.0; // area of the smallest panel, cm^2 (0 when there are none)
  double minPanelArea = 0.0; // the conversion's, cm^2
  int removedOpenCurves = 0;
  double toCurvesSeconds = 0.0, toFieldSeconds = 0.0;
};

// Throws Error when the field does not match the surface or has NaN.
Regularized regularize(const WorkSurface& ws, const DesignField& field, const RegularizeOptions& options = {});

// Why an operator refuses a regularised design for its panels, or "" when it does not: no panels, one panel (the
// curves cut nothing), or a panel under the conversion's minPanelArea that the passes left ("a 5.9 cm^2 panel after
// 3 regularisation passes, under the 40.0 cm^2 minimum").
std::string regularizedPanelsFault(const Regularized& r);

} // namespace stylevo
