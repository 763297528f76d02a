// stylevo-cli evolve with the paper's operators at n = 4 (20 offspring a generation; ~1 min per scheme on 2 threads):
// - the optimal scheme (§3.1 step 4: the n survivors are 80 % the best offspring, 20 % random others; the parents do
//   not survive) lifts the population: after 8 generations its mean F is well above the exemplars' mean, and no
//   generation's best falls more than 3 % under the exemplars' best, i.e. the offspring of the best family keep its F
//   through regularisation. Seed 1: mean F 3.45 -> 4.24; best per generation 4.21, 4.20, 4.21, 4.23, 4.23, 4.26,
//   4.24, 4.26 against the exemplars' 4.26 (side_seams; hand-made, not regularised). The population is one family
//   (side_seams, diversity 0.00 cm) from generation 5: the paper's selection has no diversity term, so beating the
//   best exemplar needs a lucky operator and is not asserted. Before the stable round trip the best fell to 3.79
//   (regularisation cost side_seams 0.4 of F) and one mutation at generation 7 happened to reach 4.47.
//   Runs are the same on any thread count.
// - the general scheme keeps 3 exemplars in every generation and ends at least as diverse as the exemplars after 5
//   (seed 1: 1.52, 2.01, 1.42, 1.51, 1.92 cm against 1.71).
#include "support/cli_run.h"
#include "support/meshes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using stylevo::test::CliRun;
using stylevo::test::runCli;

nlohmann::json index(const std::string& dir, const std::string& folder) {
  std::ifstream in(fs::path(dir) / folder / "generation.json");
  return nlohmann::json::parse(in);
}

std::string folder(int g) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "gen-%04d", g);
  return buf;
}

TEST(CliEvolveSlow, OptimalSchemeLiftsThePopulationAndKeepsTheBestFamilysF) {
  const std::string dir = stylevo::test::outputPath("cli_evolve_optimal");
  fs::remove_all(dir);
  const CliRun r = runCli("evolve --session \"" + dir + "\" --population 4 --generations 8 --threads 2");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json exemplars = index(dir, "exemplars");
  const double best0 = exemplars["stats"]["best_f"].get<double>();
  const double mean0 = exemplars["stats"]["mean_f"].get<double>();
  for (int g = 1; g <= 8; ++g)
    EXPECT_GE(index(dir, folder(g))["stats"]["best_f"].get<double>(), 0.97 * best0) << "generation " << g << r.out;
  EXPECT_GT(index(dir, folder(8))["stats"]["mean_f"].get<double>(), mean0 + 0.4) << r.out;
}

TEST(CliEvolveSlow, GeneralSchemeKeepsThreeExemplarsAndItsDiversity) {
  const std::string dir = stylevo::test::outputPath("cli_evolve_general");
  fs::remove_all(dir);
  const CliRun r =
      runCli("evolve --session \"" + dir + "\" --scheme general --population 4 --generations 5 --threads 2");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  for (int g = 1; g <= 5; ++g) {
    int exemplars = 0;
    const nlohmann::json generation = index(dir, folder(g)); // kept alive: the loop below reads into it
    for (const auto& d : generation["designs"]) exemplars += d["origin"] == "exemplar";
    EXPECT_EQ(exemplars, 3) << "generation " << g;
  }
  const double d0 = index(dir, "exemplars")["stats"]["diversity_cm"].get<double>();
  const double d5 = index(dir, folder(5))["stats"]["diversity_cm"].get<double>();
  EXPECT_GE(d5, d0) << r.out;
}

} // namespace
