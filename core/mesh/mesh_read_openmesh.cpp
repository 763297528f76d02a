// PLY, STL and OFF through OpenMesh's IO. The header (or the binary STL count) is checked first so that a huge or
// truncated file is refused before OpenMesh reads it; afterwards the counts read are compared with the header's,
// and the vertices OpenMesh's importer duplicated to fit non-manifold faces are counted (it marks them
// fixed_nonmanifold) so the report can say so; welding in cleanMesh merges them back.
#include "core/mesh/mesh_readers.h"

#include "core/util/error.h"

// MeshIO.hh registers OpenMesh's readers in this translation unit, which every executable that loads meshes links.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace stylevo::detail {
namespace {

struct PolyTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<PolyTraits>;

struct HeaderCounts {
  long long vertices = -1; // -1: unknown
  long long faces = -1;
  bool binary = false;
  std::streamoff dataStart = 0; // ASCII: offset of the first record
  struct Element {
    std::string name;
    long long count = 0;
    int scalarProperties = 0;
    bool hasList = false;
  };
  std::vector<Element> elements; // PLY
};

bool isNumber(const std::string& t) {
  if (t.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(v);
}

bool isIndex(const std::string& t, long long& out) {
  if (t.empty() || t.size() > 18) return false;
  size_t i = t[0] == '-' ? 1 : 0;
  if (i == t.size()) return false;
  for (size_t k = i; k < t.size(); ++k)
    if (!std::isdigit(static_cast<unsigned char>(t[k]))) return false;
  out = std::stoll(t);
  return true;
}

// Next non-empty, non-comment line split into tokens; false at the end of the file.
bool nextRecord(std::istream& in, std::vector<std::string>& tokens, long long& lineNo) {
  std::string line;
  while (std::getline(in, line)) {
    ++lineNo;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    tokens.clear();
    std::string t;
    while (ls >> t) tokens.push_back(t);
    if (!tokens.empty()) return true;
  }
  return false;
}

// Checks the face records of an ASCII OFF or PLY file before OpenMesh reads it: OpenMesh trusts the corner count
// of each face (a corrupted one makes it allocate gigabytes) and skips faces with bad indices without saying why.
void checkFaceRecord(const std::string& path, const std::vector<std::string>& tok, long long nv, long long face,
                     long long lineNo) {
  const std::string where =
      (lineNo >= 0 ? "line " + std::to_string(lineNo) + ": " : "") + "face " + std::to_string(face);
  long long n = 0;
  if (!isIndex(tok[0], n) || n < 3 || n > 1000)
    throw InputError(path, where + " has a malformed corner count '" + tok[0] + "'");
  if (static_cast<long long>(tok.size()) < n + 1) throw InputError(path, where + " has fewer indices than corners");
  for (long long k = 1; k <= n; ++k) {
    long long v = 0;
    if (!isIndex(tok[k], v)) throw InputError(path, where + " has a malformed vertex index '" + tok[k] + "'");
    if (v < 0 || v >= nv)
      throw InputError(path, where + " has vertex index " + std::to_string(v) + " out of range (" + std::to_string(nv) +
                                 " vertices)");
  }
}

void checkVertexRecord(const std::string& path, const std::vector<std::string>& tok, int minValues, long long vertex,
                       long long lineNo) {
  const std::string where =
      (lineNo >= 0 ? "line " + std::to_string(lineNo) + ": " : "") + "vertex " + std::to_string(vertex);
  if (static_cast<int>(tok.size()) < minValues) throw InputError(path, where + " has too few values");
  for (int k = 0; k < minValues; ++k)
    if (!isNumber(tok[k])) throw InputError(path, where + ": malformed or non-finite number '" + tok[k] + "'");
}

// Reads whitespace-separated tokens of an ASCII header, skipping # comments.
std::string nextToken(std::istream& in) {
  std::string t;
  while (in >> t) {
    if (t[0] == '#') {
      std::string rest;
      std::getline(in, rest);
      continue;
    }
    return t;
  }
  return "";
}

bool parseCount(const std::string& t, long long& out) {
  if (t.empty()) return false;
  for (char c : t)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  try {
    out = std::stoll(t);
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

HeaderCounts offHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  HeaderCounts h;
  std::string magic = nextToken(in);
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0)
    throw InputError(path, "not an OFF file (missing OFF header)");
  std::string t = nextToken(in);
  if (t == "BINARY") {
    h.binary = true;
    return h; // counts are binary; OpenMesh reads them
  }
  // nOFF carries a dimension first.
  if (magic.find('n') != std::string::npos) t = nextToken(in);
  long long nv = 0, nf = 0;
  if (!parseCount(t, nv) || !parseCount(nextToken(in), nf))
    throw InputError(path, "malformed OFF header (expected vertex and face counts)");
  h.vertices = nv;
  h.faces = nf;
  // Records: the rest of the count line is ignored; then nv vertex and nf face lines.
  std::string rest;
  std::getline(in, rest);
  std::vector<std::string> tok;
  long long lineNo = 0;
  for (long long i = 0; i < nv; ++i) {
    if (!nextRecord(in, tok, lineNo))
      throw InputError(path, "truncated: " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    checkVertexRecord(path, tok, 3, i, -1); // OFF headers are read by tokens: no line numbers
  }
  for (long long f = 0; f < nf; ++f) {
    if (!nextRecord(in, tok, lineNo))
      throw InputError(path, "truncated: " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    checkFaceRecord(path, tok, nv, f, -1);
  }
  return h;
}

HeaderCounts plyHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  HeaderCounts h;
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0)
    throw InputError(path, "not a PLY file (missing ply header)");
  bool ended = false;
  int lines = 0;
  while (std::getline(in, line) && ++lines < 10000) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string kw;
    ls >> kw;
    if (kw == "format") {
      std::string fmt;
      ls >> fmt;
      h.binary = fmt != "ascii";
    } else if (kw == "element") {
      std::string name, count;
      ls >> name >> count;
      long long n = 0;
      if (!parseCount(count, n))
        throw InputError(path, "malformed PLY header: element " + name + " count '" + count + "'");
      if (name == "vertex") h.vertices = n;
      if (name == "face") h.faces = n;
      h.elements.push_back({name, n, 0, false});
    } else if (kw == "property") {
      if (h.elements.empty()) throw InputError(path, "malformed PLY header: property before any element");
      std::string type;
      ls >> type;
      if (type == "list")
        h.elements.back().hasList = true;
      else
        ++h.elements.back().scalarProperties;
    } else if (kw == "end_header") {
      ended = true;
      break;
    }
  }
  if (!ended) throw InputError(path, "malformed PLY header (no end_header)");
  if (h.vertices < 0) throw InputError(path, "PLY file has no vertex element");
  if (h.faces < 0) throw InputError(path, "PLY file has no face element (not a mesh)");
  if (!h.binary) {
    std::vector<std::string> tok;
    long long lineNo = lines + 1;
    for (const auto& e : h.elements)
      for (long long i = 0; i < e.count; ++i) {
        if (!nextRecord(in, tok, lineNo))
          throw InputError(path, "truncated: " + std::to_string(i) + " of " + std::to_string(e.count) + " " + e.name +
                                     " records");
        if (e.name == "vertex") checkVertexRecord(path, tok, e.scalarProperties, i, lineNo);
        if (e.name == "face") checkFaceRecord(path, tok, h.vertices, i, lineNo);
      }
  }
  return h;
}

HeaderCounts stlHeader(const std::string& path, std::uintmax_t size) {
  std::ifstream in(path, std::ios::binary);
  HeaderCounts h;
  char head[84] = {};
  in.read(head, 84);
  const bool asciiStart = std::strncmp(head, "solid", 5) == 0;
  if (in.gcount() == 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, head + 80, 4);
    if (84 + 50ull * n == size) {
      h.binary = true;
      h.faces = n;
      return h;
    }
  }
  if (!asciiStart) throw InputError(path, "not an STL file (neither ASCII 'solid' nor a consistent binary size)");
  return h;
}

} // namespace

RawRead readWithOpenMesh(const std::string& path, const std::string& ext, const LoadOptions& options) {
  RawRead out;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  HeaderCounts h;
  if (ext == "off") h = offHeader(path);
  if (ext == "ply") h = plyHeader(path);
  if (ext == "stl") h = stlHeader(path, ec ? 0 : size);
  if (h.faces >= 0 && static_cast<unsigned long long>(h.faces) > options.maxFaces)
    throw InputError(path, "too large: " + std::to_string(h.faces) + " faces (limit " +
                               std::to_string(options.maxFaces) + ")");
  if (h.vertices >= 0 && static_cast<unsigned long long>(h.vertices) > 3 * options.maxFaces + 3)
    throw InputError(path, "too large: " + std::to_string(h.vertices) + " vertices");
  if (h.faces == 0) throw InputError(path, "no faces");
  if (h.vertices == 0) throw InputError(path, "no vertices");

  PolyMesh mesh;
  OpenMesh::IO::Options opt;
  if (!OpenMesh::IO::read_mesh(mesh, path, opt)) throw InputError(path, "OpenMesh could not read the " + ext + " file");

  int duplicated = 0;
  for (const auto& vh : mesh.vertices())
    if (mesh.status(vh).fixed_nonmanifold()) ++duplicated;
  // The importer copies every corner of a face it cannot add; those copies are the duplicates.
  out.importerDuplicatedVertices = duplicated;
  const long long originalVertices = static_cast<long long>(mesh.n_vertices()) - duplicated;
  if (h.vertices >= 0 && originalVertices < h.vertices)
    throw InputError(path, "truncated or malformed: read " + std::to_string(originalVertices) + " of " +
                               std::to_string(h.vertices) + " vertices");
  if (h.faces >= 0 && static_cast<long long>(mesh.n_faces()) < h.faces)
    throw InputError(path, "read " + std::to_string(mesh.n_faces()) + " of " + std::to_string(h.faces) +
                               " faces (truncated, malformed, a vertex index out of range or a repeated vertex)");
  if (mesh.n_vertices() == 0) throw InputError(path, "no vertices");
  if (mesh.n_faces() == 0) throw InputError(path, "no faces");
  out.fileVertices = static_cast<int>(h.vertices >= 0 ? h.vertices : originalVertices);
  out.fileFaces = static_cast<int>(mesh.n_faces());

  out.mesh.positions.reserve(mesh.n_vertices());
  for (const auto& vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    out.mesh.positions.emplace_back(p[0], p[1], p[2]);
  }
  out.mesh.polygons.reserve(mesh.n_faces());
  for (const auto& fh : mesh.faces()) {
    std::vector<int> poly;
    for (const auto& vh : mesh.fv_range(fh)) poly.push_back(vh.idx());
    out.mesh.polygons.push_back(std::move(poly));
  }
  return out;
}

} // namespace stylevo::detail
