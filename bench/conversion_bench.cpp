// Conversion benchmark (paper Fig. 7): for each exemplar on the default body's full-suit domain, the time of
// one curves -> field and one field -> curves conversion, and (as counters) the drift of the curves from the
// original after 1, 10 and 100 round trips (mean and max distance, cm) and the panel counts.
// BM_Regularise: one field -> curves -> field (what every offspring goes through), with the per-stage thread CPU
// times as counters (ms): band cut, decimation, chordal axis, snaps (boundary snaps + junction relocation),
// projection (smoothing, resampling, closest points), paths, cleanup (junction graph, spurs, fragments); then
// heat (the heat-method distance), near (exact distance near the curves + crossed-edge fix), scale. Its second
// argument 0 runs it without the corner fits (FieldToCurvesOptions::cornerFitAngle).
#include "core/anatomy/body_generator.h"
#include "core/design/exemplars.h"
#include "core/design/round_trip.h"
#include "core/util/cpu_timer.h"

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
  FieldToCurvesStats st;
  for (auto _ : state) {
    FieldToCurvesResult r = f.converter.fieldToCurves().convert(field);
    st = r.stats;
    benchmark::DoNotOptimize(r);
  }
  // The sizes the stages work on: band mesh, interior vertices before / after decimation, Delaunay flips.
  state.counters["bandV"] = st.bandVertices;
  state.counters["bandF"] = st.bandFaces;
  state.counters["inner"] = st.decimation.interiorBefore;
  state.counters["left"] = st.decimation.interiorAfter;
  state.counters["flips"] = st.decimation.flips;
  state.counters["bodyV"] = f.body.domain.surface.numVertices();
}

void BM_Regularise(benchmark::State& state) {
  Fixture& f = fixture();
  const Design& d = f.designs[state.range(0)];
  state.SetLabel(d.name);
  const DesignField field = f.converter.toField(d.curves);
  const HeatGeodesicSolver solver(f.body.domain.surface, designFieldHeatOptions());
  // The second argument 0 turns the corner fits off (FieldToCurvesOptions::cornerFitAngle), to measure their cost.
  FieldToCurvesOptions options;
  if (state.range(1) == 0) options.cornerFitAngle = 0.0;
  const FieldToCurves toCurves(f.body.domain.surface, options);
  FieldToCurvesStats::Seconds sum;
  double heat = 0.0, near = 0.0, scale = 0.0, cpu = 0.0;
  for (auto _ : state) {
    const double c0 = threadCpuSeconds();
    const FieldToCurvesResult r = toCurves.convert(field);
    const auto& s = r.stats.seconds;
    sum.band += s.band;
    sum.decimation += s.decimation;
    sum.axis += s.axis;
    sum.snaps += s.snaps;
    sum.projection += s.projection;
    sum.paths += s.paths;
    sum.cleanup += s.cleanup;
    // curvesToField's steps one by one (as curvesToField runs them; the crossed-edge fix counts as near).
    CpuLap lap;
    const SurfacePolyline segments = r.curves.allSegments();
    Eigen::VectorXd g = solver.distance(segments);
    heat += lap.lap();
    correctNearCurves(f.body.domain.surface, segments, CurvesToFieldOptions{}.nearRadius, g);
    near += lap.lap();
    benchmark::DoNotOptimize(scaleDesignField(f.body.domain.surface, g));
    scale += lap.lap();
    cpu += threadCpuSeconds() - c0;
  }
  const double n = static_cast<double>(state.iterations());
  auto ms = [&](double seconds) { return 1e3 * seconds / n; };
  state.counters["band"] = ms(sum.band);
  state.counters["decim"] = ms(sum.decimation);
  state.counters["axis"] = ms(sum.axis);
  state.counters["snaps"] = ms(sum.snaps);
  state.counters["proj"] = ms(sum.projection);
  state.counters["paths"] = ms(sum.paths);
  state.counters["clean"] = ms(sum.cleanup);
  state.counters["heat"] = ms(heat);
  state.counters["near"] = ms(near);
  state.counters["scale"] = ms(scale);
  state.counters["cpu"] = ms(cpu);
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
BENCHMARK(BM_Regularise)->ArgsProduct({benchmark::CreateDenseRange(0, 9, 1), {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RoundTripDrift)->DenseRange(0, 9)->Iterations(1)->Unit(benchmark::kSecond);
