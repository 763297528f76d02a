#pragma once
// The status bar under the viewport: the last message (errors in red), else what the jobs are doing.
#include "app/gui/app_state.h"

namespace stylevo::gui {

// Draws the bar from x = `left` to the window's right edge, `height` pixels tall at the bottom.
void drawStatusBar(const AppState& app, float left, float height);

} // namespace stylevo::gui
