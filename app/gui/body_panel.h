#pragma once
// The Body panel: the body's description, garment choice, the measurement sliders (live preview, rebuild on
// release) and opening a mesh file.
#include "app/gui/app_state.h"

namespace stylevo::gui {

struct BodyPanel {
  explicit BodyPanel(const AppOptions& options);
  void draw(AppState& app);

  int garmentIndex = 0;
  int presetIndex = 1; // 0 female, 1 male
  char bodyPath[512] = "";
};

} // namespace stylevo::gui
