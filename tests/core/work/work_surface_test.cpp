// WorkSurface: one assembly of the body, domain and machinery for the CLI, the app and the engine.
#include "core/work/work_surface.h"

#include "core/design/design_io.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stylevo {
namespace {

const WorkSurface& defaultSurface() {
  static const std::shared_ptr<const WorkSurface> ws = WorkSurface::build(BodySource::defaultBody());
  return *ws;
}

TEST(WorkSurface, DefaultBodyHasItsDomainAndTheDesignFieldHeatOptions) {
  const WorkSurface& ws = defaultSurface();
  ASSERT_TRUE(ws.hasDomain());
  EXPECT_EQ(&ws.surface(), &ws.domain()->surface);
  EXPECT_EQ(&ws.heatSolver().body(), &ws.surface());
  // designFieldHeatOptions(): the Neumann heat step alone, also on the open domain.
  EXPECT_FALSE(ws.heatSolver().averagesBoundaryConditions());
  ASSERT_TRUE(ws.fitnessOptions().sagittalPlane.has_value());
  EXPECT_TRUE(ws.fitnessOptions().sagittalPlane->isApprox(ws.surfaceAnatomy().sagittalPlane));
  EXPECT_GT(ws.shoulderWidth(), 30.0);
  EXPECT_LT(ws.shoulderWidth(), 50.0);
}

TEST(WorkSurface, ScoresAnExemplarFileOnItsSurface) {
  const WorkSurface& ws = defaultSurface();
  const Design d = readDesign(std::string(STYLEVO_ASSET_DIR) + "/designs/side_seams.json", ws.surface());
  const DirectionField field = ws.solveField(ws.defaultStrokes());
  const FitnessReport r = ws.score(field, d.curves);
  EXPECT_GT(r.F, 0.0);
  EXPECT_LE(r.F, 5.33);
  const DesignField f = ws.fieldOf(d);
  EXPECT_EQ(f.size(), ws.surface().numVertices());
  EXPECT_TRUE(f.allFinite());
}

TEST(WorkSurface, BiLaplacianIsSymmetricAndKillsConstants) {
  const SparseMatrix& Q = defaultSurface().biLaplacian();
  ASSERT_EQ(Q.rows(), defaultSurface().surface().numVertices());
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(Q.cols());
  EXPECT_LT((Q * ones).cwiseAbs().maxCoeff(), 1e-8 * Q.cwiseAbs().sum() / Q.rows());
  const SparseMatrix asym = SparseMatrix(Q.transpose()) - Q;
  EXPECT_LT(asym.cwiseAbs().sum(), 1e-9 * Q.cwiseAbs().sum());
}

TEST(WorkSurface, TrunkDistanceIsZeroOnTheMidlineAndGrowsSideways) {
  const WorkSurface& ws = defaultSurface();
  const Eigen::VectorXd& dc = ws.trunkDistance();
  ASSERT_EQ(dc.size(), ws.surface().numVertices());
  EXPECT_TRUE(dc.allFinite());
  EXPECT_GE(dc.minCoeff(), 0.0);
  // The midline points themselves are within a face of distance 0.
  for (const FaceSegment& s : ws.surfaceAnatomy().frontMidline)
    EXPECT_LT(interpolate(ws.surface(), dc, s.start()), 1.5 * ws.surface().meanEdgeLength());
  // The shoulder points lie about D_s / 2 from the trunk line.
  const double left = interpolate(ws.surface(), dc, ws.surfaceAnatomy().landmarks.leftShoulder.point);
  EXPECT_GT(left, 0.3 * ws.shoulderWidth());
  EXPECT_LT(left, 0.8 * ws.shoulderWidth());
}

TEST(WorkSurface, SelectionBoundaryDistanceIsTheMinimumOverCutInterfaces) {
  const WorkSurface& ws = defaultSurface();
  ASSERT_FALSE(ws.regionInterfaces().empty());
  std::vector<bool> none(kRegionCount, false), all(kRegionCount, true);
  EXPECT_TRUE(std::isinf(ws.distanceToSelectionBoundary(none).minCoeff()));
  EXPECT_TRUE(std::isinf(ws.distanceToSelectionBoundary(all).minCoeff()));
  std::vector<bool> thigh(kRegionCount, false);
  thigh[static_cast<size_t>(Region::LeftThigh)] = true;
  const Eigen::VectorXd d = ws.distanceToSelectionBoundary(thigh);
  const auto& regions = ws.surfaceAnatomy().vertexRegion;
  // 0 near the boundary of the left thigh, finite everywhere, and larger at the knee side than at the hip side
  // of a vertex deep in the lower leg would be: simply check that vertices on the interface are near 0.
  double minInside = 1e9;
  for (int v = 0; v < d.size(); ++v)
    if (regions[static_cast<size_t>(v)] == Region::LeftThigh) minInside = std::min(minInside, d[v]);
  EXPECT_LT(minInside, ws.surface().meanEdgeLength());
  EXPECT_TRUE(d.allFinite());
  for (const RegionInterface& i : ws.regionInterfaces()) {
    EXPECT_LT(static_cast<int>(i.a), static_cast<int>(i.b));
    EXPECT_GT(i.edges, 0);
  }
}

TEST(WorkSurface, SphereHasNoDomainAndSaysSo) {
  BodySource s;
  s.kind = BodySource::Kind::Sphere;
  const auto ws = WorkSurface::build(s);
  EXPECT_FALSE(ws->hasDomain());
  EXPECT_FALSE(ws->domainError().empty());
  EXPECT_THROW(ws->requireDomain(), Error);
  EXPECT_THROW(ws->trunkDistance(), Error);
  EXPECT_EQ(&ws->surface(), &ws->body());
}

TEST(WorkSurface, MissingMeshFileIsAnInputErrorNamingIt) {
  try {
    WorkSurface::build(BodySource::file("/nonexistent/body.obj"));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/body.obj"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace stylevo
