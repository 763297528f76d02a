// Explicit, reproducible random draws for evolution.
#include "core/evolve/rng.h"

#include "core/util/error.h"

#include <gtest/gtest.h>

#include <set>

namespace stylevo {
namespace {

TEST(Rng, OffspringStreamsAreReproducibleAndDistinct) {
  Rng a = offspringRng(1, 3, 7), b = offspringRng(1, 3, 7);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a(), b());
  std::set<std::uint64_t> firsts;
  for (int g = 0; g < 10; ++g)
    for (int k = 0; k < 50; ++k) firsts.insert(offspringRng(1, g, k)());
  EXPECT_EQ(firsts.size(), 500u);
  EXPECT_NE(offspringRng(1, 0, 0)(), offspringRng(2, 0, 0)());
  EXPECT_NE(offspringRng(1, 0, 0, 0)(), offspringRng(1, 0, 0, 1)());
}

TEST(Rng, UniformIntCoversItsInclusiveRangeEvenly) {
  Rng rng(42);
  std::vector<int> counts(5, 0);
  for (int i = 0; i < 50000; ++i) {
    const int x = uniformInt(rng, 3, 7);
    ASSERT_GE(x, 3);
    ASSERT_LE(x, 7);
    ++counts[static_cast<size_t>(x - 3)];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
  EXPECT_EQ(uniformInt(rng, 4, 4), 4);
}

TEST(Rng, Uniform01StaysInItsHalfOpenInterval) {
  Rng rng(7);
  double sum = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double x = uniform01(rng);
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    sum += x;
  }
  EXPECT_NEAR(sum / 20000, 0.5, 0.01);
  const double r = uniformReal(rng, 5.0, 15.0);
  EXPECT_GE(r, 5.0);
  EXPECT_LT(r, 15.0);
}

TEST(Rng, WeightedIndexFollowsTheWeightsAndNeverPicksZeroWeight) {
  Rng rng(3);
  std::vector<int> counts(3, 0);
  for (int i = 0; i < 30000; ++i) ++counts[static_cast<size_t>(weightedIndex(rng, {1.0, 0.0, 2.0}))];
  EXPECT_EQ(counts[1], 0);
  EXPECT_NEAR(counts[2] / double(counts[0]), 2.0, 0.1);
  EXPECT_THROW(weightedIndex(rng, {0.0, 0.0}), Error);
}

TEST(Rng, ShuffleIsAPermutation) {
  Rng rng(9);
  std::vector<int> v{0, 1, 2, 3, 4, 5, 6, 7};
  shuffle(rng, v);
  std::set<int> s(v.begin(), v.end());
  EXPECT_EQ(s.size(), 8u);
}

} // namespace
} // namespace stylevo
