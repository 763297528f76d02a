// Mutation and symmetrisation (paper §4.2, §4.3) on the default body with exemplar parents, next to one
// field -> curves and one curves -> field of the same designs in the same run (the conversions every operator's
// regularisation is made of). Counters: the share of the operator's time spent in regularisation
// ("regularise" stages) and in its curves -> field trials (curve removal), per stage in ms.
#include "core/design/exemplars.h"
#include "core/evolve/mutation.h"
#include "core/evolve/regularize.h"
#include "core/evolve/symmetrize.h"
#include "core/util/cpu_timer.h"

#include <benchmark/benchmark.h>

#include <map>

namespace {

using namespace stylevo;

struct Fixture {
  std::shared_ptr<const WorkSurface> ws = WorkSurface::build(BodySource::defaultBody());
  DirectionField field = ws->solveField(ws->defaultStrokes());
  std::vector<Design> designs = makeExemplars(*ws->domain());
  Fixture() { ws->trunkDistance(); } // the operator data is built on first use: not part of the timings
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// Designs benchmarked: side_seams, princess_lines, diagonal_wrap (exemplar indices).
constexpr int kDesigns[] = {0, 1, 6};

void addStages(const OperatorResult& r, std::map<std::string, double>& sums) {
  for (const OperatorStage& s : r.stages) sums[s.name] += s.seconds;
  sums["total"] += r.seconds();
}

void report(benchmark::State& state, const std::map<std::string, double>& sums) {
  const double n = static_cast<double>(state.iterations());
  double regularise = 0.0;
  for (const auto& [name, s] : sums) {
    if (name == "total") continue;
    state.counters[name + "_ms"] = 1000.0 * s / n;
    if (name.find("regularise") != std::string::npos) regularise += s;
  }
  if (sums.count("total") && sums.at("total") > 0.0) state.counters["regularise_share"] = regularise / sums.at("total");
}

void BM_CurvesToField(benchmark::State& state) {
  Fixture& f = fixture();
  const Design& d = f.designs[static_cast<size_t>(state.range(0))];
  state.SetLabel(d.name);
  for (auto _ : state) benchmark::DoNotOptimize(f.ws->converter().toField(d.curves));
}

void BM_FieldToCurves(benchmark::State& state) {
  Fixture& f = fixture();
  const Design& d = f.designs[static_cast<size_t>(state.range(0))];
  state.SetLabel(d.name);
  const DesignField field = f.ws->converter().toField(d.curves);
  for (auto _ : state) benchmark::DoNotOptimize(f.ws->converter().toCurves(field));
}

// regularize() as every operator calls it on its field (here an exemplar's own field: one pass, no open curves):
// field -> curves, closing the network, curves -> field and the panels of the result. The issue-11 goal is 40 ms
// on one core; counters: its two halves (ms, wall), the passes made and the thread's CPU time.
void BM_Regularize(benchmark::State& state) {
  Fixture& f = fixture();
  const Design& d = f.designs[static_cast<size_t>(state.range(0))];
  state.SetLabel(d.name);
  const DesignField field = f.ws->converter().toField(d.curves);
  double toCurves = 0.0, toField = 0.0, passes = 0.0, cpu = 0.0;
  for (auto _ : state) {
    const double c0 = threadCpuSeconds();
    const Regularized r = regularize(*f.ws, field);
    cpu += threadCpuSeconds() - c0;
    toCurves += r.toCurvesSeconds;
    toField += r.toFieldSeconds;
    passes += r.passes;
    benchmark::DoNotOptimize(r.panels);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["toCurves_ms"] = 1000.0 * toCurves / n;
  state.counters["toField_ms"] = 1000.0 * toField / n;
  state.counters["passes"] = passes / n;
  state.counters["cpu_ms"] = 1000.0 * cpu / n; // this thread's CPU time: what the goal counts, whatever the load
}

// Full mutation (erosion + regularisation, curve removal + regularisation); seeds 1, 2, ... one per iteration.
void BM_Mutate(benchmark::State& state) {
  Fixture& f = fixture();
  const Design& d = f.designs[static_cast<size_t>(state.range(0))];
  state.SetLabel(d.name);
  std::map<std::string, double> sums;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Rng rng(seed++);
    const OperatorResult r = mutate(*f.ws, d, f.field, rng);
    addStages(r, sums);
    benchmark::DoNotOptimize(r.panels);
  }
  report(state, sums);
}

// Patch erosion alone (with its regularisation).
void BM_MutateErosionOnly(benchmark::State& state) {
  Fixture& f = fixture();
  const Design& d = f.designs[static_cast<size_t>(state.range(0))];
  state.SetLabel(d.name);
  MutationOptions o;
  o.curveRemoval = false;
  std::map<std::string, double> sums;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Rng rng(seed++);
    const OperatorResult r = mutate(*f.ws, d, f.field, rng, o);
    addStages(r, sums);
    benchmark::DoNotOptimize(r.panels);
  }
  report(state, sums);
}

void BM_Symmetrize(benchmark::State& state) {
  Fixture& f = fixture();
  const Design& d = f.designs[static_cast<size_t>(state.range(0))];
  state.SetLabel(d.name);
  std::map<std::string, double> sums;
  for (auto _ : state) {
    const OperatorResult r = symmetrize(*f.ws, d, f.field);
    addStages(r, sums);
    benchmark::DoNotOptimize(r.panels);
  }
  report(state, sums);
}

void designArgs(benchmark::internal::Benchmark* b) {
  for (int i : kDesigns) b->Arg(i);
}

} // namespace

BENCHMARK(BM_CurvesToField)->Apply(designArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FieldToCurves)->Apply(designArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Regularize)->DenseRange(0, 9)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Mutate)->Apply(designArgs)->Iterations(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MutateErosionOnly)->Apply(designArgs)->Iterations(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Symmetrize)->Apply(designArgs)->Iterations(4)->Unit(benchmark::kMillisecond);
