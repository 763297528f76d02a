#pragma once
// The designs the population grid shows: one generation's designs prepared on the workspace (field, panels) with
// their fitness against the streamline field: the ten exemplars before an evolution, then each generation the
// evolution engine publishes (a snapshot, core/evolve/generation.h). GL-free.
#include "app/gui/design_view.h"
#include "core/design/fitness.h"
#include "core/evolve/generation.h"

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace stylevo::gui {

struct PopulationEntry {
  std::shared_ptr<const DesignView> view;
  std::optional<FitnessReport> fitness; // absent until the field is solved
  std::string label;                    // the design's name (its id in a generation)
  Origin origin = Origin::Exemplar;     // how it came into its generation
};

struct Population {
  std::shared_ptr<const Workspace> workspace;
  std::string title; // "exemplars (S^0)", "generation 3", ...
  int generation = 0;
  std::shared_ptr<const Generation> source; // the engine's snapshot it shows (null for the exemplar grid)
  std::vector<PopulationEntry> entries;
  int find(const std::string& label) const; // entry index, or -1
};

// The ten exemplars on `ws` (stored designs when they fit, else built from the anatomy), scored against `field`
// when it is given. Exemplars that cannot be made on this body are skipped and named in `errors`.
Population exemplarPopulation(std::shared_ptr<const Workspace> ws, const DirectionField* field,
                              std::vector<std::string>* errors = nullptr);

// One generation of an evolution on ws: every design with its field (the one the engine computed) and panels, its
// fitness report against `field` (the run's streamline field), id and origin. Checks `cancel` between designs
// (returns what it has made when it is set).
Population generationPopulation(std::shared_ptr<const Workspace> ws, std::shared_ptr<const Generation> generation,
                                const DirectionField& field, const std::atomic<bool>* cancel = nullptr);

// Design k of a generation as an entry: its field and panels on ws, scored against `field`.
PopulationEntry generationEntry(std::shared_ptr<const Workspace> ws, const Generation& generation, int k,
                                const DirectionField& field);

// Re-scores every entry against `field` (after the streamlines changed).
void rescore(Population& population, const DirectionField& field);

} // namespace stylevo::gui
