// stylevo-cli body info: the printed report (height line, units, counts), --json, --units, --remesh, --group, and
// the exit code and message on bad input.
#include "core/mesh/mesh_loader.h"
#include "core/mesh/primitives.h"
#include "support/cli_run.h"
#include "support/meshes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

using namespace stylevo;
using stylevo::test::CliRun;
using stylevo::test::lineStarting;
using stylevo::test::runCli;

namespace {

// A 170 cm tall closed figure written in metres, Y up.
std::string writeFigure(const std::string& name) {
  const Body s = makeIcosphere(1.0, 3);
  Eigen::MatrixX3d P = s.positions();
  for (int i = 0; i < P.rows(); ++i) {
    const double t = (P(i, 1) + 1.0) / 2.0;
    const double w = 0.25 - 0.15 * t;
    P.row(i) = Eigen::RowVector3d(w * P(i, 0), 1.7 * t, 0.6 * w * P(i, 2));
  }
  const std::string path = test::outputPath(name);
  saveObj(Body(P, s.faces(), "figure"), path);
  return path;
}

} // namespace

TEST(CliBodyInfo, PrintsHeightUnitsAndCounts) {
  const std::string path = writeFigure("cli_figure.obj");
  const CliRun r = runCli("body info \"" + path + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(lineStarting(r.out, "height:"), "height: 170.0 cm") << r.out;
  EXPECT_EQ(lineStarting(r.out, "units:").rfind("units: m (detected)", 0), 0u) << r.out;
  EXPECT_EQ(lineStarting(r.out, "vertices:"), "vertices: 642") << r.out;
  EXPECT_EQ(lineStarting(r.out, "faces:"), "faces: 1280") << r.out;
  EXPECT_EQ(lineStarting(r.out, "components:"), "components: 1") << r.out;
  EXPECT_EQ(lineStarting(r.out, "boundary loops:"), "boundary loops: 0") << r.out;
  EXPECT_NE(lineStarting(r.out, "bounding box:"), "") << r.out;
  EXPECT_EQ(lineStarting(r.out, "fixed:"), "fixed: nothing") << r.out;

  const CliRun cm = runCli("body info \"" + path + "\" --units cm");
  ASSERT_EQ(cm.exitCode, 0) << cm.out;
  EXPECT_EQ(lineStarting(cm.out, "height:"), "height: 1.7 cm") << cm.out;
  EXPECT_NE(lineStarting(cm.out, "warning:"), "") << cm.out;
}

TEST(CliBodyInfo, JsonAndRemesh) {
  const std::string path = writeFigure("cli_figure_json.obj");
  const CliRun r = runCli("body info \"" + path + "\" --json --remesh 3");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("height_cm").get<double>(), 170.0, 0.5);
  EXPECT_EQ(j.at("unit").get<std::string>(), "m");
  EXPECT_EQ(j.at("up_axis").get<std::string>(), "+Y");
  EXPECT_TRUE(j.at("remeshed").get<bool>());
  EXPECT_NEAR(j.at("mean_edge_cm").get<double>(), 3.0, 0.3);
  EXPECT_EQ(j.at("boundary_loops").get<int>(), 0);
  EXPECT_EQ(j.at("file").at("vertices").get<int>(), 642);
  EXPECT_GT(j.at("vertices").get<int>(), 642);
  EXPECT_TRUE(j.at("fixed").is_object());
}

TEST(CliBodyInfo, GroupsAndBadInput) {
  const std::string groups = test::outputPath("cli_groups.obj");
  {
    std::ofstream out(groups);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\ng body\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  }
  const CliRun ok = runCli("body info \"" + groups + "\" --group body");
  EXPECT_EQ(ok.exitCode, 0) << ok.out;
  EXPECT_NE(ok.out.find("groups: body (4)"), std::string::npos) << ok.out;
  const CliRun missingGroup = runCli("body info \"" + groups + "\" --group arms");
  EXPECT_NE(missingGroup.exitCode, 0);
  EXPECT_NE(missingGroup.out.find("no group 'arms'"), std::string::npos) << missingGroup.out;

  const std::string missing = test::outputPath("cli_missing.obj");
  const CliRun m = runCli("body info \"" + missing + "\"");
  EXPECT_EQ(m.exitCode, 1);
  EXPECT_NE(m.out.find(missing), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("error"), std::string::npos) << m.out;

  const std::string bad = test::outputPath("cli_bad.obj");
  {
    std::ofstream out(bad);
    out << "v 0 0 0\nv 1 zz 0\nv 0 1 0\nf 1 2 3\n";
  }
  const CliRun b = runCli("body info \"" + bad + "\"");
  EXPECT_EQ(b.exitCode, 1);
  EXPECT_NE(b.out.find(bad + ": line 2: malformed number 'zz'"), std::string::npos) << b.out;

  EXPECT_NE(runCli("body info").exitCode, 0);
  EXPECT_NE(runCli("body info \"" + groups + "\" --units furlong").exitCode, 0);
  EXPECT_NE(runCli("body info \"" + groups + "\" --remesh abc").exitCode, 0);
}

TEST(CliBodyInfo, SharedRealBody) {
  const std::string path = test::sharedBodyPath();
  if (path.empty()) GTEST_SKIP() << "shared body absent";
  const CliRun r = runCli("body info \"" + path + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(lineStarting(r.out, "height:"), "height: 178.9 cm") << r.out;
  EXPECT_EQ(lineStarting(r.out, "up axis:"), "up axis: +Y, front axis: +Z") << r.out;
}
