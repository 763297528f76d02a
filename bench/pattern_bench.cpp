// Flat pattern benchmark (issue 15): for each exemplar on the default body's full-suit domain, the time of one
// makePattern (panel extraction, CGAL ARAP flattening and boundary fit of every panel, pieces, layout), with the
// pieces' count and the time per piece as counters; one field -> curves conversion of the same design in the same
// run as the baseline, and makePattern with the seam fit on the free ARAP map alone (seamSpringWeight 0, the
// flattening before the seam-constrained solve). Counters: pieces, s_per_piece, marker length (cm), utilisation,
// worst |area ratio - 1|, area sum / domain area.
#include "core/anatomy/body_generator.h"
#include "core/design/exemplars.h"
#include "core/design/round_trip.h"
#include "core/pattern/pattern.h"

#include <benchmark/benchmark.h>

#include <cmath>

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

void runPattern(benchmark::State& state, const PatternOptions& options) {
  Fixture& f = fixture();
  const Design& d = f.designs[state.range(0)];
  state.SetLabel(d.name);
  const DesignField field = f.converter.toField(d.curves);
  const std::string size = measurementsLabel(f.body.measurements);
  Pattern pattern;
  for (auto _ : state) {
    pattern = makePattern({&f.body.domain, &d, &field, size}, options);
    benchmark::DoNotOptimize(pattern.pieces.data());
  }
  double worst = 0.0;
  for (const auto& p : pattern.pieces) worst = std::max(worst, std::abs(p.distortion.areaRatio - 1.0));
  const double pieces = static_cast<double>(pattern.pieces.size());
  state.counters["pieces"] = pieces;
  state.counters["s_per_piece"] =
      benchmark::Counter(pieces, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["marker_cm"] = pattern.layout.length;
  state.counters["utilisation"] = pattern.layout.utilisation;
  state.counters["worst_area"] = worst;
  double sum = 0.0;
  for (const auto& p : pattern.pieces) sum += p.area2d;
  state.counters["area_sum"] = sum / pattern.domainArea;
}

void BM_Pattern(benchmark::State& state) {
  runPattern(state, {});
}

void BM_PatternFreeMapFit(benchmark::State& state) {
  PatternOptions options;
  options.flatten.seamSpringWeight = 0.0;
  runPattern(state, options);
}

void BM_FieldToCurvesBaseline(benchmark::State& state) {
  Fixture& f = fixture();
  const Design& d = f.designs[state.range(0)];
  state.SetLabel(d.name);
  const DesignField field = f.converter.toField(d.curves);
  for (auto _ : state) benchmark::DoNotOptimize(f.converter.toCurves(field));
}

} // namespace

BENCHMARK(BM_FieldToCurvesBaseline)->DenseRange(0, 9)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Pattern)->DenseRange(0, 9)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_PatternFreeMapFit)->DenseRange(0, 9)->Unit(benchmark::kMillisecond)->Iterations(1);
