#include "render/surface_paint.h"

#include <cstdint>

namespace stylevo::render {

namespace {

constexpr glm::vec4 kDefaultSkin{0.83f, 0.71f, 0.63f, 1.0f};
constexpr int kPaintFloats = 5; // colour 4, scalar 1
constexpr int kLineFloats = 8;  // position 3, colour 4, width 1

void attribute(GLuint index, int size, int stride, int offset) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride * static_cast<int>(sizeof(float)),
                        reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset) * sizeof(float)));
}

} // namespace

SurfacePaint::~SurfacePaint() {
  clearLineLayers();
  if (vbo_) glDeleteBuffers(1, &vbo_);
}

void SurfacePaint::setCornerColors(std::vector<glm::vec4> cornerColors) {
  colors_ = std::move(cornerColors);
  dirty_ = true;
}

void SurfacePaint::setCornerScalars(std::vector<float> cornerScalars) {
  scalars_ = std::move(cornerScalars);
  dirty_ = true;
}

void SurfacePaint::upload() {
  const size_t corners = std::max(colors_.size(), scalars_.size());
  std::vector<float> data;
  data.reserve(corners * kPaintFloats);
  for (size_t i = 0; i < corners; ++i) {
    const glm::vec4& c = i < colors_.size() ? colors_[i] : kDefaultSkin;
    const float s = i < scalars_.size() ? scalars_[i] : 1.0f;
    data.insert(data.end(), {c.r, c.g, c.b, c.a, s});
  }
  if (!vbo_) glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
  uploadedCorners_ = corners;
  dirty_ = false;
}

bool SurfacePaint::bindSurfaceAttributes(size_t corners) {
  if (dirty_) upload();
  const bool colors = colors_.size() == corners && uploadedCorners_ == corners;
  const bool scalars = scalars_.size() == corners && uploadedCorners_ == corners;
  if (colors || scalars) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    attribute(2, 4, kPaintFloats, 0);
    attribute(3, 1, kPaintFloats, 4);
  } else {
    glDisableVertexAttribArray(2);
    glDisableVertexAttribArray(3);
  }
  if (!colors) {
    glDisableVertexAttribArray(2);
    glVertexAttrib4f(2, kDefaultSkin.r, kDefaultSkin.g, kDefaultSkin.b, kDefaultSkin.a);
  }
  if (!scalars) {
    glDisableVertexAttribArray(3);
    glVertexAttrib1f(3, 1.0f);
  }
  return scalars;
}

void SurfacePaint::setLineLayer(const std::string& name, const std::vector<Polyline>& lines) {
  std::vector<float> data;
  for (const Polyline& line : lines) {
    const glm::vec4& c = line.color;
    auto push = [&](const glm::vec3& p) { data.insert(data.end(), {p.x, p.y, p.z, c.r, c.g, c.b, c.a, line.width}); };
    if (line.points.size() == 1) { // a dot: a zero-length segment draws as a disc
      push(line.points[0]);
      push(line.points[0]);
    }
    for (size_t i = 0; i + 1 < line.points.size(); ++i) {
      push(line.points[i]);
      push(line.points[i + 1]);
    }
  }
  LineBuffer& buffer = lineLayers_[name];
  if (!buffer.vao) {
    glGenVertexArrays(1, &buffer.vao);
    glGenBuffers(1, &buffer.vbo);
  }
  GLint previousVao = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &previousVao);
  glBindVertexArray(buffer.vao);
  glBindBuffer(GL_ARRAY_BUFFER, buffer.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
  attribute(0, 3, kLineFloats, 0);
  attribute(1, 4, kLineFloats, 3);
  attribute(2, 1, kLineFloats, 7);
  glBindVertexArray(static_cast<GLuint>(previousVao));
  buffer.vertexCount = static_cast<GLsizei>(data.size() / kLineFloats);
}

void SurfacePaint::removeLineLayer(const std::string& name) {
  auto it = lineLayers_.find(name);
  if (it == lineLayers_.end()) return;
  glDeleteVertexArrays(1, &it->second.vao);
  glDeleteBuffers(1, &it->second.vbo);
  lineLayers_.erase(it);
}

void SurfacePaint::clearLineLayers() {
  while (!lineLayers_.empty()) removeLineLayer(lineLayers_.begin()->first);
}

bool SurfacePaint::hasLines() const {
  for (const auto& [name, buffer] : lineLayers_)
    if (buffer.vertexCount > 0) return true;
  return false;
}

void SurfacePaint::drawLines(ShaderProgram& program, float eyeOffset) {
  int layer = 0;
  for (const auto& [name, buffer] : lineLayers_) {
    if (buffer.vertexCount == 0) continue;
    program.set("uEyeOffset", eyeOffset + 0.05f * float(layer++));
    glBindVertexArray(buffer.vao);
    program.set("uOutline", 1);
    glDrawArrays(GL_LINES, 0, buffer.vertexCount);
    program.set("uOutline", 0);
    glDrawArrays(GL_LINES, 0, buffer.vertexCount);
  }
}

} // namespace stylevo::render
