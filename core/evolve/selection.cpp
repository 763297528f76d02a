#include "core/evolve/selection.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace stylevo {

std::vector<int> rankByFitness(const std::vector<double>& fitness) {
  std::vector<int> order(fitness.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return fitness[static_cast<size_t>(a)] > fitness[static_cast<size_t>(b)]; });
  return order;
}

std::vector<int> drawDistinct(int size, int count, Rng& rng) {
  std::vector<int> all(static_cast<size_t>(std::max(size, 0)));
  std::iota(all.begin(), all.end(), 0);
  // Partial Fisher-Yates: the first `count` positions are a uniform draw without replacement.
  const int take = std::min(std::max(count, 0), size);
  for (int i = 0; i < take; ++i)
    std::swap(all[static_cast<size_t>(i)], all[static_cast<size_t>(uniformInt(rng, i, size - 1))]);
  all.resize(static_cast<size_t>(take));
  return all;
}

std::vector<int> selectOptimal(const std::vector<double>& fitness, int count, double bestFraction, Rng& rng) {
  const std::vector<int> ranked = rankByFitness(fitness);
  const int n = static_cast<int>(ranked.size());
  const int total = std::min(std::max(count, 0), n);
  const int best = std::min(total, static_cast<int>(std::lround(bestFraction * total)));
  std::vector<int> out(ranked.begin(), ranked.begin() + best);
  const std::vector<int> rest(ranked.begin() + best, ranked.end());
  for (int i : drawDistinct(static_cast<int>(rest.size()), total - best, rng))
    out.push_back(rest[static_cast<size_t>(i)]);
  return out;
}

int binOfRank(int rank, int offspring, int bins) {
  // Bin b holds [b N / bins, (b + 1) N / bins): the largest b with b N / bins <= rank.
  int b = static_cast<int>((static_cast<long long>(rank) * bins) / offspring);
  while (b > 0 && (static_cast<long long>(b) * offspring) / bins > rank) --b;
  while (b + 1 < bins && (static_cast<long long>(b + 1) * offspring) / bins <= rank) ++b;
  return b;
}

std::vector<int> selectFromBins(const std::vector<double>& fitness, int bins, Rng& rng) {
  const std::vector<int> ranked = rankByFitness(fitness);
  const int n = static_cast<int>(ranked.size());
  if (bins <= 0 || n == 0) return {};
  if (n <= bins) return ranked;
  std::vector<int> out;
  for (int b = 0; b < bins; ++b) {
    const int lo = static_cast<int>((static_cast<long long>(b) * n) / bins);
    const int hi = static_cast<int>((static_cast<long long>(b + 1) * n) / bins); // exclusive
    out.push_back(ranked[static_cast<size_t>(uniformInt(rng, lo, hi - 1))]);
  }
  return out;
}

} // namespace stylevo
