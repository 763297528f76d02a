// WorkSurface: one assembly of the body, domain and machinery for the CLI, the app and the engine.
#include "core/work/work_surface.h"

#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/design/field_to_curves.h"
#include "core/design/round_trip.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/primitives.h"
#include "core/util/error.h"
#include "support/bodies.h"
#include "support/body_variants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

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

namespace stylevo {
namespace {

TEST(WorkSurface, CoarseMeshesAreRemeshedToTheBandScaleUnlessKept) {
  // A 5 cm mesh: triangles five times wider than the design field's 1 cm band.
  const std::string path = std::string(STYLEVO_TEST_OUTPUT_DIR) + "/coarse_sphere.obj";
  saveObj(makeSphere(20.0, 5.0), path);
  BodySource source = BodySource::file(path);
  source.load.units = Units::Centimetre;
  const auto remeshed = WorkSurface::build(source);
  EXPECT_NEAR(remeshed->body().meanEdgeLength(), 1.0, 0.2);
  ASSERT_TRUE(remeshed->loadReport().has_value());
  EXPECT_TRUE(remeshed->loadReport()->remeshed);
  bool said = false;
  for (const std::string& w : remeshed->notes()) said = said || w.find("remeshed from") != std::string::npos;
  EXPECT_TRUE(said) << "the report says the mesh was remeshed";
  source.keepMesh = true;
  const auto kept = WorkSurface::build(source);
  EXPECT_GT(kept->body().meanEdgeLength(), 3.0);
  EXPECT_FALSE(kept->loadReport()->remeshed);
}

// Issue 14: a designer's own body, loaded from a file, gets everything the default body has. Generated bodies handed
// over as other tools would (a T-pose lying along Z facing +X; a 5 cm base mesh, remeshed to 1 cm on loading; a female
// with her arms at 20 degrees, facing -Z; a male with his arms at 60 degrees, Z up, without hands and feet, open at the
// wrists and ankles) and the shared real A- and T-pose bodies (skipped when absent) are loaded through WorkSurface
// (loader, remesh, detection, domain): the default streamlines are made and solve, and the ten exemplars are made and
// score, each with the panel count it has on the default body. (Mended for issue 14: diagonal_wrap's 3 panels on the
// default body and spiral_legs' 17 on the 5 cm body were junction splitting leaving 1 mm pieces at a curve's end; on
// the real A-pose raglan's 5, set_in_sleeves' 12 and contrast_sides' 7 were recipes placed for the generator's
// proportions; on the T-poses back_yoke's yoke ran along the arms; on the real bodies raglan's loop zig-zagged across
// the side seam in the armpit's crease: exemplars.cpp.) Raglan's and back_yoke's networks have the default body's 13
// and 12 curves on every body (the yoke ends on both top-arm seams; on the real T-pose it ran to the cuffs: 10). On the
// 5 cm body one round trip of raglan drifts no more than on the default body (within 0.03 cm; measured 0.015 against
// 0.013). The male variants are made from the default body itself (the male preset).
TEST(WorkSurface, LoadedBodiesGetTheDefaultBodysStreamlinesAndExemplars) {
  const WorkSurface& ref = defaultSurface();
  // Panels of at least 10 cm^2, as the exemplar round-trip tests count them. No exemplar may have a panel under the
  // converter's minimum: field -> curves would fill it on the first round trip (spiral_legs' 5 cm^2 wedges between a
  // helix and the inner seam at the ankle cuffs did, 20 -> 18 panels). The smallest is taken over the components
  // PanelOptions' default counts (5 cm^2 and up).
  const double countFrom = 10.0, minPanelArea = FieldToCurvesOptions{}.minPanelArea;
  auto panels = [&](const WorkSurface& ws, const Design& d) {
    int n = 0;
    double smallest = 1e300;
    for (const Panel& p : computePanels(ws.surface(), ws.converter().toField(d.curves)).panels) {
      smallest = std::min(smallest, p.area);
      n += p.area >= countFrom ? 1 : 0;
    }
    EXPECT_GE(smallest, minPanelArea) << d.name;
    return n;
  };
  std::vector<int> refPanels;
  std::vector<size_t> refCurves;
  std::string refCounts;
  for (const Design& d : makeExemplars(ref.requireDomain())) {
    refPanels.push_back(panels(ref, d));
    refCurves.push_back(d.curves.curves.size());
    refCounts += " " + std::to_string(refPanels.back());
  }
  std::printf("default body: panels%s\n", refCounts.c_str());
  const Design refRaglan = makeExemplar(ref.requireDomain(), "raglan");
  const Design refBackYoke = makeExemplar(ref.requireDomain(), "back_yoke");
  // Junctions with a curve to the neck (a boundary node within 15 cm of the neck's front point): back_yoke's yoke meets
  // the top-arm seams there, one on each side. (On the generated T-pose it met the underarm seams 20 cm out along the
  // arms, with the same curve and panel counts: no junction on the way to the neck.)
  auto junctionsToTheNeck = [](const Design& d, const Anatomy& a) {
    int n = 0;
    for (int node = 0; node < static_cast<int>(d.curves.nodes.size()); ++node) {
      if (d.curves.nodes[node].kind != CurveNodeKind::Junction) continue;
      bool toNeck = false;
      for (const Curve& c : d.curves.curves) {
        if (c.closed() || (c.startNode != node && c.endNode != node)) continue;
        const CurveNode& other = d.curves.nodes[c.startNode == node ? c.endNode : c.startNode];
        toNeck = toNeck || (other.kind == CurveNodeKind::Boundary &&
                            (other.position - a.landmarks.neckBase.position).norm() < 15.0);
      }
      n += toNeck ? 1 : 0;
    }
    return n;
  };
  const int refYokeJunctions = junctionsToTheNeck(refBackYoke, ref.surfaceAnatomy());
  EXPECT_EQ(refYokeJunctions, 2);
  const double refDrift =
      curveDistance(ref.surface(), ref.converter().toCurves(ref.converter().toField(refRaglan.curves)),
                    refRaglan.curves)
          .mean;

  ASSERT_NE(ref.bodyAnatomy(), nullptr);
  const Body& male = ref.body();
  const Anatomy& maleAnatomy = *ref.bodyAnatomy();
  const DefaultBody& female = test::testBody(BodyPreset::Female);
  const auto convention = test::axisConvention; // rotations to other axis conventions
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  struct Loaded {
    std::string name, path;
  };
  std::vector<Loaded> bodies;
  auto save = [&](const std::string& name, const std::string& file, const Body& b) {
    const std::string path = std::string(STYLEVO_TEST_OUTPUT_DIR) + "/" + file;
    saveObj(b, path);
    bodies.push_back({name, path});
  };
  {
    const test::BodyVariant tpose = test::armsAt(male, maleAnatomy, 90.0);
    save("T-pose, Z up, facing +X", "loaded_tpose_z_up.obj",
         test::rotated(tpose.body, tpose.landmarks, convention(Y, Z, X), "tpose_z_up").body);
  }
  save("5 cm base mesh", "loaded_5cm.obj", test::decimated(male, 850));
  {
    const test::BodyVariant arms = test::armsAt(female.body, female.anatomy, 20.0);
    save("female, arms at 20 degrees, facing -Z", "loaded_female_arms20.obj",
         test::rotated(arms.body, arms.landmarks, convention(-X, Y, -Z), "female_arms20").body);
  }
  {
    const test::BodyVariant arms = test::armsAt(male, maleAnatomy, 60.0);
    const Body open = test::withoutRegions(arms.body, maleAnatomy.vertexRegion,
                                           {Region::LeftHand, Region::RightHand, Region::LeftFoot, Region::RightFoot},
                                           false, "no_hands_feet");
    save("arms at 60 degrees, Z up, no hands or feet", "loaded_arms60_open.obj",
         test::rotated(open, arms.landmarks, convention(X, Z, -Y), "arms60_z_up").body);
  }
  for (const auto& [name, file] :
       {std::pair<std::string, std::string>{"shared real A-pose", "garmentcode_mean_male.obj"},
        {"shared real T-pose", "garmentcode_mean_all_tpose.obj"}}) {
    const std::string real = std::string(STYLEVO_SHARED_BODIES_DIR) + "/" + file;
    if (std::ifstream(real).good()) bodies.push_back({name, real});
  }

  for (const Loaded& l : bodies) {
    SCOPED_TRACE(l.name);
    const auto ws = WorkSurface::build(BodySource::file(l.path));
    ASSERT_TRUE(ws->hasDomain()) << ws->domainError();
    EXPECT_EQ(countBoundaryLoops(ws->surface()), 5); // neck, wrists, ankles
    const StrokeSet strokes = ws->defaultStrokes();
    EXPECT_FALSE(strokes.strokes.empty());
    const DirectionField field = ws->solveField(strokes);
    EXPECT_EQ(static_cast<int>(field.directions.rows()), ws->surface().numFaces());
    const std::vector<Design> designs = makeExemplars(ws->requireDomain());
    ASSERT_EQ(designs.size(), refPanels.size());
    std::string counts;
    for (size_t i = 0; i < designs.size(); ++i) {
      const int n = panels(*ws, designs[i]);
      EXPECT_EQ(n, refPanels[i]) << designs[i].name;
      EXPECT_GT(ws->score(field, designs[i].curves).F, 0.0) << designs[i].name;
      counts += " " + std::to_string(n);
    }
    const Design& raglan = designs[4];
    ASSERT_EQ(raglan.name, "raglan");
    EXPECT_EQ(raglan.curves.curves.size(), refRaglan.curves.curves.size()) << "one crossing at each armpit";
    // One crossing of the underarm seam per armhole (on the real T-pose the armhole's plane grazes the torso's side
    // wall: 24 curves), and spiral_legs' helices from seam to seam on every leg length (with a fixed pitch the real
    // T-pose had 35 curves against 45: where the helices crossed the seams depended on the leg's length).
    for (size_t i = 0; i < designs.size(); ++i) {
      if (designs[i].name != "set_in_sleeves" && designs[i].name != "spiral_legs") continue;
      EXPECT_EQ(designs[i].curves.curves.size(), refCurves[i]) << designs[i].name;
    }
    ASSERT_EQ(designs[3].name, "back_yoke");
    EXPECT_EQ(designs[3].curves.curves.size(), refBackYoke.curves.curves.size());
    EXPECT_EQ(junctionsToTheNeck(designs[3], ws->surfaceAnatomy()), refYokeJunctions) << "yoke on the top-arm seams";
    if (l.name == "5 cm base mesh") {
      EXPECT_TRUE(ws->loadReport()->remeshed);
      EXPECT_NEAR(ws->body().meanEdgeLength(), 1.0, 0.2);
      const double drift =
          curveDistance(ws->surface(), ws->converter().toCurves(ws->converter().toField(raglan.curves)), raglan.curves)
              .mean;
      std::printf("raglan, one round trip: %.4f cm on the 5 cm body, %.4f cm on the default body\n", drift, refDrift);
      EXPECT_LE(drift, refDrift + 0.03);
    }
    std::printf(
        "%s: %d -> %d vertices, D_s %.1f cm, panels%s, curves: raglan %zu, set_in_sleeves %zu, spiral_legs %zu\n",
        l.name.c_str(), ws->loadReport()->fileVertices, ws->surface().numVertices(), ws->shoulderWidth(),
        counts.c_str(), raglan.curves.curves.size(), designs[5].curves.curves.size(), designs[7].curves.curves.size());
  }
}

} // namespace
} // namespace stylevo
