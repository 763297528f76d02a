// Triangle quality of the body template (template_quality.h): angle bounds, no negative cotan weights, exact
// mirror symmetry (positions and connectivity) and the cut loops still planar edge loops; and what is left of it
// on generated bodies of other presets and sizes.
#include "core/anatomy/body_generator.h"
#include "core/anatomy/template_quality.h"
#include "support/bodies.h"

#include <gtest/gtest.h>

#include <iostream>
#include <set>

namespace stylevo {
namespace {

using anatomy_detail::measureMeshQuality;
using anatomy_detail::MeshQuality;
using test::BodySize;

void print(const std::string& what, const MeshQuality& q) {
  std::cout << what << ": V " << q.vertices << " F " << q.faces << ", angles " << q.minAngle << " .. " << q.maxAngle
            << " deg, min angle < 10 deg: " << 100 * q.shareBelow10 << " %, < 20 deg: " << 100 * q.shareBelow20
            << " %, negative cotan edges " << q.negativeCotanEdges << " (smallest sum " << q.minCotanSum << "), edges "
            << q.minEdge << " / " << q.meanEdge << " / " << q.maxEdge << " cm\n";
}

const BodyGenerator& gen() {
  return BodyGenerator::shared();
}

MeshQuality templateQuality() {
  return measureMeshQuality(gen().templatePositions(), gen().faces());
}

TEST(TemplateQuality, AngleBoundsAndNoNegativeCotanWeights) {
  const MeshQuality q = templateQuality();
  print("template", q);
  EXPECT_GE(q.minAngle, 25.0);
  EXPECT_LE(q.maxAngle, 115.0);
  EXPECT_EQ(q.shareBelow20, 0.0);
  EXPECT_EQ(q.negativeCotanEdges, 0);
  EXPECT_GT(q.minEdge, 0.4 * gen().options().edgeLength);
  EXPECT_LT(q.maxEdge, 1.6 * gen().options().edgeLength);
}

TEST(TemplateQuality, BetterThanTheUnimprovedTemplate) {
  BodyGeneratorOptions o;
  o.improveTemplate = false;
  const BodyGenerator raw(o);
  const MeshQuality before = measureMeshQuality(raw.templatePositions(), raw.faces());
  const MeshQuality after = templateQuality();
  print("template without improvement", before);
  EXPECT_GT(after.minAngle, before.minAngle + 10.0);
  EXPECT_LT(after.maxAngle, before.maxAngle - 10.0);
  EXPECT_LT(after.negativeCotanEdges, before.negativeCotanEdges);
  // about the same resolution
  EXPECT_GT(after.vertices, 0.95 * before.vertices);
  EXPECT_NEAR(after.meanEdge, before.meanEdge, 0.05);
}

TEST(TemplateQuality, MirrorIsExactInPositionsAndConnectivity) {
  const auto& mv = gen().mirrorVertex();
  const auto& F = gen().faces();
  std::set<std::array<int, 3>> faces;
  auto canonical = [](std::array<int, 3> t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  for (int f = 0; f < F.rows(); ++f) faces.insert(canonical({F(f, 0), F(f, 1), F(f, 2)}));
  for (int f = 0; f < F.rows(); ++f) {
    const std::array<int, 3> m{mv[static_cast<size_t>(F(f, 0))], mv[static_cast<size_t>(F(f, 2))],
                               mv[static_cast<size_t>(F(f, 1))]};
    ASSERT_TRUE(faces.count(canonical(m))) << "face " << f << " has no mirror face";
  }
  const Eigen::MatrixX3d& T = gen().templatePositions();
  const Body& male = test::testBody(BodyPreset::Male).body;
  const Body& female = test::testBody(BodyPreset::Female, BodySize::Small).body;
  for (const Eigen::MatrixX3d* P : {&T, &male.positions(), &female.positions()})
    for (int v = 0; v < P->rows(); ++v) {
      const int w = mv[static_cast<size_t>(v)];
      ASSERT_EQ((*P)(w, 0), -(*P)(v, 0)) << v;
      ASSERT_EQ((*P)(w, 1), (*P)(v, 1)) << v;
      ASSERT_EQ((*P)(w, 2), (*P)(v, 2)) << v;
    }
}

TEST(TemplateQuality, CutLoopsArePlanarSimpleEdgeLoops) {
  const DefaultBody& d = test::testBody(BodyPreset::Male);
  const Eigen::MatrixX3d& T = gen().templatePositions();
  const auto& mv = gen().mirrorVertex();
  std::set<std::pair<int, int>> edges;
  const auto& F = gen().faces();
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(F(f, k), F(f, (k + 1) % 3)));
  ASSERT_EQ(d.anatomy.cuts.size(), static_cast<size_t>(kCutCount));
  std::vector<std::set<int>> sets;
  for (const CutLoop& c : d.anatomy.cuts) {
    const auto& loop = c.edgeLoop;
    ASSERT_GE(loop.size(), 10u) << cutName(c.name);
    sets.emplace_back(loop.begin(), loop.end());
    EXPECT_EQ(sets.back().size(), loop.size()) << cutName(c.name) << " is not simple";
    for (size_t i = 0; i < loop.size(); ++i)
      EXPECT_TRUE(edges.count(std::minmax(loop[i], loop[(i + 1) % loop.size()]))) << cutName(c.name) << " " << i;
    // on a plane on the template (the smallest principal direction of the loop's vertices)
    Eigen::Vector3d ctr = Eigen::Vector3d::Zero();
    for (int v : loop) ctr += T.row(v).transpose();
    ctr /= static_cast<double>(loop.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (int v : loop) C += (T.row(v).transpose() - ctr) * (T.row(v) - ctr.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    const Eigen::Vector3d n = es.eigenvectors().col(0);
    double worst = 0;
    for (int v : loop) worst = std::max(worst, std::abs(n.dot(T.row(v).transpose() - ctr)));
    EXPECT_LT(worst, 1e-6) << cutName(c.name) << " is off its plane";
  }
  // left and right loops are each other's mirror images
  auto mirrored = [&](const std::set<int>& s) {
    std::set<int> out;
    for (int v : s) out.insert(mv[static_cast<size_t>(v)]);
    return out;
  };
  for (auto [l, r] : {std::pair{CutName::LeftWrist, CutName::RightWrist},
                      {CutName::LeftAnkle, CutName::RightAnkle},
                      {CutName::LeftShortSleeve, CutName::RightShortSleeve},
                      {CutName::LeftShortLeg, CutName::RightShortLeg},
                      {CutName::Neck, CutName::Neck},
                      {CutName::Waist, CutName::Waist},
                      {CutName::HipBottom, CutName::HipBottom}})
    EXPECT_EQ(mirrored(sets[static_cast<size_t>(l)]), sets[static_cast<size_t>(r)]) << cutName(l);
}

// The template is moved by generate(): report the quality there and keep it within what was measured.
TEST(TemplateQuality, GeneratedBodies) {
  for (auto [p, s] : {std::pair{BodyPreset::Male, BodySize::Medium}, std::pair{BodyPreset::Female, BodySize::Medium},
                      std::pair{BodyPreset::Male, BodySize::Large}, std::pair{BodyPreset::Female, BodySize::Small}}) {
    const DefaultBody& b = test::testBody(p, s);
    const MeshQuality q = measureMeshQuality(b.body.positions(), b.body.faces());
    print(presetName(p) + " size " + std::to_string(static_cast<int>(s)), q);
    // measured: generate() squeezes a few triangles in the armpit crease of the large body, which its sliver
    // repair spreads out again (min angle 4.8 deg there, 6-30 deg elsewhere), and stretches some anisotropically
    // (0.1-0.5 % of the edges get a mildly negative cotan weight)
    EXPECT_GT(q.minAngle, 3.0);
    EXPECT_LT(q.maxAngle, 165.0);
    EXPECT_LT(q.shareBelow10, 0.001);
    EXPECT_LT(q.negativeCotanEdges, 0.01 * 1.5 * q.faces);
  }
}

} // namespace
} // namespace stylevo
