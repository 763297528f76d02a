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
