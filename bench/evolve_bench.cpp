// Evolution operators benchmark (paper §4; issue 10) on the default body's garment domain with exemplar parents.
// Numbers are reported, never asserted. Sections:
//   1. Baseline: one curves -> field and one field -> curves conversion (the regularisation's two halves).
//   2. Crossover (§4.1): selection, buffers, bounded biharmonic (coarse and fine, with active-set iterations),
//      blend, regularisation, the whole operator, and the coarse-vs-fine difference of the blend.
// (Mutation, symmetrisation and the engine add their sections below.)
#include "core/design/design_io.h"
#include "core/design/panels.h"
#include "core/evolve/close_network.h"
#include "core/evolve/crossover.h"
#include "core/evolve/regularize.h"

#include <benchmark/benchmark.h>

#include <map>

namespace {

using namespace stylevo;

struct Fixture {
  std::shared_ptr<const WorkSurface> ws = WorkSurface::build(BodySource::defaultBody());
  std::shared_ptr<const CrossoverSupport> support = std::make_shared<const CrossoverSupport>(*ws);
  Design a = load("princess_lines"), b = load("spiral_legs");
  std::vector<CrossoverPlan> plans; // seeds 0..7
  std::vector<std::vector<bool>> buffers;

  Fixture() {
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      Rng rng(seed);
      plans.push_back(drawCrossoverPlan(*ws, rng));
      buffers.push_back(crossoverBuffers(*ws, plans.back()));
    }
  }
  // Parents with their fields, as the engine holds them (the files store curves only).
  Design load(const std::string& name) const {
    Design d = readDesign(std::string(STYLEVO_ASSET_DIR) + "/designs/" + name + ".json", ws->surface());
    d.field = ws->fieldOf(d);
    return d;
  }
  CrossoverOptions options(bool coarse) const {
    CrossoverOptions o;
    if (coarse) o.support = support;
    return o;
  }
  DesignField blend(const Eigen::VectorXd& w) const {
    return (1.0 - w.array()) * a.field->array() + w.array() * b.field->array();
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// --- 1. Baseline: the conversions -------------------------------------------------------------------------------

void BM_Baseline_CurvesToField(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.ws->converter().toField(f.a.curves));
}

void BM_Baseline_FieldToCurves(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.ws->converter().toCurves(*f.a.field));
}

// --- 2. Crossover -----------------------------------------------------------------------------------------------

void BM_Crossover_Selection(benchmark::State& state) {
  Fixture& f = fixture();
  std::uint64_t seed = 0;
  for (auto _ : state) {
    Rng rng(seed++);
    benchmark::DoNotOptimize(drawCrossoverPlan(*f.ws, rng));
  }
}

void BM_Crossover_Buffers(benchmark::State& state) {
  Fixture& f = fixture();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(crossoverBuffers(*f.ws, f.plans[i++ % f.plans.size()]));
}

// range(0): 1 = coarse domain (CrossoverSupport), 0 = full domain. Counters: mean unknowns and active-set iterations
// over the plans run.
void BM_Crossover_Biharmonic(benchmark::State& state) {
  Fixture& f = fixture();
  const CrossoverOptions o = f.options(state.range(0) == 1);
  state.SetLabel(state.range(0) == 1 ? "coarse" : "fine");
  size_t i = 0;
  double iterations = 0.0, unknowns = 0.0;
  for (auto _ : state) {
    const size_t k = i++ % f.plans.size();
    const CrossoverWeights w = crossoverWeights(*f.ws, f.plans[k], f.buffers[k], o);
    iterations += w.iterations;
    unknowns += w.unknowns;
  }
  state.counters["iterations"] = iterations / static_cast<double>(i);
  state.counters["unknowns"] = unknowns / static_cast<double>(i);
}

void BM_Crossover_Blend(benchmark::State& state) {
  Fixture& f = fixture();
  const CrossoverWeights w = crossoverWeights(*f.ws, f.plans[0], f.buffers[0], f.options(true));
  for (auto _ : state) benchmark::DoNotOptimize(f.blend(w.w));
}

// regularize() and, when the child has curves with a free end, their removal and the rebuilt field (as the operator
// does). Counters: the two conversions (ms), the share of children with open curves, the curve length removed (cm).
void BM_Crossover_Regularise(benchmark::State& state) {
  Fixture& f = fixture();
  std::vector<DesignField> fields;
  for (size_t k = 0; k < f.plans.size(); ++k)
    fields.push_back(f.blend(crossoverWeights(*f.ws, f.plans[k], f.buffers[k], f.options(true)).w));
  size_t i = 0;
  double toCurves = 0.0, toField = 0.0, open = 0.0, removed = 0.0;
  for (auto _ : state) {
    Regularized r = regularize(*f.ws, fields[i++ % fields.size()]);
    toCurves += r.toCurvesSeconds;
    toField += r.toFieldSeconds;
    if (r.curves.numTerminals() > 0) {
      const ClosedNetwork c = removeOpenCurves(f.ws->surface(), r.curves);
      benchmark::DoNotOptimize(f.ws->converter().toField(c.curves));
      open += 1.0;
      removed += c.removedLength;
    }
  }
  state.counters["toCurves_ms"] = 1000.0 * toCurves / static_cast<double>(i);
  state.counters["toField_ms"] = 1000.0 * toField / static_cast<double>(i);
  state.counters["open_share"] = open / static_cast<double>(i);
  state.counters["removed_cm"] = removed / static_cast<double>(i);
}

// The whole operator with random plans (seeds 0, 1, ...); counters: the mean of each stage (ms) and the share of
// regularisation.
void BM_Crossover_Total(benchmark::State& state) {
  Fixture& f = fixture();
  const CrossoverOptions o = f.options(state.range(0) == 1);
  state.SetLabel(state.range(0) == 1 ? "coarse" : "fine");
  std::uint64_t seed = 0;
  std::map<std::string, double> stages;
  double total = 0.0, rejected = 0.0;
  for (auto _ : state) {
    Rng rng(seed++);
    const OperatorResult r = crossover(*f.ws, f.a, f.b, rng, o);
    for (const OperatorStage& s : r.stages) stages[s.name] += s.seconds;
    total += r.seconds();
    rejected += r.ok() ? 0.0 : 1.0;
  }
  const double n = static_cast<double>(seed);
  for (const auto& [name, s] : stages) state.counters[name + "_ms"] = 1000.0 * s / n;
  state.counters["regularise_share"] = stages["regularise"] / total;
  state.counters["rejected"] = rejected / n;
}

// One iteration over the 8 plans: the coarse blend against the full-domain solve. Counters: max |w_c - w_f| and its
// mean over the undefined vertices, max |d_c - d_f| of the blended fields (the field runs from -10 to 5), vertices
// whose field sign differs, and the Hausdorff distance (cm) between the two regularised children's curves.
void BM_Crossover_CoarseVsFine(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    double maxW = 0.0, meanW = 0.0, maxD = 0.0, flips = 0.0, hausdorff = 0.0;
    for (size_t k = 0; k < f.plans.size(); ++k) {
      const Eigen::VectorXd wf = crossoverWeights(*f.ws, f.plans[k], f.buffers[k], f.options(false)).w;
      const Eigen::VectorXd wc = crossoverWeights(*f.ws, f.plans[k], f.buffers[k], f.options(true)).w;
      int undefined = 0;
      for (bool u : f.buffers[k]) undefined += u;
      maxW = std::max(maxW, (wf - wc).cwiseAbs().maxCoeff());
      meanW += (wf - wc).cwiseAbs().sum() / std::max(1, undefined) / static_cast<double>(f.plans.size());
      const DesignField df = f.blend(wf), dc = f.blend(wc);
      maxD = std::max(maxD, (df - dc).cwiseAbs().maxCoeff());
      for (int v = 0; v < df.size(); ++v) flips += (df[v] > 0.0) != (dc[v] > 0.0);
      const CurveNetwork cf = f.ws->converter().toCurves(df), cc = f.ws->converter().toCurves(dc);
      hausdorff = std::max(hausdorff, hausdorffDistance(f.ws->surface(), cf, cc));
    }
    state.counters["max_dw"] = maxW;
    state.counters["mean_dw"] = meanW;
    state.counters["max_dfield"] = maxD;
    state.counters["sign_flips"] = flips / static_cast<double>(f.plans.size());
    state.counters["curves_hausdorff_cm"] = hausdorff;
  }
}

} // namespace

BENCHMARK(BM_Baseline_CurvesToField)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Baseline_FieldToCurves)->Unit(benchmark::kMillisecond);

BENCHMARK(BM_Crossover_Selection)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Crossover_Buffers)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Crossover_Biharmonic)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Crossover_Blend)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Crossover_Regularise)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Crossover_Total)->Arg(1)->Arg(0)->Iterations(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Crossover_CoarseVsFine)->Iterations(1)->Unit(benchmark::kSecond);
