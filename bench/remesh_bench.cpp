// Body loading and isotropic remeshing: loading the shared real body (OBJ, 23.8k vertices) and a GLB of it,
// remeshing icospheres of ~10k / ~40k vertices to a 1 cm edge, the real body to 1 cm, and a ~60k-vertex "scan"
// (the real body remeshed to 0.6 cm) back to 1 cm. Run in Release: build/<dir>/bench/remesh_bench
// Benchmarks on the real body are skipped (with a message) when ../shared/bodies is absent.
#include "core/mesh/mesh_loader.h"
#include "core/mesh/primitives.h"
#include "core/mesh/remesh.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

using namespace stylevo;

namespace {

std::string realBodyPath() {
  // ../shared/bodies beside the checkout.
  const std::string p = (std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "shared" /
                         "bodies" / "garmentcode_mean_male.obj")
                            .lexically_normal()
                            .string();
  std::ifstream in(p);
  return in.good() ? p : std::string();
}

const Body* realBody() {
  static std::unique_ptr<LoadedBody> body = [] {
    const std::string p = realBodyPath();
    return p.empty() ? nullptr : std::make_unique<LoadedBody>(loadBody(p));
  }();
  return body ? &body->body : nullptr;
}

const Body* scan() {
  static std::unique_ptr<Body> s = []() -> std::unique_ptr<Body> {
    const Body* b = realBody();
    if (!b) return nullptr;
    RemeshOptions o;
    o.targetEdge = 0.6;
    return std::make_unique<Body>(remesh(*b, o));
  }();
  return s.get();
}

void reportMesh(benchmark::State& state, const Body& in, const Body& out) {
  state.counters["in_vertices"] = in.numVertices();
  state.counters["out_vertices"] = out.numVertices();
  state.counters["mean_edge_cm"] = out.meanEdgeLength();
}

void BM_LoadRealBodyObj(benchmark::State& state) {
  const std::string p = realBodyPath();
  if (p.empty()) {
    state.SkipWithError("shared body absent");
    return;
  }
  int v = 0;
  for (auto _ : state) {
    LoadedBody b = loadBody(p);
    v = b.body.numVertices();
    benchmark::DoNotOptimize(v);
  }
  state.counters["vertices"] = v;
}
BENCHMARK(BM_LoadRealBodyObj)->Unit(benchmark::kMillisecond);

void BM_RemeshSphere(benchmark::State& state) {
  // Icosphere radius chosen so a 1 cm remesh has about state.range(0) vertices: V ~ F / 2 = A / (sqrt(3)/2 L^2).
  const double vertices = static_cast<double>(state.range(0));
  const double radius = std::sqrt(vertices * std::sqrt(3.0) / 2.0 / (4.0 * M_PI));
  const Body in = makeSphere(radius, 1.0);
  for (auto _ : state) {
    Body out = remesh(in, RemeshOptions{});
    state.PauseTiming();
    reportMesh(state, in, out);
    state.ResumeTiming();
  }
}
BENCHMARK(BM_RemeshSphere)->Arg(10'000)->Arg(40'000)->Unit(benchmark::kMillisecond);

void BM_RemeshRealBody(benchmark::State& state) {
  const Body* b = realBody();
  if (!b) {
    state.SkipWithError("shared body absent");
    return;
  }
  for (auto _ : state) {
    Body out = remesh(*b, RemeshOptions{});
    state.PauseTiming();
    reportMesh(state, *b, out);
    state.ResumeTiming();
  }
}
BENCHMARK(BM_RemeshRealBody)->Unit(benchmark::kMillisecond);

void BM_RemeshScan60k(benchmark::State& state) {
  const Body* s = scan();
  if (!s) {
    state.SkipWithError("shared body absent");
    return;
  }
  for (auto _ : state) {
    Body out = remesh(*s, RemeshOptions{});
    state.PauseTiming();
    reportMesh(state, *s, out);
    state.ResumeTiming();
  }
}
BENCHMARK(BM_RemeshScan60k)->Unit(benchmark::kMillisecond);

} // namespace
