#pragma once
// Loading a body mesh from a file: OBJ (own parser, with groups), PLY, STL and OFF (OpenMesh IO), glTF and GLB
// (tinygltf, every triangle primitive of the default scene with node transforms). The polygons go through
// cleanMesh (mesh_cleanup.h), then normalizeBody (normalize.h: centimetres, Y up), then optionally remesh
// (remesh.h). Everything found and fixed is recorded in a LoadReport.
//
// Bad input (unreadable, empty, not a mesh, NaN/inf, no faces, too large, unknown extension, malformed numbers,
// indices out of range, truncated or inconsistent glTF buffers) throws InputError(path, fault).
#include "core/mesh/body.h"
#include "core/mesh/mesh_cleanup.h"
#include "core/mesh/normalize.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace stylevo {

struct LoadOptions {
  std::string group;         // OBJ group to load; "" = the largest sensible one (see loadBody)
  Units units = Units::Auto; // file unit; Auto detects it from the height
  bool normalize = true;     // scale to centimetres and rotate to Y up; false keeps the file's coordinates
  double remeshEdge = 0.0;   // target edge length in cm for isotropic remeshing; 0 keeps the mesh
  // Remesh to workEdge when remeshEdge is 0 and the mean edge lies outside [workEdgeMin, workEdgeMax] cm: the design
  // field's band is 1 cm wide (paper §3.3, delta_d), so the conversions need triangles at that scale. Off by default
  // here (the loader tests read meshes as they are); the work surface turns it on unless the user keeps the mesh.
  bool remeshToWorkScale = false;
  double workEdge = 1.0;
  double workEdgeMin = 0.7;
  double workEdgeMax = 1.4;
  // Larger inputs are refused ("too large", saying to decimate first). A 4.4M-face body took 52 s CPU and 5 GB to
  // load and remesh (4 minutes at a load of 7 on 2 cores: cleaning and building the body, not the remesh, 12 %);
  // 1.1M faces 11 s and 1.3 GB.
  size_t maxFaces = 2'000'000;
  CleanupOptions cleanup;
};

struct LoadReport {
  std::string path;
  std::string format;                    // "obj", "ply", "stl", "off", "gltf", "glb"
  std::vector<std::string> groups;       // OBJ group names in file order ("" for faces before any g/o line)
  std::vector<int> groupFaces;           // faces per group
  std::vector<std::string> chosenGroups; // the groups loaded
  int fileVertices = 0;                  // vertices as read (for OFF/PLY the header's count)
  int fileFaces = 0;                     // polygons as read
  int importerDuplicatedVertices = 0;    // vertices OpenMesh's importer added to fit non-manifold faces
  CleanupReport cleanup;
  int vertices = 0; // final counts (after remeshing when asked)
  int faces = 0;
  int boundaryLoops = 0;
  NormalizeResult normalization; // unit, scale, axes, height
  double heightCm = 0.0;
  Eigen::Vector3d bboxMin = Eigen::Vector3d::Zero(); // cm, final
  Eigen::Vector3d bboxMax = Eigen::Vector3d::Zero();
  double surfaceAreaCm2 = 0.0;
  double meanEdgeCm = 0.0;
  bool remeshed = false;
  double remeshEdge = 0.0;
  std::vector<std::string> warnings;

  nlohmann::json toJson() const;
};

struct LoadedBody {
  Body body;
  LoadReport report;
};

// Loads, cleans, normalises (and remeshes if asked). The body is named after the file. An OBJ with several groups
// loads options.group (InputError naming the groups when it does not exist) or, by default, the group with the
// most faces among those not named "helper*"/"joint*" (MakeHuman proxies), together with every group that shares a
// vertex with it (a body split into parts stays whole).
LoadedBody loadBody(const std::string& path, const LoadOptions& options = {});

// Reads the raw polygons of a mesh file without any clean-up (file units). Fills the format/group/count fields of
// `report` when given.
PolygonMesh readPolygonMesh(const std::string& path, const LoadOptions& options = {}, LoadReport* report = nullptr);

// Writes an OBJ (v and f lines, full double precision) to a temporary file beside `path`, then renames it.
// Throws Error when the file cannot be written.
void saveObj(const Body& body, const std::string& path);

} // namespace stylevo
