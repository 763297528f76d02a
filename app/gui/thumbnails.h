#pragma once
// Offscreen thumbnails of designs for the population grid: the body already uploaded in the SceneRenderer, drawn
// with each design's own SurfacePaint (panel colours, curves) from the front and the back side by side into one
// OffscreenTarget per design, whose texture ImGui::Image shows. A few are rendered per frame (update()'s budget),
// so a new generation never stalls the UI; each is rendered once and kept until its design leaves the cache.
// GL: the renderer's thread and context.
#include "app/gui/display_mesh.h"
#include "app/gui/population.h"
#include "render/offscreen_target.h"
#include "render/scene_renderer.h"

#include <map>
#include <memory>

namespace stylevo::gui {

class ThumbnailCache {
public:
  explicit ThumbnailCache(int width = 176, int height = 150) : width_(width), height_(height) {}

  // Keeps only the designs of `population`; renders up to `budget` missing thumbnails with `renderer` (whose surface
  // must be the display mesh of the population's workspace). Returns how many it rendered.
  int update(const Population& population, const DisplayMesh& mesh, render::SceneRenderer& renderer, int budget);
  // The texture of a design's thumbnail, 0 while it is not rendered yet.
  unsigned texture(const DesignView* design) const;
  bool complete(const Population& population) const;
  void clear() { entries_.clear(); }
  int width() const { return width_; }
  int height() const { return height_; }

private:
  struct Entry {
    std::shared_ptr<const DesignView> design; // keeps the key alive
    std::unique_ptr<render::OffscreenTarget> target;
  };
  void render(const DesignView& design, const DisplayMesh& mesh, render::SceneRenderer& renderer,
              render::OffscreenTarget& target);

  int width_, height_;
  std::map<const DesignView*, Entry> entries_;
  std::shared_ptr<const Workspace> workspace_;
};

} // namespace stylevo::gui
