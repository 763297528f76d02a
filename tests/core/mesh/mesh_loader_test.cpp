// Loading bodies: every format gives the same body, units and up axis are detected, OBJ groups are chosen,
// clean-up fixes and reports broken input, and every kind of bad input throws InputError naming the file.
#include "core/mesh/mesh_loader.h"
#include "core/mesh/primitives.h"
#include "core/util/error.h"
#include "support/meshes.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

using namespace stylevo;
using stylevo::test::outputPath;

namespace {

// A closed, body-like test shape in cm, Y up, facing +Z, 170 cm tall: an icosphere stretched to a tapering
// column (wide "feet", narrow "head"), wider in X than in Z, with the bottom pushed forward like toes.
Body makeTestFigure(int subdivisions = 4) {
  const Body s = makeIcosphere(1.0, subdivisions);
  Eigen::MatrixX3d P = s.positions();
  for (int i = 0; i < P.rows(); ++i) {
    const double t = (P(i, 1) + 1.0) / 2.0; // 0 at the feet, 1 at the head
    const double wx = 25.0 - 15.0 * t, wz = 0.6 * wx;
    const double toes = 8.0 * std::max(0.0, 1.0 - t / 0.1);
    P.row(i) = Eigen::RowVector3d(wx * P(i, 0), 170.0 * t, wz * P(i, 2) + toes);
  }
  return Body(P, s.faces(), "figure");
}

// The figure in file coordinates: scaled by 1/cmPerUnit and rotated by R (file = R * body).
Body inFileFrame(const Body& b, double cmPerUnit, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::MatrixX3d P = (b.positions() * R.transpose()) / cmPerUnit;
  Eigen::MatrixX3i F = b.faces();
  if (R.determinant() < 0) F.col(1).swap(F.col(2));
  return Body(P, F, b.name());
}

// Z up, -Y front (Blender's convention): body (x, y, z) -> file (x, -z, y).
Eigen::Matrix3d zUp() {
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return R;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

void writeWithOpenMesh(const Body& b, const std::string& path, bool binary) {
  OpenMesh::IO::Options opt;
  if (binary) opt += OpenMesh::IO::Options::Binary;
  ASSERT_TRUE(OpenMesh::IO::write_mesh(b.mesh(), path, opt)) << path;
}

// glTF with the mesh split into one vertex triple per face (as at UV seams) under a parent node scaling by 2
// and a child node translating by t, so the loader must compose transforms and weld.
void writeGltf(const Body& b, const std::string& path, bool binary) {
  const Eigen::Vector3d t(0.1, -0.2, 0.05);
  std::vector<float> pos;
  std::vector<std::uint32_t> idx;
  for (int f = 0; f < b.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d local = b.corner(f, k) / 2.0 - t;
      for (int c = 0; c < 3; ++c) pos.push_back(static_cast<float>(local[c]));
      idx.push_back(static_cast<std::uint32_t>(3 * f + k));
    }
  tinygltf::Model model;
  tinygltf::Buffer buf;
  buf.data.resize(pos.size() * 4 + idx.size() * 4);
  std::memcpy(buf.data.data(), pos.data(), pos.size() * 4);
  std::memcpy(buf.data.data() + pos.size() * 4, idx.data(), idx.size() * 4);
  model.buffers.push_back(buf);
  tinygltf::BufferView pv;
  pv.buffer = 0;
  pv.byteOffset = 0;
  pv.byteLength = pos.size() * 4;
  pv.target = TINYGLTF_TARGET_ARRAY_BUFFER;
  tinygltf::BufferView iv;
  iv.buffer = 0;
  iv.byteOffset = pos.size() * 4;
  iv.byteLength = idx.size() * 4;
  iv.target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
  model.bufferViews = {pv, iv};
  tinygltf::Accessor pa;
  pa.bufferView = 0;
  pa.byteOffset = 0;
  pa.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  pa.count = pos.size() / 3;
  pa.type = TINYGLTF_TYPE_VEC3;
  const Eigen::Vector3f lo = Eigen::Map<const Eigen::MatrixXf>(pos.data(), 3, pa.count).rowwise().minCoeff();
  const Eigen::Vector3f hi = Eigen::Map<const Eigen::MatrixXf>(pos.data(), 3, pa.count).rowwise().maxCoeff();
  pa.minValues = {lo[0], lo[1], lo[2]};
  pa.maxValues = {hi[0], hi[1], hi[2]};
  tinygltf::Accessor ia;
  ia.bufferView = 1;
  ia.byteOffset = 0;
  ia.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  ia.count = idx.size();
  ia.type = TINYGLTF_TYPE_SCALAR;
  model.accessors = {pa, ia};
  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = 0;
  prim.indices = 1;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.primitives.push_back(prim);
  model.meshes.push_back(mesh);
  tinygltf::Node parent, child;
  parent.scale = {2.0, 2.0, 2.0};
  parent.children = {1};
  child.translation = {t[0], t[1], t[2]};
  child.mesh = 0;
  model.nodes = {parent, child};
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.asset.version = "2.0";
  tinygltf::TinyGLTF writer;
  ASSERT_TRUE(writer.WriteGltfSceneToFile(&model, path, true, true, true, binary)) << path;
}

void expectSameBody(const Body& expected, const LoadedBody& got, double relTol) {
  EXPECT_EQ(got.body.numVertices(), expected.numVertices());
  EXPECT_EQ(got.body.numFaces(), expected.numFaces());
  EXPECT_NEAR(got.body.totalArea(), expected.totalArea(), relTol * expected.totalArea());
  EXPECT_NEAR(got.report.heightCm, 170.0, relTol * 170.0);
  EXPECT_NEAR((got.body.bboxMin() - expected.bboxMin()).norm(), 0.0, relTol * 170.0);
  EXPECT_NEAR((got.body.bboxMax() - expected.bboxMax()).norm(), 0.0, relTol * 170.0);
  EXPECT_EQ(got.report.boundaryLoops, 0);
  EXPECT_EQ(got.report.cleanup.components, 1);
  EXPECT_FALSE(got.body.hasBoundary());
}

// Signed volume; positive when faces point outward.
double volume(const Body& b) {
  double v = 0;
  for (int f = 0; f < b.numFaces(); ++f) v += b.corner(f, 0).dot(b.corner(f, 1).cross(b.corner(f, 2))) / 6.0;
  return v;
}

void expectInputError(const std::string& path, const std::string& fault, const LoadOptions& opt = {}) {
  try {
    loadBody(path, opt);
    ADD_FAILURE() << path << ": expected InputError (" << fault << ")";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(fault), std::string::npos) << "expected '" << fault << "' in: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": expected InputError, got " << e.what();
  }
}

} // namespace

TEST(MeshLoader, EachFormatGivesTheSameBody) {
  const Body figure = makeTestFigure();
  const Body file = inFileFrame(figure, 100.0, zUp()); // metres, Z up
  struct Case {
    std::string name;
    std::function<void(const std::string&)> write;
    double tol;
  };
  const std::vector<Case> cases = {
      {"figure.obj", [&](const std::string& p) { saveObj(file, p); }, 1e-9},
      {"figure_ascii.ply", [&](const std::string& p) { writeWithOpenMesh(file, p, false); }, 1e-5},
      {"figure_binary.ply", [&](const std::string& p) { writeWithOpenMesh(file, p, true); }, 1e-5},
      {"figure_ascii.stl", [&](const std::string& p) { writeWithOpenMesh(file, p, false); }, 1e-5},
      {"figure_binary.stl", [&](const std::string& p) { writeWithOpenMesh(file, p, true); }, 1e-5},
      {"figure.off", [&](const std::string& p) { writeWithOpenMesh(file, p, false); }, 1e-5},
      {"figure.gltf", [&](const std::string& p) { writeGltf(file, p, false); }, 1e-5},
      {"figure.glb", [&](const std::string& p) { writeGltf(file, p, true); }, 1e-5},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = outputPath(c.name);
    c.write(path);
    const LoadedBody got = loadBody(path);
    expectSameBody(figure, got, c.tol);
    EXPECT_EQ(got.report.normalization.unit, Units::Metre);
    EXPECT_EQ(got.report.normalization.upAxis, "+Z");
    EXPECT_EQ(got.report.normalization.frontAxis, "-Y");
    EXPECT_GT(volume(got.body), 0.0);
    // Positions come back in the body frame (the loader does not translate).
    const double maxErr = (got.body.positions() - figure.positions()).cwiseAbs().maxCoeff();
    if (got.body.numVertices() == figure.numVertices() && (c.name == "figure.obj" || c.name == "figure.off")) {
      EXPECT_LT(maxErr, 1e-3);
    }
    const std::string ext = std::filesystem::path(path).extension().string().substr(1);
    EXPECT_EQ(got.report.format, ext);
  }
}

TEST(MeshLoader, GltfWeldsSeamSplitVertices) {
  const Body file = inFileFrame(makeTestFigure(3), 100.0);
  const std::string path = outputPath("split.glb");
  writeGltf(file, path, true);
  const LoadedBody got = loadBody(path);
  EXPECT_EQ(got.report.fileVertices, 3 * file.numFaces());
  EXPECT_EQ(got.body.numVertices(), file.numVertices());
  EXPECT_EQ(got.report.cleanup.verticesWelded, 3 * file.numFaces() - file.numVertices());
}

namespace {

// A one-primitive glTF with the given positions, optional uint16 indices (empty = none) and mode.
void writeRawGltf(const std::string& path, const std::vector<float>& pos, const std::vector<std::uint16_t>& idx,
                  int mode) {
  tinygltf::Model model;
  tinygltf::Buffer buf;
  buf.data.resize(pos.size() * 4 + idx.size() * 2);
  std::memcpy(buf.data.data(), pos.data(), pos.size() * 4);
  if (!idx.empty()) std::memcpy(buf.data.data() + pos.size() * 4, idx.data(), idx.size() * 2);
  model.buffers.push_back(buf);
  tinygltf::BufferView pv;
  pv.buffer = 0;
  pv.byteLength = pos.size() * 4;
  model.bufferViews.push_back(pv);
  tinygltf::Accessor pa;
  pa.bufferView = 0;
  pa.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  pa.count = pos.size() / 3;
  pa.type = TINYGLTF_TYPE_VEC3;
  model.accessors.push_back(pa);
  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = 0;
  prim.mode = mode;
  if (!idx.empty()) {
    tinygltf::BufferView iv;
    iv.buffer = 0;
    iv.byteOffset = pos.size() * 4;
    iv.byteLength = idx.size() * 2;
    model.bufferViews.push_back(iv);
    tinygltf::Accessor ia;
    ia.bufferView = 1;
    ia.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    ia.count = idx.size();
    ia.type = TINYGLTF_TYPE_SCALAR;
    model.accessors.push_back(ia);
    prim.indices = 1;
  }
  tinygltf::Mesh mesh;
  mesh.primitives.push_back(prim);
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.asset.version = "2.0";
  tinygltf::TinyGLTF writer;
  ASSERT_TRUE(writer.WriteGltfSceneToFile(&model, path, true, true, false, false)) << path;
}

} // namespace

TEST(MeshLoader, GltfStripsFansAndBadAccessors) {
  LoadOptions opt;
  opt.units = Units::None;
  // A strip of 6 vertices zig-zagging along x: 4 triangles covering a 2 x 1 rectangle, all facing +Z.
  const std::string strip = outputPath("strip.gltf");
  writeRawGltf(strip, {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0, 2, 1, 0}, {}, TINYGLTF_MODE_TRIANGLE_STRIP);
  const LoadedBody s = loadBody(strip, opt);
  EXPECT_EQ(s.body.numFaces(), 4);
  EXPECT_NEAR(s.body.totalArea(), 2.0, 1e-6);
  EXPECT_EQ(s.report.boundaryLoops, 1);
  EXPECT_EQ(s.report.cleanup.facesReoriented % 4, 0); // all four agree (flipped together or not at all)
  // A fan around the centre of a regular hexagon, indexed.
  std::vector<float> hex = {0, 0, 0};
  for (int k = 0; k <= 6; ++k)
    for (float c : {std::cos(k * float(M_PI) / 3), std::sin(k * float(M_PI) / 3), 0.0f}) hex.push_back(c);
  std::vector<std::uint16_t> fan = {0, 1, 2, 3, 4, 5, 6, 7};
  const std::string fanPath = outputPath("fan.gltf");
  writeRawGltf(fanPath, hex, fan, TINYGLTF_MODE_TRIANGLE_FAN);
  const LoadedBody f = loadBody(fanPath, opt);
  EXPECT_EQ(f.body.numFaces(), 6);
  EXPECT_EQ(f.body.numVertices(), 7); // the closing vertex is welded to the first rim vertex
  EXPECT_NEAR(f.body.totalArea(), 3.0 * std::sqrt(3.0) / 2.0, 1e-5);

  // Index out of range, indices of the wrong type, a stride below the element size, a missing buffer view.
  const std::string badIndex = outputPath("badindex.gltf");
  writeRawGltf(badIndex, {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 3}, TINYGLTF_MODE_TRIANGLES);
  expectInputError(badIndex, "index 3 out of range (3 vertices)");
  auto edited = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::ifstream in(badIndex);
    std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = json.find(from);
    EXPECT_NE(at, std::string::npos) << from << " in " << json;
    if (at != std::string::npos) json.replace(at, from.size(), to);
    const std::string p = outputPath(name);
    writeText(p, json);
    return p;
  };
  expectInputError(edited("floatindex.gltf", "\"componentType\":5123", "\"componentType\":5126"),
                   "indices accessor 1 (3 elements) exceeds its buffer view"); // 3 floats do not fit 6 bytes
  expectInputError(edited("stride.gltf", "\"byteLength\":36", "\"byteLength\":36,\"byteStride\":4"),
                   "below its element size");
  expectInputError(edited("noview.gltf", "\"bufferView\":1", "\"bufferView\":7"),
                   "invalid bufferView"); // caught by tinygltf
}

TEST(MeshLoader, DetectsUnits) {
  const Body figure = makeTestFigure(3);
  const std::vector<std::pair<Units, std::string>> units = {{Units::Metre, "m"},
                                                            {Units::Decimetre, "dm"},
                                                            {Units::Centimetre, "cm"},
                                                            {Units::Millimetre, "mm"},
                                                            {Units::Inch, "in"}};
  for (const auto& [u, name] : units) {
    SCOPED_TRACE(name);
    const std::string path = outputPath("units_" + name + ".obj");
    saveObj(inFileFrame(figure, centimetresPer(u)), path);
    const LoadedBody got = loadBody(path);
    EXPECT_EQ(got.report.normalization.unit, u);
    EXPECT_TRUE(got.report.normalization.unitDetected);
    EXPECT_NEAR(got.report.heightCm, 170.0, 1e-6);
    EXPECT_NEAR(got.body.totalArea(), figure.totalArea(), 1e-6 * figure.totalArea());
    EXPECT_TRUE(got.report.warnings.empty()) << got.report.warnings.front();
  }
  // Override, and a mesh that cannot be an adult: loaded as it is, with a warning.
  const std::string path = outputPath("units_mm_override.obj");
  saveObj(inFileFrame(figure, 0.1), path);
  LoadOptions opt;
  opt.units = Units::Centimetre;
  const LoadedBody asCm = loadBody(path, opt);
  EXPECT_NEAR(asCm.report.heightCm, 1700.0, 1e-6);
  EXPECT_FALSE(asCm.report.warnings.empty());
  const std::string sphere = outputPath("units_sphere.obj");
  saveObj(makeIcosphere(5.0, 3), sphere);
  const LoadedBody s = loadBody(sphere);
  EXPECT_EQ(s.report.normalization.unit, Units::None);
  EXPECT_NEAR(s.report.heightCm, 10.0, 0.01);
  EXPECT_FALSE(s.report.warnings.empty());
  EXPECT_EQ(parseUnits("inches"), Units::Inch);
  EXPECT_THROW(parseUnits("furlong"), Error);
}

TEST(MeshLoader, DetectsUpAxisAndFront) {
  const Body figure = makeTestFigure(3);
  // Every axis-aligned orientation: up along +-X, +-Y, +-Z, front along a perpendicular axis.
  int cases = 0;
  for (int up = 0; up < 3; ++up)
    for (double upSign : {1.0, -1.0})
      for (int front = 0; front < 3; ++front) {
        if (front == up) continue;
        for (double frontSign : {1.0, -1.0}) {
          Eigen::Vector3d u = Eigen::Vector3d::Zero(), f = Eigen::Vector3d::Zero();
          u[up] = upSign;
          f[front] = frontSign;
          Eigen::Matrix3d R; // file = R * body: body Y -> u, body Z -> f, body X -> u x f
          R.col(0) = u.cross(f);
          R.col(1) = u;
          R.col(2) = f;
          const std::string path = outputPath("axes_" + std::to_string(cases++) + ".obj");
          saveObj(inFileFrame(figure, 1.0, R), path);
          const LoadedBody got = loadBody(path);
          const std::string name = std::string(upSign > 0 ? "+" : "-") + "XYZ"[up];
          const std::string fname = std::string(frontSign > 0 ? "+" : "-") + "XYZ"[front];
          SCOPED_TRACE(name + " up, " + fname + " front");
          EXPECT_EQ(got.report.normalization.upAxis, name);
          EXPECT_EQ(got.report.normalization.frontAxis, fname);
          EXPECT_LT((got.body.positions() - figure.positions()).cwiseAbs().maxCoeff(), 1e-9);
        }
      }
  EXPECT_EQ(cases, 24);
}

TEST(MeshLoader, ObjGroupsAndPolygonForms) {
  // A body of two groups sharing vertices (an octahedron split in halves), "eyes" (a separate tetrahedron),
  // and a larger "helper-tights" proxy that the default must skip. Faces use v/vt/vn forms and negative indices.
  const std::string text = "# test\n"
                           "mtllib none.mtl\n"
                           "v 0 0 1\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nv 0 0 -1\n"
                           "vt 0 0\nvn 0 0 1\n"
                           "g upper\n"
                           "f 1/1/1 2/1/1 3/1/1\nf 1//1 3//1 4//1\nf 1/1 4/1 5/1\nf 1 5 2\n"
                           "g lower\n"
                           "usemtl skin\ns 1\n"
                           "f 6 3 2\nf 6 4 3\nf 6 5 4\nf -1 -5 -2\n"
                           "o eyes\n"
                           "v 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\n"
                           "f -4 -2 -3\nf -4 -3 -1\nf -4 -1 -2\nf -3 -2 -1\n"
                           "g helper-tights\n"
                           "v 10 0 0\nv 12 0 0\nv 10 2 0\nv 10 0 2\nv 12 2 2\n"
                           "f -5 -3 -4\nf -5 -4 -2\nf -5 -2 -3\nf -4 -3 -1\nf -3 -2 -1\nf -2 -4 -1\n";
  const std::string path = outputPath("groups.obj");
  writeText(path, text);
  LoadOptions opt;
  opt.units = Units::None;
  const LoadedBody all = loadBody(path, opt);
  ASSERT_EQ(all.report.groups.size(), 4u);
  EXPECT_EQ(all.report.groups[0], "upper");
  EXPECT_EQ(all.report.groups[3], "helper-tights");
  EXPECT_EQ(all.report.groupFaces[3], 6);
  ASSERT_EQ(all.report.chosenGroups.size(), 2u);
  EXPECT_EQ(all.report.chosenGroups[0], "upper");
  EXPECT_EQ(all.report.chosenGroups[1], "lower");
  EXPECT_EQ(all.body.numVertices(), 6);
  EXPECT_EQ(all.body.numFaces(), 8);
  EXPECT_FALSE(all.body.hasBoundary());
  EXPECT_NEAR(all.body.totalArea(), 8 * std::sqrt(3.0) / 2.0, 1e-9);

  opt.group = "eyes";
  const LoadedBody eyes = loadBody(path, opt);
  EXPECT_EQ(eyes.body.numVertices(), 4);
  EXPECT_EQ(eyes.body.numFaces(), 4);
  opt.group = "helper-tights";
  EXPECT_EQ(loadBody(path, opt).body.numVertices(), 5);
  opt.group = "nose";
  expectInputError(path, "no group 'nose' (groups: upper, lower, eyes, helper-tights)", opt);

  // Quads and a pentagon are triangulated.
  const std::string quads = outputPath("quads.obj");
  writeText(quads, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                   "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  opt.group.clear();
  const LoadedBody cube = loadBody(quads, opt);
  EXPECT_EQ(cube.report.cleanup.polygonsTriangulated, 6);
  EXPECT_EQ(cube.body.numFaces(), 12);
  EXPECT_NEAR(cube.body.totalArea(), 6.0, 1e-12);
  EXPECT_NEAR(volume(cube.body), 1.0, 1e-12);
}

namespace {
const char* kCube = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
} // namespace

TEST(MeshLoader, CleansAndReportsBrokenInput) {
  // A cube plus: a duplicate face, a degenerate face (through an edge midpoint), a repeated-vertex face, a fin on
  // an edge (non-manifold), duplicated vertices at a corner, and a separate small triangle.
  std::string text = kCube;
  text += "v 0.5 0 0\n"  // 9: midpoint of edge 1-2
          "v 0.5 -1 0\n" // 10: fin tip
          "v 1 1 1\n"    // 11: duplicate of 7
          "v 5 5 5\nv 5.1 5 5\nv 5 5.1 5\n";
  text += "f 1 4 3\nf 1 3 2\nf 5 6 11\nf 5 11 8\nf 1 2 6\nf 1 6 5\nf 2 3 11\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\n"
          "f 4 5 8\n";
  text += "f 4 5 8\n"     // duplicate
          "f 1 9 2\n"     // degenerate
          "f 1 1 2\n"     // repeated vertex
          "f 1 10 2\n"    // fin on edge 1-2
          "f 12 13 14\n"; // separate component
  const std::string path = outputPath("broken.obj");
  writeText(path, text);
  LoadOptions opt;
  opt.units = Units::None;
  const LoadedBody got = loadBody(path, opt);
  const CleanupReport& r = got.report.cleanup;
  EXPECT_EQ(r.duplicateFaces, 1);
  EXPECT_EQ(r.degenerateFaces, 1);
  EXPECT_EQ(r.repeatedVertexFaces, 1);
  EXPECT_EQ(r.nonManifoldEdgeFaces, 1);
  EXPECT_EQ(r.verticesWelded, 1);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.componentFacesDropped, 1);
  EXPECT_EQ(got.body.numVertices(), 8);
  EXPECT_EQ(got.body.numFaces(), 12);
  EXPECT_FALSE(got.body.hasBoundary());
  EXPECT_NEAR(volume(got.body), 1.0, 1e-12);
  const auto j = got.report.toJson().dump();
  EXPECT_NE(j.find("\"duplicate_faces\":1"), std::string::npos) << j;
}

TEST(MeshLoader, FixesOrientationAndSplitsNonManifoldVertices) {
  // Inside-out cube with two faces flipped back: every face ends up outward.
  std::string text = kCube;
  text += "f 1 3 4\nf 1 2 3\nf 5 7 6\nf 5 8 7\nf 1 6 2\nf 1 5 6\n"
          "f 2 7 3\nf 2 6 7\nf 3 8 4\nf 3 7 8\nf 4 1 5\nf 4 5 8\n"; // the last two keep the outward winding
  const std::string path = outputPath("flipped.obj");
  writeText(path, text);
  LoadOptions opt;
  opt.units = Units::None;
  const LoadedBody got = loadBody(path, opt);
  EXPECT_EQ(got.report.cleanup.facesReoriented, 10);
  EXPECT_NEAR(volume(got.body), 1.0, 1e-12);

  // Two tetrahedra touching at one vertex (a bowtie): the vertex is split, one tetrahedron kept.
  const std::string bowtie = outputPath("bowtie.obj");
  writeText(bowtie, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv -1 0 0\nv 0 -1 0\nv 0 0 -1.5\n"
                    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
                    "f 1 5 6\nf 1 7 5\nf 1 6 7\nf 5 7 6\n");
  const LoadedBody b = loadBody(bowtie, opt);
  EXPECT_EQ(b.report.cleanup.nonManifoldVertices, 1);
  EXPECT_EQ(b.report.cleanup.components, 2);
  EXPECT_EQ(b.body.numVertices(), 4);
  EXPECT_EQ(b.body.numFaces(), 4);
  EXPECT_FALSE(b.body.hasBoundary());
  EXPECT_GT(volume(b.body), 0.0);
  EXPECT_NEAR(b.report.heightCm, 1.5, 1e-12); // the larger tetrahedron is kept
}

TEST(MeshLoader, ReportsVerticesOpenMeshDuplicates) {
  // OFF: a closed tetrahedron plus a fin on edge 0-1. OpenMesh's importer cannot add the fin and copies its three
  // vertices; the loader counts them, welds them back and drops the fin as non-manifold.
  const std::string path = outputPath("fin.off");
  writeText(path, "OFF\n5 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.5 -1 0.5\n"
                  "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 1 4\n");
  LoadOptions opt;
  opt.units = Units::None;
  const LoadedBody got = loadBody(path, opt);
  EXPECT_EQ(got.report.importerDuplicatedVertices, 3);
  EXPECT_EQ(got.report.cleanup.nonManifoldEdgeFaces, 1);
  EXPECT_EQ(got.body.numVertices(), 4);
  EXPECT_EQ(got.body.numFaces(), 4);
  EXPECT_FALSE(got.body.hasBoundary());
  bool warned = false;
  for (const auto& w : got.report.warnings) warned = warned || w.find("duplicated 3 vertices") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(MeshLoader, BadInputThrowsInputErrorNamingTheFile) {
  expectInputError(outputPath("missing.obj"), "no such file");
  expectInputError(std::string(STYLEVO_TEST_OUTPUT_DIR), "directory");
  const auto bad = [](const std::string& name, const std::string& text) {
    const std::string p = outputPath(name);
    writeText(p, text);
    return p;
  };
  expectInputError(bad("empty.obj", ""), "empty file");
  expectInputError(bad("notmesh.obj", "hello world\nthis is not a mesh\n"), "no vertices");
  expectInputError(bad("nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces");
  expectInputError(bad("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "not finite");
  expectInputError(bad("inf.obj", "v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n"), "not finite");
  expectInputError(bad("huge.obj", "v 1e400 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "malformed number");
  expectInputError(bad("malformed.obj", "v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n"), "line 2: malformed number 'abc'");
  expectInputError(bad("badindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "out of range");
  expectInputError(bad("negindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"), "out of range");
  expectInputError(bad("zeroindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "index 0");
  expectInputError(bad("badface.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n"), "malformed face index");
  expectInputError(bad("allrepeated.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n"), "no usable faces");
  expectInputError(bad("mesh.xyz", "v 0 0 0\n"), "unknown mesh format '.xyz'");
  expectInputError(bad("noext", "v 0 0 0\n"), "unknown mesh format");
  expectInputError(bad("notoff.off", "hello\n"), "not an OFF file");
  expectInputError(bad("offnofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "no faces");
  expectInputError(bad("offtrunc.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n"), "of 4 vertices");
  expectInputError(bad("offindex.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
                   "face 0 has vertex index 7 out of range (3 vertices)");
  expectInputError(bad("offnan.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                   "vertex 0: malformed or non-finite");
  expectInputError(bad("offcorners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"),
                   "malformed corner count");
  expectInputError(bad("plyindex.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                       "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -2\n"),
                   "line 13: face 0 has vertex index -2 out of range");
  expectInputError(bad("notply.ply", "solid nonsense\n"), "not a PLY file");
  expectInputError(bad("plyheader.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), "no end_header");
  expectInputError(bad("plynoface.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n"),
                   "no face element");
  expectInputError(bad("notstl.stl", "garbage bytes here"), "not an STL file");
  expectInputError(bad("notgltf.gltf", "{ not json"), "invalid glTF file");
  expectInputError(bad("notglb.glb", "glTF but not really"), "invalid GLB file");

  // Too large.
  const Body figure = makeTestFigure(2);
  const std::string big = outputPath("big.obj");
  saveObj(figure, big);
  LoadOptions small;
  small.maxFaces = 100;
  expectInputError(big, "too large", small);
  const std::string bigOff = outputPath("big.off");
  writeWithOpenMesh(figure, bigOff, false);
  expectInputError(bigOff, "too large", small);
  // the refusal says what to do
  expectInputError(big, "decimate it to at most 100 faces first", small);
  expectInputError(bigOff, "decimate it to at most 100 faces first", small);

  // Truncated GLB: half of a valid file.
  const std::string glb = outputPath("whole.glb");
  writeGltf(figure, glb, true);
  std::ifstream in(glb, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = bad("truncated.glb", bytes.substr(0, bytes.size() / 2));
  expectInputError(cut, "GLB");
  // A buffer view pointing past its buffer.
  const std::string gltf = outputPath("whole.gltf");
  writeGltf(figure, gltf, false);
  std::ifstream gin(gltf);
  std::string json((std::istreambuf_iterator<char>(gin)), std::istreambuf_iterator<char>());
  const size_t at = json.find("\"byteOffset\"");
  ASSERT_NE(at, std::string::npos);
  // Append a bogus accessor count: replace the first accessor's count with a huge one.
  const size_t cnt = json.find("\"count\"");
  ASSERT_NE(cnt, std::string::npos);
  const size_t colon = json.find(':', cnt), comma = json.find_first_of(",}\n", colon);
  json.replace(colon + 1, comma - colon - 1, " 99999999");
  expectInputError(bad("overrun.gltf", json), "exceeds its buffer view");
}

TEST(MeshLoader, CorruptedFilesNeverCrash) {
  // Truncations and random byte changes of valid files in every format either load or throw stylevo::Error.
  const Body figure = inFileFrame(makeTestFigure(2), 100.0);
  std::vector<std::string> files;
  auto add = [&](const std::string& name, const std::function<void(const std::string&)>& write) {
    files.push_back(outputPath("fuzz_src_" + name));
    write(files.back());
  };
  add("a.obj", [&](const std::string& p) { saveObj(figure, p); });
  add("a.off", [&](const std::string& p) { writeWithOpenMesh(figure, p, false); });
  add("a.ply", [&](const std::string& p) { writeWithOpenMesh(figure, p, false); });
  add("b.ply", [&](const std::string& p) { writeWithOpenMesh(figure, p, true); });
  add("b.stl", [&](const std::string& p) { writeWithOpenMesh(figure, p, true); });
  add("a.stl", [&](const std::string& p) { writeWithOpenMesh(figure, p, false); });
  add("a.glb", [&](const std::string& p) { writeGltf(figure, p, true); });
  add("a.gltf", [&](const std::string& p) { writeGltf(figure, p, false); });
  std::mt19937 rng(12345);
  int loaded = 0, rejected = 0;
  for (const std::string& src : files) {
    std::ifstream in(src, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string ext = std::filesystem::path(src).extension().string();
    for (int trial = 0; trial < 12; ++trial) {
      std::string b = bytes;
      if (trial % 3 == 0) {
        b.resize(std::uniform_int_distribution<size_t>(0, b.size() - 1)(rng));
      } else {
        const int changes = 1 + trial;
        for (int c = 0; c < changes; ++c) {
          const size_t at = std::uniform_int_distribution<size_t>(0, b.size() - 1)(rng);
          b[at] = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
        }
      }
      const std::string path =
          outputPath("fuzz_" + std::to_string(trial) + "_" + std::filesystem::path(src).stem().string() + ext);
      writeText(path, b);
      try {
        loadBody(path);
        ++loaded;
      } catch (const Error&) {
        ++rejected;
      } catch (const std::exception& e) {
        ADD_FAILURE() << path << ": unexpected exception " << e.what();
      }
    }
  }
  EXPECT_EQ(loaded + rejected, 12 * static_cast<int>(files.size()));
  EXPECT_GT(rejected, 0);
}

TEST(MeshLoader, SaveObjRoundTrip) {
  const Body figure = makeTestFigure(2);
  const std::string path = outputPath("roundtrip.obj");
  saveObj(figure, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  LoadOptions opt;
  opt.normalize = false;
  const LoadedBody got = loadBody(path, opt);
  EXPECT_EQ(got.body.faces(), figure.faces());
  EXPECT_EQ((got.body.positions() - figure.positions()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(saveObj(figure, outputPath("no/such/dir/x.obj")), Error);
  // a long name (a variant's, tags appended) stays on its comment line: the first vertex is still read
  const Body named = figure.withPositions(figure.positions(), std::string(300, 'n'));
  saveObj(named, path);
  const LoadedBody back = loadBody(path, opt);
  EXPECT_EQ(back.body.numVertices(), figure.numVertices());
  EXPECT_EQ(back.body.faces(), figure.faces());
}

TEST(MeshLoader, SharedRealBody) {
  const std::string path = test::sharedBodyPath();
  if (path.empty()) GTEST_SKIP() << "shared body absent";
  const LoadedBody got = loadBody(path);
  EXPECT_NEAR(got.report.heightCm, 178.9, 0.2);
  EXPECT_EQ(got.report.normalization.unit, Units::Metre);
  EXPECT_EQ(got.report.normalization.upAxis, "+Y");
  EXPECT_EQ(got.report.normalization.frontAxis, "+Z");
  EXPECT_EQ(got.body.numVertices(), 23752);
  EXPECT_EQ(got.body.numFaces(), 47500);
  EXPECT_EQ(got.report.boundaryLoops, 0);
  EXPECT_EQ(got.report.cleanup.components, 1);
  EXPECT_GT(volume(got.body), 0.0);

  // The same body written Z up in millimetres, and upside down in inches, is recognised.
  const std::string zmm = outputPath("real_zup_mm.obj");
  saveObj(inFileFrame(got.body, 0.1, zUp()), zmm);
  const LoadedBody a = loadBody(zmm);
  EXPECT_EQ(a.report.normalization.unit, Units::Millimetre);
  EXPECT_EQ(a.report.normalization.upAxis, "+Z");
  EXPECT_EQ(a.report.normalization.frontAxis, "-Y");
  EXPECT_LT((a.body.positions() - got.body.positions()).cwiseAbs().maxCoeff(), 1e-6);
  Eigen::Matrix3d flip;
  flip << -1, 0, 0, 0, -1, 0, 0, 0, 1; // rotated 180 degrees about Z: head down
  const std::string down = outputPath("real_down_in.obj");
  saveObj(inFileFrame(got.body, 2.54, flip), down);
  const LoadedBody b = loadBody(down);
  EXPECT_EQ(b.report.normalization.unit, Units::Inch);
  EXPECT_EQ(b.report.normalization.upAxis, "-Y");
  EXPECT_EQ(b.report.normalization.frontAxis, "+Z");
  EXPECT_LT((b.body.positions() - got.body.positions()).cwiseAbs().maxCoeff(), 1e-6);
}
