#pragma once
// The View panel: camera presets, render switches, which overlays show and how the surface is coloured.
#include "app/gui/app_state.h"
#include "app/gui/scene_builder.h"
#include "render/camera.h"

#include <functional>

namespace stylevo::gui {

struct ViewPanel {
  // `setView` frames the body from a preset (null: just refit).
  void draw(AppState& app, ViewSettings& view, render::RenderOptions& options, bool sketchMode,
            const std::function<void(const render::ViewPreset*)>& setView);
};

} // namespace stylevo::gui
