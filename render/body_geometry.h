#pragma once
// Conversions from core types to what the renderer draws: a Body's triangles with smooth normals, surface
// polylines lifted slightly off the surface along the face normals, and colour helpers (panel palette,
// diverging colour map).
#include "core/mesh/body.h"
#include "core/mesh/face_segment.h"
#include "render/scene_renderer.h"

#include <vector>

namespace stylevo::render {

// One pose of a fixed connectivity: vertex positions and the face normals overlays are lifted along. A Body's own
// geometry, or the same faces at other positions (the live preview of another body size) without building a Body,
// so surface points (face + barycentric coordinates) land on whichever pose is shown.
struct MeshPose {
  Eigen::MatrixX3d positions;   // #V x 3
  Eigen::MatrixX3i faces;       // #F x 3
  Eigen::MatrixX3d faceNormals; // #F x 3, unit (zero for a degenerate face)
  double meanEdgeLength = 0.0;

  int numFaces() const { return static_cast<int>(faces.rows()); }
  Eigen::Vector3d corner(int face, int k) const { return positions.row(faces(face, k)).transpose(); }
  Eigen::Vector3d position(const SurfacePoint& p) const;
};

MeshPose meshPose(const Body& body);
// Face normals and mean edge length computed from `positions` (#V x 3 on `faces`).
MeshPose meshPose(Eigen::MatrixX3d positions, const Eigen::MatrixX3i& faces);

// Area-weighted unit vertex normals (#V; +Y for an isolated vertex).
std::vector<glm::vec3> vertexNormals(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces);
std::vector<glm::vec3> toGlm(const Eigen::MatrixX3d& positions);

// Positions, area-weighted vertex normals and faces of the body.
SurfaceGeometry surfaceGeometry(const Body& body);

// One rendered polyline per run of joined segments (a new polyline starts where consecutive segments do not
// meet). Points are lifted by `lift` (scene units) along the face normal of the pose.
std::vector<Polyline> polylinesOnSurface(const MeshPose& pose, const SurfacePolyline& segments, const glm::vec4& color,
                                         float width, float lift);

// Distinct soft colours for panel i (a fixed list of twelve, then a golden-ratio hue walk), sRGB.
glm::vec4 panelColor(int index);
// Diverging map for t in [-1, 1]: blue (negative) - near white (0) - orange/red (positive), sRGB.
glm::vec4 divergingColor(float t);

// Per-corner colours (3 per face) from per-face or per-vertex colours.
std::vector<glm::vec4> cornerColorsFromFaces(const Body& body, const std::vector<glm::vec4>& faceColors);
std::vector<glm::vec4> cornerColorsFromVertices(const Body& body, const std::vector<glm::vec4>& vertexColors);

} // namespace stylevo::render
