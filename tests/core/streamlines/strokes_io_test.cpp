#include "core/streamlines/strokes_io.h"

#include "core/mesh/primitives.h"
#include "core/util/error.h"
#include "stroke_helpers.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

namespace stylevo {
namespace {

StrokeSet sampleStrokes(const Body& body) {
  StrokeSet set;
  set.symmetry = FieldSymmetry::Two;
  set.strokes.push_back(test::strokeAlong(
      body, Eigen::Vector3d(3, 0, 3), [](const Eigen::Vector3d&) { return Eigen::Vector3d(1, 0, 0.3); }, 8.0));
  set.strokes.push_back(test::strokeAlong(
      body, Eigen::Vector3d(2, 0, 8), [](const Eigen::Vector3d&) { return Eigen::Vector3d(0.2, 0, 1); }, 5.0));
  set.strokes[1].weight = 2.5;
  return set;
}

// Expects InputError whose message names `source` and contains `fault`.
template <typename F>
void expectInputError(F&& fn, const std::string& source, const std::string& fault) {
  try {
    fn();
    ADD_FAILURE() << "no exception; expected " << fault;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(source), std::string::npos) << what;
    EXPECT_NE(what.find(fault), std::string::npos) << what;
  }
}

TEST(StrokesIo, FileRoundTripIsExact) {
  const Body grid = makeGrid(12, 12, 1.0);
  const StrokeSet set = sampleStrokes(grid);
  ASSERT_GT(set.strokes[0].segments.size(), 5u);
  const std::string path = test::outputPath("strokes_roundtrip.json");
  writeStrokes(path, grid, set);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const StrokeSet back = readStrokes(path, grid);
  EXPECT_EQ(back.symmetry, FieldSymmetry::Two);
  ASSERT_EQ(back.strokes.size(), set.strokes.size());
  for (size_t s = 0; s < set.strokes.size(); ++s) {
    EXPECT_EQ(back.strokes[s].weight, set.strokes[s].weight);
    ASSERT_EQ(back.strokes[s].segments.size(), set.strokes[s].segments.size());
    for (size_t k = 0; k < set.strokes[s].segments.size(); ++k) {
      EXPECT_EQ(back.strokes[s].segments[k].face, set.strokes[s].segments[k].face);
      EXPECT_LT((back.strokes[s].segments[k].a - set.strokes[s].segments[k].a).norm(), 1e-15);
      EXPECT_LT((back.strokes[s].segments[k].b - set.strokes[s].segments[k].b).norm(), 1e-15);
    }
  }
  const nlohmann::json j = strokesToJson(grid, set);
  EXPECT_EQ(j["format"], "stylevo-streamlines");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["body"]["hash"], grid.fingerprint().hex());
  EXPECT_EQ(j["symmetry"], 2);
}

TEST(StrokesIo, EveryBadInputIsAnInputErrorNamingTheFault) {
  const Body grid = makeGrid(12, 12, 1.0);
  const StrokeSet set = sampleStrokes(grid);
  const nlohmann::json good = strokesToJson(grid, set);
  const std::string src = "test.json";
  auto bad = [&](const std::function<void(nlohmann::json&)>& edit, const std::string& fault) {
    nlohmann::json j = good;
    edit(j);
    expectInputError([&] { strokesFromJson(j, grid, src); }, src, fault);
  };
  // Another body.
  const Body other = makeGrid(12, 13, 1.0);
  expectInputError([&] { strokesFromJson(good, other, src); }, src, "another body");
  bad([](nlohmann::json& j) { j["body"]["hash"] = "0000000000000000"; }, "another body");
  // Faces and barycentrics.
  bad([&](nlohmann::json& j) { j["strokes"][0]["segments"][1][0]["face"] = grid.numFaces(); }, "out of range");
  bad([](nlohmann::json& j) { j["strokes"][0]["segments"][1][0]["face"] = -1; }, "out of range");
  bad([](nlohmann::json& j) { j["strokes"][0]["segments"][0][1]["bary"] = {0.5, 0.5, 0.2}; }, "convex combination");
  bad([](nlohmann::json& j) { j["strokes"][0]["segments"][0][1]["bary"] = {1.1, -0.1, 0.0}; }, "convex combination");
  bad(
      [](nlohmann::json& j) {
        j["strokes"][1]["segments"][0][1]["face"] = j["strokes"][1]["segments"][0][0]["face"].get<int>() + 1;
      },
      "different faces");
  // NaN / infinity.
  bad(
      [](nlohmann::json& j) {
        j["strokes"][0]["segments"][0][0]["bary"][0] = std::numeric_limits<double>::quiet_NaN();
      },
      "not a finite number");
  bad([](nlohmann::json& j) { j["strokes"][1]["weight"] = std::numeric_limits<double>::infinity(); }, "finite");
  // Missing keys.
  bad([](nlohmann::json& j) { j.erase("strokes"); }, "missing key \"strokes\"");
  bad([](nlohmann::json& j) { j.erase("body"); }, "missing key \"body\"");
  bad([](nlohmann::json& j) { j.erase("symmetry"); }, "missing key \"symmetry\"");
  bad([](nlohmann::json& j) { j["strokes"][0].erase("weight"); }, "stroke 0: missing key \"weight\"");
  bad([](nlohmann::json& j) { j["strokes"][0]["segments"][2][1].erase("bary"); }, "missing key \"bary\"");
  bad([](nlohmann::json& j) { j["body"].erase("hash"); }, "missing key \"hash\"");
  // Wrong types and values.
  bad([](nlohmann::json& j) { j["strokes"][0]["segments"][0][0]["face"] = "3"; }, "expected an integer");
  bad([](nlohmann::json& j) { j["strokes"][0]["segments"][0][0]["bary"] = "x"; }, "expected an array of 3");
  bad([](nlohmann::json& j) { j["strokes"][0]["segments"][0] = {1, 2, 3}; }, "two {face, bary} points");
  bad([](nlohmann::json& j) { j["strokes"] = 5; }, "expected an array");
  bad([](nlohmann::json& j) { j["strokes"][0]["weight"] = -1.0; }, "weight must be positive");
  bad([](nlohmann::json& j) { j["symmetry"] = 3; }, "neither 4 nor 2");
  bad([](nlohmann::json& j) { j["format"] = "stylevo-design"; }, "format");
  bad([](nlohmann::json& j) { j["version"] = 2; }, "unsupported version 2");
  expectInputError([&] { strokesFromJson(nlohmann::json::array(), grid, src); }, src, "expected a JSON object");
}

TEST(StrokesIo, FileFaultsNameTheFile) {
  const Body grid = makeGrid(6, 6, 1.0);
  const std::string missing = test::outputPath("no_such_strokes.json");
  expectInputError([&] { readStrokes(missing, grid); }, missing, "cannot open");
  const std::string broken = test::outputPath("broken_strokes.json");
  { std::ofstream(broken) << "{\"format\": \"stylevo-streamlines\", \"version\": 1, \"symmetry\": NaN}"; }
  expectInputError([&] { readStrokes(broken, grid); }, broken, "not valid JSON");
  const std::string unwritable = test::outputPath("no_such_dir/strokes.json");
  expectInputError([&] { writeStrokes(unwritable, grid, StrokeSet{}); }, unwritable, "cannot open");
}

} // namespace
} // namespace stylevo
