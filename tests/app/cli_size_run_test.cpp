// stylevo-cli size-run: an exemplar of the default body on the generated body at S, M, L and XL (the default chart),
// carried by barycentric coordinates: size M is the default body itself (the same F), the panels stay, the seams grow
// with the size; -o writes the designs and a summary; an unknown size or a bad chart is an error naming it.
#include "support/cli_run.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

namespace stylevo {
namespace {

const std::string kDesigns = std::string(STYLEVO_ASSET_DIR) + "/designs/";

TEST(CliSizeRun, TheDesignAtEverySizeOfTheDefaultChart) {
  const std::string dir = std::string(STYLEVO_TEST_OUTPUT_DIR) + "/cli_size_run";
  std::filesystem::remove_all(dir);
  const test::CliRun r = test::runCli("size-run " + kDesigns + "chest_yoke.json -o " + dir);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const std::regex baseRe(R"(base body: .*, F (-?[0-9.]+))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, baseRe)) << r.out;
  const double baseF = std::stod(m[1]);
  const std::regex sizeRe(R"(size (\S+): height ([0-9.]+) .*; (\d+) panels, F (-?[0-9.]+) .*seams ([0-9.]+) cm)");
  std::vector<std::smatch> sizes;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), sizeRe); it != std::sregex_iterator(); ++it)
    sizes.push_back(*it);
  ASSERT_EQ(sizes.size(), 4u) << r.out;
  const char* names[] = {"S", "M", "L", "XL"};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(sizes[i][1].str(), names[i]);
    EXPECT_EQ(std::stoi(sizes[i][3]), std::stoi(sizes[1][3])) << "the same panels at every size";
    EXPECT_GT(std::stod(sizes[i][4]), 0.0);
    if (i > 0) {
      EXPECT_GT(std::stod(sizes[i][2]), std::stod(sizes[i - 1][2])) << "taller";
      EXPECT_GT(std::stod(sizes[i][5]), std::stod(sizes[i - 1][5])) << "longer seams on a larger body";
    }
  }
  // Size M is the preset's own measurements: the default body, where the design was made.
  EXPECT_NEAR(std::stod(sizes[1][4]), baseF, 1e-4);
  // The summary and one design per size.
  std::ifstream in(dir + "/size-run.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("sizes").size(), 4u);
  for (const auto& e : j.at("sizes")) EXPECT_TRUE(std::filesystem::exists(dir + "/" + e.at("file").get<std::string>()));
  EXPECT_NEAR(j.at("sizes")[1].at("F").get<double>(), baseF, 1e-4);
}

TEST(CliSizeRun, UnknownSizesAndBadChartsAreNamed) {
  const test::CliRun unknown = test::runCli("size-run " + kDesigns + "chest_yoke.json --sizes M,XXXL");
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_NE(unknown.out.find("XXXL"), std::string::npos) << unknown.out;
  const std::string chart = std::string(STYLEVO_TEST_OUTPUT_DIR) + "/cli_size_run_bad_chart.json";
  std::ofstream(chart)
      << R"({"format": "stylevo-size-chart", "version": 1, "preset": "male", "sizes": [{"name": "M"}]})";
  const test::CliRun bad = test::runCli("size-run " + kDesigns + "chest_yoke.json --chart " + chart);
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.out.find("cli_size_run_bad_chart.json"), std::string::npos) << bad.out;
  EXPECT_EQ(test::runCli("size-run " + kDesigns + "chest_yoke.json --bogus").exitCode, 2);
}

} // namespace
} // namespace stylevo
