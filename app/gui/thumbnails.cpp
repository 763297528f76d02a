#include "app/gui/thumbnails.h"

#include "app/gui/scene_builder.h"
#include "render/body_geometry.h"
#include "render/camera.h"
#include "render/gl.h"

namespace stylevo::gui {

int ThumbnailCache::update(const Population& population, const DisplayMesh& mesh, render::SceneRenderer& renderer,
                           int budget) {
  if (population.workspace != workspace_) {
    entries_.clear();
    workspace_ = population.workspace;
  }
  // Drop designs no longer shown.
  for (auto it = entries_.begin(); it != entries_.end();) {
    bool kept = false;
    for (const PopulationEntry& e : population.entries) kept |= e.view.get() == it->first;
    it = kept ? std::next(it) : entries_.erase(it);
  }
  if (!renderer.hasSurface() || !workspace_) return 0;
  int rendered = 0;
  for (const PopulationEntry& e : population.entries) {
    if (rendered >= budget) break;
    if (entries_.count(e.view.get())) continue;
    Entry entry;
    entry.design = e.view;
    entry.target = std::make_unique<render::OffscreenTarget>(width_, height_, 4);
    render(*e.view, mesh, renderer, *entry.target);
    entries_.emplace(e.view.get(), std::move(entry));
    ++rendered;
  }
  return rendered;
}

void ThumbnailCache::render(const DesignView& design, const DisplayMesh& mesh, render::SceneRenderer& renderer,
                            render::OffscreenTarget& target) {
  const Body& surface = workspace_->surface();
  render::SurfacePaint paint;
  paint.setCornerColors(displayCornerColors(mesh, panelVertexColors(surface, design)));
  const render::MeshPose pose = render::meshPose(surface);
  paint.setLineLayer("30_curves", designCurveLines(pose, design.design, overlayLift(surface), 2.0f));
  render::RenderOptions options;
  options.shadows = false; // a shadow pass per thumbnail costs more than the thumbnail
  options.ground = false;
  options.lineEyeOffset = 0.6f;
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  target.bind();
  glViewport(0, 0, width_, height_);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.16f, 0.17f, 0.20f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const int half = width_ / 2;
  for (int side = 0; side < 2; ++side) {
    render::OrbitCamera camera;
    camera.setView(side == 0 ? render::ViewPreset::Front : render::ViewPreset::Back);
    const render::Viewport vp{side * half, 0, half, height_};
    camera.fit(renderer.boundsMin(), renderer.boundsMax(), vp.aspect());
    camera.distance *= 0.93f; // the body fills the cell (the fit leaves room for the ground)
    renderer.draw(camera, vp, options, &paint);
  }
  target.resolve();
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

unsigned ThumbnailCache::texture(const DesignView* design) const {
  auto it = entries_.find(design);
  return it == entries_.end() ? 0u : it->second.target->texture();
}

bool ThumbnailCache::complete(const Population& population) const {
  for (const PopulationEntry& e : population.entries)
    if (!entries_.count(e.view.get())) return false;
  return true;
}

} // namespace stylevo::gui
