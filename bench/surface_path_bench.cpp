// Shortest surface paths on the default body's garment domain between random points 5-40 cm apart: from face
// interiors, from a point on an edge (traced from the other end and reversed), and between two points on edges (both
// ways traced, the shorter kept): the cost of the edge-point rule against the interior-point paths of the same run.
#include "core/anatomy/body_generator.h"
#include "core/mesh/surface_path.h"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using namespace stylevo;

struct Pairs {
  DefaultBody def = makeDefaultBody();
  std::vector<std::pair<SurfacePoint, SurfacePoint>> interior, edgeStart, bothEdges;
  Pairs() {
    const Body& s = def.domain.surface;
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> face(0, s.numFaces() - 1);
    std::uniform_real_distribution<double> u(0.1, 0.8);
    auto inside = [&] {
      const double a = u(rng), b = u(rng) * (1.0 - a);
      return SurfacePoint(face(rng), Eigen::Vector3d(a, b, 1.0 - a - b));
    };
    auto onEdge = [&] {
      const double t = u(rng);
      return SurfacePoint(face(rng), Eigen::Vector3d(t, 1.0 - t, 0.0));
    };
    while (interior.size() < 64) {
      const SurfacePoint a = inside(), b = inside(), c = onEdge(), d = onEdge();
      const double ab = (s.position(a) - s.position(b)).norm(), cb = (s.position(c) - s.position(b)).norm(),
                   cd = (s.position(c) - s.position(d)).norm();
      if (ab < 5 || ab > 40 || cb < 5 || cb > 40 || cd < 5 || cd > 40) continue;
      interior.emplace_back(a, b);
      edgeStart.emplace_back(c, b);
      bothEdges.emplace_back(c, d);
    }
  }
};

const Pairs& pairs() {
  static const Pairs p;
  return p;
}

void run(benchmark::State& state, const std::vector<std::pair<SurfacePoint, SurfacePoint>>& list) {
  const SurfacePathTracer tracer(pairs().def.domain.surface);
  size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = list[i++ % list.size()];
    benchmark::DoNotOptimize(tracer.shortestPath(a, b));
  }
}

void BM_ShortestPathInterior(benchmark::State& state) {
  run(state, pairs().interior);
}
void BM_ShortestPathFromEdge(benchmark::State& state) {
  run(state, pairs().edgeStart);
}
void BM_ShortestPathEdgeToEdge(benchmark::State& state) {
  run(state, pairs().bothEdges);
}
BENCHMARK(BM_ShortestPathInterior)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ShortestPathFromEdge)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ShortestPathEdgeToEdge)->Unit(benchmark::kMicrosecond);

} // namespace
