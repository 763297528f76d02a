#pragma once
// The parameters of the evolution (paper §3.1 and Table 1) in one struct with the paper's defaults, settable from the
// CLI, the app and the session file (JSON, validated on read).
#include "core/evolve/crossover.h"
#include "core/evolve/mutation.h"

#include <nlohmann/json.hpp>
#include <string>

namespace stylevo {

// §3.1 step 4.
enum class SelectionScheme {
  Optimal, // bestFraction of the n survivors are the best by F, the rest drawn at random from the others
  General, // the 5n sorted by F in (n - exemplarsKept) equal bins, one drawn from each, plus exemplarsKept from S^0
};
std::string schemeName(SelectionScheme s);            // "optimal" / "general"
SelectionScheme parseScheme(const std::string& text); // throws Error naming the text

struct EvolutionOptions {
  int population = 10;          // n (Table 1)
  int offspringFactor = 5;      // §3.1 step 1: offspringFactor * n crossovers per generation (5n)
  double mutationRate = 0.10;   // P_m (Table 1: 10 %): fraction of the offspring mutated
  double symmetrizeRate = 0.30; // P_s (Table 1: 30 %): fraction of the offspring symmetrised
  SelectionScheme scheme = SelectionScheme::Optimal;
  double bestFraction = 0.8;    // optimal inspiration 80:20 (Table 1)
  int exemplarsKept = 3;        // general inspiration: designs drawn from S^0 into every generation (§3.1)
  int crossoverAttempts = 8;    // a rejected crossover draws another pair, at most this many pairs per offspring
  double favouriteWeight = 3.0; // a favourite is drawn as a parent with this weight (the others 1, bans 0)
  int threads = 0;              // worker threads; 0 = all hardware threads. Never changes the designs.
  CrossoverOptions crossover;   // buffer range 5-15 cm, the 50-panel limit (Table 1, §3.1 step 1)
  MutationOptions mutation;     // alpha range 0.5-1.0, compactness ratio 1.5, 5 % removal (Table 1, §4.2)

  int offspringCount() const { return offspringFactor * population; }
  // The worker count actually used: threads, or the hardware threads when 0 (at least 1).
  int workerThreads() const;
};

// Throws Error naming the parameter and its allowed range for any value out of range.
void validateOptions(const EvolutionOptions& options);

// {"population": 10, "offspring_factor": 5, "mutation_rate": 0.1, ..., "crossover": {...}, "mutation": {...}}.
// With includeThreads = false the thread count is left out (generation files must not depend on it).
nlohmann::json optionsToJson(const EvolutionOptions& options, bool includeThreads = true);
// Missing keys keep their defaults; unknown keys, wrong types and out-of-range values: InputError(source, fault).
EvolutionOptions optionsFromJson(const nlohmann::json& j, const std::string& source = "options json");

} // namespace stylevo
