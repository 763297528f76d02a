// Survivor selection (§3.1 step 4) and the evolution options (Table 1, JSON).
#include "core/evolve/evolution_options.h"
#include "core/evolve/selection.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace stylevo {
namespace {

std::vector<double> spreadFitness(int n) {
  std::vector<double> f;
  Rng rng(3);
  for (int i = 0; i < n; ++i) f.push_back(uniformReal(rng, 1.0, 5.0));
  return f;
}

TEST(Selection, RankIsByFitnessThenIndex) {
  const std::vector<int> r = rankByFitness({1.0, 3.0, 2.0, 3.0});
  EXPECT_EQ(r, (std::vector<int>{1, 3, 2, 0}));
}

TEST(Selection, OptimalTakesTheBestEightyPercentThenDrawsFromTheRest) {
  const std::vector<double> f = spreadFitness(50);
  const std::vector<int> ranked = rankByFitness(f);
  for (int seed = 0; seed < 20; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed));
    const std::vector<int> s = selectOptimal(f, 10, 0.8, rng);
    ASSERT_EQ(s.size(), 10u);
    EXPECT_EQ(std::vector<int>(s.begin(), s.begin() + 8), std::vector<int>(ranked.begin(), ranked.begin() + 8));
    EXPECT_EQ(std::set<int>(s.begin(), s.end()).size(), 10u);
    for (int i = 8; i < 10; ++i) {
      const auto at = std::find(ranked.begin(), ranked.end(), s[static_cast<size_t>(i)]) - ranked.begin();
      EXPECT_GE(at, 8); // from the rest
    }
  }
  Rng rng(1);
  EXPECT_EQ(selectOptimal(f, 60, 0.8, rng).size(), 50u); // never more than there are
}

TEST(Selection, TheRandomPartReachesTheWholeRest) {
  const std::vector<double> f = spreadFitness(50);
  std::set<int> seen;
  for (int seed = 0; seed < 400; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed));
    const std::vector<int> s = selectOptimal(f, 10, 0.8, rng);
    seen.insert(s[8]);
    seen.insert(s[9]);
  }
  EXPECT_EQ(seen.size(), 42u);
}

TEST(Selection, BinsSplitTheRanksEvenlyAndOneIsDrawnFromEach) {
  const int n = 50, bins = 7;
  std::vector<int> perBin(bins, 0);
  for (int r = 0; r < n; ++r) ++perBin[static_cast<size_t>(binOfRank(r, n, bins))];
  for (int c : perBin) {
    EXPECT_GE(c, n / bins);
    EXPECT_LE(c, n / bins + 1);
  }
  for (int r = 1; r < n; ++r) EXPECT_GE(binOfRank(r, n, bins), binOfRank(r - 1, n, bins));

  const std::vector<double> f = spreadFitness(n);
  const std::vector<int> ranked = rankByFitness(f);
  for (int seed = 0; seed < 20; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed));
    const std::vector<int> s = selectFromBins(f, bins, rng);
    ASSERT_EQ(s.size(), static_cast<size_t>(bins));
    for (int b = 0; b < bins; ++b) {
      const int rank =
          static_cast<int>(std::find(ranked.begin(), ranked.end(), s[static_cast<size_t>(b)]) - ranked.begin());
      EXPECT_EQ(binOfRank(rank, n, bins), b);
    }
  }
  Rng rng(2);
  EXPECT_EQ(selectFromBins({1.0, 2.0}, 7, rng), (std::vector<int>{1, 0})); // fewer offspring than bins: all
}

TEST(Selection, DrawDistinctIsAPermutationPrefix) {
  Rng rng(5);
  const std::vector<int> d = drawDistinct(10, 4, rng);
  EXPECT_EQ(d.size(), 4u);
  EXPECT_EQ(std::set<int>(d.begin(), d.end()).size(), 4u);
  for (int x : d) {
    EXPECT_GE(x, 0);
    EXPECT_LT(x, 10);
  }
  EXPECT_EQ(drawDistinct(3, 9, rng).size(), 3u);
  EXPECT_TRUE(drawDistinct(0, 2, rng).empty());
}

TEST(EvolutionOptions, DefaultsAreTable1) {
  const EvolutionOptions o;
  EXPECT_EQ(o.population, 10);
  EXPECT_EQ(o.offspringCount(), 50);
  EXPECT_DOUBLE_EQ(o.mutationRate, 0.10);
  EXPECT_DOUBLE_EQ(o.symmetrizeRate, 0.30);
  EXPECT_DOUBLE_EQ(o.bestFraction, 0.8);
  EXPECT_DOUBLE_EQ(o.crossover.bufferMin, 5.0);
  EXPECT_DOUBLE_EQ(o.crossover.bufferMax, 15.0);
  EXPECT_EQ(o.crossover.maxPanels, 50);
  EXPECT_DOUBLE_EQ(o.mutation.alphaMin, 0.5);
  EXPECT_DOUBLE_EQ(o.mutation.alphaMax, 1.0);
  EXPECT_DOUBLE_EQ(o.mutation.compactnessRatio, 1.5);
  EXPECT_DOUBLE_EQ(o.mutation.removalFraction, 0.05);
  EXPECT_EQ(o.scheme, SelectionScheme::Optimal);
  EXPECT_NO_THROW(validateOptions(o));
}

TEST(EvolutionOptions, JsonRoundTripsEveryParameter) {
  EvolutionOptions o;
  o.population = 7;
  o.mutationRate = 0.25;
  o.scheme = SelectionScheme::General;
  o.crossover.bufferMax = 12.0;
  o.mutation.alphaMin = 0.6;
  o.mutation.curveRemoval = false;
  o.threads = 3;
  const EvolutionOptions back = optionsFromJson(optionsToJson(o));
  EXPECT_EQ(optionsToJson(back), optionsToJson(o));
  EXPECT_FALSE(optionsToJson(o, false).contains("threads"));
  EXPECT_EQ(optionsFromJson(nlohmann::json::object()).population, 10); // missing keys: defaults
}

TEST(EvolutionOptions, BadJsonNamesTheSourceAndTheParameter) {
  const auto fault = [](const nlohmann::json& j) {
    try {
      optionsFromJson(j, "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(fault({{"populaton", 10}}).find("s.json: unknown option 'populaton'"), std::string::npos);
  EXPECT_NE(fault({{"mutation", {{"alpha_max", 0.2}}}}).find("mutation.alpha_max"), std::string::npos);
  EXPECT_NE(fault({{"mutation_rate", 1.5}}).find("mutation_rate"), std::string::npos);
  EXPECT_NE(fault({{"population", "ten"}}).find("population must be an integer"), std::string::npos);
  EXPECT_NE(fault({{"scheme", "best"}}).find("scheme"), std::string::npos);
  EXPECT_NE(fault(nlohmann::json::array()).find("must be an object"), std::string::npos);
}

} // namespace
} // namespace stylevo
