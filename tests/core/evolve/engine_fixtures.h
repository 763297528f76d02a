#pragma once
// Shared by the engine and session tests: the default body's work surface, its default streamline field, S^0 from
// the shipped exemplars, and two sets of test operators made of real parts (no fake designs):
//   blendOperators: crossover = the parents' design fields blended with a random weight t in [0.25, 0.75], then
//     regularised (field -> curves -> field, regularize.h); mutation = the field scaled by a random factor and
//     regularised; symmetrisation = the design unchanged. Real, varied offspring at ~2 regularisations each.
//   copyOperators: crossover = parent a or b (drawn), mutation/symmetrisation unchanged: for runner tests that need
//     many fast generations. A design with more than maxPanels panels is rejected, like the paper's crossover.
#include "core/design/design_io.h"
#include "core/evolve/evolution_engine.h"
#include "core/evolve/regularize.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

namespace stylevo::test {

inline const std::shared_ptr<const WorkSurface>& engineSurface() {
  static const std::shared_ptr<const WorkSurface> ws = WorkSurface::build(BodySource::defaultBody());
  return ws;
}

inline const std::shared_ptr<const DirectionField>& engineField() {
  static const std::shared_ptr<const DirectionField> f =
      std::make_shared<const DirectionField>(engineSurface()->solveField(engineSurface()->defaultStrokes()));
  return f;
}

inline std::vector<Design> shippedExemplars(int count = 10) {
  static const char* names[] = {"side_seams",     "princess_lines", "chest_yoke",  "back_yoke", "raglan",
                                "set_in_sleeves", "diagonal_wrap",  "spiral_legs", "zip_line",  "contrast_sides"};
  std::vector<Design> out;
  for (int i = 0; i < count; ++i) {
    Design d =
        readDesign(std::string(STYLEVO_ASSET_DIR) + "/designs/" + names[i] + ".json", engineSurface()->surface());
    d.name = names[i];
    out.push_back(std::move(d));
  }
  return out;
}

// S^0 from the first `count` exemplars (built once per count).
inline std::shared_ptr<const Generation> engineExemplars(int count = 10) {
  static std::map<int, std::shared_ptr<const Generation>> cache;
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[count];
  if (!slot)
    slot = std::make_shared<const Generation>(
        exemplarGeneration(*engineSurface(), *engineField(), shippedExemplars(count)));
  return slot;
}

inline OperatorResult regularizedResult(const WorkSurface& ws, const DesignField& field, const std::string& what,
                                        int maxPanels) {
  OperatorResult r;
  r.description = what;
  const auto t0 = std::chrono::steady_clock::now();
  Regularized reg = regularize(ws, field);
  r.stages.push_back({"regularise", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
  if (reg.curves.empty()) {
    r.rejection = "empty result";
    return r;
  }
  r.panels = reg.panels.count();
  if (r.panels > maxPanels) {
    r.rejection = std::to_string(r.panels) + " panels > " + std::to_string(maxPanels);
    return r;
  }
  Design d;
  d.curves = std::move(reg.curves);
  d.field = std::move(reg.field);
  r.design = std::move(d);
  return r;
}

inline OperatorFactory blendOperators(std::shared_ptr<const WorkSurface> ws) {
  return [ws](const EvolutionOptions& o) {
    EvolutionOperators ops;
    const int maxPanels = o.crossover.maxPanels;
    ops.crossover = [ws, maxPanels](const Design& a, const Design& b, Rng& rng, const StopToken& stop) {
      stop.throwIfStopped();
      const double t = uniformReal(rng, 0.25, 0.75);
      const DesignField f = (1.0 - t) * ws->fieldOf(a) + t * ws->fieldOf(b);
      char what[64];
      std::snprintf(what, sizeof what, "blend(t=%.3f)", t);
      OperatorResult r = regularizedResult(*ws, f, what, maxPanels);
      stop.throwIfStopped();
      return r;
    };
    ops.mutate = [ws, maxPanels](const Design& d, Rng& rng, const StopToken& stop) {
      stop.throwIfStopped();
      const double s = uniformReal(rng, 0.7, 1.3);
      char what[64];
      std::snprintf(what, sizeof what, "scale(s=%.3f)", s);
      OperatorResult r = regularizedResult(*ws, s * ws->fieldOf(d), what, maxPanels);
      stop.throwIfStopped();
      return r;
    };
    ops.symmetrize = [](const Design& d, const StopToken& stop) {
      stop.throwIfStopped();
      OperatorResult r;
      r.description = "unchanged";
      r.design = d;
      return r;
    };
    return ops;
  };
}

inline OperatorFactory copyOperators() {
  return [](const EvolutionOptions&) {
    EvolutionOperators ops;
    ops.crossover = [](const Design& a, const Design& b, Rng& rng, const StopToken& stop) {
      stop.throwIfStopped();
      OperatorResult r;
      const bool first = bernoulli(rng, 0.5);
      r.description = first ? "copy(a)" : "copy(b)";
      r.design = first ? a : b;
      return r;
    };
    ops.mutate = [](const Design& d, Rng&, const StopToken&) {
      OperatorResult r;
      r.description = "unchanged";
      r.design = d;
      return r;
    };
    ops.symmetrize = [](const Design& d, const StopToken&) {
      OperatorResult r;
      r.description = "unchanged";
      r.design = d;
      return r;
    };
    return ops;
  };
}

// copyOperators whose crossover then scores the copy `rounds` times, checking the stop token before each score
// (~10-50 ms): a slow operator with fine-grained stages, for the cancellation test.
inline OperatorFactory slowCopyOperators(std::shared_ptr<const WorkSurface> ws,
                                         std::shared_ptr<const DirectionField> field, int rounds) {
  return [ws, field, rounds](const EvolutionOptions& o) {
    EvolutionOperators ops = copyOperators()(o);
    auto copy = ops.crossover;
    ops.crossover = [ws, field, rounds, copy](const Design& a, const Design& b, Rng& rng, const StopToken& stop) {
      OperatorResult r = copy(a, b, rng, stop);
      for (int i = 0; i < rounds; ++i) {
        stop.throwIfStopped();
        r.panels = static_cast<int>(ws->score(*field, r.design->curves).histogram.size());
      }
      return r;
    };
    return ops;
  };
}

inline EngineSetup engineSetup(const OperatorFactory& ops, int population, int exemplarCount = 10) {
  EngineSetup s;
  s.ws = engineSurface();
  s.field = engineField();
  s.exemplars = engineExemplars(exemplarCount);
  s.operators = ops;
  s.options.population = population;
  s.options.threads = 1;
  s.seed = 7;
  return s;
}

// Every design of a generation as its file text, and the generation index: equal iff the files would be equal.
inline std::string generationText(const Generation& g) {
  std::ostringstream s;
  for (const std::string& f : g.files) s << f;
  return s.str();
}

inline std::string outputDir(const std::string& name) {
  const std::string dir = std::string(STYLEVO_TEST_OUTPUT_DIR) + "/" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

} // namespace stylevo::test
