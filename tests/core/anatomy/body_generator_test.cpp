// The measured body generator: measurements reproduced, watertight manifold template shared by every size,
// exact left<->right map, regions.
#include "core/anatomy/anatomy_report.h"
#include "core/anatomy/body_generator.h"
#include "core/util/error.h"
#include "support/bodies.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace stylevo {
namespace {

using test::BodySize;

void expectMeasured(const BodyMeasurements& want, const BodyMeasurements& got, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_NEAR(got.height, want.height, 0.5);
  EXPECT_NEAR(got.chest, want.chest, 0.02 * want.chest);
  EXPECT_NEAR(got.waist, want.waist, 0.02 * want.waist);
  EXPECT_NEAR(got.hip, want.hip, 0.02 * want.hip);
  EXPECT_NEAR(got.thigh, want.thigh, 0.02 * want.thigh);
  EXPECT_NEAR(got.neck, want.neck, 0.02 * want.neck);
  EXPECT_NEAR(got.shoulderWidth, want.shoulderWidth, 0.02 * want.shoulderWidth);
  EXPECT_NEAR(got.armLength, want.armLength, 0.02 * want.armLength);
  EXPECT_NEAR(got.inseam, want.inseam, 0.02 * want.inseam);
}

int connectedComponents(const Body& b) {
  std::vector<int> comp(static_cast<size_t>(b.numFaces()), -1);
  int n = 0;
  for (int f0 = 0; f0 < b.numFaces(); ++f0) {
    if (comp[static_cast<size_t>(f0)] >= 0) continue;
    std::vector<int> q{f0};
    comp[static_cast<size_t>(f0)] = n;
    for (size_t h = 0; h < q.size(); ++h)
      for (int k = 0; k < 3; ++k) {
        int g = b.faceAdjacency()(q[h], k);
        if (g >= 0 && comp[static_cast<size_t>(g)] < 0) {
          comp[static_cast<size_t>(g)] = n;
          q.push_back(g);
        }
      }
    ++n;
  }
  return n;
}

TEST(BodyGenerator, PresetsReproduceTheirMeasurements) {
  for (BodyPreset p : {BodyPreset::Male, BodyPreset::Female}) {
    const DefaultBody& b = test::testBody(p, BodySize::Medium);
    BodyMeasurements got = measureBody(b.body, b.anatomy);
    expectMeasured(b.measurements, got, presetName(p));
  }
}

TEST(BodyGenerator, OtherSizesReproduceTheirMeasurements) {
  for (auto [p, s] : {std::pair{BodyPreset::Female, BodySize::Small}, std::pair{BodyPreset::Male, BodySize::Large}}) {
    const DefaultBody& b = test::testBody(p, s);
    expectMeasured(b.measurements, measureBody(b.body, b.anatomy),
                   presetName(p) + " size " + std::to_string(static_cast<int>(s)));
  }
}

TEST(BodyGenerator, CustomMeasurementsAreHit) {
  BodyMeasurements m = presetMeasurements(BodyPreset::Female);
  m.height = 172;
  m.chest = 88;
  m.waist = 70;
  m.hip = 100;
  m.thigh = 58;
  m.inseam = 79;
  GeneratedBody g = BodyGenerator::shared().generate(m);
  expectMeasured(m, g.measured, "custom female");
  expectMeasured(m, measureBody(g.body, g.anatomy), "custom female, measured again");
}

TEST(BodyGenerator, WatertightManifoldAtEverySize) {
  for (auto [p, s] : {std::pair{BodyPreset::Male, BodySize::Medium}, std::pair{BodyPreset::Female, BodySize::Small},
                      std::pair{BodyPreset::Male, BodySize::Large}}) {
    const Body& b = test::testBody(p, s).body; // Body's constructor rejects non-manifold meshes
    EXPECT_FALSE(b.hasBoundary());
    EXPECT_EQ(connectedComponents(b), 1);
    // closed orientable genus-0 surface: V - E + F = 2, with E = 3F/2
    EXPECT_EQ(2 * b.numVertices() - b.numFaces(), 4);
    // outward orientation: positive enclosed volume
    double vol = 0;
    for (int f = 0; f < b.numFaces(); ++f) vol += b.corner(f, 0).dot(b.corner(f, 1).cross(b.corner(f, 2))) / 6.0;
    EXPECT_GT(vol, 30000.0); // cm^3: tens of litres
    EXPECT_LT(vol, 200000.0);
  }
}

TEST(BodyGenerator, ResolutionAroundOneCentimetre) {
  const Body& b = test::defaultBody().body;
  EXPECT_GE(b.numVertices(), 25000);
  EXPECT_LE(b.numVertices(), 45000);
  EXPECT_GT(b.meanEdgeLength(), 0.7);
  EXPECT_LT(b.meanEdgeLength(), 1.3);
  double minArea = b.faceAreas().minCoeff();
  EXPECT_GT(minArea, 1e-4);
}

TEST(BodyGenerator, SameConnectivityForEverySize) {
  const Body& a = test::testBody(BodyPreset::Male, BodySize::Medium).body;
  for (auto [p, s] : {std::pair{BodyPreset::Female, BodySize::Small}, std::pair{BodyPreset::Male, BodySize::Large},
                      std::pair{BodyPreset::Female, BodySize::Medium}}) {
    const Body& b = test::testBody(p, s).body;
    EXPECT_TRUE(a.fingerprint().sameConnectivity(b.fingerprint()));
    EXPECT_TRUE(a.faces() == b.faces());
    EXPECT_GT((a.positions() - b.positions()).rowwise().norm().maxCoeff(), 1.0); // the shape did change
  }
  // garment domains too
  const GarmentDomain& da = test::testBody(BodyPreset::Male, BodySize::Medium).domain;
  const GarmentDomain& db = test::testBody(BodyPreset::Female, BodySize::Small).domain;
  EXPECT_TRUE(da.surface.fingerprint().sameConnectivity(db.surface.fingerprint()));
}

TEST(BodyGenerator, MirrorMapIsAnExactInvolution) {
  for (BodySize s : {BodySize::Medium, BodySize::Large}) {
    const DefaultBody& d = test::testBody(BodyPreset::Male, s);
    const Body& b = d.body;
    const auto& mv = d.anatomy.mirrorVertex;
    ASSERT_EQ(mv.size(), static_cast<size_t>(b.numVertices()));
    ASSERT_EQ(d.anatomy.mirror.size(), mv.size());
    double worst = 0;
    for (int v = 0; v < b.numVertices(); ++v) {
      const int m = mv[static_cast<size_t>(v)];
      ASSERT_EQ(mv[static_cast<size_t>(m)], v);
      Eigen::Vector3d p = b.positions().row(v).transpose();
      Eigen::Vector3d q = b.position(d.anatomy.mirror[static_cast<size_t>(v)]);
      Eigen::Vector3d back = b.position(d.anatomy.mirror[static_cast<size_t>(m)]);
      worst = std::max(worst, (Eigen::Vector3d(-p.x(), p.y(), p.z()) - q).norm());
      worst = std::max(worst, (back - p).norm());
    }
    EXPECT_LT(worst, 0.2); // 2 mm
  }
}

TEST(BodyGenerator, MirrorMapsLeftArmToRightArm) {
  const DefaultBody& d = test::defaultBody();
  int left = 0;
  for (int v = 0; v < d.body.numVertices(); ++v) {
    Region r = d.anatomy.vertexRegion[static_cast<size_t>(v)];
    Region rm = d.anatomy.vertexRegion[static_cast<size_t>(d.anatomy.mirrorVertex[static_cast<size_t>(v)])];
    EXPECT_EQ(rm, mirrorRegion(r));
    if (level2(r) == RegionGroup::LeftArm) {
      ++left;
      EXPECT_EQ(level2(rm), RegionGroup::RightArm);
      EXPECT_GT(d.body.positions()(v, 0), 0.0);
    }
  }
  EXPECT_GT(left, 1000);
}

TEST(BodyGenerator, EveryRegionIsPresentAndConnected) {
  const DefaultBody& d = test::defaultBody();
  const auto regions = test::regionConnectivity(d.body, d.anatomy.vertexRegion);
  EXPECT_EQ(regions.size(), static_cast<size_t>(kRegionCount));
  // connectivity through edges inside the region
  for (auto& [r, sizes] : regions) EXPECT_EQ(sizes.second, sizes.first) << regionName(r) << " is not connected";
}

TEST(BodyGenerator, LandmarksSitWhereTheyShould) {
  const DefaultBody& d = test::defaultBody();
  const Landmarks& l = d.anatomy.landmarks;
  const double H = d.measurements.height;
  EXPECT_NEAR(l.crotch.position.x(), 0.0, 1e-6);
  EXPECT_NEAR(l.crotch.position.y(), d.measurements.inseam, 0.5);
  EXPECT_GT(l.leftArmpit.position.y(), 0.68 * H);
  EXPECT_LT(l.leftArmpit.position.y(), 0.78 * H);
  EXPECT_GT(l.leftShoulder.position.y(), l.leftArmpit.position.y() + 8.0);
  EXPECT_GT(l.neckBase.position.y(), l.leftShoulder.position.y() - 3.0);
  EXPECT_GT(l.neckBase.position.z(), l.neckBack.position.z());
  EXPECT_NEAR(d.anatomy.shoulderWidth, d.measurements.shoulderWidth, 0.02 * d.measurements.shoulderWidth);
  for (const auto& n : landmarkNames()) {
    const Landmark& x = landmarkByName(l, n);
    ASSERT_TRUE(x.point.valid()) << n;
    EXPECT_LT((d.body.position(x.point) - x.position).norm(), 1e-6) << n;
  }
  // mirror landmarks
  auto mirrored = [](const Eigen::Vector3d& p) { return Eigen::Vector3d(-p.x(), p.y(), p.z()); };
  EXPECT_LT((mirrored(l.leftArmpit.position) - l.rightArmpit.position).norm(), 1e-6);
  EXPECT_LT((mirrored(l.leftWrist.position) - l.rightWrist.position).norm(), 1e-6);
}

TEST(BodyGenerator, TrunkLineRunsDownTheMiddle) {
  const DefaultBody& d = test::defaultBody();
  const Body& b = d.body;
  for (const SurfacePolyline* line : {&d.anatomy.frontMidline, &d.anatomy.backMidline}) {
    ASSERT_GT(line->size(), 20u);
    double len = 0;
    for (size_t i = 0; i < line->size(); ++i) {
      const FaceSegment& s = (*line)[i];
      Eigen::Vector3d a = b.position(s.start()), e = b.position(s.end());
      EXPECT_NEAR(a.x(), 0.0, 1e-3);
      len += (e - a).norm();
      if (i + 1 < line->size()) {
        EXPECT_LT((e - b.position((*line)[i + 1].start())).norm(), 1e-6);
      }
    }
    EXPECT_GT(len, 50.0);
    EXPECT_LT(len, 120.0);
    EXPECT_LT((b.position(line->back().end()) - d.anatomy.landmarks.crotch.position).norm(), 1.5);
  }
  EXPECT_GT(b.position(d.anatomy.frontMidline[5].start()).z(), 0.0);
  EXPECT_LT(b.position(d.anatomy.backMidline[5].start()).z(), 0.0);
}

TEST(BodyGenerator, PositionsFastPathMatchesGenerate) {
  BodyMeasurements m = presetMeasurements(BodyPreset::Male);
  m.waist = 92;
  Eigen::MatrixX3d p = BodyGenerator::shared().positions(m);
  GeneratedBody g = BodyGenerator::shared().generate(m);
  EXPECT_EQ((p - g.body.positions()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(p.rows(), BodyGenerator::shared().numVertices());
}

// A slider drag: each request starts from the previous fit. Every step meets the tolerances, moves the body a
// little and smoothly (no vertex jumps), and the measured value follows the slider monotonically.
TEST(BodyGenerator, DraggedSliderMovesTheBodySmoothly) {
  const BodyGenerator& g = BodyGenerator::shared();
  for (BodyPreset preset : {BodyPreset::Female, BodyPreset::Male}) {
    SCOPED_TRACE(presetName(preset));
    BodyMeasurements m = presetMeasurements(preset);
    BodyPreview prev = g.preview(m);
    ASSERT_TRUE(prev.fit.valid);
    std::vector<double> stepMax;
    for (int step = 0; step < 12; ++step) {
      m.chest += 0.5;
      BodyPreview p = g.preview(m, &prev.fit);
      expectMeasured(m, p.measured, "chest " + std::to_string(m.chest));
      EXPECT_NEAR(p.measured.chest, m.chest, 0.006 * m.chest);
      EXPECT_GT(p.measured.chest, prev.measured.chest);
      stepMax.push_back((p.positions - prev.positions).rowwise().norm().maxCoeff());
      prev = std::move(p);
    }
    // 0.5 cm of chest girth is 0.08 cm of radius: no vertex moves more than several millimetres per step (the arm-torso
    // junction slides most), and no step is far larger than the typical one (a jump would be).
    std::vector<double> sorted = stepMax;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (double d : stepMax) {
      EXPECT_LT(d, 0.8);
      EXPECT_LT(d, 4.0 * median + 0.05);
    }
  }
}

TEST(BodyGenerator, WarmStartMeetsTheSameTolerancesAsAColdOne) {
  const BodyGenerator& g = BodyGenerator::shared();
  BodyMeasurements a = presetMeasurements(BodyPreset::Male);
  BodyMeasurements b = a;
  b.waist += 6;
  b.hip += 4;
  b.height += 5;
  b.inseam += 3;
  const GeneratedBody fromA = g.generate(a);
  const GeneratedBody warm = g.generate(b, &fromA.fit);
  const GeneratedBody cold = g.generate(b);
  expectMeasured(b, warm.measured, "warm");
  expectMeasured(b, measureBody(warm.body, warm.anatomy), "warm, measured again");
  EXPECT_TRUE(warm.body.fingerprint().sameConnectivity(cold.body.fingerprint()));
  // two fits of the same request agree to a few millimetres
  EXPECT_LT((warm.body.positions() - cold.body.positions()).rowwise().norm().maxCoeff(), 0.5);
  // the preview path makes the same positions as generate for the same start
  EXPECT_EQ((g.preview(b, &fromA.fit).positions - warm.body.positions()).cwiseAbs().maxCoeff(), 0.0);
  // a state of the other preset, or an invalid one, is ignored (the request starts from its preset)
  BodyMeasurements f = presetMeasurements(BodyPreset::Female);
  EXPECT_EQ((g.preview(f, &fromA.fit).positions - g.preview(f).positions).cwiseAbs().maxCoeff(), 0.0);
  BodyFitState broken = fromA.fit;
  broken.values[3] = std::nan("");
  EXPECT_EQ((g.preview(a, &broken).positions - g.preview(a).positions).cwiseAbs().maxCoeff(), 0.0);
}

TEST(AnatomyReport, JsonHasMeasurementsLandmarksAndRegionAreas) {
  const DefaultBody& d = test::defaultBody();
  nlohmann::json j = anatomyReportJson(d.body, d.anatomy);
  EXPECT_NEAR(j["measurements"]["height"].get<double>(), d.measurements.height, 0.5);
  EXPECT_NEAR(j["measurements"]["chest"].get<double>(), d.measurements.chest, 0.02 * d.measurements.chest);
  for (const auto& n : landmarkNames()) ASSERT_TRUE(j["landmarks"].contains(n)) << n;
  double area = 0;
  for (auto& [k, v] : j["region_areas_cm2"].items()) {
    EXPECT_NO_THROW(regionFromName(k));
    EXPECT_GT(v.get<double>(), 0.0) << k;
    area += v.get<double>();
  }
  EXPECT_NEAR(area, d.body.totalArea(), 1e-6 * d.body.totalArea());
  EXPECT_NEAR(j["shoulder_width_cm"].get<double>(), d.anatomy.shoulderWidth, 1e-9);
  std::ostringstream text;
  printAnatomyReport(text, d.body, d.anatomy);
  EXPECT_NE(text.str().find("left_armpit"), std::string::npos);
  EXPECT_NE(text.str().find("shoulder width D_s"), std::string::npos);
}

TEST(BodyGenerator, RejectsUnsupportedMeasurements) {
  BodyMeasurements m = presetMeasurements(BodyPreset::Male);
  m.height = 40;
  EXPECT_THROW(BodyGenerator::shared().generate(m), Error);
  m = presetMeasurements(BodyPreset::Male);
  m.waist = std::nan("");
  EXPECT_THROW(BodyGenerator::shared().generate(m), Error);
  EXPECT_THROW(parsePreset("child"), Error);
}

} // namespace
} // namespace stylevo
