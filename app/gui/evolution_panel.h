#pragma once
// The Evolution panel (paper §3.1, Table 1): before a run, the exemplars S^0 (tick any of the ten, add design files),
// the selection scheme and the Table 1 parameters with the paper's defaults and a reset, the seed, how many
// generations and where the session goes; Start, or open a session folder. During a run: Pause / Continue, Step,
// Stop, a progress bar (offspring done / 5n, stage, time per generation) and the best / mean / worst F per
// generation as a plot.
#include "app/gui/app_state.h"

#include <imgui.h>
#include <string>

namespace stylevo::gui {

struct EvolutionPanel {
  void draw(AppState& app);

  char exemplarFile[512] = "";
  char sessionDir[512] = "";
  char openDir[512] = "";
  // The fitness plot drawn in the last frame: its screen rectangle (x0, y0, x1, y1) and how many generations it shows
  // (0: none drawn), for the screenshot harness and tests.
  ImVec4 plotRect{0, 0, 0, 0};
  int plotPoints = 0;

private:
  void drawSettings(AppState& app);
  void drawRun(AppState& app);
};

// best / mean / worst F of every generation in `run` as three lines over the generations (ImDrawList), with the
// shown generation marked. Returns the generation clicked, or -1.
int drawFitnessPlot(const EvolutionRun& run, ImVec2 size);

} // namespace stylevo::gui
