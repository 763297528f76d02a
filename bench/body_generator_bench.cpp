// Body generator: template build, generate() (the slider path), makeDefaultBody, detection on a loaded-like body,
// garment domain cutting.
#include "core/anatomy/anatomy.h"
#include "core/anatomy/body_generator.h"
#include "core/anatomy/garment_domain.h"

#include <benchmark/benchmark.h>

namespace {

using namespace stylevo;

void BM_TemplateBuild(benchmark::State& state) {
  for (auto _ : state) {
    BodyGenerator g;
    benchmark::DoNotOptimize(g.numVertices());
  }
}
BENCHMARK(BM_TemplateBuild)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Generate(benchmark::State& state) {
  const BodyGenerator& g = BodyGenerator::shared();
  BodyMeasurements m = presetMeasurements(state.range(0) ? BodyPreset::Female : BodyPreset::Male);
  for (auto _ : state) {
    m.chest += 0.1; // a slider drag: a new request every time
    GeneratedBody b = g.generate(m);
    benchmark::DoNotOptimize(b.body.numVertices());
  }
  state.counters["vertices"] = g.numVertices();
}
BENCHMARK(BM_Generate)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// A slider drag as the app does it: each request starts from the previous one's fit state. Arg 1: preview only
// (positions, no Body or anatomy), the live path; arg 0: the whole generate().
void BM_Drag(benchmark::State& state) {
  const BodyGenerator& g = BodyGenerator::shared();
  BodyMeasurements m = presetMeasurements(BodyPreset::Female);
  BodyFitState fit = g.preview(m).fit;
  double dir = 0.25;
  for (auto _ : state) {
    m.chest += dir; // 0.25 cm per request, back and forth over 10 cm
    if (m.chest > 100 || m.chest < 90) dir = -dir;
    if (state.range(0)) {
      BodyPreview p = g.preview(m, &fit);
      fit = p.fit;
      benchmark::DoNotOptimize(p.positions.data());
    } else {
      GeneratedBody b = g.generate(m, &fit);
      fit = b.fit;
      benchmark::DoNotOptimize(b.body.numVertices());
    }
  }
}
BENCHMARK(BM_Drag)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_MakeDefaultBody(benchmark::State& state) {
  BodyGenerator::shared();
  for (auto _ : state) {
    DefaultBody b = makeDefaultBody();
    benchmark::DoNotOptimize(b.domain.surface.numVertices());
  }
}
BENCHMARK(BM_MakeDefaultBody)->Unit(benchmark::kMillisecond);

void BM_DetectAnatomy(benchmark::State& state) {
  GeneratedBody b = BodyGenerator::shared().generate(presetMeasurements(BodyPreset::Male));
  for (auto _ : state) {
    Anatomy a = detectAnatomy(b.body);
    benchmark::DoNotOptimize(a.shoulderWidth);
  }
}
BENCHMARK(BM_DetectAnatomy)->Unit(benchmark::kMillisecond);

void BM_GarmentDomain(benchmark::State& state) {
  GeneratedBody b = BodyGenerator::shared().generate(presetMeasurements(BodyPreset::Male));
  for (auto _ : state) {
    GarmentDomain d = makeGarmentDomain(b.body, b.anatomy, GarmentKind::FullSuit);
    benchmark::DoNotOptimize(d.surface.numFaces());
  }
}
BENCHMARK(BM_GarmentDomain)->Unit(benchmark::kMillisecond);

} // namespace
