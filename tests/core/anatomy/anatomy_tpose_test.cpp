// Anatomy of a loaded body in a standing T-pose: a generated body with its arms raised to horizontal (smoothly
// skinned about the shoulder joints, arms stretched a little so that the arm span exceeds the height), written
// re-posed (Z up, metres, shuffled vertex order) as OBJ, loaded with loadBody and detected without options.up.
// The up axis must not be taken from the arm span; landmarks, regions, the mirror map, measurements and the
// full-suit domain must come back. Also the shared real body raised the same way (skipped when absent), and a
// shape whose ends tell no up axis (a warning from the loader, an error naming the orientation from detection).
#include "core/anatomy/anatomy.h"
#include "core/anatomy/anatomy_report.h"
#include "core/anatomy/body_measurements.h"
#include "core/anatomy/garment_domain.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/normalize.h"
#include "core/mesh/primitives.h"
#include "core/util/error.h"
#include "support/bodies.h"
#include "support/body_variants.h"
#include "support/meshes.h"
#include "support/reposed_obj.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace stylevo {
namespace {

// ---- the T-pose body

struct TPoseBody {
  Body body;
  Landmarks landmarks; // the generated landmarks carried along by the pose (same surface points)
  double armStretch = 1.0;
};

using stylevo::test::armRootDistance;
using stylevo::test::isArmRegion;

// Each arm rotated about its shoulder joint (about the front axis) until the shoulder -> wrist axis is
// horizontal, and stretched along that axis by `stretch`. The weight ramps smoothly (smoothstep) from 0 at the
// arm's boundary with the torso to 1 at `ramp` cm (along the surface) into the arm, arm vertices only; the angle
// (not the position) is blended, so the arm keeps its girth while the armpit stretches open.
TPoseBody makeTPose(const Body& b, const Anatomy& anatomy, double stretch, double ramp = 12.0) {
  const auto& reg = anatomy.vertexRegion;
  Eigen::MatrixX3d P = b.positions();
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const Eigen::Vector3d js = left ? anatomy.skeleton.leftShoulder : anatomy.skeleton.rightShoulder;
    const Eigen::Vector3d wr = left ? anatomy.skeleton.leftWrist : anatomy.skeleton.rightWrist;
    const Eigen::Vector3d d = (wr - js).normalized();
    // angle lifting the axis to horizontal: counter-clockwise (seen from the front) for the left arm
    const double lift = std::atan2(-d.y(), std::abs(d.x())) * (left ? 1.0 : -1.0);
    std::vector<double> dist = armRootDistance(b, reg, left);
    for (int v = 0; v < b.numVertices(); ++v) {
      if (!isArmRegion(reg[static_cast<size_t>(v)], left)) continue;
      double t = std::clamp(dist[static_cast<size_t>(v)] / ramp, 0.0, 1.0);
      double w = t * t * (3.0 - 2.0 * t);
      Eigen::Vector3d r = b.positions().row(v).transpose() - js;
      double along = r.dot(d);
      Eigen::Vector3d q = r + (w * (stretch - 1.0) * along) * d;
      P.row(v) = (js + Eigen::AngleAxisd(w * lift, Eigen::Vector3d::UnitZ()) * q).transpose();
    }
  }
  TPoseBody t{b.withPositions(P, "tpose"), anatomy.landmarks, stretch};
  for (const auto& n : landmarkNames()) {
    Landmark& l = landmarkByName(t.landmarks, n);
    l.position = t.body.position(l.point);
  }
  return t;
}

// ---- self-intersection near the armpits

bool segmentHitsTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d dir = q - p, e1 = b - a, e2 = c - a;
  const Eigen::Vector3d h = dir.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-12) return false;
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return false;
  const Eigen::Vector3d qq = s.cross(e1);
  const double v = dir.dot(qq) / det;
  if (v < 0 || u + v > 1) return false;
  const double t = e2.dot(qq) / det;
  return t >= 0 && t <= 1;
}

// Pairs of faces (sharing no vertex) that intersect, among the faces with a corner within `radius` of a centre.
int intersectingFacePairs(const Body& b, const std::vector<Eigen::Vector3d>& centres, double radius) {
  const auto& P = b.positions();
  const auto& F = b.faces();
  std::vector<int> faces;
  for (int f = 0; f < b.numFaces(); ++f) {
    bool near = false;
    for (int k = 0; k < 3 && !near; ++k)
      for (const auto& c : centres) near = near || (P.row(F(f, k)).transpose() - c).norm() < radius;
    if (near) faces.push_back(f);
  }
  const double cell = 3.0;
  auto cellOf = [&](double x) { return static_cast<long long>(std::floor(x / cell)); };
  auto key = [](long long x, long long y, long long z) {
    return ((x & 0xfffff) << 40) | ((y & 0xfffff) << 20) | (z & 0xfffff);
  };
  std::unordered_map<long long, std::vector<int>> grid;
  auto bounds = [&](int f, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
    lo = hi = P.row(F(f, 0)).transpose();
    for (int k = 1; k < 3; ++k) {
      lo = lo.cwiseMin(P.row(F(f, k)).transpose());
      hi = hi.cwiseMax(P.row(F(f, k)).transpose());
    }
  };
  for (int f : faces) {
    Eigen::Vector3d lo, hi;
    bounds(f, lo, hi);
    for (long long x = cellOf(lo.x()); x <= cellOf(hi.x()); ++x)
      for (long long y = cellOf(lo.y()); y <= cellOf(hi.y()); ++y)
        for (long long z = cellOf(lo.z()); z <= cellOf(hi.z()); ++z) grid[key(x, y, z)].push_back(f);
  }
  std::set<std::pair<int, int>> hits;
  for (const auto& [k, fs] : grid)
    for (size_t i = 0; i < fs.size(); ++i)
      for (size_t j = i + 1; j < fs.size(); ++j) {
        const int f = std::min(fs[i], fs[j]), g = std::max(fs[i], fs[j]);
        bool share = false;
        for (int a = 0; a < 3; ++a)
          for (int c = 0; c < 3; ++c) share = share || F(f, a) == F(g, c);
        if (share || hits.count({f, g})) continue;
        auto corner = [&](int face, int c) { return Eigen::Vector3d(P.row(F(face, c)).transpose()); };
        bool hit = false;
        for (int e = 0; e < 3 && !hit; ++e) {
          hit = segmentHitsTriangle(corner(f, e), corner(f, (e + 1) % 3), corner(g, 0), corner(g, 1), corner(g, 2)) ||
                segmentHitsTriangle(corner(g, e), corner(g, (e + 1) % 3), corner(f, 0), corner(f, 1), corner(f, 2));
        }
        if (hit) hits.insert({f, g});
      }
  return static_cast<int>(hits.size());
}

// Largest angle (degrees) between the normals of two faces sharing an edge, among faces near the centres.
double sharpestFold(const Body& b, const std::vector<Eigen::Vector3d>& centres, double radius) {
  double worst = 0;
  const auto& A = b.faceAdjacency();
  for (int f = 0; f < b.numFaces(); ++f) {
    Eigen::Vector3d c = (b.corner(f, 0) + b.corner(f, 1) + b.corner(f, 2)) / 3.0;
    bool near = false;
    for (const auto& x : centres) near = near || (c - x).norm() < radius;
    if (!near) continue;
    for (int k = 0; k < 3; ++k) {
      int g = A(f, k);
      if (g < 0) continue;
      double cosA = std::clamp(b.faceNormals().row(f).dot(b.faceNormals().row(g)), -1.0, 1.0);
      worst = std::max(worst, std::acos(cosA) * 180.0 / M_PI);
    }
  }
  return worst;
}

// ---- writing re-posed (support/reposed_obj.h): Z up, metres, shuffled vertex order
using test::repose;
using test::writeReposedObj;
std::vector<int> shuffled(int n) {
  return test::shuffled(n, 777);
}

// The original (canonical cm) coordinates of a loaded position / direction.
Eigen::Vector3d toOriginal(const NormalizeResult& nr, const Eigen::Vector3d& q) {
  Eigen::Vector3d file = nr.rotation.transpose() * q / nr.scale;
  return Eigen::Vector3d(file.x(), file.z(), -file.y()) * 100.0;
}
Eigen::Vector3d dirToOriginal(const NormalizeResult& nr, const Eigen::Vector3d& d) {
  Eigen::Vector3d file = nr.rotation.transpose() * d;
  return Eigen::Vector3d(file.x(), file.z(), -file.y());
}

const TPoseBody& tposeBody(BodyPreset preset) {
  static std::map<int, std::unique_ptr<TPoseBody>> cache;
  auto& slot = cache[static_cast<int>(preset)];
  if (slot) return *slot;
  const DefaultBody& src = test::testBody(preset);
  // stretch the arms until the span exceeds the height by 3 %
  double stretch = 1.0;
  for (int it = 0; it < 4; ++it) {
    TPoseBody t = makeTPose(src.body, src.anatomy, stretch);
    const Eigen::Vector3d ext = t.body.bboxMax() - t.body.bboxMin();
    if (ext.x() > 1.03 * ext.y()) {
      slot = std::make_unique<TPoseBody>(std::move(t));
      return *slot;
    }
    const Eigen::Vector3d& js = src.anatomy.skeleton.leftShoulder;
    const double arm = (src.anatomy.skeleton.leftHandTip - js).norm();
    stretch += (1.03 * ext.y() - ext.x()) / (2.0 * arm) + 0.005;
  }
  slot = std::make_unique<TPoseBody>(makeTPose(src.body, src.anatomy, stretch));
  return *slot;
}

class AnatomyTPose : public ::testing::TestWithParam<BodyPreset> {};

TEST_P(AnatomyTPose, PoseIsSoundAndExercisesTheAmbiguity) {
  const DefaultBody& src = test::testBody(GetParam());
  const TPoseBody& t = tposeBody(GetParam());
  const Eigen::Vector3d ext = t.body.bboxMax() - t.body.bboxMin();
  std::printf("%s: height %.1f cm, arm span %.1f cm, arm stretch %.3f\n", presetName(GetParam()).c_str(), ext.y(),
              ext.x(), t.armStretch);
  EXPECT_GT(ext.x(), ext.y()); // the span is the longest extent: the longest-axis rule would pick it
  EXPECT_LT(t.armStretch, 1.12);
  // the arms are horizontal: the wrists at the shoulder joints' height
  const Skeleton& sk = src.anatomy.skeleton;
  EXPECT_NEAR(t.landmarks.leftWrist.position.y(), sk.leftShoulder.y(), 8.0);
  EXPECT_NEAR(t.landmarks.rightWrist.position.y(), sk.rightShoulder.y(), 8.0);
  // still a closed manifold (the connectivity is the generated one), no fold or self-intersection around the
  // shoulders (faces within 30 cm of the shoulder joints)
  EXPECT_EQ(countBoundaryLoops(t.body), 0);
  const std::vector<Eigen::Vector3d> centres{sk.leftShoulder, sk.rightShoulder};
  EXPECT_EQ(intersectingFacePairs(src.body, centres, 30.0), 0);
  EXPECT_EQ(intersectingFacePairs(t.body, centres, 30.0), 0);
  const double foldBefore = sharpestFold(src.body, centres, 30.0), foldAfter = sharpestFold(t.body, centres, 30.0);
  std::printf("sharpest fold near the shoulders: %.1f deg generated, %.1f deg T-pose\n", foldBefore, foldAfter);
  // no face folded back onto its neighbour (that is near 180 degrees; the raised arm creases the armpit to ~85)
  EXPECT_LT(foldAfter, 135.0);
  // the longest-extent rule alone would take the arm span for the height
  Eigen::MatrixX3d P(t.body.numVertices(), 3);
  for (int v = 0; v < t.body.numVertices(); ++v) P.row(v) = repose(t.body.positions().row(v).transpose()).transpose();
  Eigen::MatrixX3d normalized = P;
  NormalizeResult nr = normalizeBody(normalized, t.body.faces());
  EXPECT_EQ(nr.upAxis, "+Z");
  EXPECT_EQ(nr.frontAxis, "-Y");
  EXPECT_TRUE(nr.upConfident);
  EXPECT_NEAR(nr.heightCm, ext.y(), 1e-6);
  // and detection on the body as it is (Z up, cm, not normalised) finds Z among the Z and X extents
  Body zUp(P * 100.0, t.body.faces(), "tpose_zup");
  Anatomy a = detectAnatomy(zUp);
  EXPECT_GT(a.up.dot(Eigen::Vector3d::UnitZ()), 0.99);
  EXPECT_GT(a.front.dot(-Eigen::Vector3d::UnitY()), 0.99);
  EXPECT_GT(a.left.dot(Eigen::Vector3d::UnitX()), 0.99);
}

TEST_P(AnatomyTPose, ReposedObjComesBack) {
  const BodyPreset preset = GetParam();
  const DefaultBody& src = test::testBody(preset);
  const TPoseBody& t = tposeBody(preset);
  const std::string path = test::outputPath(std::string("tpose_") + presetName(preset) + ".obj");
  const std::vector<int> perm = shuffled(t.body.numVertices());
  writeReposedObj(t.body, perm, path);
  LoadedBody loaded = loadBody(path);
  ASSERT_EQ(loaded.body.numVertices(), t.body.numVertices());
  EXPECT_EQ(loaded.report.boundaryLoops, 0);
  EXPECT_EQ(loaded.report.cleanup.components, 1);
  const NormalizeResult& nr = loaded.report.normalization;
  EXPECT_EQ(nr.upAxis, "+Z");
  // the loaded vertex v is the posed vertex perm[v]: check it through the normalisation
  for (int v = 0; v < loaded.body.numVertices(); v += 97)
    ASSERT_LT((toOriginal(nr, loaded.body.positions().row(v).transpose()) -
               t.body.positions().row(perm[static_cast<size_t>(v)]).transpose())
                  .norm(),
              1e-6);
  Anatomy a = detectAnatomy(loaded.body); // no options.up
  EXPECT_GT(dirToOriginal(nr, a.up).dot(Eigen::Vector3d::UnitY()), 0.99);
  EXPECT_GT(dirToOriginal(nr, a.front).dot(Eigen::Vector3d::UnitZ()), 0.99);
  EXPECT_GT(dirToOriginal(nr, a.left).dot(Eigen::Vector3d::UnitX()), 0.99);
  // landmarks near the generated ones carried along by the pose (the arm-root landmarks sit where the weight is
  // 0, so they stay; the wrists rotate with the arm). Tolerances as for the A-pose round trip: 3 cm, the
  // landmarks' placement noise on a ~1 cm mesh plus a slice or two; wrists and ankles 4 cm, as they are the
  // narrowest limb section when detected but the joint plane when generated. The armpit apex and the shoulder
  // point of a raised arm are found differently (the gap's corner, the top contour above it) and keep 3 cm.
  for (const auto& n : landmarkNames()) {
    Eigen::Vector3d got = toOriginal(nr, landmarkByName(a.landmarks, n).position);
    Eigen::Vector3d want = landmarkByName(t.landmarks, n).position;
    const bool limb = n.find("wrist") != std::string::npos || n.find("ankle") != std::string::npos;
    const double tol = limb ? 4.0 : 3.0;
    std::printf("%s %.2f cm\n", n.c_str(), (got - want).norm());
    EXPECT_LT((got - want).norm(), tol) << n << " detected at " << got.transpose() << ", posed generated at "
                                        << want.transpose();
  }
  const double dsWant = (t.landmarks.leftShoulder.position - t.landmarks.rightShoulder.position).norm();
  EXPECT_NEAR(a.shoulderWidth, dsWant, 3.0);
  // regions: level 2 nearly everywhere, level 3 mostly, as for the A-pose (measured 98 % and 96-97 %; the arm
  // root boundary may shift by a few cm in the stretched skin)
  int same2 = 0, same3 = 0;
  const int nv = loaded.body.numVertices();
  for (int v = 0; v < nv; ++v) {
    Region r = a.vertexRegion[static_cast<size_t>(v)];
    Region o = src.anatomy.vertexRegion[static_cast<size_t>(perm[static_cast<size_t>(v)])];
    same2 += level2(r) == level2(o);
    same3 += r == o;
  }
  std::printf("regions agreeing: level 2 %.2f %%, level 3 %.2f %%\n", 100.0 * same2 / nv, 100.0 * same3 / nv);
  EXPECT_GT(same2, 0.95 * nv);
  EXPECT_GT(same3, 0.90 * nv);
  // the sagittal plane is x = 0 of the original; the mirror map sends p to (-x, y, z)
  EXPECT_GT(dirToOriginal(nr, a.sagittalPlane.head<3>()).dot(Eigen::Vector3d::UnitX()), 0.999);
  double worst = 0;
  for (int v = 0; v < nv; v += 7) {
    Eigen::Vector3d po = toOriginal(nr, loaded.body.positions().row(v).transpose());
    Eigen::Vector3d mo = toOriginal(nr, loaded.body.position(a.mirror[static_cast<size_t>(v)]));
    worst = std::max(worst, (Eigen::Vector3d(-po.x(), po.y(), po.z()) - mo).norm());
  }
  EXPECT_LT(worst, 0.5);
  // measurements: the torso and legs are the generated ones
  BodyMeasurements got = measureBody(loaded.body, a), want = measureBody(src.body, src.anatomy);
  std::printf("height %.1f/%.1f chest %.1f/%.1f waist %.1f/%.1f hip %.1f/%.1f cm (T-pose/generated)\n", got.height,
              want.height, got.chest, want.chest, got.waist, want.waist, got.hip, want.hip);
  EXPECT_NEAR(got.height, want.height, 0.5);
  EXPECT_NEAR(got.chest, want.chest, 0.02 * want.chest);
  EXPECT_NEAR(got.waist, want.waist, 0.02 * want.waist);
  EXPECT_NEAR(got.hip, want.hip, 0.02 * want.hip);
  // arm length (shoulder point to wrist): the posed generated landmarks', within the wrists' 4 cm (the wrists
  // come back 2-3 cm up the forearm from the generator's joint plane, the narrowest section)
  const Landmarks& tl = t.landmarks;
  const double armWant = 0.5 * ((tl.leftShoulder.position - tl.leftWrist.position).norm() +
                                (tl.rightShoulder.position - tl.rightWrist.position).norm());
  std::printf("arm length %.1f cm, posed generated landmarks %.1f cm\n", got.armLength, armWant);
  EXPECT_NEAR(got.armLength, armWant, 4.0);
  // the full suit: cut through faces along the detected planes, neck + 2 wrists + 2 ankles
  GarmentDomain d = makeGarmentDomain(loaded.body, a, GarmentKind::FullSuit);
  EXPECT_EQ(countBoundaryLoops(d.surface), 5);
  // the same surface as the full suit of the posed generated body (its garment regions), within 5 %
  double areaWant = 0;
  for (int f = 0; f < t.body.numFaces(); ++f) {
    bool in = true;
    for (int k = 0; k < 3; ++k)
      in = in && !outsideGarment(src.anatomy.vertexRegion[static_cast<size_t>(t.body.faces()(f, k))]);
    if (in) areaWant += t.body.faceAreas()[f];
  }
  std::printf("full suit area %.0f cm2, posed generated garment regions %.0f cm2\n", d.surface.totalArea(), areaWant);
  EXPECT_NEAR(d.surface.totalArea(), areaWant, 0.05 * areaWant);
}

// The shared real body (not generated; skipped when absent) raised to a T-pose by the same skinning driven by
// its own detected A-pose anatomy, written Z up in metres. Its A-pose landmarks are detections themselves and
// its mesh is not symmetric, so only what does not depend on them is checked: orientation without options.up,
// a standing body's landmark order, the trunk measurements below the arms and the full suit's loops.
TEST(AnatomyTPoseReal, SharedRealBodyRaised) {
  const std::string real = test::sharedBodyPath();
  if (real.empty()) GTEST_SKIP() << "../shared/bodies is absent";
  LoadedBody aPose = loadBody(real);
  Anatomy a0 = detectAnatomy(aPose.body);
  TPoseBody t = makeTPose(aPose.body, a0, 1.0);
  const Eigen::Vector3d ext = t.body.bboxMax() - t.body.bboxMin();
  std::printf("real body raised: height %.1f cm, arm span %.1f cm\n", ext.y(), ext.x());
  EXPECT_GT(ext.x(), ext.y());
  const std::string path = test::outputPath("tpose_real.obj");
  const std::vector<int> perm = shuffled(t.body.numVertices());
  writeReposedObj(t.body, perm, path);
  LoadedBody loaded = loadBody(path);
  const NormalizeResult& nr = loaded.report.normalization;
  EXPECT_EQ(nr.upAxis, "+Z");
  EXPECT_EQ(nr.frontAxis, "-Y");
  Anatomy a = detectAnatomy(loaded.body);
  EXPECT_GT(dirToOriginal(nr, a.up).dot(Eigen::Vector3d::UnitY()), 0.99);
  EXPECT_GT(dirToOriginal(nr, a.front).dot(Eigen::Vector3d::UnitZ()), 0.99);
  auto y = [&](const Landmark& l) { return toOriginal(nr, l.position).y(); };
  const Landmarks& L = a.landmarks;
  for (int side = 0; side < 2; ++side) {
    const Landmark& ap = side == 0 ? L.leftArmpit : L.rightArmpit;
    const Landmark& sp = side == 0 ? L.leftShoulder : L.rightShoulder;
    const Landmark& wr = side == 0 ? L.leftWrist : L.rightWrist;
    EXPECT_LT(y(L.crotch), y(ap));
    EXPECT_LT(y(ap), y(sp));
    EXPECT_LT(y(sp), y(L.neckBase) + 1.0);
    EXPECT_GT(std::abs(toOriginal(nr, wr.position).x()), 60.0); // out at the end of the raised arm
  }
  EXPECT_NEAR(a.shoulderWidth, a0.shoulderWidth, 6.0);
  BodyMeasurements got = measureBody(loaded.body, a), want = measureBody(aPose.body, a0);
  std::printf("height %.1f/%.1f chest %.1f/%.1f waist %.1f/%.1f hip %.1f/%.1f cm, D_s %.1f/%.1f (T-pose/A-pose)\n",
              got.height, want.height, got.chest, want.chest, got.waist, want.waist, got.hip, want.hip, a.shoulderWidth,
              a0.shoulderWidth);
  EXPECT_NEAR(got.height, want.height, 0.5);
  EXPECT_NEAR(got.waist, want.waist, 0.03 * want.waist);
  EXPECT_NEAR(got.hip, want.hip, 0.03 * want.hip);
  int same2 = 0;
  const int nv = loaded.body.numVertices();
  for (int v = 0; v < nv; ++v)
    same2 += level2(a.vertexRegion[static_cast<size_t>(v)]) ==
             level2(a0.vertexRegion[static_cast<size_t>(perm[static_cast<size_t>(v)])]);
  std::printf("regions agreeing at level 2: %.2f %%\n", 100.0 * same2 / nv);
  EXPECT_GT(same2, 0.93 * nv);
  GarmentDomain d = makeGarmentDomain(loaded.body, a, GarmentKind::FullSuit);
  EXPECT_EQ(countBoundaryLoops(d.surface), 5);
}

// A shape with no distinct ends along extents within 40 % of each other (a ball): the loader keeps the longest
// with a warning, detection says it cannot orient the body.
TEST(AnatomyTPoseAmbiguity, NoDistinctEndsIsReported) {
  Body ball = makeSphere(20.0, 2.0);
  Eigen::MatrixX3d P = ball.positions();
  NormalizeResult nr = normalizeBody(P, ball.faces());
  bool warned = false;
  for (const auto& w : nr.warnings) warned = warned || w.find("up axis") != std::string::npos;
  EXPECT_TRUE(warned);
  try {
    detectAnatomy(ball);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("orientation"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("AnatomyOptions::up"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, AnatomyTPose, ::testing::Values(BodyPreset::Male, BodyPreset::Female),
                         [](const ::testing::TestParamInfo<BodyPreset>& i) { return presetName(i.param); });

} // namespace
} // namespace stylevo
