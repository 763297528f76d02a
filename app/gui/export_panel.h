#pragma once
// The Export panel: the design shown in the viewport as a design file (JSON), its curves as OBJ polylines, or a GLB
// (panels as coloured primitives, curves as line strips, F and lineage in extras), to a path stem. The 2D patterns
// join this menu with the patterns issue.
#include "app/gui/app_state.h"

#include <string>

namespace stylevo::gui {

struct ExportPanel {
  void draw(AppState& app);
  // During a run: the starred designs as design files into a folder, and a contact sheet of the shown generation.
  void drawRun(AppState& app);
  // Set by the "Contact sheet" button: the path the viewer writes the shown generation's contact sheet to (it needs
  // the thumbnails' textures), then clears.
  std::string contactSheetWanted;
  char sheetPath[512] = "contact_sheet.png";
  char starredDir[512] = "starred";

  char stem[512] = "design"; // files are <stem>.json, <stem>_curves.obj, <stem>.glb
};

} // namespace stylevo::gui
