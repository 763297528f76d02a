// stylevo-cli crossover: a fixed selection of two exemplars writes a child design that reads back on the default
// body; unknown options and bad --parts are errors.
#include "support/cli_run.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace stylevo {
namespace {

const std::string kDesigns = std::string(STYLEVO_ASSET_DIR) + "/designs/";

TEST(CliCrossover, UnknownOptionsAndMissingParentsExitWithTwo) {
  EXPECT_EQ(test::runCli("crossover " + kDesigns + "raglan.json " + kDesigns + "side_seams.json --bogus").exitCode, 2);
  EXPECT_EQ(test::runCli("crossover " + kDesigns + "raglan.json").exitCode, 2);
  EXPECT_EQ(
      test::runCli("crossover " + kDesigns + "raglan.json " + kDesigns + "side_seams.json --parts chest").exitCode, 2);
  // An unknown region name is an error (exit 1, from core) before the body is built.
  const test::CliRun bad =
      test::runCli("crossover " + kDesigns + "raglan.json " + kDesigns + "side_seams.json --parts elbow/legs");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.out.find("elbow"), std::string::npos) << bad.out;
  const test::CliRun help = test::runCli("crossover --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--parts"), std::string::npos);
}

TEST(CliCrossover, FixedSelectionWritesAChildAndPrintsTheChoices) {
  const std::string out = std::string(STYLEVO_TEST_OUTPUT_DIR) + "/cli_crossover_child.json";
  std::filesystem::remove(out);
  const test::CliRun r = test::runCli("crossover " + kDesigns + "princess_lines.json " + kDesigns +
                                      "spiral_legs.json --seed 3 --parts upper_body/legs --buffer 8 -o " + out);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("chosen: crossover(parts=upper_body, rest=legs, buffer=8.0cm)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("child "), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out));
  // The child reads back (score checks the fingerprint against the default body).
  const test::CliRun s = test::runCli("score " + out);
  EXPECT_EQ(s.exitCode, 0) << s.out;
}

} // namespace
} // namespace stylevo
