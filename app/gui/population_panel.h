#pragma once
// The population grid: one thumbnail per design of the shown population (front and back, panels coloured, curves
// drawn) with its F and panel count under it, sortable by F or panel count; clicking a thumbnail opens the design
// in the main viewport. During an evolution a generation browser (slider and arrows over every generation of the
// session, "follow the newest") sits on top, and each cell has a star (favourite: kept and preferred as a parent from
// the next generation) and a ban toggle, and a design-space view (beyond the paper) plots every design of the
// session, F against total seam length (the cost of §5.5), coloured by generation: hover for its name and F, click
// to open it. Drawn as its own window along the right edge of the viewport.
#include "app/gui/app_state.h"
#include "app/gui/thumbnails.h"

#include <imgui.h>
#include <vector>

namespace stylevo::gui {

struct PopulationPanel {
  void drawDesignSpace(AppState& app, const ThumbnailCache& thumbnails);
  // `left`, `top`, `width`, `height`: the window's rectangle in ImGui (window pixel) coordinates.
  void draw(AppState& app, const ThumbnailCache& thumbnails, float left, float top, float width, float height);

  enum class Sort { None, Fitness, Panels, SeamLength } sort = Sort::Fitness;
  bool designSpace = false; // the design-space view instead of the grid
  // Screen rectangles (x0, y0, x1, y1) of the thumbnails drawn in the last frame, in entry order (screenshot
  // harness and tests).
  std::vector<ImVec4> cells;
  std::vector<int> cellEntries;    // entry index of each cell
  std::vector<ImVec4> starButtons; // screen rectangles of the cells' star toggles (during an evolution), cell order
};

} // namespace stylevo::gui
