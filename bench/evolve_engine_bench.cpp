// One generation of the evolution engine at n = 10 (50 offspring) on the default body with the paper's operators,
// on 1 and 2 worker threads. Counters: seconds per stage summed over the offspring (crossover, mutation,
// symmetrisation, regularisation, fitness) and per generation (selection, statistics), rejected crossovers.
// Baseline in the same run: one regularisation (field -> curves -> field) of an exemplar's field.
#include "core/design/design_io.h"
#include "core/evolve/evolution_engine.h"
#include "core/evolve/regularize.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

using namespace stylevo;

struct Fixture {
  std::shared_ptr<const WorkSurface> ws = WorkSurface::build(BodySource::defaultBody());
  std::shared_ptr<const DirectionField> field =
      std::make_shared<const DirectionField>(ws->solveField(ws->defaultStrokes()));
  std::shared_ptr<const Generation> exemplars;
  Fixture() {
    std::vector<Design> designs;
    for (const auto& e : std::filesystem::directory_iterator(std::string(STYLEVO_ASSET_DIR) + "/designs")) {
      Design d = readDesign(e.path().string(), ws->surface());
      d.name = e.path().stem().string();
      designs.push_back(std::move(d));
    }
    std::sort(designs.begin(), designs.end(), [](const Design& a, const Design& b) { return a.name < b.name; });
    exemplars = std::make_shared<const Generation>(exemplarGeneration(*ws, *field, std::move(designs)));
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_Generation(benchmark::State& state) {
  Fixture& f = fixture();
  const int threads = static_cast<int>(state.range(0));
  StepInput in;
  in.ws = f.ws.get();
  in.field = f.field.get();
  in.seed = 1;
  in.generation = 1;
  in.parents = f.exemplars.get();
  in.exemplars = f.exemplars.get();
  in.options.threads = threads;
  WorkerPool pool(threads);
  const EvolutionOperators ops = paperOperators(*f.ws, *f.field, in.options);
  GenerationTiming sum;
  int rejected = 0, runs = 0;
  for (auto _ : state) {
    const Generation g = makeGeneration(in, ops, pool);
    sum.crossover += g.timing.crossover;
    sum.mutation += g.timing.mutation;
    sum.symmetrization += g.timing.symmetrization;
    sum.regularization += g.timing.regularization;
    sum.fitness += g.timing.fitness;
    sum.selection += g.timing.selection;
    sum.statistics += g.timing.statistics;
    rejected += g.crossoverRejections();
    ++runs;
    in.seed += 1;
  }
  state.counters["crossover_s"] = sum.crossover / runs;
  state.counters["mutation_s"] = sum.mutation / runs;
  state.counters["symmetrization_s"] = sum.symmetrization / runs;
  state.counters["regularization_s"] = sum.regularization / runs;
  state.counters["fitness_s"] = sum.fitness / runs;
  state.counters["selection_s"] = sum.selection / runs;
  state.counters["statistics_s"] = sum.statistics / runs;
  state.counters["rejected"] = static_cast<double>(rejected) / runs;
}
BENCHMARK(BM_Generation)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();

void BM_RegularizeBaseline(benchmark::State& state) {
  Fixture& f = fixture();
  const DesignField field = *f.exemplars->designs[0].field;
  for (auto _ : state) benchmark::DoNotOptimize(regularize(*f.ws, field));
}
BENCHMARK(BM_RegularizeBaseline)->Unit(benchmark::kMillisecond)->Iterations(5);

} // namespace
