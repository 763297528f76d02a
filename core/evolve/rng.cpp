#include "core/evolve/rng.h"

#include "core/util/error.h"

#include <cmath>

namespace stylevo {

std::uint64_t mixSeed(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a ^ (b * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Rng offspringRng(std::uint64_t runSeed, int generation, int offspring, int stream) {
  std::uint64_t s = mixSeed(runSeed, static_cast<std::uint64_t>(generation));
  s = mixSeed(s, static_cast<std::uint64_t>(offspring));
  s = mixSeed(s, static_cast<std::uint64_t>(stream));
  return Rng(s);
}

double uniform01(Rng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double uniformReal(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

int uniformInt(Rng& rng, int lo, int hi) {
  if (lo > hi) throw Error("uniformInt: empty range");
  const std::uint64_t range = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
  const std::uint64_t limit = (~std::uint64_t(0)) - (~std::uint64_t(0)) % range; // multiple of range
  std::uint64_t x = rng();
  while (x >= limit) x = rng();
  return lo + static_cast<int>(x % range);
}

bool bernoulli(Rng& rng, double p) {
  return uniform01(rng) < p;
}

int weightedIndex(Rng& rng, const std::vector<double>& weights) {
  double total = 0.0;
  for (double w : weights) {
    if (!(w >= 0.0) || !std::isfinite(w)) throw Error("weightedIndex: weights must be finite and >= 0");
    total += w;
  }
  if (!(total > 0.0)) throw Error("weightedIndex: all weights are zero");
  double x = uniform01(rng) * total;
  for (size_t i = 0; i < weights.size(); ++i) {
    if (x < weights[i]) return static_cast<int>(i);
    x -= weights[i];
  }
  for (size_t i = weights.size(); i-- > 0;)
    if (weights[i] > 0.0) return static_cast<int>(i);
  return 0;
}

} // namespace stylevo
