// glTF 2.0 / GLB reader through tinygltf: every triangle, strip and fan primitive of the default scene (or scene
// 0, or every root node when there is no scene), with the node transforms composed. Every accessor is checked
// against its buffer view and buffer before it is read. Vertices are not welded here: cleanMesh welds by position
// (exporters split vertices at UV and normal seams).
#include "core/mesh/mesh_readers.h"

#include "core/util/error.h"

#include <tiny_gltf.h>

#include <cstring>
#include <functional>

namespace stylevo::detail {
namespace {

// Images are irrelevant to the mesh: accept them unread.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

Eigen::Matrix4d nodeMatrix(const tinygltf::Node& n, const std::string& path, int index) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  const std::string what = "node " + std::to_string(index);
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16)
      throw InputError(path, what + " matrix has " + std::to_string(n.matrix.size()) + " values");
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = n.matrix[4 * c + r];
  } else {
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    if (!n.translation.empty()) {
      if (n.translation.size() != 3) throw InputError(path, what + " translation is not 3 values");
      t.translate(Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]));
    }
    if (!n.rotation.empty()) {
      if (n.rotation.size() != 4) throw InputError(path, what + " rotation is not 4 values");
      Eigen::Quaterniond q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
      if (q.norm() < 1e-12) throw InputError(path, what + " rotation is a zero quaternion");
      t.rotate(q.normalized());
    }
    if (!n.scale.empty()) {
      if (n.scale.size() != 3) throw InputError(path, what + " scale is not 3 values");
      t.scale(Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]));
    }
    m = t.matrix();
  }
  if (!m.allFinite()) throw InputError(path, what + " transform is not finite");
  return m;
}

int componentSize(int componentType) {
  switch (componentType) {
  case TINYGLTF_COMPONENT_TYPE_BYTE:
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
    return 1;
  case TINYGLTF_COMPONENT_TYPE_SHORT:
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
    return 2;
  case TINYGLTF_COMPONENT_TYPE_INT:
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
  case TINYGLTF_COMPONENT_TYPE_FLOAT:
    return 4;
  case TINYGLTF_COMPONENT_TYPE_DOUBLE:
    return 8;
  }
  return 0;
}

// Bounds-checked view of an accessor's elements.
struct AccessorView {
  const unsigned char* base = nullptr;
  size_t stride = 0;
  size_t count = 0;
  int componentType = 0;
};

AccessorView viewAccessor(const tinygltf::Model& model, int index, int wantType, const std::string& path,
                          const std::string& what) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    throw InputError(path, what + " accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = model.accessors[index];
  const std::string name = what + " accessor " + std::to_string(index);
  if (a.sparse.isSparse) throw InputError(path, name + " is sparse (not supported)");
  if (a.type != wantType) throw InputError(path, name + " has the wrong element type");
  const int cs = componentSize(a.componentType);
  if (cs == 0) throw InputError(path, name + " has an unknown component type " + std::to_string(a.componentType));
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model.bufferViews.size()))
    throw InputError(path, name + " refers to missing buffer view " + std::to_string(a.bufferView));
  const tinygltf::BufferView& bv = model.bufferViews[a.bufferView];
  if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model.buffers.size()))
    throw InputError(path, name + ": buffer view refers to missing buffer " + std::to_string(bv.buffer));
  const tinygltf::Buffer& buf = model.buffers[bv.buffer];
  if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset)
    throw InputError(path, name + ": buffer view " + std::to_string(a.bufferView) + " exceeds its buffer (" +
                               std::to_string(bv.byteOffset) + " + " + std::to_string(bv.byteLength) + " > " +
                               std::to_string(buf.data.size()) + " bytes; truncated file?)");
  const size_t components = wantType == TINYGLTF_TYPE_VEC3 ? 3 : 1;
  const size_t elem = components * static_cast<size_t>(cs);
  const size_t stride = bv.byteStride ? bv.byteStride : elem;
  if (stride < elem)
    throw InputError(path, name + " byte stride " + std::to_string(stride) + " is below its element size");
  if (a.count > 0) {
    const size_t needed = a.byteOffset + stride * (a.count - 1) + elem;
    if (a.byteOffset > bv.byteLength || stride * (a.count - 1) / stride != a.count - 1 || needed > bv.byteLength)
      throw InputError(path, name + " (" + std::to_string(a.count) + " elements) exceeds its buffer view");
  }
  AccessorView v;
  v.base = buf.data.data() + bv.byteOffset + a.byteOffset;
  v.stride = stride;
  v.count = a.count;
  v.componentType = a.componentType;
  return v;
}

} // namespace

RawRead readGltf(const std::string& path, bool binary, const LoadOptions& options) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skipImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    throw InputError(path,
                     "invalid " + std::string(binary ? "GLB" : "glTF") + " file" + (err.empty() ? "" : ": " + err));
  }
  RawRead out;
  if (!warn.empty()) out.warnings.push_back("glTF: " + warn);

  std::vector<int> roots;
  int scene = model.defaultScene >= 0 ? model.defaultScene : (model.scenes.empty() ? -1 : 0);
  if (scene >= static_cast<int>(model.scenes.size())) throw InputError(path, "default scene does not exist");
  if (scene >= 0) {
    roots = model.scenes[scene].nodes;
  } else {
    std::vector<bool> isChild(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && c < static_cast<int>(isChild.size())) isChild[c] = true;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!isChild[i]) roots.push_back(static_cast<int>(i));
  }

  auto& P = out.mesh.positions;
  auto& F = out.mesh.polygons;
  size_t skippedPrimitives = 0;
  std::function<void(int, const Eigen::Matrix4d&, int)> visit = [&](int ni, const Eigen::Matrix4d& parent, int depth) {
    if (ni < 0 || ni >= static_cast<int>(model.nodes.size()))
      throw InputError(path, "node " + std::to_string(ni) + " does not exist");
    if (depth > 256) throw InputError(path, "node hierarchy deeper than 256 (a cycle?)");
    const tinygltf::Node& node = model.nodes[ni];
    const Eigen::Matrix4d world = parent * nodeMatrix(node, path, ni);
    if (node.mesh >= 0) {
      if (node.mesh >= static_cast<int>(model.meshes.size()))
        throw InputError(path, "node " + std::to_string(ni) + " refers to missing mesh " + std::to_string(node.mesh));
      const Eigen::Matrix3d lin = world.topLeftCorner<3, 3>();
      const bool mirror = lin.determinant() < 0;
      const tinygltf::Mesh& mesh = model.meshes[node.mesh];
      for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const tinygltf::Primitive& prim = mesh.primitives[pi];
        const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
          ++skippedPrimitives;
          continue;
        }
        const std::string what = "mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(pi);
        auto pos = prim.attributes.find("POSITION");
        if (pos == prim.attributes.end()) throw InputError(path, what + " has no POSITION attribute");
        const AccessorView pv = viewAccessor(model, pos->second, TINYGLTF_TYPE_VEC3, path, what + " POSITION");
        if (pv.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
          throw InputError(path, what + " POSITION is not float (quantized positions are not supported)");
        const size_t offset = P.size();
        if (offset + pv.count > 3 * options.maxFaces + 3) throw InputError(path, "too large: too many vertices");
        for (size_t i = 0; i < pv.count; ++i) {
          float xyz[3];
          std::memcpy(xyz, pv.base + i * pv.stride, sizeof xyz);
          const Eigen::Vector4d h(xyz[0], xyz[1], xyz[2], 1.0);
          P.push_back((world * h).head<3>());
        }
        std::vector<size_t> idx;
        if (prim.indices >= 0) {
          const AccessorView iv = viewAccessor(model, prim.indices, TINYGLTF_TYPE_SCALAR, path, what + " indices");
          if (iv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
              iv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
              iv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            throw InputError(path, what + " indices are not unsigned integers");
          idx.resize(iv.count);
          for (size_t i = 0; i < iv.count; ++i) {
            const unsigned char* e = iv.base + i * iv.stride;
            std::uint32_t v = 0;
            if (iv.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) v = *e;
            if (iv.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
              std::uint16_t s;
              std::memcpy(&s, e, 2);
              v = s;
            }
            if (iv.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) std::memcpy(&v, e, 4);
            if (v >= pv.count)
              throw InputError(path, what + " index " + std::to_string(v) + " out of range (" +
                                         std::to_string(pv.count) + " vertices)");
            idx[i] = v;
          }
        } else {
          idx.resize(pv.count);
          for (size_t i = 0; i < pv.count; ++i) idx[i] = i;
        }
        auto addTri = [&](size_t a, size_t b, size_t c) {
          if (mirror) std::swap(b, c);
          F.push_back({static_cast<int>(offset + a), static_cast<int>(offset + b), static_cast<int>(offset + c)});
          if (F.size() > options.maxFaces)
            throw InputError(path, "too large: more than " + std::to_string(options.maxFaces) + " faces");
        };
        if (mode == TINYGLTF_MODE_TRIANGLES) {
          if (idx.size() % 3 != 0)
            out.warnings.push_back(what + ": " + std::to_string(idx.size() % 3) + " trailing indices ignored");
          for (size_t i = 0; i + 2 < idx.size(); i += 3) addTri(idx[i], idx[i + 1], idx[i + 2]);
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
          for (size_t i = 0; i + 2 < idx.size(); ++i)
            (i % 2 == 0) ? addTri(idx[i], idx[i + 1], idx[i + 2]) : addTri(idx[i + 1], idx[i], idx[i + 2]);
        } else {
          for (size_t i = 1; i + 1 < idx.size(); ++i) addTri(idx[0], idx[i], idx[i + 1]);
        }
      }
    }
    for (int c : node.children) visit(c, world, depth + 1);
  };
  for (int r : roots) visit(r, Eigen::Matrix4d::Identity(), 0);
  if (skippedPrimitives) out.warnings.push_back(std::to_string(skippedPrimitives) + " point/line primitives ignored");
  if (P.empty()) throw InputError(path, "no mesh vertices in the scene");
  if (F.empty()) throw InputError(path, "no triangles in the scene");
  out.fileVertices = static_cast<int>(P.size());
  out.fileFaces = static_cast<int>(F.size());
  return out;
}

} // namespace stylevo::detail
