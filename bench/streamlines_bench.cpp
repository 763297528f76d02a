// Direction field and streamline benchmarks on the default body's full-suit domain with the default streamlines:
// factorisation, a cold solve (both formulations and the multigrid), one stroke edit (warm start: back-substitutions
// or multigrid), tracing.
#include "core/anatomy/body_generator.h"
#include "core/streamlines/default_streamlines.h"
#include "core/streamlines/direction_field.h"
#include "core/streamlines/streamline_tracer.h"

#include <benchmark/benchmark.h>

namespace {

using namespace stylevo;

struct Fixture {
  DefaultBody def = makeDefaultBody();
  StrokeSet strokes = defaultStreamlines(def.domain);
  DirectionFieldSolver solver{def.domain.surface};
  const Body& surface() const { return def.domain.surface; }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_FieldFactorisation(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    DirectionFieldSolver solver(f.surface());
    benchmark::DoNotOptimize(&solver);
  }
  state.counters["faces"] = f.surface().numFaces();
}
BENCHMARK(BM_FieldFactorisation)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_FieldSolveGuidanceCold(benchmark::State& state) {
  Fixture& f = fixture();
  int solves = 0;
  for (auto _ : state) {
    DirectionField field = f.solver.solve(f.strokes, FieldFormulation::Guidance);
    solves = field.iterations;
    benchmark::DoNotOptimize(field.directions.data());
  }
  state.counters["back_substitutions"] = solves;
}
BENCHMARK(BM_FieldSolveGuidanceCold)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_FieldSolveConstrained(benchmark::State& state) {
  Fixture& f = fixture();
  double err = 0;
  for (auto _ : state) {
    DirectionField field = f.solver.solve(f.strokes, FieldFormulation::Constrained);
    err = field.maxStrokeErrorDegrees;
    benchmark::DoNotOptimize(field.directions.data());
  }
  state.counters["max_error_deg"] = err;
}
BENCHMARK(BM_FieldSolveConstrained)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_FieldSolveMultigridCold(benchmark::State& state) {
  Fixture& f = fixture();
  int iterations = 0;
  for (auto _ : state) {
    DirectionField field = f.solver.solveEdit(f.strokes, DirectionField{});
    iterations = field.iterations;
    benchmark::DoNotOptimize(field.directions.data());
  }
  state.counters["cg_iterations"] = iterations;
}
BENCHMARK(BM_FieldSolveMultigridCold)->Unit(benchmark::kMillisecond)->Iterations(3);

// One stroke edit: stroke `range(0)` removed from the previous field, then put back (the app's undo/redo).
// BM_FieldStrokeEdit: the guidance CG warm-started from the previous sources (solveFrom; back-substitutions of A's
// factor). BM_FieldStrokeEditMultigrid: the multigrid edit solve (solveEdit). Counters: the angle to the full
// (cold) solve and to a tightly converged one (0.001° on the stroke faces), mean and max over faces, in degrees.
void strokeEdit(benchmark::State& state, bool multigrid) {
  Fixture& f = fixture();
  StrokeSet less = f.strokes;
  less.strokes.erase(less.strokes.begin() + state.range(0));
  const DirectionField before = f.solver.solve(less);
  DirectionField field;
  for (auto _ : state) {
    field = multigrid ? f.solver.solveEdit(f.strokes, before) : f.solver.solveFrom(f.strokes, before);
    benchmark::DoNotOptimize(field.directions.data());
  }
  state.counters[multigrid ? "cg_iterations" : "back_substitutions"] = field.iterations;
  static const DirectionField full = f.solver.solve(f.strokes);
  static const DirectionField exact = [&] {
    FieldOptions o;
    o.guidanceToleranceDegrees = 0.001;
    o.maxGuidanceIterations = 400;
    return DirectionFieldSolver(f.surface(), o).solve(f.strokes);
  }();
  const Eigen::VectorXd toFull = fieldAngleDifferenceDegrees(field, full);
  const Eigen::VectorXd toExact = fieldAngleDifferenceDegrees(field, exact);
  state.counters["vs_full_mean_deg"] = toFull.mean();
  state.counters["vs_full_max_deg"] = toFull.maxCoeff();
  state.counters["vs_exact_mean_deg"] = toExact.mean();
  state.counters["vs_exact_max_deg"] = toExact.maxCoeff();
}
void BM_FieldStrokeEdit(benchmark::State& state) {
  strokeEdit(state, false);
}
void BM_FieldStrokeEditMultigrid(benchmark::State& state) {
  strokeEdit(state, true);
}
BENCHMARK(BM_FieldStrokeEdit)->Arg(5)->Arg(20)->Arg(36)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_FieldStrokeEditMultigrid)->Arg(5)->Arg(20)->Arg(36)->Unit(benchmark::kMillisecond)->Iterations(10);

// The app's stroke preview while a stroke is drawn: the field of the committed strokes plus the first half of stroke
// `range(0)` solved from the field without it (solveEdit), then its streamlines traced at `range(1)` / 10 times the
// default separation (the whole of the "stroke-preview" lane's work but the stroke's projection on the surface).
void BM_StrokePreview(benchmark::State& state) {
  Fixture& f = fixture();
  StrokeSet less = f.strokes;
  less.strokes.erase(less.strokes.begin() + state.range(0));
  const DirectionField before = f.solver.solve(less);
  StrokeSet drawing = less;
  AnchorStroke partial = f.strokes.strokes[state.range(0)];
  partial.segments.resize(partial.segments.size() / 2);
  drawing.strokes.push_back(partial);
  TraceOptions trace;
  trace.separation *= state.range(1) / 10.0;
  size_t lines = 0;
  for (auto _ : state) {
    const DirectionField field = f.solver.solveEdit(drawing, before);
    const auto traced = traceStreamlines(f.surface(), field, trace);
    lines = traced.size();
    benchmark::DoNotOptimize(traced.data());
  }
  state.counters["lines"] = static_cast<double>(lines);
}
BENCHMARK(BM_StrokePreview)
    ->Args({20, 10})
    ->Args({20, 15})
    ->Args({20, 20})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);

void BM_OneBackSubstitution(benchmark::State& state) {
  Fixture& f = fixture();
  FieldOptions o;
  o.maxGuidanceIterations = 0;
  DirectionFieldSolver plain(f.surface(), o);
  for (auto _ : state) {
    DirectionField field = plain.solve(f.strokes);
    benchmark::DoNotOptimize(field.directions.data());
  }
}
BENCHMARK(BM_OneBackSubstitution)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_TraceStreamlines(benchmark::State& state) {
  Fixture& f = fixture();
  const DirectionField field = f.solver.solve(f.strokes);
  size_t lines = 0;
  for (auto _ : state) {
    auto traced = traceStreamlines(f.surface(), field);
    lines = traced.size();
    benchmark::DoNotOptimize(traced.data());
  }
  state.counters["lines"] = static_cast<double>(lines);
}
BENCHMARK(BM_TraceStreamlines)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_DefaultStreamlinesFromLandmarks(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    StrokeSet s = defaultStreamlines(f.def.domain);
    benchmark::DoNotOptimize(s.strokes.data());
  }
}
BENCHMARK(BM_DefaultStreamlinesFromLandmarks)->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace
