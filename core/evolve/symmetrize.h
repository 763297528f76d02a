#pragma once
// Symmetrisation (paper §4.3): F_left and F_right by Eq. (2) on the two halves of the curves (split at the sagittal
// plane); the better half's design field is copied onto the other half through the left<->right map of the domain's
// anatomy (vertex-exact on generated bodies, interpolated at the mirrored surface point on loaded bodies), then
// regularised.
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

// field: the streamline direction field (to score the halves). Checks stop between stages (throws Cancelled).
OperatorResult symmetrize(const WorkSurface& ws, const Design& design, const DirectionField& field,
                          const SymmetrizeOptions& options = {}, const StopToken& stop = {});

} // namespace stylevo
