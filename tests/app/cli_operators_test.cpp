// stylevo-cli mutate and symmetrize: usage errors exit 2 (CLI11), --help exits 0.
#include "support/cli_run.h"

#include <gtest/gtest.h>


namespace stylevo {
namespace {

std::string asset(const std::string& name) {
  return std::string(STYLEVO_ASSET_DIR) + "/designs/" + name;
}

TEST(CliOperators, UnknownFlagsAndMissingArgumentsExitTwo) {
  EXPECT_EQ(test::runCli("mutate " + asset("side_seams.json") + " --seed 1 -o /dev/null --bogus").exitCode, 2);
  EXPECT_EQ(test::runCli("mutate " + asset("side_seams.json") + " -o /dev/null").exitCode, 2); // no --seed
  EXPECT_EQ(test::runCli("mutate " + asset("side_seams.json") + " --seed x -o /dev/null").exitCode, 2);
  EXPECT_EQ(test::runCli("symmetrize " + asset("side_seams.json") + " -o /dev/null --keep middle").exitCode, 2);
  EXPECT_EQ(test::runCli("symmetrize " + asset("side_seams.json") + " -o /dev/null --frobnicate").exitCode, 2);
  const test::CliRun help = test::runCli("symmetrize --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--keep"), std::string::npos) << help.out;
}

} // namespace
} // namespace stylevo
