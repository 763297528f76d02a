#include "core/mesh/mesh_loader.h"

#include "core/util/atomic_file.h"

#include "core/mesh/mesh_readers.h"
#include "core/mesh/remesh.h"
#include "core/util/error.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace stylevo {
namespace {

std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "read error");
  return ss.str();
}

nlohmann::json vec(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v[0], v[1], v[2]});
}

} // namespace

PolygonMesh readPolygonMesh(const std::string& path, const LoadOptions& options, LoadReport* report) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path, "cannot open: no such file");
  if (fs::is_directory(st)) throw InputError(path, "cannot open: is a directory");
  if (!fs::is_regular_file(st)) throw InputError(path, "cannot open: not a regular file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "cannot read the file size");
  if (size == 0) throw InputError(path, "empty file");
  const std::string ext = extensionOf(path);
  // A generous bound on the bytes per face of any supported format (OBJ with vt/vn lines and comments).
  // what a refusal for size adds: why, and what to do
  const std::string hint = "; decimate it to at most " + std::to_string(options.maxFaces) +
                           " faces first (it is remeshed to 1 cm, some 40k faces, for work anyway; a mesh of millions "
                           "of faces takes minutes and gigabytes to load)";
  if (size > 400ull * options.maxFaces + (1u << 20))
    throw InputError(path, "too large: " + std::to_string(size >> 20) + " MiB for at most " +
                               std::to_string(options.maxFaces) + " faces" + hint);

  detail::RawRead raw;
  try {
    if (ext == "obj") {
      raw = detail::readObj(path, readWholeFile(path), options);
    } else if (ext == "ply" || ext == "stl" || ext == "off") {
      raw = detail::readWithOpenMesh(path, ext, options);
    } else if (ext == "gltf" || ext == "glb") {
      raw = detail::readGltf(path, ext == "glb", options);
    } else {
      throw InputError(path, "unknown mesh format '" + (ext.empty() ? std::string("(no extension)") : "." + ext) +
                                 "' (expected .obj, .ply, .stl, .off, .gltf or .glb)");
    }
  } catch (const InputError& e) {
    const std::string what = e.what(), prefix = path + ": too large";
    if (what.compare(0, prefix.size(), prefix) != 0) throw;
    throw InputError(path, what.substr(path.size() + 2) + hint);
  }
  if (report) {
    report->path = path;
    report->format = ext;
    report->groups = raw.groups;
    report->groupFaces = raw.groupFaces;
    report->chosenGroups = raw.chosenGroups;
    report->fileVertices = raw.fileVertices;
    report->fileFaces = raw.fileFaces;
    report->importerDuplicatedVertices = raw.importerDuplicatedVertices;
    for (auto& w : raw.warnings) report->warnings.push_back(w);
  }
  return std::move(raw.mesh);
}

LoadedBody loadBody(const std::string& path, const LoadOptions& options) {
  LoadReport report;
  PolygonMesh raw = readPolygonMesh(path, options, &report);
  CleanMesh clean = cleanMesh(raw, path, options.cleanup);
  raw = PolygonMesh();
  report.cleanup = clean.report;
  const CleanupReport& c = clean.report;
  if (report.importerDuplicatedVertices > 0)
    report.warnings.push_back("OpenMesh's importer duplicated " + std::to_string(report.importerDuplicatedVertices) +
                              " vertices of non-manifold faces (welded back and resolved)");
  if (c.components > 1)
    report.warnings.push_back("kept the largest of " + std::to_string(c.components) + " components, dropped " +
                              std::to_string(c.componentFacesDropped) + " faces");
  if (c.nonManifoldEdgeFaces + c.nonOrientableFaces > 0)
    report.warnings.push_back("dropped " + std::to_string(c.nonManifoldEdgeFaces + c.nonOrientableFaces) +
                              " non-manifold or non-orientable faces");

  if (options.normalize) {
    NormalizeOptions no;
    no.units = options.units;
    report.normalization = normalizeBody(clean.positions, clean.faces, no);
  } else {
    NormalizeOptions no;
    no.units = options.units == Units::Auto ? Units::None : options.units;
    no.detectUp = false;
    report.normalization = normalizeBody(clean.positions, clean.faces, no);
  }
  for (const auto& w : report.normalization.warnings) report.warnings.push_back(w);

  const std::string name = std::filesystem::path(path).filename().string();
  Body body(std::move(clean.positions), std::move(clean.faces), name);
  double remeshEdge = options.remeshEdge;
  if (remeshEdge <= 0 && options.remeshToWorkScale) {
    const double mean = body.meanEdgeLength();
    if (mean < options.workEdgeMin || mean > options.workEdgeMax) {
      remeshEdge = options.workEdge;
      char text[200];
      std::snprintf(text, sizeof(text),
                    "remeshed from a %.2f cm mean edge to %.2f cm, the design field's band scale (keep the mesh as "
                    "it is with --keep-mesh)",
                    mean, remeshEdge);
      report.warnings.emplace_back(text);
    }
  }
  if (remeshEdge > 0) {
    RemeshOptions ro;
    ro.targetEdge = remeshEdge;
    body = remesh(body, ro);
    report.remeshed = true;
    report.remeshEdge = remeshEdge;
  }
  report.vertices = body.numVertices();
  report.faces = body.numFaces();
  report.boundaryLoops = countBoundaryLoops(body);
  report.bboxMin = body.bboxMin();
  report.bboxMax = body.bboxMax();
  report.heightCm = report.bboxMax.y() - report.bboxMin.y();
  report.surfaceAreaCm2 = body.totalArea();
  report.meanEdgeCm = body.meanEdgeLength();
  return LoadedBody{std::move(body), std::move(report)};
}

nlohmann::json LoadReport::toJson() const {
  using nlohmann::json;
  json j;
  j["path"] = path;
  j["format"] = format;
  json g = json::array();
  for (size_t i = 0; i < groups.size(); ++i)
    g.push_back({{"name", groups[i]}, {"faces", i < groupFaces.size() ? groupFaces[i] : 0}});
  j["groups"] = g;
  j["chosen_groups"] = chosenGroups;
  j["file"] = {{"vertices", fileVertices}, {"faces", fileFaces}};
  j["vertices"] = vertices;
  j["faces"] = faces;
  j["components"] = cleanup.components;
  j["boundary_loops"] = boundaryLoops;
  j["fixed"] = {{"polygons_triangulated", cleanup.polygonsTriangulated},
                {"vertices_welded", cleanup.verticesWelded},
                {"repeated_vertex_faces", cleanup.repeatedVertexFaces},
                {"degenerate_faces", cleanup.degenerateFaces},
                {"duplicate_faces", cleanup.duplicateFaces},
                {"non_manifold_edge_faces", cleanup.nonManifoldEdgeFaces},
                {"non_manifold_vertices_split", cleanup.nonManifoldVertices},
                {"non_orientable_faces", cleanup.nonOrientableFaces},
                {"faces_reoriented", cleanup.facesReoriented},
                {"unreferenced_vertices", cleanup.unreferencedVertices},
                {"component_faces_dropped", cleanup.componentFacesDropped},
                {"component_vertices_dropped", cleanup.componentVerticesDropped},
                {"importer_duplicated_vertices", importerDuplicatedVertices}};
  j["unit"] = unitsName(normalization.unit);
  j["unit_detected"] = normalization.unitDetected;
  j["scale_to_cm"] = normalization.scale;
  j["up_axis"] = normalization.upAxis;
  j["up_confident"] = normalization.upConfident;
  j["front_axis"] = normalization.frontAxis;
  j["height_cm"] = heightCm;
  j["bbox_min_cm"] = vec(bboxMin);
  j["bbox_max_cm"] = vec(bboxMax);
  j["surface_area_cm2"] = surfaceAreaCm2;
  j["mean_edge_cm"] = meanEdgeCm;
  j["remeshed"] = remeshed;
  if (remeshed) j["remesh_edge_cm"] = remeshEdge;
  j["warnings"] = warnings;
  return j;
}

void saveObj(const Body& body, const std::string& path) {
  std::string text;
  text.reserve(static_cast<size_t>(body.numVertices()) * 60 + static_cast<size_t>(body.numFaces()) * 24);
  // the name as it is (a fixed buffer would cut a long one, and its newline with it)
  text += "# stylevo body " + body.name() + ": " + std::to_string(body.numVertices()) + " vertices, " +
          std::to_string(body.numFaces()) + " faces, centimetres, Y up\n";
  char line[160];
  const auto& P = body.positions();
  const auto& F = body.faces();
  for (int i = 0; i < body.numVertices(); ++i) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", P(i, 0), P(i, 1), P(i, 2));
    text += line;
  }
  for (int i = 0; i < body.numFaces(); ++i) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", F(i, 0) + 1, F(i, 1) + 1, F(i, 2) + 1);
    text += line;
  }
  writeFileAtomically(path, text);
}

} // namespace stylevo
