#pragma once
// The Size run window: the size chart (one row per size, its measurements editable; load / save the chart JSON), a
// button that makes the open design at every size, and the sizes side by side: a thumbnail (front and back) per
// size with its F and panel count. The thumbnails are rendered by the viewer (the display posed on each size's
// body), a few per frame.
#include "app/gui/app_state.h"
#include "app/gui/thumbnails.h"

#include <map>
#include <memory>
#include <string>

namespace stylevo::gui {

struct SizeRunPanel {
  SizeRunPanel();
  // `textureOf`: the thumbnail of a size's design (0 while not rendered).
  void draw(AppState& app, const std::map<const DesignView*, unsigned>& textures, float x, float y, float width,
            float height);

  bool open = false;
  char path[512] = "sizes.json";
  // Where the last draw put each size's thumbnail (screen pixels), for the screenshot log and tests.
  struct Cell {
    std::string size;
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  std::vector<Cell> cells;
};

} // namespace stylevo::gui
