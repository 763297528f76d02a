// Flattening analytic surfaces: a cylinder cut open is a rectangle, a hemisphere cap has the ARAP distortion of a
// positively curved cap, and shapes that cannot be cut to a disc are refused with the panel's name.
#include "core/pattern/flatten.h"

#include "core/mesh/primitives.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stylevo {
namespace {

PanelMesh meshOf(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  PanelMesh m;
  m.positions = V;
  m.faces = F;
  m.pointId.resize(V.rows());
  m.domainVertex.resize(V.rows());
  for (int i = 0; i < V.rows(); ++i) m.pointId[i] = m.domainVertex[i] = i;
  return m;
}

// Faces of `body` whose centroid satisfies keep, compacted.
PanelMesh submesh(const Body& body, const std::function<bool(const Eigen::Vector3d&)>& keep) {
  std::vector<int> index(body.numVertices(), -1);
  std::vector<Eigen::Vector3i> faces;
  std::vector<Eigen::Vector3d> points;
  for (int f = 0; f < body.numFaces(); ++f) {
    const Eigen::Vector3d c = (body.corner(f, 0) + body.corner(f, 1) + body.corner(f, 2)) / 3.0;
    if (!keep(c)) continue;
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) {
      const int v = body.faces()(f, k);
      if (index[v] < 0) {
        index[v] = static_cast<int>(points.size());
        points.push_back(body.positions().row(v).transpose());
      }
      t[k] = index[v];
    }
    faces.push_back(t);
  }
  Eigen::MatrixX3d V(points.size(), 3);
  Eigen::MatrixX3i F(faces.size(), 3);
  for (size_t i = 0; i < points.size(); ++i) V.row(i) = points[i].transpose();
  for (size_t i = 0; i < faces.size(); ++i) F.row(i) = faces[i].transpose();
  return meshOf(V, F);
}

TEST(Flatten, CylinderCutOpenIsARectangle) {
  const double r = 10.0, h = 30.0;
  const Body cylinder = makeCylinder(r, h, 1.0);
  PanelMesh m = meshOf(cylinder.positions(), cylinder.faces());
  cutToDisc(m, "cylinder");
  EXPECT_EQ(m.loopsBefore, 2);
  ASSERT_EQ(m.cuts.size(), 1u);
  // The shortest edge path between the rims: a generator, lengthened by the zigzag along mesh edges.
  EXPECT_GE(m.cuts[0].length, h - 1e-9);
  EXPECT_LT(m.cuts[0].length, 1.2 * h);
  const FlatPanel flat = flattenPanel(m, "cylinder");
  EXPECT_EQ(flat.distortion.flippedTriangles, 0);
  EXPECT_NEAR(flat.distortion.areaRatio, 1.0, 0.005);
  EXPECT_LT(flat.distortion.maxStretch, 0.005); // developable: ARAP is an isometry
  // Rectangle: the two rims (garment edges) are straight, parallel segments of the rim's length, h apart (the
  // cut itself follows mesh edges, so its two sides zigzag alike).
  const int n = static_cast<int>(m.boundary.size());
  std::vector<std::vector<Eigen::Vector2d>> rims;
  int start = 0;
  while (m.boundaryNeighbour[start] != kCutEdge) ++start;
  for (int j = 1; j <= n; ++j) {
    const int i = (start + j) % n;
    if (m.boundaryNeighbour[i] != kGarmentEdge) continue;
    if (m.boundaryNeighbour[(i + n - 1) % n] != kGarmentEdge) rims.emplace_back();
    rims.back().push_back(flat.uv.row(m.boundary[i]).transpose());
    rims.back().push_back(flat.uv.row(m.boundary[(i + 1) % n]).transpose());
  }
  ASSERT_EQ(rims.size(), 2u);
  const double rimLength = 2.0 * M_PI * r;
  Eigen::Vector2d dir[2];
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d a = rims[k].front(), b = rims[k].back();
    EXPECT_NEAR((b - a).norm(), rimLength, 0.005 * rimLength);
    dir[k] = (b - a).normalized();
    for (const auto& p : rims[k]) {
      const Eigen::Vector2d q = p - a;
      EXPECT_LT(std::abs(q.x() * dir[k].y() - q.y() * dir[k].x()), 0.005 * h) << "rim not straight";
    }
  }
  EXPECT_GT(std::abs(dir[0].dot(dir[1])), std::cos(0.005)) << "rims not parallel";
  const Eigen::Vector2d q = rims[1].front() - rims[0].front();
  EXPECT_NEAR(std::abs(q.x() * dir[0].y() - q.y() * dir[0].x()), h, 0.005 * h);
  EXPECT_LT(flat.distortion.maxEdgeLengthError, 1e-3);
}

TEST(Flatten, HemisphereCapHasTheArapDistortionOfACurvedCap) {
  const double r = 10.0;
  const Body sphere = makeSphere(r, 0.8);
  PanelMesh m = submesh(sphere, [](const Eigen::Vector3d& c) { return c.y() > 0.0; });
  cutToDisc(m, "hemisphere");
  EXPECT_EQ(m.loopsBefore, 1);
  EXPECT_TRUE(m.cuts.empty());
  const FlatPanel flat = flattenPanel(m, "hemisphere");
  const PanelDistortion& d = flat.distortion;
  EXPECT_EQ(d.flippedTriangles, 0);
  // The rim is a garment edge (not sewn), so this is ARAP's own free-boundary result. A cap of total Gauss
  // curvature 2 pi cannot be flattened isometrically: ARAP keeps the area within ~5 % (measured 0.962 at 0.8 cm
  // edges) and pays in shape, ~30 % stretch over most of the cap (measured p95 0.33, max 0.42); a conformal map
  // would instead shrink the pole's area by half.
  EXPECT_GT(d.areaRatio, 0.90);
  EXPECT_LT(d.areaRatio, 0.99);
  EXPECT_GT(d.p95Stretch, 0.15);
  EXPECT_LT(d.p95Stretch, 0.45);
  EXPECT_LT(d.maxStretch, 0.6);
  EXPECT_FALSE(d.flagged == (std::abs(d.areaRatio - 1.0) <= 0.03));
  EXPECT_LT(d.maxEdgeLengthError, 1e-3);
}

TEST(Flatten, TorusCannotBeCutToADisc) {
  // A torus with one hole punched has genus 1: refused, naming the panel.
  const int nu = 24, nv = 12;
  Eigen::MatrixX3d V(nu * nv, 3);
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      V.row(i * nv + j) << (10 + 3 * std::cos(v)) * std::cos(u), 3 * std::sin(v), (10 + 3 * std::cos(v)) * std::sin(u);
    }
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      if (i == 0 && j == 0) continue; // the hole
      const int a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv,
                d = i * nv + (j + 1) % nv;
      faces.push_back({a, d, c});
      faces.push_back({a, c, b});
    }
  Eigen::MatrixX3i F(faces.size(), 3);
  for (size_t i = 0; i < faces.size(); ++i) F.row(i) = faces[i].transpose();
  PanelMesh m = meshOf(V, F);
  try {
    cutToDisc(m, "panel 7");
    FAIL() << "a punctured torus was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("panel 7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("genus 1"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace stylevo
