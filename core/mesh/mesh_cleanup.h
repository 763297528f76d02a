#pragma once
// Clean-up of a polygon soup into a mesh Body accepts: triangulated, welded, without degenerate, repeated-vertex
// or duplicate faces, edge- and vertex-manifold, consistently oriented (outward where the sign can be told),
// one connected component. Every change is counted in a CleanupReport so the loader can say what it fixed.
#include <Eigen/Dense>

#include <string>
#include <vector>

namespace stylevo {

// What a reader produces: positions in file units and polygons (0-based vertex indices, any size >= 3).
struct PolygonMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::vector<int>> polygons;
};

struct CleanupOptions {
  double weldTolerance = 1e-6;      // vertices closer than this times the bbox diagonal are merged
  bool keepLargestComponent = true; // drop every connected component but the one of largest area
};

struct CleanupReport {
  int inputVertices = 0;
  int inputPolygons = 0;
  int polygonsTriangulated = 0;  // polygons with more than three corners, fan-split
  int verticesWelded = 0;        // vertices merged into an earlier one within the tolerance
  int repeatedVertexFaces = 0;   // triangles that name a vertex twice (after welding), dropped
  int degenerateFaces = 0;       // zero-area triangles, dropped
  int duplicateFaces = 0;        // triangles on the same three vertices as an earlier one, dropped
  int nonManifoldEdgeFaces = 0;  // triangles that would give an edge a third face, dropped
  int nonManifoldVertices = 0;   // vertices where separate fans of faces meet, split into one copy per fan
  int nonOrientableFaces = 0;    // triangles whose orientation cannot agree with their neighbours, dropped
  int facesReoriented = 0;       // triangles flipped to agree with their neighbours / face outward
  int unreferencedVertices = 0;  // vertices no kept face uses, removed
  int components = 0;            // connected components after the fixes above
  int componentFacesDropped = 0; // faces of the components that were not kept
  int componentVerticesDropped = 0;
};

struct CleanMesh {
  Eigen::MatrixX3d positions; // #V by 3, the input's units
  Eigen::MatrixX3i faces;     // #F by 3
  CleanupReport report;
};

// Throws InputError(source, ...) when nothing is left (no faces, every face degenerate, ...), when a polygon has
// an index out of range, or when a coordinate is NaN or infinite.
CleanMesh cleanMesh(const PolygonMesh& input, const std::string& source, const CleanupOptions& options = {});

} // namespace stylevo
