#pragma once
// The Anchor streamlines panel: drawing mode, undo / redo / delete / clear, strokes files, field symmetry and
// streamline spacing, and the field's status.
#include "app/gui/app_state.h"

namespace stylevo::gui {

struct StrokesPanel {
  explicit StrokesPanel(const AppOptions& options);
  void draw(AppState& app);

  bool sketchMode = true; // the left mouse button draws strokes (else it orbits)
  char path[512] = "";
};

} // namespace stylevo::gui
