// Design exports (app/gui/design_export.h): the GLB reads back with tinygltf with one triangle primitive per panel,
// line strips for the curves, positions in metres and the extras; the OBJ has one polyline per curve piece; the JSON
// reads back with the same curves.
#include "app/gui/design_export.h"
#include "core/design/design_io.h"
#include "core/design/round_trip.h"
#include "core/mesh/primitives.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include <fstream>
#include <iterator>
#include <sstream>

namespace {

using namespace stylevo;

// A sphere (radius 30 cm) with a band around its equator: two panels (north and south) and the ring between them.
struct BandedSphere {
  Body sphere = makeSphere(30.0, 2.5);
  Design design;
  PanelSet panels;
  BandedSphere() {
    DesignField field(sphere.numVertices());
    for (int v = 0; v < sphere.numVertices(); ++v) field(v) = std::abs(sphere.positions()(v, 1)) - 3.0;
    DesignConverter converter(sphere);
    design.name = "banded";
    design.curves = converter.toCurves(field);
    design.fitness = 4.25;
    design.lineage.parents = {"a", "b"};
    design.lineage.operators = {"crossover(k=1)"};
    design.lineage.generation = 3;
    panels = computePanels(sphere, field);
  }
};

TEST(DesignExport, GlbHasOnePrimitivePerPanelLineStripsMetresAndExtras) {
  BandedSphere s;
  ASSERT_EQ(s.panels.count(), 2);
  ASSERT_GT(s.design.curves.numCurves(), 0);
  const std::string path = test::outputPath("export_banded.glb");
  gui::GlbExportOptions options;
  options.panelColors = {{0.2f, 0.6f, 0.9f, 1.0f}, {0.9f, 0.7f, 0.2f, 1.0f}};
  gui::exportDesignGlb(path, s.design, s.panels, s.sphere, options);

  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, path)) << err;
  ASSERT_EQ(m.meshes.size(), 2u);
  const tinygltf::Mesh& panels = m.meshes[0];
  EXPECT_EQ(panels.name, "panels");
  ASSERT_EQ(panels.primitives.size(), 2u);
  int triangles = 0;
  for (const tinygltf::Primitive& p : panels.primitives) {
    EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
    const tinygltf::Accessor& pos = m.accessors[static_cast<size_t>(p.attributes.at("POSITION"))];
    // Metres: the sphere's 30 cm radius is 0.3.
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(pos.maxValues[k], 0.3 + 1e-3);
      EXPECT_GE(pos.minValues[k], -0.3 - 1e-3);
    }
    EXPECT_GT(pos.maxValues[0], 0.25);
    triangles += static_cast<int>(m.accessors[static_cast<size_t>(p.indices)].count / 3);
    EXPECT_GE(p.material, 0);
  }
  EXPECT_EQ(triangles, s.sphere.numFaces()); // every face in exactly one panel
  // The two panels are the north and the south cap: one above the equator, one below (+Y up).
  const auto& a = m.accessors[static_cast<size_t>(panels.primitives[0].attributes.at("POSITION"))];
  const auto& b = m.accessors[static_cast<size_t>(panels.primitives[1].attributes.at("POSITION"))];
  EXPECT_TRUE((a.minValues[1] > -0.05 && b.maxValues[1] < 0.05) || (b.minValues[1] > -0.05 && a.maxValues[1] < 0.05));

  const tinygltf::Mesh& curves = m.meshes[1];
  EXPECT_EQ(curves.name, "curves");
  ASSERT_FALSE(curves.primitives.empty());
  for (const tinygltf::Primitive& p : curves.primitives) {
    EXPECT_EQ(p.mode, TINYGLTF_MODE_LINE_STRIP);
    const tinygltf::Accessor& pos = m.accessors[static_cast<size_t>(p.attributes.at("POSITION"))];
    EXPECT_GE(pos.count, 2u);
    EXPECT_LT(std::abs(pos.maxValues[1]), 0.05); // the ring lies near the equator
  }

  ASSERT_FALSE(m.nodes.empty());
  const tinygltf::Value& extras = m.nodes[0].extras;
  ASSERT_TRUE(extras.IsObject());
  EXPECT_EQ(extras.Get("name").Get<std::string>(), "banded");
  EXPECT_NEAR(extras.Get("F").GetNumberAsDouble(), 4.25, 1e-12);
  EXPECT_EQ(extras.Get("panels").GetNumberAsInt(), 2);
  const tinygltf::Value& lineage = extras.Get("lineage");
  EXPECT_EQ(lineage.Get("parents").ArrayLen(), 2u);
  EXPECT_EQ(lineage.Get("operators").Get(0).Get<std::string>(), "crossover(k=1)");
  EXPECT_EQ(lineage.Get("generation").GetNumberAsInt(), 3);
}

TEST(DesignExport, ObjPolylinesAndJsonRoundTrip) {
  BandedSphere s;
  const std::string obj = test::outputPath("export_banded.obj");
  gui::exportCurvesObj(obj, s.design, s.sphere);
  std::ifstream in(obj);
  int vertices = 0, lines = 0;
  double maxRadius = 0, maxAbsY = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      double x, y, z;
      ls >> x >> y >> z;
      ++vertices;
      maxRadius = std::max(maxRadius, std::sqrt(x * x + y * y + z * z));
      maxAbsY = std::max(maxAbsY, std::abs(y));
    } else if (tag == "l") {
      ++lines;
      int idx = 0, count = 0;
      while (ls >> idx) {
        EXPECT_GE(idx, 1);
        EXPECT_LE(idx, vertices);
        ++count;
      }
      EXPECT_GE(count, 2);
    }
  }
  EXPECT_GE(lines, s.design.curves.numCurves());
  EXPECT_LE(maxRadius, 30.0 + 1e-4); // cm, on the sphere (chords lie inside it)
  EXPECT_LT(maxAbsY, 3.0);           // the ring in the band

  const std::string json = test::outputPath("export_banded.json");
  gui::exportDesignJson(json, s.design, s.sphere);
  const Design back = readDesign(json, s.sphere);
  EXPECT_EQ(back.curves.numCurves(), s.design.curves.numCurves());
  EXPECT_EQ(back.lineage.generation, 3);
}

} // namespace
