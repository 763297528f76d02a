#pragma once
// Draws one frame of the viewer: gradient background, the body with studio lighting (key / fill / rim lights,
// hemisphere ambient, soft shadow map), a shadow-catching ground, optional wireframe and zero contour of a
// per-vertex scalar, and layers of thick anti-aliased polylines (screen-space quads from a geometry shader,
// pulled towards the eye so they sit on the surface without z-fighting).
//
// The renderer draws into whatever framebuffer is bound (the window, or an OffscreenTarget for screenshots),
// inside the given viewport. It needs a current OpenGL 3.3 core context and must stay on that thread.
#include "render/camera.h"
#include "render/gl.h"
#include "render/shader_program.h"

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

// One polyline of a line layer. Colours are sRGB with straight alpha; width in pixels.
struct Polyline {
  std::vector<glm::vec3> points;
  glm::vec4 color{0.1f, 0.1f, 0.1f, 1.0f};
  float width = 3.0f;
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

  // Replaces the surface; resets colours to the default skin tone and clears the scalars.
  void setSurface(const SurfaceGeometry& geometry);
  // Moves the vertices of the current surface (same vertex count, same triangles), keeping colours, scalars and
  // occlusion. Returns false and changes nothing when the counts do not match.
  bool setSurfacePositions(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals);
  bool hasSurface() const { return triangleCount_ > 0; }
  glm::vec3 boundsMin() const { return boundsMin_; }
  glm::vec3 boundsMax() const { return boundsMax_; }

  // Per-corner sRGB colours (3 per triangle, in triangle order); empty restores the default tone.
  void setSurfaceColors(const std::vector<glm::vec4>& cornerColors);
  // Per-vertex scalars for the contour; empty disables it.
  void setSurfaceScalars(const std::vector<float>& vertexScalars);
  // Per-vertex ambient occlusion in [0, 1] (1 = open); empty means fully open.
  void setSurfaceOcclusion(const std::vector<float>& vertexOcclusion);

  // Named polyline layers, drawn in name order after the surface.
  void setLineLayer(const std::string& name, const std::vector<Polyline>& lines);
  void removeLineLayer(const std::string& name);
  void clearLineLayers();

  void draw(const OrbitCamera& camera, const Viewport& viewport, const RenderOptions& options);

private:
  struct LineBuffer {
    GLuint vao = 0, vbo = 0;
    GLsizei vertexCount = 0;
  };
  void uploadSurface();
  void updateBounds();
  void ensureShadowMap();
  void drawBackground(const RenderOptions& options);
  void drawShadowPass(const glm::mat4& lightViewProj);
  void drawGround(const glm::mat4& viewProj, const glm::mat4& lightViewProj, const OrbitCamera& camera,
                  const RenderOptions& options);
  void drawSurface(const glm::mat4& view, const glm::mat4& proj, const glm::mat4& lightViewProj,
                   const OrbitCamera& camera, const glm::vec3& keyDir, const RenderOptions& options);
  void drawLines(const glm::mat4& view, const glm::mat4& proj, const Viewport& viewport, const RenderOptions& options);

  std::unique_ptr<ShaderProgram> background_, surface_, depth_, ground_, lines_;
  GLuint emptyVao_ = 0;
  GLuint surfaceVao_ = 0, surfaceVbo_ = 0;
  GLuint groundVao_ = 0, groundVbo_ = 0;
  GLuint shadowFbo_ = 0, shadowTex_ = 0;
  int shadowSize_ = 2048;
  GLsizei triangleCount_ = 0;
  glm::vec3 boundsMin_{-1.0f}, boundsMax_{1.0f};

  SurfaceGeometry geometry_;
  std::vector<glm::vec4> cornerColors_;
  std::vector<float> scalars_;
  std::vector<float> occlusion_;
  bool hasScalars_ = false;
  bool surfaceDirty_ = false;
  std::map<std::string, LineBuffer> lineLayers_;
};

} // namespace stylevo::render
