#pragma once
// Internal to core/anatomy: triangle quality of the body template. After the garment cut loops are inserted the
// template has slivers (loop edge splits next to vertices, surface-nets corners); this improves it with
// mirror-paired edge collapses, Delaunay edge flips and tangential smoothing, keeping
//   - exact mirror symmetry in x (every operation is done on an element and its mirror; vertices on the
//     sagittal plane stay at x == 0),
//   - every cut loop an edge loop (loop vertices stay on their plane and only slide along the plane's section of
//     the surface; loop edges are never flipped; a loop edge is collapsed only along the loop),
//   - a closed manifold (link condition, no folded faces),
//   - vertices on the implicit surface (projectToSurface after every move).
#include "core/anatomy/body_shape.h"

#include <Eigen/Dense>
#include <array>
#include <vector>

namespace stylevo::anatomy_detail {

struct TemplateQualityOptions {
  double edgeLength = 1.0;     // target edge length, cm
  double collapseBelow = 0.45; // collapse edges shorter than this times edgeLength
  int rounds = 3;              // collapse + flip + smooth rounds
  int smoothIterations = 4;    // tangential smoothing passes per round
  // smoothing moves only the vertices near faces with an angle below / above these, degrees
  double smoothBelowDeg = 35, smoothAboveDeg = 100;
};

// Triangle quality of a mesh (angles in degrees).
struct MeshQuality {
  int vertices = 0, faces = 0;
  double minAngle = 0, maxAngle = 0;
  double shareBelow10 = 0, shareBelow20 = 0;     // share of faces whose smallest angle is below 10 / 20 degrees
  int negativeCotanEdges = 0;                    // edges whose two opposite-angle cotangents sum below 0
  double minCotanSum = 0;                        // smallest such sum over all edges
  double minEdge = 0, meanEdge = 0, maxEdge = 0; // cm
};
MeshQuality measureMeshQuality(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F);

// The template being improved. loops[i] is an edge loop in order, lying on planes[i] (n.p + d = 0); an empty loop
// is ignored. positions must be exactly mirror-symmetric in x (a vertex within 1e-6 cm of x = 0 is its own mirror).
struct TemplateMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> faces;
  std::vector<std::vector<int>> loops;
  std::vector<Eigen::Vector4d> planes;
};

// Improves m in place (vertices are re-indexed; loops are kept in order). Throws Error when the input is not
// mirror-symmetric or a loop is not an edge loop.
void improveTemplateQuality(TemplateMesh& m, const ShapeParams& shape, const TemplateQualityOptions& options = {});

} // namespace stylevo::anatomy_detail
