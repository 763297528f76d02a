// Fitness (Eqs. (1), (2), (4)) of a design on the default body's domain against the default streamlines' field.
// The design is the curves of assets/designs/*.json when one matches the body, else a network of traced curves
// of comparable total length (a rotated-field streamline set, ~20 m of curves).
#include "core/anatomy/body_generator.h"
#include "core/design/design_io.h"
#include "core/design/fitness.h"
#include "core/streamlines/default_streamlines.h"
#include "core/streamlines/direction_field.h"
#include "core/streamlines/streamline_tracer.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

using namespace stylevo;

struct Fixture {
  DefaultBody def = makeDefaultBody();
  DirectionField field;
  std::vector<SurfacePolyline> curves;
  std::string source = "traced curves";
  Fixture() {
    const Body& surface = def.domain.surface;
    DirectionFieldSolver solver(surface);
    field = solver.solve(loadDefaultStreamlines(def.domain));
    std::error_code ec;
    const std::string dir = std::string(STYLEVO_ASSET_DIR) + "/designs";
    if (std::filesystem::is_directory(dir, ec))
      for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
        if (e.path().extension() != ".json") continue;
        try {
          curves = readDesign(e.path().string(), surface).curves.polylines();
          source = e.path().filename().string();
          break;
        } catch (const std::exception&) {
        }
      }
    if (curves.empty()) {
      DirectionField rotated = field; // 22.5° off the field: a mediocre design
      for (int f = 0; f < surface.numFaces(); ++f) {
        const Eigen::Vector3d n = surface.faceNormals().row(f).transpose(), d = field.direction(f);
        rotated.directions.row(f) = (std::cos(M_PI / 8) * d + std::sin(M_PI / 8) * n.cross(d)).transpose();
      }
      TraceOptions t;
      t.separation = 8.0;
      curves = traceStreamlines(surface, rotated, t);
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_FitnessOfDesign(benchmark::State& state) {
  Fixture& f = fixture();
  FitnessOptions opt;
  opt.sagittalPlane = f.def.domain.anatomy.sagittalPlane;
  double F = 0, L = 0;
  size_t segments = 0;
  for (const auto& c : f.curves) segments += c.size();
  for (auto _ : state) {
    FitnessReport r = evaluateFitness(f.def.domain.surface, f.field, f.curves, opt);
    F = r.F;
    L = r.totalLength;
    benchmark::DoNotOptimize(r.histogram.data());
  }
  state.counters["F"] = F;
  state.counters["length_cm"] = L;
  state.counters["segments"] = static_cast<double>(segments);
  state.SetLabel(f.source);
}
BENCHMARK(BM_FitnessOfDesign)->Unit(benchmark::kMicrosecond);

} // namespace
