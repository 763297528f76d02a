#pragma once
// One generation S^g of an evolution run, as the engine publishes it (an immutable snapshot shared as
// std::shared_ptr<const Generation>) and as a session stores it (gen-XXXX/generation.json plus one design file per
// design). Generation 0 is the exemplars S^0.
//
// Everything here except `timing` is a function of the run's seed, its exemplars, streamlines and body, and the
// options and steering each generation was made with: never of time or of the thread count.
#include "core/design/design.h"
#include "core/evolve/evolution_options.h"

#include <string>
#include <vector>

namespace stylevo {

// "g0003-k012": offspring k (of the 5n crossovers) of generation g. Exemplars keep their own names as ids.
std::string offspringId(int generation, int offspring);

// Designer steering (beyond the paper): favourites always survive into the next generation and are drawn as
// parents with EvolutionOptions::favouriteWeight; banned designs are never parents. Ids of any earlier generation.
struct Steering {
  std::vector<std::string> favourites;
  std::vector<std::string> bans;
  bool empty() const { return favourites.empty() && bans.empty(); }
  bool isFavourite(const std::string& id) const;
  bool isBanned(const std::string& id) const;
};

// How a design came into the generation.
enum class Origin { Offspring, Favourite, Exemplar };
std::string originName(Origin o); // "offspring", "favourite", "exemplar"
Origin parseOrigin(const std::string& text);

struct GenerationStats {
  double bestF = 0.0, meanF = 0.0, worstF = 0.0; // Eq. (2) over the designs of the generation
  int minPanels = 0, maxPanels = 0;
  int distinctPanelCounts = 0;
  double diversity = 0.0; // cm: mean pairwise symmetric closest-point curve distance (diversity.h)
};

// One of the 5n crossovers of a generation: what was drawn and what came of it (kept whether or not selected).
struct Candidate {
  std::string id;                            // offspringId(g, k)
  bool produced = false;                     // false: every attempted pair was rejected (or the offspring failed)
  int attempts = 0;                          // crossover pairs tried
  std::vector<std::string> parents;          // of the accepted crossover (empty when !produced)
  std::vector<std::string> operators;        // descriptions of the operators applied, in order
  std::vector<std::string> rejections;       // why each rejected crossover / mutation / symmetrisation was refused
  bool mutated = false, symmetrized = false; // drawn for mutation / symmetrisation (P_m, P_s)
  double fitness = 0.0;
  int panels = 0;
};

// Wall time per stage of making one generation, summed over offspring (so it can exceed the wall time on several
// threads). Reported by the CLI, the bench and the session's timings log, never written into gen-* files.
struct GenerationTiming {
  double crossover = 0.0, mutation = 0.0, symmetrization = 0.0, regularization = 0.0, fitness = 0.0;
  double selection = 0.0, statistics = 0.0, saving = 0.0;
  double wall = 0.0; // the whole generation, start to published
  int threads = 1;
};

struct Generation {
  int index = 0;                  // g (0 = the exemplars)
  std::vector<Design> designs;    // S^g: name = id, fitness set, field set, lineage filled
  std::vector<std::string> files; // per design: its file text (design_io.h format), what the session writes
  std::vector<int> panels;        // per design
  std::vector<Origin> origins;    // per design
  GenerationStats stats;
  std::vector<Candidate> candidates; // the 5n offspring of this generation (empty for generation 0)
  EvolutionOptions options;          // the options it was made with
  Steering steering;                 // the favourites and bans it was made with
  // Which of the session's streamlines the F values are scored against: 0 the run's first (streamlines.json), k the
  // k-th set the designer changed them to mid-run (streamlines-000k.json). A generation re-scored after a change keeps
  // its index and gets the new version (rescoreGeneration); the generations made after it are made with that field.
  int streamlines = 0;
  GenerationTiming timing;

  std::vector<std::string> ids() const;
  int find(const std::string& id) const; // index of the design with that id, or -1
  int crossoverRejections() const;       // rejected crossover pairs over all candidates
  int exhausted() const;                 // candidates with no design (every attempt rejected)
};

// Fills stats from designs (fitness must be set) and panels.
GenerationStats computeStats(const Body& surface, const std::vector<Design>& designs, const std::vector<int>& panels);
// Only bestF / meanF / worstF of s, from the designs' fitness (the rest of s is left as it is).
void fillFitnessStats(GenerationStats& s, const std::vector<Design>& designs);

} // namespace stylevo
