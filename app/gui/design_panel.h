#pragma once
// The Design panel: open a design file or an exemplar, the open design's curves, panels and fitness (F, the
// Fig. 4 histogram, left / right F), its panels (area, compactness), its lineage (parents as thumbnails with their
// F, clickable during a run, and the operators that made it), and the evolution operators tried by hand on it:
// crossover with an exemplar, mutation, symmetrisation (background jobs), with F and panels before / after.
#include "app/gui/app_state.h"
#include "app/gui/thumbnails.h"

namespace stylevo::gui {

struct DesignPanel {
  explicit DesignPanel(const AppOptions& options);
  void draw(AppState& app);
  void drawOperators(AppState& app);
  void drawPanels(const DesignView& view);               // area, seam length and compactness per panel
  void drawLineage(AppState& app, const Design& design); // generation, operators, parents (click: go to one)

  char path[512] = "";
  int exemplarIndex = 0;
  int partnerIndex = 1; // crossover partner (exemplar)
  int seed = 1;         // seeds the operators' generator
  // The parents' thumbnails (AppState::lineage, rendered by the viewer); parents without one are buttons.
  const ThumbnailCache* parentThumbnails = nullptr;
  bool* sizeRunOpen = nullptr; // the Size run window's toggle
};

} // namespace stylevo::gui
