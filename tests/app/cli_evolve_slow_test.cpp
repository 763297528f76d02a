// stylevo-cli evolve with the paper's operators at n = 4 (20 offspring a generation; ~1 min per scheme on 2 threads):
// the optimal scheme ends above the exemplars' best F after 8 generations (seed 1: best F per generation 3.89, 3.86,
// 3.93, 3.88, 3.79, 3.92, 3.96, 4.47 against the exemplars' 4.26; runs are the same on any thread count); the
// general scheme keeps 3 exemplars in every generation and ends at least as diverse as the exemplars after 5 (seed 1:
// 1.52, 2.01, 1.42, 1.51, 1.92 cm against 1.71).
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

TEST(CliEvolveSlow, OptimalSchemeEndsAboveTheExemplarsBest) {
  const std::string dir = stylevo::test::outputPath("cli_evolve_optimal");
  fs::remove_all(dir);
  const CliRun r = runCli("evolve --session \"" + dir + "\" --population 4 --generations 8 --threads 2");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const double best0 = index(dir, "exemplars")["stats"]["best_f"].get<double>();
  const double best8 = index(dir, folder(8))["stats"]["best_f"].get<double>();
  EXPECT_GT(best8, best0) << r.out;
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
