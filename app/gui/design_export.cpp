#include "app/gui/design_export.h"

#include "core/design/design_io.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace stylevo::gui {

std::vector<int> spreadPanelLabels(const Body& s, const Eigen::VectorXi& labels) {
  const int n = s.numVertices();
  std::vector<int> out(static_cast<size_t>(n), -1);
  std::vector<std::vector<int>> nbr(static_cast<size_t>(n));
  for (int f = 0; f < s.numFaces(); ++f)
    for (int k = 0; k < 3; ++k)
      nbr[s.faces()(f, k)].push_back(s.faces()(f, (k + 1) % 3)),
          nbr[s.faces()(f, (k + 1) % 3)].push_back(s.faces()(f, k));
  std::vector<int> queue;
  for (int v = 0; v < n && v < labels.size(); ++v)
    if (labels(v) >= 0) out[v] = labels(v), queue.push_back(v);
  for (size_t head = 0; head < queue.size(); ++head)
    for (int w : nbr[queue[head]])
      if (out[w] < 0) out[w] = out[queue[head]], queue.push_back(w);
  return out;
}

void exportDesignJson(const std::string& path, const Design& design, const Body& surface) {
  writeDesign(path, design, surface);
}

void exportCurvesObj(const std::string& path, const Design& design, const Body& surface) {
  std::ostringstream out;
  out.precision(10);
  out << "# stylevo design curves" << (design.name.empty() ? "" : ": " + design.name) << "\n# units: cm\n";
  int next = 1;
  for (const Curve& c : design.curves.curves) {
    // One polyline per run of joined segments.
    std::vector<Eigen::Vector3d> run;
    auto flush = [&] {
      if (run.size() >= 2) {
        for (const Eigen::Vector3d& p : run) out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
        out << "l";
        for (size_t i = 0; i < run.size(); ++i) out << " " << next + static_cast<int>(i);
        out << "\n";
        next += static_cast<int>(run.size());
      }
      run.clear();
    };
    for (const FaceSegment& s : c.segments) {
      const Eigen::Vector3d a = surface.position(s.start()), b = surface.position(s.end());
      if (!run.empty() && (run.back() - a).norm() > 1e-6) flush();
      if (run.empty()) run.push_back(a);
      run.push_back(b);
    }
    flush();
  }
  writeFileAtomically(path, out.str());
}

namespace {

// Appends raw bytes to buffer 0 and returns a buffer view over them.
int addView(tinygltf::Model& m, const void* data, size_t bytes, int target) {
  auto& buf = m.buffers[0].data;
  while (buf.size() % 4) buf.push_back(0);
  const size_t offset = buf.size();
  buf.resize(offset + bytes);
  std::memcpy(buf.data() + offset, data, bytes);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = offset;
  v.byteLength = bytes;
  v.target = target;
  m.bufferViews.push_back(v);
  return static_cast<int>(m.bufferViews.size()) - 1;
}

int addPositions(tinygltf::Model& m, const std::vector<float>& xyz) {
  tinygltf::Accessor a;
  a.bufferView = addView(m, xyz.data(), xyz.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = TINYGLTF_TYPE_VEC3;
  a.count = xyz.size() / 3;
  a.minValues = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                 std::numeric_limits<double>::max()};
  a.maxValues = {-std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                 -std::numeric_limits<double>::max()};
  for (size_t i = 0; i < xyz.size(); ++i) {
    a.minValues[i % 3] = std::min(a.minValues[i % 3], double(xyz[i]));
    a.maxValues[i % 3] = std::max(a.maxValues[i % 3], double(xyz[i]));
  }
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size()) - 1;
}

int addMaterial(tinygltf::Model& m, const std::string& name, const std::array<float, 4>& c, bool lines) {
  tinygltf::Material mat;
  mat.name = name;
  // glTF base colours are linear: convert from sRGB.
  auto lin = [](float v) { return v <= 0.04045f ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
  mat.pbrMetallicRoughness.baseColorFactor = {lin(c[0]), lin(c[1]), lin(c[2]), c[3]};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = lines ? 1.0 : 0.8;
  mat.doubleSided = true;
  m.materials.push_back(mat);
  return static_cast<int>(m.materials.size()) - 1;
}

tinygltf::Value stringList(const std::vector<std::string>& v) {
  tinygltf::Value::Array a;
  for (const std::string& s : v) a.emplace_back(s);
  return tinygltf::Value(a);
}

} // namespace

void exportDesignGlb(const std::string& path, const Design& design, const PanelSet& panels, const Body& surface,
                     const GlbExportOptions& options) {
  if (panels.vertexPanel.size() != surface.numVertices())
    throw Error(path + ": the panels do not belong to this surface");
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "stylevo";
  m.buffers.resize(1);
  const float s = static_cast<float>(options.scale);

  // Panels: faces by the panel of their first corner after filling the band.
  const std::vector<int> label = spreadPanelLabels(surface, panels.vertexPanel);
  const int panelCount = std::max(1, panels.count());
  std::vector<std::vector<int>> faces(static_cast<size_t>(panelCount));
  for (int f = 0; f < surface.numFaces(); ++f) {
    const int p = label[surface.faces()(f, 0)];
    if (p >= 0 && p < panelCount) faces[p].push_back(f);
  }
  // Area-weighted vertex normals.
  Eigen::MatrixX3d normals = Eigen::MatrixX3d::Zero(surface.numVertices(), 3);
  for (int f = 0; f < surface.numFaces(); ++f)
    for (int k = 0; k < 3; ++k)
      normals.row(surface.faces()(f, k)) += surface.faceNormals().row(f) * surface.faceAreas()(f);
  for (int v = 0; v < surface.numVertices(); ++v) {
    const double n = normals.row(v).norm();
    normals.row(v) = n > 0 ? Eigen::RowVector3d(normals.row(v) / n) : Eigen::RowVector3d(0, 1, 0);
  }
  tinygltf::Mesh panelMesh;
  panelMesh.name = "panels";
  for (int p = 0; p < panelCount; ++p) {
    if (faces[p].empty()) continue;
    std::vector<int> local(static_cast<size_t>(surface.numVertices()), -1);
    std::vector<float> xyz, nrm;
    std::vector<std::uint32_t> idx;
    for (int f : faces[p])
      for (int k = 0; k < 3; ++k) {
        const int v = surface.faces()(f, k);
        if (local[v] < 0) {
          local[v] = static_cast<int>(xyz.size() / 3);
          for (int c = 0; c < 3; ++c) xyz.push_back(s * float(surface.positions()(v, c)));
          for (int c = 0; c < 3; ++c) nrm.push_back(float(normals(v, c)));
        }
        idx.push_back(static_cast<std::uint32_t>(local[v]));
      }
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = addPositions(m, xyz);
    tinygltf::Accessor na;
    na.bufferView = addView(m, nrm.data(), nrm.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    na.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    na.type = TINYGLTF_TYPE_VEC3;
    na.count = nrm.size() / 3;
    m.accessors.push_back(na);
    prim.attributes["NORMAL"] = static_cast<int>(m.accessors.size()) - 1;
    tinygltf::Accessor ia;
    ia.bufferView = addView(m, idx.data(), idx.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    ia.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    ia.type = TINYGLTF_TYPE_SCALAR;
    ia.count = idx.size();
    m.accessors.push_back(ia);
    prim.indices = static_cast<int>(m.accessors.size()) - 1;
    const std::array<float, 4> grey{0.6f, 0.6f, 0.65f, 1.0f};
    const std::array<float, 4>& color =
        options.panelColors.empty() ? grey : options.panelColors[static_cast<size_t>(p) % options.panelColors.size()];
    prim.material = addMaterial(m, "panel " + std::to_string(p), color, false);
    panelMesh.primitives.push_back(prim);
  }

  // Curves: one line strip per run of joined segments.
  tinygltf::Mesh curveMesh;
  curveMesh.name = "curves";
  const int curveMaterial = addMaterial(m, "curves", options.curveColor, true);
  for (const Curve& c : design.curves.curves) {
    std::vector<Eigen::Vector3d> run;
    auto flush = [&] {
      if (run.size() >= 2) {
        std::vector<float> xyz;
        for (const Eigen::Vector3d& p : run)
          for (int k = 0; k < 3; ++k) xyz.push_back(s * float(p(k)));
        tinygltf::Primitive prim;
        prim.mode = TINYGLTF_MODE_LINE_STRIP;
        prim.attributes["POSITION"] = addPositions(m, xyz);
        prim.material = curveMaterial;
        curveMesh.primitives.push_back(prim);
      }
      run.clear();
    };
    for (const FaceSegment& seg : c.segments) {
      const Eigen::Vector3d a = surface.position(seg.start()), b = surface.position(seg.end());
      if (!run.empty() && (run.back() - a).norm() > 1e-6) flush();
      if (run.empty()) run.push_back(a);
      run.push_back(b);
    }
    flush();
  }

  tinygltf::Value::Object extras;
  extras["name"] = tinygltf::Value(design.name);
  const std::optional<double> F = options.fitness ? options.fitness : design.fitness;
  if (F) extras["F"] = tinygltf::Value(*F);
  extras["panels"] = tinygltf::Value(panels.count());
  tinygltf::Value::Object lineage;
  lineage["parents"] = stringList(design.lineage.parents);
  lineage["operators"] = stringList(design.lineage.operators);
  lineage["generation"] = tinygltf::Value(design.lineage.generation);
  extras["lineage"] = tinygltf::Value(lineage);

  tinygltf::Node root;
  root.name = design.name.empty() ? "design" : design.name;
  root.extras = tinygltf::Value(extras);
  m.meshes.push_back(panelMesh);
  tinygltf::Node panelNode;
  panelNode.name = "panels";
  panelNode.mesh = 0;
  m.nodes.push_back(root);
  m.nodes.push_back(panelNode);
  m.nodes[0].children.push_back(1);
  if (!curveMesh.primitives.empty()) {
    m.meshes.push_back(curveMesh);
    tinygltf::Node curveNode;
    curveNode.name = "curves";
    curveNode.mesh = 1;
    m.nodes.push_back(curveNode);
    m.nodes[0].children.push_back(2);
  }
  tinygltf::Scene scene;
  scene.name = root.name;
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true)) throw Error(path + ": cannot encode the GLB");
  writeFileAtomically(path, out.str());
}

} // namespace stylevo::gui
