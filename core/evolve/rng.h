#pragma once
// Random numbers for evolution. Every random choice takes an explicit generator (no global RNG); offspring k of
// generation g of a run draws from offspringRng(seed, g, k), so the designs of a run do not depend on which thread
// computed which offspring, nor on resuming. The draws below are written here rather than taken from <random>'s
// distributions (whose output is implementation-defined), so a seed gives the same designs with any standard library.
#include <cstdint>
#include <random>
#include <vector>

namespace stylevo {

using Rng = std::mt19937_64; // its output sequence is fixed by the C++ standard

// SplitMix64 finaliser of a ^ (b * golden ratio): a well-mixed 64-bit hash of two values.
std::uint64_t mixSeed(std::uint64_t a, std::uint64_t b);
// The generator of offspring `offspring` of generation `generation` in a run seeded by `runSeed`; `stream` separates
// independent uses within one offspring (0 = the offspring's operators).
Rng offspringRng(std::uint64_t runSeed, int generation, int offspring, int stream = 0);

// Uniform in [0, 1) from the top 53 bits of one draw.
double uniform01(Rng& rng);
// Uniform in [lo, hi).
double uniformReal(Rng& rng, double lo, double hi);
// Uniform integer in [lo, hi] (inclusive), unbiased (rejection sampling). Requires lo <= hi.
int uniformInt(Rng& rng, int lo, int hi);
// True with probability p.
bool bernoulli(Rng& rng, double p);
// Index drawn with probability proportional to weights (>= 0, at least one > 0).
int weightedIndex(Rng& rng, const std::vector<double>& weights);
// Fisher-Yates shuffle of v, using uniformInt.
template <class T>
void shuffle(Rng& rng, std::vector<T>& v) {
  for (int i = static_cast<int>(v.size()) - 1; i > 0; --i)
    std::swap(v[static_cast<size_t>(i)], v[static_cast<size_t>(uniformInt(rng, 0, i))]);
}

} // namespace stylevo
