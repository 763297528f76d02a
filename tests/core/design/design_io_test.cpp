#include "core/design/design_io.h"

#include "core/util/error.h"
#include "design_fixtures.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace stylevo {
namespace {

using json = nlohmann::json;

class DesignIo : public ::testing::Test {
protected:
  Body sphere = makeSphere(10.0, 1.0);
  Design design() const {
    Design d;
    d.name = "x on a sphere";
    d.curves = CurveNetwork::fromPolylines(sphere, test::sphereX(sphere));
    DesignField f(sphere.numVertices());
    for (int v = 0; v < f.size(); ++v) f[v] = 0.5 * v - 3.0;
    d.field = f;
    d.fitness = 3.25;
    d.lineage.parents = {"gen3/7", "gen3/2"};
    d.lineage.operators = {"crossover", "symmetrize"};
    d.lineage.generation = 4;
    return d;
  }
  std::string writeJson(const json& j, const std::string& name) const {
    const std::string p = test::outputPath(name);
    std::ofstream(p) << j.dump();
    return p;
  }
  // Expects readDesign to throw an InputError naming the file and containing `fault`.
  void expectFault(const json& j, const std::string& fault) const {
    const std::string p = writeJson(j, "bad_design.json");
    try {
      readDesign(p, sphere);
      ADD_FAILURE() << "no error for " << fault;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fault), std::string::npos) << e.what();
    }
  }
};

TEST_F(DesignIo, RoundTripKeepsEverything) {
  const Design d = design();
  const std::string p = test::outputPath("design_roundtrip.json");
  writeDesign(p, d, sphere);
  const Design r = readDesign(p, sphere);
  EXPECT_EQ(r.name, d.name);
  ASSERT_EQ(r.curves.numCurves(), d.curves.numCurves());
  EXPECT_EQ(r.curves.numJunctions(), 2);
  for (int c = 0; c < d.curves.numCurves(); ++c) {
    ASSERT_EQ(r.curves.curves[c].segments.size(), d.curves.curves[c].segments.size());
    for (size_t s = 0; s < d.curves.curves[c].segments.size(); ++s) {
      EXPECT_EQ(r.curves.curves[c].segments[s].face, d.curves.curves[c].segments[s].face);
      EXPECT_LT((r.curves.curves[c].segments[s].a - d.curves.curves[c].segments[s].a).norm(), 1e-12);
      EXPECT_LT((r.curves.curves[c].segments[s].b - d.curves.curves[c].segments[s].b).norm(), 1e-12);
    }
  }
  ASSERT_TRUE(r.field.has_value());
  EXPECT_LT((*r.field - *d.field).cwiseAbs().maxCoeff(), 1e-12);
  ASSERT_TRUE(r.fitness.has_value());
  EXPECT_DOUBLE_EQ(*r.fitness, 3.25);
  EXPECT_EQ(r.lineage.parents, d.lineage.parents);
  EXPECT_EQ(r.lineage.operators, d.lineage.operators);
  EXPECT_EQ(r.lineage.generation, 4);
  EXPECT_TRUE(readDesignFingerprint(p).sameConnectivity(sphere.fingerprint()));
}

TEST_F(DesignIo, OptionalPartsMayBeAbsent) {
  Design d = design();
  d.field.reset();
  d.fitness.reset();
  json j = designToJson(d, sphere);
  EXPECT_TRUE(j["fitness"].is_null());
  EXPECT_FALSE(j.contains("field"));
  const Design r = readDesign(writeJson(j, "design_minimal.json"), sphere);
  EXPECT_FALSE(r.field.has_value());
  EXPECT_FALSE(r.fitness.has_value());
}

TEST_F(DesignIo, WriteIsAtomicAndLeavesNoTemporaryFile) {
  const std::string p = test::outputPath("design_atomic.json");
  writeDesign(p, design(), sphere);
  writeDesign(p, design(), sphere); // overwrite
  EXPECT_NO_THROW(readDesign(p, sphere));
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(p).parent_path()))
    EXPECT_EQ(entry.path().filename().string().rfind("design_atomic.json.tmp", 0), std::string::npos) << entry.path();
  EXPECT_THROW(writeDesign("/nonexistent_dir/x/design.json", design(), sphere), InputError);
}

TEST_F(DesignIo, RejectsAnotherBody) {
  const Body other = makeSphere(10.0, 0.6);
  const std::string p = test::outputPath("design_other_body.json");
  writeDesign(p, design(), sphere);
  try {
    readDesign(p, other);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another body"), std::string::npos) << e.what();
  }
  json j = designToJson(design(), sphere);
  j["body"]["hash"] = "0123456789abcdef";
  expectFault(j, "another body");
}

TEST_F(DesignIo, RejectsEveryKindOfBadInput) {
  const json good = designToJson(design(), sphere);
  auto with = [&](auto edit) {
    json j = good;
    edit(j);
    return j;
  };
  expectFault(with([](json& j) { j["curves"][0]["segments"][0][0]["face"] = 1 << 30; }), "out of range");
  expectFault(with([](json& j) { j["curves"][0]["segments"][0][0]["face"] = -1; }), "out of range");
  expectFault(with([](json& j) {
                j["curves"][0]["segments"][0][0]["bary"] = {0.7, 0.7, -0.4};
              }),
              "not a convex combination");
  expectFault(with([](json& j) {
                j["curves"][0]["segments"][0][0]["bary"] = {0.5, 0.5, 0.5};
              }),
              "not a convex combination");
  expectFault(with([](json& j) { j["curves"][0]["segments"][0][0]["bary"] = {0.5, 0.5}; }), "not 3");
  expectFault(with([](json& j) { j["curves"][0]["segments"][0][0]["bary"][1] = nullptr; }), "not a number");
  expectFault(with([](json& j) { j["field"][5] = nullptr; }), "field[5]");
  expectFault(with([](json& j) { j["field"].erase(0); }), "values for");
  expectFault(with([](json& j) { j["fitness"] = "high"; }), "fitness");
  expectFault(with([](json& j) { j.erase("curves"); }), "\"curves\"");
  expectFault(with([](json& j) { j.erase("body"); }), "\"body\"");
  expectFault(with([](json& j) { j.erase("lineage"); }), "lineage");
  expectFault(with([](json& j) { j["lineage"]["generation"] = "one"; }), "lineage.generation");
  expectFault(with([](json& j) { j["format"] = "something-else"; }), "format");
  expectFault(with([](json& j) { j["version"] = 7; }), "version 7");
  expectFault(with([](json& j) { j["curves"][0]["segments"][0][1]["face"] = 0; }), "different faces");
  expectFault(with([](json& j) { j["curves"][0] = json::object(); }), "segments");
  expectFault(with([](json& j) { j["curves"][0]["segments"] = json::array(); }), "no segments");
  expectFault(with([](json& j) { j["curves"] = 3; }), "not an array");
  // NaN cannot be written as JSON; a file that spells it is not valid JSON.
  const std::string nanPath = test::outputPath("design_nan.json");
  std::ofstream(nanPath) << "{\"format\": \"stylevo-design\", \"version\": 1, \"fitness\": NaN}";
  EXPECT_THROW(readDesign(nanPath, sphere), InputError);
  EXPECT_THROW(readDesign(test::outputPath("does_not_exist.json"), sphere), InputError);
}

TEST_F(DesignIo, ShuffledSegmentsAreRejectedAsDisconnected) {
  json j = designToJson(design(), sphere);
  auto& segs = j["curves"][0]["segments"];
  ASSERT_GT(segs.size(), 4u);
  std::swap(segs[1], segs[3]);
  expectFault(j, "does not start where");
}

} // namespace
} // namespace stylevo
