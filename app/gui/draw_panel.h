#pragma once
// The Draw curves panel (the styling-curve drawing tool): start a drawing (from the open design or empty), Add / Edit
// mode, finish a curve, undo / redo, delete a point or a curve, the snapping tolerance, what the drawing makes
// (curves, junctions, free ends, panels, F), save it as a design file and add it to the run's exemplars.
#include "app/gui/app_state.h"

namespace stylevo::gui {

struct DrawPanel {
  DrawPanel();
  void draw(AppState& app);

  char path[512] = "drawn.json";
};

} // namespace stylevo::gui
