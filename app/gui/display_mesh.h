#pragma once
// What the viewport shows as the body surface: the body's faces outside the garment domain (skin) followed by
// the domain surface's own faces, so per-domain-vertex data (panels, design field) colours the domain part
// directly. Without a domain it is just the body.
#include "app/gui/workspace.h"
#include "render/body_geometry.h"
#include "render/scene_renderer.h"

#include <vector>

namespace stylevo::gui {

struct DisplayMesh {
  render::SurfaceGeometry geometry;
  std::vector<float> occlusion; // per display vertex
  int skinTriangles = 0;        // first triangles: body faces outside the domain
  int domainVertexOffset = 0;   // display vertex of domain vertex 0
  int domainVertices = 0;       // 0 when there is no domain (then the surface is the body, offset 0)
  int surfaceVertices = 0;      // vertices of the work surface (domain or body)
};

DisplayMesh buildDisplayMesh(const Workspace& ws);

// The display mesh of `ws` with its body moved to `bodyPositions` (#V x 3 of ws.body(), same connectivity: another
// size from the same template): new display positions and normals, and the work surface at the new positions
// (domain vertices follow their body vertex, or their body surface point for vertices made by cutting).
struct DisplayPose {
  std::vector<glm::vec3> positions; // per display vertex
  std::vector<glm::vec3> normals;   // per display vertex, unit
  render::MeshPose surface;         // the work surface (domain or body) at the new positions
};
// Throws Error when the row count does not match the body.
DisplayPose poseDisplayMesh(const Workspace& ws, const Eigen::MatrixX3d& bodyPositions);

// Per-corner colours: skin outside the domain; inside, `surfaceVertexColors` (#V of the work surface) or the
// fabric tone when empty.
std::vector<glm::vec4> displayCornerColors(const DisplayMesh& mesh, const std::vector<glm::vec4>& surfaceVertexColors);
// Per display vertex scalars from per-surface-vertex values (other vertices get `outside`).
std::vector<float> displayScalars(const DisplayMesh& mesh, const Eigen::VectorXd& surfaceValues, float outside);

constexpr glm::vec4 kSkinColor{0.84f, 0.71f, 0.62f, 1.0f};
constexpr glm::vec4 kFabricColor{0.50f, 0.56f, 0.64f, 1.0f};

} // namespace stylevo::gui
