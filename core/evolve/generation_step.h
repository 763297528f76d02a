#pragma once
// One step of the evolution (paper §3.1 steps 1-4): S^{g-1} -> S^g.
//   1. offspringCount() = 5n crossovers of random pairs (distinct designs, drawn with the steering's weights); a
//      rejected crossover (e.g. more than 50 panels) draws another pair, at most crossoverAttempts per offspring.
//   2. round(P_m 5n) of the offspring mutated, round(P_s 5n) symmetrised (drawn at random, independently).
//   3. fitness (Eq. 2) of each offspring.
//   4. selection of n: the favourites first, then the scheme (selection.h) fills the other slots.
// Randomness: offspring k draws its pairs and its operators' choices from offspringRng(seed, g, k, 0); the mutation
// and symmetrisation sets come from offspringRng(seed, g, -1, 1), the selection from offspringRng(seed, g, -1, 2).
// Offspring run in parallel on a WorkerPool, each writing its own slot, so S^g is the same on any thread count.
// Every design of S^g is exactly what reading its file (Generation::files) back gives, so a resumed run continues
// from the same bits as an uninterrupted one (fileDesign).
#include "core/evolve/evolution_operators.h"
#include "core/evolve/generation.h"
#include "core/evolve/stop_token.h"
#include "core/evolve/worker_pool.h"

#include <atomic>
#include <cstdint>
#include <memory>

namespace stylevo {

// What a step is doing, for progress displays.
enum class StepStage { Idle, Offspring, Selection, Statistics, Saving };
std::string stageName(StepStage s); // "idle", "offspring", "selection", "statistics", "saving"

// Progress of the step in flight, written by the workers with relaxed atomics, readable from any thread at any time.
struct StepProgress {
  std::atomic<int> generation{0}; // g being made
  std::atomic<int> done{0};       // offspring finished (produced or exhausted)
  std::atomic<int> total{0};      // 5n
  std::atomic<int> stage{0};      // StepStage
  void reset(int g, int offspring);
  void setStage(StepStage s) { stage.store(static_cast<int>(s), std::memory_order_relaxed); }
};

// A design of an earlier generation with its panel count (for favourites carried over).
struct Member {
  const Design* design = nullptr;
  const std::string* file = nullptr; // its file text (Generation::files)
  int panels = 0;
  int streamlines = 0; // the version its F is scored against (its generation's)
};

struct StepInput {
  const WorkSurface* ws = nullptr;
  const DirectionField* field = nullptr;
  std::uint64_t seed = 1;
  int generation = 1;                    // g of the generation to make (>= 1)
  const Generation* parents = nullptr;   // S^{g-1}
  const Generation* exemplars = nullptr; // S^0
  std::vector<Member> favourites;        // every favourite of steering with its design (from any earlier generation)
  EvolutionOptions options;
  Steering steering;
  int streamlines =
      0; // the version of `field` (Generation::streamlines): carried designs scored otherwise are re-scored
};

// Throws Error when fewer than two parents may be drawn (all others banned), Cancelled when stop is requested.
Generation makeGeneration(const StepInput& input, const EvolutionOperators& operators, WorkerPool& pool,
                          StepProgress* progress = nullptr, const StopToken& stop = {});

// S^0 from the exemplar designs: each gets its field (ws.fieldOf), fitness, panel count, lineage generation 0, and is
// made canonical. Names must be non-empty and distinct (they are the exemplars' ids): Error otherwise.
Generation exemplarGeneration(const WorkSurface& ws, const DirectionField& field, std::vector<Design> exemplars,
                              const EvolutionOptions& options = {});

// A design as its file gives it back: file = its text in the design_io format with the fitness (Eq. 2, against field)
// filled, design = that text read back. Reading a design file does not always return the very same network (the
// junction graph is rebuilt, barycentrics renormalised), so the engine keeps both and writes `file` unchanged.
struct FiledDesign {
  Design design;
  std::string file;
};
FiledDesign fileDesign(const Design& design, const WorkSurface& ws, const DirectionField& field);

// The same design and file scored against another streamline field (§5.3: the designer changed the streamlines):
// design.fitness and the file's "fitness" become ws.score(field, curves).F, nothing else changes (the file is the
// same text but for that number). Throws InputError(design name) when `file` is not a design file's JSON.
void rescoreDesign(Design& design, std::string& file, const WorkSurface& ws, const DirectionField& field);
// Sets design.fitness and the "fitness" member of its file text to f. Throws InputError(source) when `file` is not a
// design file's JSON. rescoreDesign and a session's rescored.json (openSession) both go through it.
void setDesignFitness(Design& design, std::string& file, double f, const std::string& source);

// g with every design re-scored against `field` (rescoreDesign), its F statistics (best / mean / worst) recomputed,
// and streamlines = version. Panels, diversity, candidates and lineage are those of g: they do not depend on the
// streamlines. A few milliseconds a design (one Eq. 2 score each).
Generation rescoreGeneration(const Generation& g, const WorkSurface& ws, const DirectionField& field, int version);

} // namespace stylevo
