#pragma once
// What one design paints onto the body: per-corner colours and contour scalars over the body's triangles, and
// named layers of polylines. The body geometry (positions, normals, occlusion) stays in the SceneRenderer, so many
// paints (one per design of a population) share one uploaded body and a thumbnail costs only its colour buffer.
// GL objects are made on first use and uploaded when dirty; needs the renderer's GL context and thread.
#include "render/gl.h"
#include "render/shader_program.h"

#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

namespace stylevo::render {

// One polyline of a line layer. Colours are sRGB with straight alpha; width in pixels.
struct Polyline {
  std::vector<glm::vec3> points;
  glm::vec4 color{0.1f, 0.1f, 0.1f, 1.0f};
  float width = 3.0f;
};

class SurfacePaint {
public:
  SurfacePaint() = default;
  ~SurfacePaint();
  SurfacePaint(const SurfacePaint&) = delete;
  SurfacePaint& operator=(const SurfacePaint&) = delete;

  // Per-corner sRGB colours (3 per triangle, in triangle order); empty (or a size that does not match the surface
  // drawn) shows the default skin tone.
  void setCornerColors(std::vector<glm::vec4> cornerColors);
  // Per-corner scalars for the zero contour; empty disables it.
  void setCornerScalars(std::vector<float> cornerScalars);
  bool hasScalars() const { return !scalars_.empty(); }

  // Named polyline layers, drawn in name order after the surface.
  void setLineLayer(const std::string& name, const std::vector<Polyline>& lines);
  void removeLineLayer(const std::string& name);
  void clearLineLayers();
  bool hasLines() const;

  // Renderer use: points vertex attributes 2 (colour) and 3 (scalar) of the bound VAO at this paint's buffers for
  // a surface of `corners` corners (constants when the sizes do not match); returns whether the contour can show.
  bool bindSurfaceAttributes(size_t corners);
  // Renderer use: draws the line layers with the bound line program (outline pass, then colour pass per layer).
  void drawLines(ShaderProgram& program, float eyeOffset);

private:
  struct LineBuffer {
    GLuint vao = 0, vbo = 0;
    GLsizei vertexCount = 0;
  };
  void upload();

  std::vector<glm::vec4> colors_;
  std::vector<float> scalars_;
  GLuint vbo_ = 0;
  size_t uploadedCorners_ = 0; // corners in vbo_
  bool dirty_ = true;
  std::map<std::string, LineBuffer> lineLayers_;
};

// Per-corner values (3 per triangle) from per-vertex ones.
template <class T, class Triangles>
std::vector<T> cornerValues(const Triangles& triangles, const std::vector<T>& vertexValues) {
  std::vector<T> out;
  out.reserve(triangles.size() * 3);
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) out.push_back(vertexValues[t[k]]);
  return out;
}

} // namespace stylevo::render
