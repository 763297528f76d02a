#pragma once
// The designs the population grid shows: one generation's designs prepared on the workspace (field, panels) with
// their fitness against the current streamline field. Today the source is the ten shipped exemplars (S^0 of the
// paper's evolution); the evolution engine's generations feed the same list. GL-free.
#include "app/gui/design_view.h"
#include "core/design/fitness.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace stylevo::gui {

struct PopulationEntry {
  std::shared_ptr<const DesignView> view;
  std::optional<FitnessReport> fitness; // absent until the field is solved
  std::string label;                    // the design's name
};

struct Population {
  std::shared_ptr<const Workspace> workspace;
  std::string title; // "exemplars (S^0)", "generation 3", ...
  int generation = 0;
  std::vector<PopulationEntry> entries;
};

// The ten exemplars on `ws` (stored designs when they fit, else built from the anatomy), scored against `field`
// when it is given. Exemplars that cannot be made on this body are skipped and named in `errors`.
Population exemplarPopulation(std::shared_ptr<const Workspace> ws, const DirectionField* field,
                              std::vector<std::string>* errors = nullptr);

// Re-scores every entry against `field` (after the streamlines changed).
void rescore(Population& population, const DirectionField& field);

} // namespace stylevo::gui
