// Anatomy of loaded bodies: generated bodies written re-posed (Z up, metres, shuffled vertex order) as OBJ and
// glTF, loaded with loadBody, detected; landmarks, regions and the frame must come back. Also the shared real
// body (skipped when absent), manual landmarks from JSON, and failures that name the landmark.
#include "core/anatomy/anatomy.h"
#include "core/anatomy/anatomy_report.h"
#include "core/anatomy/garment_domain.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/primitives.h"
#include "core/util/error.h"
#include "support/bodies.h"
#include "support/body_variants.h"
#include "support/meshes.h"
#include "support/reposed_obj.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <random>
#include <unordered_map>

namespace stylevo {
namespace {

using test::repose;
using test::writeReposedObj;
std::vector<int> shuffled(int n) {
  return test::shuffled(n, 12345);
}

std::string base64(const std::vector<unsigned char>& data) {
  static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    unsigned v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    out += tbl[(v >> 18) & 63];
    out += tbl[(v >> 12) & 63];
    out += tbl[(v >> 6) & 63];
    out += tbl[v & 63];
  }
  if (i < data.size()) {
    unsigned v = data[i] << 16;
    if (i + 1 < data.size()) v |= data[i + 1] << 8;
    out += tbl[(v >> 18) & 63];
    out += tbl[(v >> 12) & 63];
    out += i + 1 < data.size() ? tbl[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

void writeReposedGltf(const Body& b, const std::vector<int>& perm, const std::string& path) {
  std::vector<int> inv(perm.size());
  for (size_t i = 0; i < perm.size(); ++i) inv[static_cast<size_t>(perm[i])] = static_cast<int>(i);
  std::vector<unsigned char> buf;
  auto put = [&](const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    buf.insert(buf.end(), c, c + n);
  };
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  for (int i : perm) {
    Eigen::Vector3f p = repose(b.positions().row(i).transpose()).cast<float>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    put(p.data(), 12);
  }
  const size_t posBytes = buf.size();
  for (int t = 0; t < b.numFaces(); ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t v = static_cast<std::uint32_t>(inv[static_cast<size_t>(b.faces()(t, k))]);
      put(&v, 4);
    }
  nlohmann::json j;
  j["asset"] = {{"version", "2.0"}};
  j["scene"] = 0;
  j["scenes"] = nlohmann::json::array({nlohmann::json{{"nodes", {0}}}});
  j["nodes"] = nlohmann::json::array({nlohmann::json{{"mesh", 0}}});
  nlohmann::json prim;
  prim["attributes"] = {{"POSITION", 0}};
  prim["indices"] = 1;
  prim["mode"] = 4;
  nlohmann::json mesh;
  mesh["primitives"] = nlohmann::json::array({prim});
  j["meshes"] = nlohmann::json::array({mesh});
  j["buffers"] = {{{"byteLength", buf.size()}, {"uri", "data:application/octet-stream;base64," + base64(buf)}}};
  j["bufferViews"] = {
      {{"buffer", 0}, {"byteOffset", 0}, {"byteLength", posBytes}, {"target", 34962}},
      {{"buffer", 0}, {"byteOffset", posBytes}, {"byteLength", buf.size() - posBytes}, {"target", 34963}}};
  j["accessors"] = {{{"bufferView", 0},
                     {"componentType", 5126},
                     {"count", perm.size()},
                     {"type", "VEC3"},
                     {"min", {lo.x(), lo.y(), lo.z()}},
                     {"max", {hi.x(), hi.y(), hi.z()}}},
                    {{"bufferView", 1}, {"componentType", 5125}, {"count", 3 * b.numFaces()}, {"type", "SCALAR"}}};
  std::ofstream(path) << j.dump();
}

// Original vertex of each loaded vertex, by position (undoing the loader's normalisation).
std::vector<int> matchVertices(const Body& original, const LoadedBody& loaded, double tol) {
  const auto& nr = loaded.report.normalization;
  std::unordered_map<long long, std::vector<int>> grid;
  auto key = [](const Eigen::Vector3d& p) {
    auto q = [](double x) { return static_cast<long long>(std::floor(x / 2.0)) & 0xfffff; };
    return (q(p.x()) << 40) | (q(p.y()) << 20) | q(p.z());
  };
  for (int i = 0; i < original.numVertices(); ++i) grid[key(original.positions().row(i).transpose())].push_back(i);
  std::vector<int> match(static_cast<size_t>(loaded.body.numVertices()), -1);
  for (int v = 0; v < loaded.body.numVertices(); ++v) {
    Eigen::Vector3d q = loaded.body.positions().row(v).transpose();
    Eigen::Vector3d file = nr.rotation.transpose() * q / nr.scale;               // back to file coordinates
    Eigen::Vector3d cm = Eigen::Vector3d(file.x(), file.z(), -file.y()) * 100.0; // undo repose
    double best = tol;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(key(cm + 2.0 * Eigen::Vector3d(dx, dy, dz)));
          if (it == grid.end()) continue;
          for (int i : it->second) {
            double d = (original.positions().row(i).transpose() - cm).norm();
            if (d < best) {
              best = d;
              match[static_cast<size_t>(v)] = i;
            }
          }
        }
  }
  return match;
}

void checkRoundTrip(const DefaultBody& src, const std::string& path, double tol) {
  LoadedBody loaded = loadBody(path);
  ASSERT_EQ(loaded.body.numVertices(), src.body.numVertices());
  std::vector<int> match = matchVertices(src.body, loaded, tol);
  for (int m : match) ASSERT_GE(m, 0);
  Anatomy a = detectAnatomy(loaded.body);
  const auto& nr = loaded.report.normalization;
  auto toOriginal = [&](const Eigen::Vector3d& q) {
    Eigen::Vector3d file = nr.rotation.transpose() * q / nr.scale;
    return Eigen::Vector3d(Eigen::Vector3d(file.x(), file.z(), -file.y()) * 100.0);
  };
  auto dirToOriginal = [&](const Eigen::Vector3d& d) {
    Eigen::Vector3d file = nr.rotation.transpose() * d;
    return Eigen::Vector3d(file.x(), file.z(), -file.y());
  };
  EXPECT_GT(dirToOriginal(a.up).dot(Eigen::Vector3d::UnitY()), 0.99);
  EXPECT_GT(dirToOriginal(a.front).dot(Eigen::Vector3d::UnitZ()), 0.99);
  EXPECT_GT(dirToOriginal(a.left).dot(Eigen::Vector3d::UnitX()), 0.99);
  for (const auto& n : landmarkNames()) {
    Eigen::Vector3d got = toOriginal(landmarkByName(a.landmarks, n).position);
    Eigen::Vector3d want = landmarkByName(src.anatomy.landmarks, n).position;
    // wrists and ankles are the narrowest limb sections when detected, the joint planes when generated
    const double lmTol = (n.find("wrist") != std::string::npos || n.find("ankle") != std::string::npos) ? 4.0 : 3.0;
    EXPECT_LT((got - want).norm(), lmTol)
        << n << " detected at " << got.transpose() << ", generated at " << want.transpose();
  }
  EXPECT_NEAR(a.shoulderWidth, src.anatomy.shoulderWidth, 2.0);
  // regions: level 2 nearly everywhere, level 3 mostly (boundaries may shift by a few cm)
  int same2 = 0, same3 = 0;
  for (int v = 0; v < loaded.body.numVertices(); ++v) {
    Region r = a.vertexRegion[static_cast<size_t>(v)];
    Region o = src.anatomy.vertexRegion[static_cast<size_t>(match[static_cast<size_t>(v)])];
    same2 += level2(r) == level2(o);
    same3 += r == o;
  }
  EXPECT_GT(same2, 0.95 * loaded.body.numVertices());
  EXPECT_GT(same3, 0.88 * loaded.body.numVertices());
  // sagittal plane: x = 0 of the original; the mirror map is nearly an involution
  Eigen::Vector3d n = dirToOriginal(a.sagittalPlane.head<3>());
  EXPECT_GT(n.dot(Eigen::Vector3d::UnitX()), 0.999);
  double worst = 0;
  for (int v = 0; v < loaded.body.numVertices(); v += 7) {
    Eigen::Vector3d p = loaded.body.positions().row(v).transpose();
    Eigen::Vector3d m = loaded.body.position(a.mirror[static_cast<size_t>(v)]);
    Eigen::Vector3d po = toOriginal(p), mo = toOriginal(m);
    worst = std::max(worst, (Eigen::Vector3d(-po.x(), po.y(), po.z()) - mo).norm());
  }
  EXPECT_LT(worst, 0.5);
  // measurements close to the generated body's
  BodyMeasurements got = measureBody(loaded.body, a), want = measureBody(src.body, src.anatomy);
  EXPECT_NEAR(got.chest, want.chest, 0.02 * want.chest);
  EXPECT_NEAR(got.waist, want.waist, 0.02 * want.waist);
  EXPECT_NEAR(got.hip, want.hip, 0.02 * want.hip);
  EXPECT_NEAR(got.height, want.height, 0.5);
  // its garment domain: cut through faces along the planes, 5 loops
  GarmentDomain d = makeGarmentDomain(loaded.body, a, GarmentKind::FullSuit);
  EXPECT_EQ(countBoundaryLoops(d.surface), 5);
  EXPECT_NEAR(d.surface.totalArea(), src.domain.surface.totalArea(), 0.05 * src.domain.surface.totalArea());
  for (int v = 0; v < d.surface.numVertices(); v += 11)
    EXPECT_LT(
        (loaded.body.position(d.vertexToBodyPoint[static_cast<size_t>(v)]) - d.surface.positions().row(v).transpose())
            .norm(),
        1e-6);
}

TEST(AnatomyDetect, ReposedGeneratedObjComesBack) {
  for (BodyPreset p : {BodyPreset::Male, BodyPreset::Female}) {
    SCOPED_TRACE(presetName(p));
    const DefaultBody& src = test::testBody(p);
    const std::string path = test::outputPath(std::string("reposed_") + presetName(p) + ".obj");
    writeReposedObj(src.body, shuffled(src.body.numVertices()), path);
    checkRoundTrip(src, path, 1e-6);
  }
}

TEST(AnatomyDetect, ReposedGeneratedGltfComesBack) {
  const DefaultBody& src = test::defaultBody();
  const std::string path = test::outputPath("reposed_male.gltf");
  writeReposedGltf(src.body, shuffled(src.body.numVertices()), path);
  checkRoundTrip(src, path, 1e-3);
}

TEST(AnatomyDetect, ManualLandmarksFromJson) {
  const DefaultBody& src = test::defaultBody();
  const std::string path = test::outputPath("landmarks.json");
  writeLandmarksJson(path, src.anatomy.landmarks);
  Landmarks l = readLandmarksJson(path, src.body);
  for (const auto& n : landmarkNames())
    EXPECT_LT((landmarkByName(l, n).position - landmarkByName(src.anatomy.landmarks, n).position).norm(), 1e-6) << n;
  AnatomyOptions o;
  o.landmarks = PartialLandmarks::of(l);
  Anatomy a = detectAnatomy(src.body, o);
  EXPECT_NEAR(a.shoulderWidth, src.anatomy.shoulderWidth, 1e-6);
  // a landmark missing from the file is named
  std::ofstream(path) << R"({"units":"cm","landmarks":{"crotch":[0,80,0]}})";
  try {
    readLandmarksJson(path, src.body);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("left_armpit"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "not json";
  EXPECT_THROW(readLandmarksJson(path, src.body), InputError);
}

TEST(AnatomyDetect, PartialLandmarksJson) {
  const DefaultBody& src = test::defaultBody();
  PartialLandmarks some;
  some["crotch"] = src.anatomy.landmarks.crotch;
  some["left_wrist"] = src.anatomy.landmarks.leftWrist;
  const std::string path = test::outputPath("partial_landmarks.json");
  writeLandmarksJson(path, some);
  const PartialLandmarks back = readPartialLandmarksJson(path, src.body);
  EXPECT_EQ(back.count(), 2);
  ASSERT_TRUE(back["left_wrist"].has_value());
  EXPECT_LT((back["left_wrist"]->position - src.anatomy.landmarks.leftWrist.position).norm(), 1e-6);
  EXPECT_FALSE(back["right_wrist"].has_value());
  EXPECT_EQ(readLandmarkPositions(path).size(), 2u);
  // the strict reader still wants them all
  EXPECT_THROW(readLandmarksJson(path, src.body), InputError);
  // an unknown name or a bad point is refused, naming the file and the landmark
  std::ofstream(path) << R"({"units":"cm","landmarks":{"left_elbow":[0,80,0]}})";
  try {
    readPartialLandmarksJson(path, src.body);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("left_elbow"), std::string::npos) << e.what();
  }
  std::ofstream(path) << R"({"units":"cm","landmarks":{"crotch":[0,"x",0]}})";
  EXPECT_THROW(readLandmarkPositions(path), InputError);
}

// A body without its left hand (capped stump): the arm does not narrow before its end, so the left wrist is missing
// with the reason, and every other landmark is still found (within 3 cm of the generator's) and plausible. Given by
// hand, the wrist completes the anatomy: detection keeps it and finds the rest.
TEST(AnatomyDetect, GivenLandmarkCompletesAFailedDetection) {
  const DefaultBody& src = test::defaultBody();
  const Body body = test::withoutRegions(src.body, src.anatomy.vertexRegion, {Region::LeftHand}, true, "no_left_hand");
  const LandmarkSearch s = searchLandmarks(body);
  ASSERT_TRUE(s.error.empty()) << s.error;
  for (const LandmarkStatus& st : s.status) {
    if (st.name == "left_wrist") {
      EXPECT_NE(st.source, LandmarkSource::Detected) << st.fault;
      EXPECT_FALSE(st.fault.empty());
      continue;
    }
    EXPECT_EQ(st.source, LandmarkSource::Detected) << st.name << ": " << st.fault;
    ASSERT_TRUE(st.landmark) << st.name;
    EXPECT_LT((st.landmark->position - landmarkByName(src.anatomy.landmarks, st.name).position).norm(), 3.0) << st.name;
    EXPECT_GT(st.confidence, 0.0) << st.name;
  }
  try {
    completeSearch(body, s); // what detectAnatomy(body) does after the search
    FAIL() << "expected the left wrist's failure";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("left_wrist"), std::string::npos) << e.what();
  }
  AnatomyOptions o;
  o.landmarks["left_wrist"] = src.anatomy.landmarks.leftWrist;
  const LandmarkSearch g = searchLandmarks(body, o);
  EXPECT_EQ(g.status[static_cast<size_t>(landmarkIndex("left_wrist"))].source, LandmarkSource::Given);
  ASSERT_TRUE(g.complete()) << g.faults();
  const Anatomy a = completeSearch(body, g);
  EXPECT_NEAR(a.shoulderWidth, src.anatomy.shoulderWidth, 2.0);
  EXPECT_LT((a.landmarks.leftWrist.position - src.anatomy.landmarks.leftWrist.position).norm(), 1e-6);
  const GarmentDomain dom = makeGarmentDomain(body, a, GarmentKind::FullSuit);
  EXPECT_EQ(countBoundaryLoops(dom.surface), 5);
}

TEST(AnatomyDetect, FailureNamesTheLandmark) {
  Body sphere = makeSphere(20.0, 2.0);
  AnatomyOptions o;
  o.up = Eigen::Vector3d::UnitY();
  o.front = Eigen::Vector3d::UnitZ();
  try {
    detectAnatomy(sphere, o);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("crotch"), std::string::npos) << e.what();
  }
}

TEST(AnatomyDetect, SharedRealBody) {
  const std::string path = test::sharedBodyPath();
  if (path.empty()) GTEST_SKIP() << "../shared/bodies is absent";
  LoadedBody loaded = loadBody(path);
  Anatomy a = detectAnatomy(loaded.body);
  const Body& b = loaded.body;
  EXPECT_GT(a.up.dot(Eigen::Vector3d::UnitY()), 0.99);
  EXPECT_GT(a.front.dot(Eigen::Vector3d::UnitZ()), 0.99);
  BodyMeasurements m = measureBody(b, a);
  // GarmentCode mean male: 178.9 cm, bust 102.8, waist 89, hips 102.9, shoulder_w 38.5, arm 56.8
  EXPECT_NEAR(m.height, 178.9, 1.0);
  EXPECT_NEAR(m.chest, 102.8, 0.06 * 102.8);
  EXPECT_NEAR(m.waist, 89.0, 0.08 * 89.0);
  EXPECT_NEAR(m.hip, 102.9, 0.06 * 102.9);
  // GarmentCode's shoulder_w is its own definition (README): a sanity check. The shoulder points are taken in the
  // coronal section through the arm roots (their depth, not the whole arm's, whose hand reaches forward), where the
  // top contour runs out further before it turns down over the deltoid: D_s 43.5 cm (0.24 x height).
  EXPECT_NEAR(a.shoulderWidth, 38.5, 5.5);
  EXPECT_NEAR(m.armLength, 56.8, 5.0);
  EXPECT_GT(a.landmarks.crotch.position.y() - a.floor, 0.40 * m.height);
  EXPECT_LT(a.landmarks.crotch.position.y() - a.floor, 0.50 * m.height);
  std::map<RegionGroup, int> groups;
  for (Region r : a.vertexRegion) groups[level2(r)]++;
  EXPECT_EQ(groups.size(), static_cast<size_t>(kRegionGroupCount));
  GarmentDomain d = makeGarmentDomain(b, a, GarmentKind::FullSuit);
  EXPECT_EQ(countBoundaryLoops(d.surface), 5);
  std::cout << anatomyReportJson(b, a).dump(1) << "\n";
}

} // namespace
} // namespace stylevo
