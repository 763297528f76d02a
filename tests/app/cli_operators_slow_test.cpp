// stylevo-cli mutate and symmetrize on the default body: a real run writes a design that reads back, the same seed
// writes the same file.
#include "support/cli_run.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace stylevo {
namespace {

std::string asset(const std::string& name) {
  return std::string(STYLEVO_ASSET_DIR) + "/designs/" + name;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(CliOperatorsSlow, SymmetrizeAndMutateWriteDesigns) {
  const std::string dir = STYLEVO_TEST_OUTPUT_DIR;
  const test::CliRun s = test::runCli("symmetrize " + asset("diagonal_wrap.json") + " -o " + dir + "/sym.json");
  ASSERT_EQ(s.exitCode, 0) << s.out;
  EXPECT_NE(s.out.find("symmetrize(keep="), std::string::npos) << s.out;
  EXPECT_NE(s.out.find(" -> "), std::string::npos) << s.out;
  const test::CliRun m1 = test::runCli("mutate " + dir + "/sym.json --seed 5 --no-removal -o " + dir + "/m1.json");
  ASSERT_EQ(m1.exitCode, 0) << m1.out;
  EXPECT_NE(m1.out.find("mutate(erode="), std::string::npos) << m1.out;
  const test::CliRun m2 = test::runCli("mutate " + dir + "/sym.json --seed 5 --no-removal -o " + dir + "/m2.json");
  ASSERT_EQ(m2.exitCode, 0) << m2.out;
  EXPECT_EQ(slurp(dir + "/m1.json"), slurp(dir + "/m2.json"));
  // The output reads back as an input.
  EXPECT_EQ(test::runCli("symmetrize " + dir + "/m1.json -o " + dir + "/m1s.json").exitCode, 0);
}

} // namespace
} // namespace stylevo
