#pragma once
// Draws one frame of the viewer: gradient background, the body with studio lighting (key / fill / rim lights,
// hemisphere ambient, soft shadow map), a shadow-catching ground, optional wireframe and zero contour of a
// per-vertex scalar, and layers of thick anti-aliased polylines (screen-space quads from a geometry shader,
// pulled towards the eye so they sit on the surface without z-fighting).
//
// The body geometry (positions, normals, occlusion) is uploaded once; what a design paints on it (corner colours,
// contour scalars, line layers) is a SurfacePaint: the renderer's own default one (setSurfaceColors, setLineLayer,
// ...) or any other passed to draw(), e.g. one per thumbnail of a population.
//
// The renderer draws into whatever framebuffer is bound (the window, or an OffscreenTarget for screenshots),
// inside the given viewport. It needs a current OpenGL 3.3 core context and must stay on that thread.
#include "render/camera.h"
#include "render/gl.h"
#include "render/shader_program.h"
#include "render/surface_paint.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace stylevo::render {

// Indexed triangle mesh as the renderer takes it: smooth per-vertex normals.
struct SurfaceGeometry {
  std::vector<glm::vec3> positions;  // #V
  std::vector<glm::vec3> normals;    // #V, unit
  std::vector<glm::uvec3> triangles; // #F, counter-clockwise seen from outside
};

struct RenderOptions {
  bool wireframe = false;
  bool ground = true;
  bool shadows = true;
  bool contour = false;      // draw the zero level set of the surface scalars
  float contourWidth = 3.0f; // pixels
  glm::vec4 contourColor{0.08f, 0.08f, 0.1f, 1.0f};
  glm::vec3 wireColor{0.15f, 0.17f, 0.22f};
  glm::vec3 backgroundTop{0.36f, 0.40f, 0.47f};    // sRGB
  glm::vec3 backgroundBottom{0.12f, 0.13f, 0.16f}; // sRGB
  float lineEyeOffset = 0.25f;                     // scene units lines are pulled towards the eye (depth bias)
  float lightYaw = 0.6f;       // key light azimuth relative to the camera, radians (positive: from the left)
  float lightElevation = 0.9f; // key light elevation, radians
};

class SceneRenderer {
public:
  SceneRenderer(); // compiles the shaders; throws stylevo::Error naming the shader file on failure
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Replaces the surface; resets the default paint's colours to the skin tone and clears its scalars.
  void setSurface(const SurfaceGeometry& geometry);
  // Moves the vertices of the current surface (same vertex count, same triangles), keeping colours, scalars and
  // occlusion. Returns false and changes nothing when the counts do not match.
  bool setSurfacePositions(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals);
  bool hasSurface() const { return triangleCount_ > 0; }
  glm::vec3 boundsMin() const { return boundsMin_; }
  glm::vec3 boundsMax() const { return boundsMax_; }

  int cornerCount() const { return triangleCount_ * 3; }
  const SurfaceGeometry& geometry() const { return geometry_; }

  // The default paint. Per-corner sRGB colours (3 per triangle, in triangle order); empty restores the default tone.
  void setSurfaceColors(const std::vector<glm::vec4>& cornerColors);
  // Per-vertex scalars for the contour; empty disables it.
  void setSurfaceScalars(const std::vector<float>& vertexScalars);
  SurfacePaint& defaultPaint() { return paint_; }
  // Per-vertex ambient occlusion in [0, 1] (1 = open); empty means fully open.
  void setSurfaceOcclusion(const std::vector<float>& vertexOcclusion);

  // Named polyline layers of the default paint, drawn in name order after the surface.
  void setLineLayer(const std::string& name, const std::vector<Polyline>& lines) {
    paint_.setLineLayer(name, lines);
    ++revision_;
  }
  void removeLineLayer(const std::string& name) {
    paint_.removeLineLayer(name);
    ++revision_;
  }
  void clearLineLayers() {
    paint_.clearLineLayers();
    ++revision_;
  }
  // Changes with every edit of what draw() shows without an explicit paint (surface, colours, lines): a viewer that
  // keeps its last frame redraws only when this, the camera or the options changed.
  std::uint64_t revision() const { return revision_; }

  // Draws the body with `paint` (the default paint when null).
  void draw(const OrbitCamera& camera, const Viewport& viewport, const RenderOptions& options,
            SurfacePaint* paint = nullptr);

private:
  void uploadSurface();
  void updateBounds();
  void ensureShadowMap();
  void drawBackground(const RenderOptions& options);
  void drawShadowPass(const glm::mat4& lightViewProj);
  void drawGround(const glm::mat4& viewProj, const glm::mat4& lightViewProj, const OrbitCamera& camera,
                  const RenderOptions& options);
  void drawSurface(const glm::mat4& view, const glm::mat4& proj, const glm::mat4& lightViewProj,
                   const OrbitCamera& camera, const glm::vec3& keyDir, const RenderOptions& options,
                   SurfacePaint& paint);
  void drawLines(const glm::mat4& view, const glm::mat4& proj, const Viewport& viewport, const RenderOptions& options,
                 SurfacePaint& paint);

  std::unique_ptr<ShaderProgram> background_, surface_, depth_, ground_, lines_;
  GLuint emptyVao_ = 0;
  GLuint surfaceVao_ = 0, surfaceVbo_ = 0;
  GLuint groundVao_ = 0, groundVbo_ = 0;
  GLuint shadowFbo_ = 0, shadowTex_ = 0;
  int shadowSize_ = 2048;
  GLsizei triangleCount_ = 0;
  glm::vec3 boundsMin_{-1.0f}, boundsMax_{1.0f};

  SurfaceGeometry geometry_;
  std::vector<float> occlusion_;
  bool surfaceDirty_ = false;
  std::uint64_t revision_ = 0;
  SurfacePaint paint_;
};

} // namespace stylevo::render
