#include "core/evolve/evolution_operators.h"

#include "core/evolve/crossover.h"
#include "core/evolve/mutation.h"
#include "core/evolve/symmetrize.h"

namespace stylevo {

namespace {

// The operators holding `keep` (which owns or outlives *ws and *field).
EvolutionOperators bindOperators(const WorkSurface* ws, const DirectionField* field, std::shared_ptr<const void> keep,
                                 const EvolutionOptions& options) {
  EvolutionOperators ops;
  const CrossoverOptions co = options.crossover;
  const MutationOptions mo = options.mutation;
  ops.crossover = [ws, co, keep](const Design& a, const Design& b, Rng& rng, const StopToken& stop) {
    return crossover(*ws, a, b, rng, co, stop);
  };
  ops.mutate = [ws, field, mo, keep](const Design& d, Rng& rng, const StopToken& stop) {
    return mutate(*ws, d, *field, rng, mo, stop);
  };
  ops.symmetrize = [ws, field, keep](const Design& d, const StopToken& stop) {
    return symmetrize(*ws, d, *field, SymmetrizeOptions{}, stop);
  };
  return ops;
}

} // namespace

EvolutionOperators paperOperators(const WorkSurface& ws, const DirectionField& field, const EvolutionOptions& options) {
  return bindOperators(&ws, &field, nullptr, options);
}

OperatorFactory paperOperatorFactory(std::shared_ptr<const WorkSurface> ws,
                                     std::shared_ptr<const DirectionField> field) {
  return [ws, field](const EvolutionOptions& options) {
    auto keep = std::make_shared<std::pair<std::shared_ptr<const WorkSurface>, std::shared_ptr<const DirectionField>>>(
        ws, field);
    return bindOperators(ws.get(), field.get(), keep, options);
  };
}

} // namespace stylevo
