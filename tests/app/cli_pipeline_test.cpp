// stylevo-cli end to end on the default body: body info --default (anatomy included), body generate -> body info
// on the written OBJ (measurements and landmarks come back), score / panels / convert on a shipped exemplar, and
// field writing its outputs.
#include "support/cli_run.h"
#include "support/meshes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <string>

using stylevo::test::CliRun;
using stylevo::test::lastLine;
using stylevo::test::lineStarting;
using stylevo::test::runCli;

namespace {

const std::string kAssets = STYLEVO_ASSET_DIR;

nlohmann::json parseJson(const std::string& text) {
  const size_t at = text.find('{');
  if (at == std::string::npos) return nlohmann::json();
  return nlohmann::json::parse(text.substr(at), nullptr, false);
}

} // namespace

TEST(CliPipeline, DefaultBodyInfoReportsHeightDomainAndAnatomy) {
  const CliRun r = runCli("body info --default");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(lineStarting(r.out, "height:"), "height: 175.0 cm") << r.out;
  EXPECT_NE(lineStarting(r.out, "garment domain: full suit").find("5 boundary loops"), std::string::npos) << r.out;
  EXPECT_NE(lineStarting(r.out, "shoulder width D_s:"), "") << r.out;

  const CliRun j = runCli("body info --default --json");
  ASSERT_EQ(j.exitCode, 0) << j.out;
  const nlohmann::json info = parseJson(j.out);
  ASSERT_TRUE(info.is_object()) << j.out;
  EXPECT_NEAR(info["height_cm"].get<double>(), 175.0, 0.5);
  const auto& lm = info["anatomy"]["landmarks"];
  for (const char* name : {"crotch", "left_armpit", "right_armpit", "neck_base", "left_shoulder", "right_shoulder",
                           "left_wrist", "right_wrist", "left_ankle", "right_ankle"})
    ASSERT_TRUE(lm.contains(name)) << name;
  // Landmarks of a standing body: crotch below the armpits, armpits below the shoulders, mirrored in x.
  EXPECT_LT(lm["crotch"][1].get<double>(), lm["left_armpit"][1].get<double>());
  EXPECT_LT(lm["left_armpit"][1].get<double>(), lm["left_shoulder"][1].get<double>());
  EXPECT_NEAR(lm["left_wrist"][0].get<double>(), -lm["right_wrist"][0].get<double>(), 0.2);
  const double ds = info["anatomy"]["shoulder_width_cm"].get<double>();
  EXPECT_GT(ds, 30.0);
  EXPECT_LT(ds, 50.0);
}

TEST(CliPipeline, GeneratedBodyLoadsBackWithItsMeasurementsAndLandmarks) {
  const std::string obj = stylevo::test::outputPath("cli_female_160.obj");
  std::remove(obj.c_str());
  const CliRun g = runCli("body generate --preset female --height 160 --waist 70 -o \"" + obj + "\"");
  ASSERT_EQ(g.exitCode, 0) << g.out;
  ASSERT_TRUE(std::ifstream(obj).good());

  const CliRun r = runCli("body info \"" + obj + "\" --json");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json info = parseJson(r.out);
  ASSERT_TRUE(info.is_object()) << r.out;
  ASSERT_TRUE(info.contains("anatomy")) << r.out;
  const auto& m = info["anatomy"]["measurements"];
  EXPECT_NEAR(m["height"].get<double>(), 160.0, 0.5) << r.out;
  EXPECT_NEAR(m["waist"].get<double>(), 70.0, 0.02 * 70.0) << r.out;
  EXPECT_TRUE(info["anatomy"]["landmarks"].contains("crotch"));
}

TEST(CliPipeline, BodyGenerateRejectsImpossibleMeasurements) {
  const std::string obj = stylevo::test::outputPath("cli_bad_body.obj");
  std::remove(obj.c_str());
  const CliRun g = runCli("body generate --height -5 -o \"" + obj + "\"");
  EXPECT_NE(g.exitCode, 0) << g.out;
  EXPECT_NE(g.out.find("height"), std::string::npos) << g.out;
  EXPECT_FALSE(std::ifstream(obj).good()) << "no file may be written on bad input";
}

TEST(CliPipeline, ScoreOfAnExemplarIsAFitnessReport) {
  const CliRun r = runCli("score \"" + kAssets + "/designs/side_seams.json\"");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json s = parseJson(r.out);
  ASSERT_TRUE(s.is_object()) << r.out;
  const double f = s["F"].get<double>();
  EXPECT_GE(f, 0.0);
  EXPECT_LE(f, 10.0 * 2.0 / ((9.0 / 6.0) * std::sqrt(2.0 * M_PI)) + 1e-9); // at most the perfect score
  ASSERT_EQ(s["histogram"].size(), 10u);
  double sum = 0.0;
  for (const auto& h : s["histogram"]) sum += h.get<double>();
  EXPECT_NEAR(sum, 1.0, 1e-9);
  ASSERT_FALSE(s["curves"].empty());
  for (const auto& e : s["curves"]) {
    EXPECT_GE(e.get<double>(), 0.0);
    EXPECT_LE(e.get<double>(), M_PI / 4 + 1e-12);
  }
}

TEST(CliPipeline, PanelsAndOneRoundTripOfAnExemplar) {
  const std::string design = kAssets + "/designs/side_seams.json";
  const CliRun p = runCli("panels \"" + design + "\" --json");
  ASSERT_EQ(p.exitCode, 0) << p.out;
  const nlohmann::json panels = parseJson(p.out);
  ASSERT_TRUE(panels.is_object()) << p.out;

  const CliRun c = runCli("convert --roundtrips 1 \"" + design + "\"");
  ASSERT_EQ(c.exitCode, 0) << c.out;
  const std::regex last(
      R"(drift after 1 round trips: mean ([0-9.]+) cm, max ([0-9.]+) cm; panels ([0-9]+) -> ([0-9]+))");
  std::smatch m;
  const std::string line = lastLine(c.out);
  ASSERT_TRUE(std::regex_match(line, m, last)) << c.out;
  EXPECT_LE(std::stod(m[1]), std::stod(m[2]));
  EXPECT_LT(std::stod(m[1]), 1.0) << "one round trip moves curves by less than the band width on average";
}

TEST(CliPipeline, BadDesignFileIsAClearError) {
  const std::string bad = stylevo::test::outputPath("cli_bad_design.json");
  std::ofstream(bad) << "{\"format\": \"stylevo-design\", \"version\": 1, \"curves\": [[{\"face\": -3";
  for (const char* cmd : {"score", "panels", "convert --roundtrips 1"}) {
    const CliRun r = runCli(std::string(cmd) + " \"" + bad + "\"");
    EXPECT_EQ(r.exitCode, 1) << cmd << ": " << r.out;
    EXPECT_NE(r.out.find("cli_bad_design.json"), std::string::npos) << cmd << ": " << r.out;
  }
}

TEST(CliPipeline, FieldWritesFieldAndStreamlines) {
  const std::string field = stylevo::test::outputPath("cli_field.json");
  const std::string obj = stylevo::test::outputPath("cli_streamlines.obj");
  std::remove(field.c_str());
  std::remove(obj.c_str());
  const CliRun r = runCli("field -o \"" + field + "\" --obj \"" + obj + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::ifstream f(field);
  ASSERT_TRUE(f.good());
  const nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
  ASSERT_FALSE(j.is_discarded());
  std::ifstream o(obj);
  std::string line;
  int polylines = 0;
  while (std::getline(o, line)) polylines += line.rfind("l ", 0) == 0;
  EXPECT_GT(polylines, 20) << "traced streamlines as OBJ polylines";
}

TEST(CliPipeline, UnknownOrMisspeltFlagsAreUsageErrors) {
  const std::string design = kAssets + "/designs/side_seams.json";
  for (const std::string& cmd :
       std::vector<std::string>{"convert --roundtrip 100 \"" + design + "\"", "score --streamline x \"" + design + "\"",
                                "panels --jsn \"" + design + "\"", "body info --default --jason", "version --now",
                                "exemplars --out /tmp/x", "field --rebuilt"}) {
    const CliRun r = runCli(cmd);
    EXPECT_EQ(r.exitCode, 2) << cmd << ": " << r.out;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd << ": " << r.out;
  }
  const CliRun missing = runCli("convert --roundtrips");
  EXPECT_EQ(missing.exitCode, 2) << missing.out;
  const CliRun help = runCli("convert --help");
  EXPECT_EQ(help.exitCode, 0) << help.out;
  EXPECT_NE(help.out.find("--roundtrips"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--preset"), std::string::npos) << "every body command takes the body options";
}

TEST(CliPipeline, ScoreOnAnotherGeneratedBodyUsesItsOwnSurface) {
  // The generated bodies share one connectivity, so a design of the default body scores on the female preset too,
  // with its own field and sagittal plane.
  const std::string design = kAssets + "/designs/side_seams.json";
  const CliRun male = runCli("score \"" + design + "\"");
  const CliRun female = runCli("score --preset female --garment full_suit \"" + design + "\"");
  ASSERT_EQ(male.exitCode, 0) << male.out;
  ASSERT_EQ(female.exitCode, 0) << female.out;
  const double lm = parseJson(male.out)["total_length_cm"].get<double>();
  const double lf = parseJson(female.out)["total_length_cm"].get<double>();
  EXPECT_LT(lf, lm) << "the female preset (165 cm) is smaller than the male one (175 cm)";
  const CliRun clash = runCli("score --body x.obj --preset female \"" + design + "\"");
  EXPECT_EQ(clash.exitCode, 1) << clash.out;
  EXPECT_NE(clash.out.find("--body"), std::string::npos) << clash.out;
}
