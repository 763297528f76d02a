// The evolution operators on the open design (app/gui/design_panel.h, AppState::runOperator), through the same
// background job as the buttons: symmetrisation then mutation of the default exemplar on the default body each make
// a design (scored before and after against the streamline field) and report their choices. (Whether symmetrising
// keeps F is the operator's own test in core; on this body and field it lowers F today, see the log.)
#include "support/cli_run.h"
#include "support/gui_pixels.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

namespace {

int runApp(const std::string& args, const std::string& log) {
  return stylevo::test::runApp(args, log, "1280x800x24");
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(GuiOperators, SymmetriseThenMutateTheOpenDesign) {
  if (!stylevo::test::onPath("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string png = stylevo::test::outputPath("gui_operators.png");
  const std::string log = stylevo::test::outputPath("gui_operators.log");
  ASSERT_EQ(runApp("--operator symmetrise --operator mutate --seed 7 --screenshot " + png + " --size 600x800", log), 0)
      << "see " << log;
  const std::string out = readText(log);
  const std::regex re(R"(operator (\S+): (.*); F (-?[0-9.]+) -> (-?[0-9.]+); panels (\d+) -> (\d+))");
  std::vector<std::smatch> lines;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator(); ++it)
    lines.push_back(*it);
  ASSERT_EQ(lines.size(), 2u) << out;
  EXPECT_EQ(lines[0][1].str(), "symmetrise");
  const double before = std::stod(lines[0][3]), after = std::stod(lines[0][4]);
  EXPECT_GT(before, 0.0);
  EXPECT_GT(after, 0.0) << out; // a design was made and scored
  EXPECT_NE(lines[0][2].str().find("symmetrize(keep="), std::string::npos) << out;
  EXPECT_GE(std::stoi(lines[0][6]), 1);
  // The mutation starts from the symmetrised design.
  EXPECT_NEAR(std::stod(lines[1][3]), after, 1e-3);
  EXPECT_GT(std::stod(lines[1][4]), 0.0);
  EXPECT_EQ(lines[1][1].str(), "mutate");
  EXPECT_NE(lines[1][2].str().find("mut"), std::string::npos) << out;
}

} // namespace
