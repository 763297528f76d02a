#pragma once
// A size run (issue 13, beyond the paper): a design made on one generated body shown on the same template at other
// sizes. Generated bodies share their connectivity (the template's), and so do their garment domains, so the
// design's curves and the anchor streamlines move over by their barycentric coordinates (same faces, same weights);
// on the sized body the design's field is computed again from its curves, its panels cut, the streamlines' field
// solved and F re-scored there.
#include "core/anatomy/size_chart.h"
#include "core/design/design.h"
#include "core/design/fitness.h"
#include "core/design/panels.h"
#include "core/streamlines/anchor_stroke.h"
#include "core/work/work_surface.h"

#include <memory>
#include <string>

namespace stylevo {

struct SizedDesign {
  std::string size;
  std::shared_ptr<const WorkSurface> surface; // the body at that size
  Design design;                              // curves carried over, field recomputed there, fitness = F there
  FitnessReport fitness;
  PanelSet panels;      // of the recomputed field
  double seconds = 0.0; // carrying, field, panels and scoring (not the body build)
};

// The design and strokes (on base.surface()) on `sized`. Throws Error when the two surfaces do not share their
// connectivity (a loaded body, another garment), naming both.
SizedDesign carryToSize(const WorkSurface& base, std::shared_ptr<const WorkSurface> sized, const Design& design,
                        const StrokeSet& strokes, const std::string& size);

// The body of a size of the chart for the base's garment: a generated body (throws Error for a base that is not).
BodySource sizedSource(const WorkSurface& base, const SizeChart::Size& size);

} // namespace stylevo
