// Conversion benchmark (paper Fig. 7): for each exemplar on the default body's full-suit domain, the time of
// one curves -> field and one field -> curves conversion, and (as counters) the drift of the curves from the
// original after 1, 10 and 100 round trips (mean and max distance, cm) and the panel counts.
#include "core/anatomy/body_generator.h"
#include "core/design/exemplars.h"
#include "core/design/round_trip.h"

#include <benchmark/benchmark.h>

namespace {

using namespace stylevo;

struct Fixture {
  DefaultBody body = makeDefaultBody();
  DesignConverter converter{body.domain.surface};
  std::vector<Design> designs = makeExemplars(body.domain);
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_CurvesToField(benchmark::State& state) {
  Fixture& f = fixture();
  const Design& d = f.designs[state.range(0)];
  state.SetLabel(d.name);
  for (auto _ : state) benchmark::DoNotOptimize(f.converter.toField(d.curves));
}

void BM_FieldToCurves(benchmark::State& state) {
  Fixture& f = fixture();
  const Design& d = f.designs[state.range(0)];
  state.SetLabel(d.name);
  const DesignField field = f.converter.toField(d.curves);
  for (auto _ : state) benchmark::DoNotOptimize(f.converter.toCurves(field));
}

// One iteration = 100 round trips; drift after 1, 10 and 100 as counters (cm), panels before and after.
void BM_RoundTripDrift(benchmark::State& state) {
  Fixture& f = fixture();
  const Design& d = f.designs[state.range(0)];
  state.SetLabel(d.name);
  for (auto _ : state) {
    const RoundTripResult r = runRoundTrips(f.converter, d.curves, 100);
    auto at = [&](int round) { return r.steps[std::min<size_t>(r.steps.size(), round) - 1]; };
    state.counters["mean1"] = at(1).drift.mean;
    state.counters["max1"] = at(1).drift.max;
    state.counters["mean10"] = at(10).drift.mean;
    state.counters["max10"] = at(10).drift.max;
    state.counters["mean100"] = at(100).drift.mean;
    state.counters["max100"] = at(100).drift.max;
    state.counters["panels0"] = r.panelsBefore;
    state.counters["panels1"] = at(1).panels;
    state.counters["panels10"] = at(10).panels;
    state.counters["panels100"] = at(100).panels;
  }
}

} // namespace

BENCHMARK(BM_CurvesToField)->DenseRange(0, 9)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FieldToCurves)->DenseRange(0, 9)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RoundTripDrift)->DenseRange(0, 9)->Iterations(1)->Unit(benchmark::kSecond);
