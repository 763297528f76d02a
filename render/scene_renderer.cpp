#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace stylevo::render {

namespace {

constexpr int kSurfaceFloats = 7; // position 3, normal 3, occlusion 1 (colour and scalar come from a SurfacePaint)

// Saves and restores the GL state the renderer changes, so it composes with ImGui and the app.
class GlStateGuard {
public:
  GlStateGuard() {
    glGetIntegerv(GL_VIEWPORT, viewport_);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFbo_);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
    depthTest_ = glIsEnabled(GL_DEPTH_TEST);
    blend_ = glIsEnabled(GL_BLEND);
    cull_ = glIsEnabled(GL_CULL_FACE);
    scissor_ = glIsEnabled(GL_SCISSOR_TEST);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
  }
  ~GlStateGuard() {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(drawFbo_));
    glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    glUseProgram(static_cast<GLuint>(program_));
    glBindVertexArray(static_cast<GLuint>(vao_));
    glActiveTexture(static_cast<GLenum>(activeTexture_));
    toggle(GL_DEPTH_TEST, depthTest_);
    toggle(GL_BLEND, blend_);
    toggle(GL_CULL_FACE, cull_);
    toggle(GL_SCISSOR_TEST, scissor_);
    glDepthMask(depthMask_);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  GlStateGuard(const GlStateGuard&) = delete;
  GlStateGuard& operator=(const GlStateGuard&) = delete;

private:
  static void toggle(GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); }
  GLint viewport_[4] = {0, 0, 0, 0};
  GLint program_ = 0, vao_ = 0, drawFbo_ = 0, activeTexture_ = GL_TEXTURE0;
  GLboolean depthTest_ = GL_FALSE, blend_ = GL_FALSE, cull_ = GL_FALSE, scissor_ = GL_FALSE, depthMask_ = GL_TRUE;
};

void attribute(GLuint index, int size, int stride, int offset) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride * static_cast<int>(sizeof(float)),
                        reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset) * sizeof(float)));
}

glm::vec3 fromAngles(float yaw, float elevation) {
  return glm::normalize(
      glm::vec3(std::cos(elevation) * std::sin(yaw), std::sin(elevation), std::cos(elevation) * std::cos(yaw)));
}

} // namespace

SceneRenderer::SceneRenderer() {
  background_ = std::make_unique<ShaderProgram>("background.vert", "", "background.frag");
  surface_ = std::make_unique<ShaderProgram>("surface.vert", "", "surface.frag");
  depth_ = std::make_unique<ShaderProgram>("shadow_depth.vert", "", "shadow_depth.frag");
  ground_ = std::make_unique<ShaderProgram>("ground.vert", "", "ground.frag");
  lines_ = std::make_unique<ShaderProgram>("line.vert", "line.geom", "line.frag");
  glGenVertexArrays(1, &emptyVao_);
  glGenVertexArrays(1, &surfaceVao_);
  glGenBuffers(1, &surfaceVbo_);
  glGenVertexArrays(1, &groundVao_);
  glGenBuffers(1, &groundVbo_);
}

SceneRenderer::~SceneRenderer() {
  glDeleteVertexArrays(1, &emptyVao_);
  glDeleteVertexArrays(1, &surfaceVao_);
  glDeleteBuffers(1, &surfaceVbo_);
  glDeleteVertexArrays(1, &groundVao_);
  glDeleteBuffers(1, &groundVbo_);
  if (shadowFbo_) glDeleteFramebuffers(1, &shadowFbo_);
  if (shadowTex_) glDeleteTextures(1, &shadowTex_);
}

void SceneRenderer::setSurface(const SurfaceGeometry& geometry) {
  ++revision_;
  geometry_ = geometry;
  paint_.setCornerColors({});
  paint_.setCornerScalars({});
  occlusion_.clear();
  triangleCount_ = static_cast<GLsizei>(geometry_.triangles.size());
  updateBounds();
  surfaceDirty_ = true;
}

bool SceneRenderer::setSurfacePositions(const std::vector<glm::vec3>& positions,
                                        const std::vector<glm::vec3>& normals) {
  ++revision_;
  if (positions.size() != geometry_.positions.size() || normals.size() != geometry_.positions.size()) return false;
  geometry_.positions = positions;
  geometry_.normals = normals;
  updateBounds();
  surfaceDirty_ = true;
  return true;
}

void SceneRenderer::updateBounds() {
  if (geometry_.positions.empty()) return;
  boundsMin_ = boundsMax_ = geometry_.positions.front();
  for (const glm::vec3& p : geometry_.positions) {
    boundsMin_ = glm::min(boundsMin_, p);
    boundsMax_ = glm::max(boundsMax_, p);
  }
}

void SceneRenderer::setSurfaceColors(const std::vector<glm::vec4>& cornerColors) {
  ++revision_;
  paint_.setCornerColors(cornerColors.size() == geometry_.triangles.size() * 3 ? cornerColors
                                                                               : std::vector<glm::vec4>{});
}

void SceneRenderer::setSurfaceScalars(const std::vector<float>& vertexScalars) {
  ++revision_;
  const bool ok = vertexScalars.size() == geometry_.positions.size() && !vertexScalars.empty();
  paint_.setCornerScalars(ok ? cornerValues(geometry_.triangles, vertexScalars) : std::vector<float>{});
}

void SceneRenderer::setSurfaceOcclusion(const std::vector<float>& vertexOcclusion) {
  ++revision_;
  occlusion_ = vertexOcclusion.size() == geometry_.positions.size() ? vertexOcclusion : std::vector<float>{};
  surfaceDirty_ = true;
}

void SceneRenderer::uploadSurface() {
  std::vector<float> data;
  data.reserve(geometry_.triangles.size() * 3 * kSurfaceFloats);
  for (size_t f = 0; f < geometry_.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const unsigned v = geometry_.triangles[f][k];
      const glm::vec3& p = geometry_.positions[v];
      const glm::vec3& n = geometry_.normals[v];
      const float o = occlusion_.empty() ? 1.0f : occlusion_[v];
      data.insert(data.end(), {p.x, p.y, p.z, n.x, n.y, n.z, o});
    }
  }
  glBindVertexArray(surfaceVao_);
  glBindBuffer(GL_ARRAY_BUFFER, surfaceVbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
  attribute(0, 3, kSurfaceFloats, 0);
  attribute(1, 3, kSurfaceFloats, 3);
  attribute(4, 1, kSurfaceFloats, 6);
  glBindVertexArray(0);
  surfaceDirty_ = false;
}

void SceneRenderer::ensureShadowMap() {
  if (shadowFbo_) return;
  glGenTextures(1, &shadowTex_);
  glBindTexture(GL_TEXTURE_2D, shadowTex_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, shadowSize_, shadowSize_, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &shadowFbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadowTex_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
}

void SceneRenderer::draw(const OrbitCamera& camera, const Viewport& viewport, const RenderOptions& options,
                         SurfacePaint* paint) {
  GlStateGuard guard;
  SurfacePaint& p = paint ? *paint : paint_;
  GLint targetFbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &targetFbo);
  if (surfaceDirty_) uploadSurface();

  const glm::vec3 center = 0.5f * (boundsMin_ + boundsMax_);
  const float radius = std::max(1e-3f, 0.5f * glm::length(boundsMax_ - boundsMin_));
  // Key light follows the camera's azimuth so the body is lit from the viewer's upper left in every view.
  const glm::vec3 keyDir = fromAngles(camera.yaw + options.lightYaw, options.lightElevation);
  const glm::vec3 up = std::abs(keyDir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  const float extent = radius * 1.6f;
  const glm::mat4 lightView = glm::lookAt(center + keyDir * (radius * 3.0f), center, up);
  const glm::mat4 lightProj = glm::ortho(-extent, extent, -extent, extent, radius * 0.5f, radius * 6.0f);
  const glm::mat4 lightViewProj = lightProj * lightView;

  const bool shadows = options.shadows && triangleCount_ > 0;
  if (shadows) {
    ensureShadowMap();
    drawShadowPass(lightViewProj);
  }

  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(targetFbo));
  glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  drawBackground(options);

  const glm::mat4 view = camera.view();
  const glm::mat4 proj = camera.projection(viewport.aspect());
  if (triangleCount_ > 0) {
    drawSurface(view, proj, shadows ? lightViewProj : glm::mat4(0.0f), camera, keyDir, options, p);
    if (options.ground) drawGround(proj * view, shadows ? lightViewProj : glm::mat4(0.0f), camera, options);
  }
  drawLines(view, proj, viewport, options, p);
}

void SceneRenderer::drawBackground(const RenderOptions& options) {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDepthMask(GL_FALSE);
  background_->use();
  background_->set("uTop", options.backgroundTop);
  background_->set("uBottom", options.backgroundBottom);
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
}

void SceneRenderer::drawShadowPass(const glm::mat4& lightViewProj) {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, shadowFbo_);
  glViewport(0, 0, shadowSize_, shadowSize_);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);
  depth_->use();
  depth_->set("uLightViewProj", lightViewProj);
  glBindVertexArray(surfaceVao_);
  glDrawArrays(GL_TRIANGLES, 0, triangleCount_ * 3);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void SceneRenderer::drawSurface(const glm::mat4& view, const glm::mat4& proj, const glm::mat4& lightViewProj,
                                const OrbitCamera& camera, const glm::vec3& keyDir, const RenderOptions& options,
                                SurfacePaint& paint) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  // Push the surface back a little so lines and contours drawn on it win the depth test.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  surface_->use();
  surface_->set("uViewProj", proj * view);
  surface_->set("uLightViewProj", lightViewProj);
  surface_->set("uEye", camera.eye());
  surface_->set("uKeyDir", keyDir);
  surface_->set("uFillDir", glm::normalize(camera.right() * 1.0f + camera.up() * 0.1f - camera.forward() * 0.6f));
  surface_->set("uRimDir", glm::normalize(camera.forward() * 1.0f + camera.up() * 0.5f));
  surface_->set("uShadows", lightViewProj == glm::mat4(0.0f) ? 0 : 1);
  surface_->set("uShadowTexel", 1.0f / float(shadowSize_));
  surface_->set("uWireframe", options.wireframe ? 1 : 0);
  surface_->set("uWireColor", options.wireColor);
  glBindVertexArray(surfaceVao_);
  const bool scalars = paint.bindSurfaceAttributes(static_cast<size_t>(triangleCount_) * 3);
  surface_->set("uContour", options.contour && scalars ? 1 : 0);
  surface_->set("uContourWidth", options.contourWidth);
  surface_->set("uContourColor", options.contourColor);
  surface_->set("uShadowMap", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadowTex_);
  glBindVertexArray(surfaceVao_);
  glDrawArrays(GL_TRIANGLES, 0, triangleCount_ * 3);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void SceneRenderer::drawGround(const glm::mat4& viewProj, const glm::mat4& lightViewProj, const OrbitCamera& camera,
                               const RenderOptions& options) {
  (void)options;
  const glm::vec3 center = 0.5f * (boundsMin_ + boundsMax_);
  const float radius = std::max(1e-3f, 0.5f * glm::length(boundsMax_ - boundsMin_));
  const float y = boundsMin_.y - 0.02f * radius;
  const float r = radius * 2.5f;
  const float quad[] = {center.x - r, y, center.z - r, center.x + r, y, center.z - r, center.x + r, y, center.z + r,
                        center.x - r, y, center.z - r, center.x + r, y, center.z + r, center.x - r, y, center.z + r};
  glBindVertexArray(groundVao_);
  glBindBuffer(GL_ARRAY_BUFFER, groundVbo_);
  glBufferData(GL_ARRAY_BUFFER, sizeof(quad), quad, GL_DYNAMIC_DRAW);
  attribute(0, 3, 3, 0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  ground_->use();
  ground_->set("uViewProj", viewProj);
  ground_->set("uLightViewProj", lightViewProj);
  ground_->set("uShadows", lightViewProj == glm::mat4(0.0f) ? 0 : 1);
  ground_->set("uShadowTexel", 1.0f / float(shadowSize_));
  ground_->set("uCenter", glm::vec3(center.x, y, center.z));
  ground_->set("uRadius", radius);
  ground_->set("uFootprint", glm::vec2(boundsMax_.x - boundsMin_.x, boundsMax_.z - boundsMin_.z) * 0.5f);
  ground_->set("uEye", camera.eye());
  ground_->set("uShadowMap", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadowTex_);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void SceneRenderer::drawLines(const glm::mat4& view, const glm::mat4& proj, const Viewport& viewport,
                              const RenderOptions& options, SurfacePaint& paint) {
  if (!paint.hasLines()) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  lines_->use();
  lines_->set("uView", view);
  lines_->set("uProj", proj);
  lines_->set("uViewportSize", glm::vec2(float(viewport.width), float(viewport.height)));
  lines_->set("uEyeOffset", options.lineEyeOffset);
  lines_->set("uOutlineWidth", 1.1f);
  // Lines test against the body's depth but never write depth: anti-aliased rims would otherwise punch holes
  // into neighbouring segments. Draw order decides among lines: per layer an outline pass, then the colour pass,
  // layers in name order, so later layers (strokes) lie on top of earlier ones (streamlines).
  glDepthMask(GL_FALSE);
  paint.drawLines(*lines_, options.lineEyeOffset);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDepthFunc(GL_LESS);
}

} // namespace stylevo::render
