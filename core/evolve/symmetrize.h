#pragma once
// Symmetrisation (paper §4.3): F_left and F_right by Eq. (2) on the two halves of the curves (split at the sagittal
// plane); the better half's design field is copied onto the other half through the left<->right map of the domain's
// anatomy (vertex-exact on generated bodies, interpolated at the mirrored surface point on loaded bodies), then
// regularised. A result with fewer than two panels or a panel under minPanelArea is rejected (regularizedPanelsFault).
#include "core/design/design.h"
#include "core/evolve/operator_result.h"
#include "core/evolve/stop_token.h"
#include "core/streamlines/direction_field.h"
#include "core/work/work_surface.h"

namespace stylevo {

enum class SymmetrySide { Better, Left, Right };

struct SymmetrizeOptions {
  SymmetrySide keep = SymmetrySide::Better; // the half copied onto the other (Better: higher F by Eq. 2)
};

// The mirror step alone (before regularisation): d on the kept half (and on the plane) unchanged, every vertex of the
// other half set to d at its mirror (the mirror vertex when the map is vertex-exact, else interpolated at the mirrored
// surface point). Throws Error when the field or the map does not match the surface.
DesignField mirrorHalf(const WorkSurface& ws, const DesignField& d, bool keepLeft);

// field: the streamline direction field (to score the halves). Checks stop between stages (throws Cancelled).
OperatorResult symmetrize(const WorkSurface& ws, const Design& design, const DirectionField& field,
                          const SymmetrizeOptions& options = {}, const StopToken& stop = {});

} // namespace stylevo
