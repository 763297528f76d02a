// stylevo-cli evolve over 10 generations with the paper's operators at n = 4 (20 offspring a generation; ~1-2 min
// per scheme on 2 threads): the optimal scheme ends above the exemplars' best F; the general scheme keeps 3
// exemplars in every generation and ends at least as diverse as the exemplars.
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
  const CliRun r = runCli("evolve --session \"" + dir + "\" --population 4 --generations 10 --threads 2");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const double best0 = index(dir, "exemplars")["stats"]["best_f"].get<double>();
  const double best10 = index(dir, folder(10))["stats"]["best_f"].get<double>();
  EXPECT_GT(best10, best0) << r.out;
}

TEST(CliEvolveSlow, GeneralSchemeKeepsThreeExemplarsAndItsDiversity) {
  const std::string dir = stylevo::test::outputPath("cli_evolve_general");
  fs::remove_all(dir);
  const CliRun r =
      runCli("evolve --session \"" + dir + "\" --scheme general --population 5 --generations 10 --threads 2");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  for (int g = 1; g <= 10; ++g) {
    int exemplars = 0;
    const nlohmann::json generation = index(dir, folder(g)); // kept alive: the loop below reads into it
    for (const auto& d : generation["designs"]) exemplars += d["origin"] == "exemplar";
    EXPECT_EQ(exemplars, 3) << "generation " << g;
  }
  const double d0 = index(dir, "exemplars")["stats"]["diversity_cm"].get<double>();
  const double d10 = index(dir, folder(10))["stats"]["diversity_cm"].get<double>();
  EXPECT_GE(d10, d0) << r.out;
}

} // namespace
