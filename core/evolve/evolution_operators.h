#pragma once
// The three operators one generation applies (paper §4), bound to a work surface, the streamline field and the
// options of that generation. The engine takes them as function objects so that its selection, runner and sessions
// do not depend on how an operator is made; production code (the app, the CLI) always passes paperOperators.
#include "core/evolve/evolution_options.h"
#include "core/evolve/operator_result.h"
#include "core/evolve/rng.h"
#include "core/evolve/stop_token.h"
#include "core/streamlines/direction_field.h"
#include "core/work/work_surface.h"

#include <functional>
#include <memory>

namespace stylevo {

struct EvolutionOperators {
  // Every one must be callable from several threads at once and check the stop token between its stages.
  std::function<OperatorResult(const Design& a, const Design& b, Rng& rng, const StopToken& stop)> crossover;
  std::function<OperatorResult(const Design& design, Rng& rng, const StopToken& stop)> mutate;
  std::function<OperatorResult(const Design& design, const StopToken& stop)> symmetrize;
};

// Makes the operators for one generation's options (called once per generation by the engine).
using OperatorFactory = std::function<EvolutionOperators(const EvolutionOptions& options)>;

// crossover.h, mutation.h and symmetrize.h with options.crossover / options.mutation, on ws against field. ws and
// field must outlive the operators.
EvolutionOperators paperOperators(const WorkSurface& ws, const DirectionField& field, const EvolutionOptions& options);
OperatorFactory paperOperatorFactory(std::shared_ptr<const WorkSurface> ws,
                                     std::shared_ptr<const DirectionField> field);

} // namespace stylevo
