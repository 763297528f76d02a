#pragma once
// The Design panel: open a design file or an exemplar, the open design's curves, panels and fitness (F, the
// Fig. 4 histogram, left / right F).
#include "app/gui/app_state.h"

namespace stylevo::gui {

struct DesignPanel {
  explicit DesignPanel(const AppOptions& options);
  void draw(AppState& app);

  char path[512] = "";
  int exemplarIndex = 0;
};

} // namespace stylevo::gui
