#pragma once
// Survivor selection (paper §3.1 step 4) over the fitness values of the offspring of one generation. Pure functions
// of their inputs and one explicit generator, so a generation's survivors are the same on every run and resume.
#include "core/evolve/rng.h"

#include <vector>

namespace stylevo {

// Offspring indices ordered by F, best first; ties by index (so the order never depends on the sort algorithm).
std::vector<int> rankByFitness(const std::vector<double>& fitness);

// Optimal inspiration: round(bestFraction * count) of the best by F, then the remaining slots drawn uniformly
// without replacement from the rest. Returns min(count, #fitness) distinct indices: the best ones first (in rank
// order), then the drawn ones in the order drawn.
std::vector<int> selectOptimal(const std::vector<double>& fitness, int count, double bestFraction, Rng& rng);

// General inspiration: the offspring sorted by F (best first) and split into `bins` bins of equal size (bin b holds
// ranks [b N / bins, (b + 1) N / bins)), one index drawn uniformly from each. With fewer offspring than bins, every
// offspring once. Returns the indices in bin order (best bin first).
std::vector<int> selectFromBins(const std::vector<double>& fitness, int bins, Rng& rng);
// Bin of each rank position for N offspring in `bins` bins (the split selectFromBins uses), for tests and reports.
int binOfRank(int rank, int offspring, int bins);

// `count` distinct indices drawn uniformly from [0, size) (all of them, shuffled, when count >= size).
std::vector<int> drawDistinct(int size, int count, Rng& rng);

} // namespace stylevo
