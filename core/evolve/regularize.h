#pragma once
// Regularisation (paper §4.1, last paragraph): a field made by an operator goes through field -> curves -> field, so
// every design the operators return is a consistent pair of curves and a design field scaled patch by patch.
#include "core/design/design.h"
#include "core/design/panels.h"
#include "core/work/work_surface.h"

namespace stylevo {

struct Regularized {
  CurveNetwork curves;
  DesignField field; // empty (size 0) when the curves are empty
  PanelSet panels;   // of field (empty set when the curves are empty)
  double toCurvesSeconds = 0.0, toFieldSeconds = 0.0;
};

// Throws Error when the field does not match the surface or has NaN.
Regularized regularize(const WorkSurface& ws, const DesignField& field);

} // namespace stylevo
