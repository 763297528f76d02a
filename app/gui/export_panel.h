#pragma once
// The Export panel: the design shown in the viewport as a design file (JSON), its curves as OBJ polylines, or a GLB
// (panels as coloured primitives, curves as line strips, F and lineage in extras), to a path stem. The 2D patterns
// join this menu with the patterns issue.
#include "app/gui/app_state.h"

namespace stylevo::gui {

struct ExportPanel {
  void draw(AppState& app);

  char stem[512] = "design"; // files are <stem>.json, <stem>_curves.obj, <stem>.glb
};

} // namespace stylevo::gui
