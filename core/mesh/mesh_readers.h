#pragma once
// Internal to the loader: the per-format readers behind readPolygonMesh (mesh_loader.h). Each returns the raw
// polygons in file units and throws InputError(path, fault) on bad input.
#include "core/mesh/mesh_cleanup.h"
#include "core/mesh/mesh_loader.h"

#include <string>
#include <vector>

namespace stylevo::detail {

struct RawRead {
  PolygonMesh mesh;
  std::vector<std::string> groups; // OBJ only
  std::vector<int> groupFaces;
  std::vector<std::string> chosenGroups;
  int fileVertices = 0;
  int fileFaces = 0;
  int importerDuplicatedVertices = 0;
  std::vector<std::string> warnings;
};

// `text` is the whole file.
RawRead readObj(const std::string& path, const std::string& text, const LoadOptions& options);
// ext is "ply", "stl" or "off".
RawRead readWithOpenMesh(const std::string& path, const std::string& ext, const LoadOptions& options);
RawRead readGltf(const std::string& path, bool binary, const LoadOptions& options);

} // namespace stylevo::detail
