#pragma once
// The 2D pattern view (issue 15): the open design's pattern pieces drawn flat as they lie on the fabric sheet (the
// layout of core/pattern/pattern.h): the panel's colour inside the sew line, the cut line around it, notches, the
// grain arrow and the piece name; a piece flagged for its distortion gets a red sew line and its figures in the
// tooltip. The pattern is made in the background ("pattern-view" lane, newest design wins), never waited for.
//
// Hover both ways: the piece under the mouse in this view highlights its panel on the body (ViewSettings::
// highlightPanel: the scene builder brightens that panel and dims the others), and the panel under the mouse on
// the body (the viewer picks the surface and calls hoverBody) highlights its piece here. Wheel zooms about the
// mouse, a drag pans, a double click (or "Fit") frames the sheet again.
#include "app/gui/app_state.h"
#include "app/gui/scene_builder.h"
#include "core/pattern/pattern.h"

#include <imgui.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace stylevo::gui {

struct PatternView {
  // `left`, `top`, `width`, `height`: the window's rectangle (window pixels). Starts the pattern job when the open
  // design changed; sets view.highlightPanel (and marks the colours dirty) when the hovered piece changed.
  void draw(AppState& app, ViewSettings& view, float left, float top, float width, float height);
  // The viewer's pick under the mouse on the body (`face` -1: the mouse is not over the body); the piece of that
  // panel is highlighted in the next draw.
  void hoverBody(const AppState& app, int face);
  // The pattern and its view are dropped (the view was closed).
  void close(AppState& app, ViewSettings& view);

  bool open = false;
  float width = 470.0f; // of the window along the right edge of the viewport

  // What is shown, for the screenshot harness and tests.
  std::shared_ptr<const Pattern> pattern; // of the design below (null while it is being made, or on error)
  std::string error;                      // why the open design has no pattern
  int hoveredPiece = -1;                  // under the mouse in this view, else the piece of the body's panel
  std::vector<ImVec4> pieceRects;         // screen rectangles (x0, y0, x1, y1) of the pieces' cut lines, last frame
  ImVec4 canvas{0, 0, 0, 0};              // screen rectangle of the drawing area, last frame
  // A point inside piece i on the screen (the centre of its largest triangle), last frame.
  std::optional<ImVec2> pointInPiece(int i) const;

private:
  void request(AppState& app);
  bool designChanged(const AppState& app) const;

  // The design the pattern is (being) made for: its workspace and field.
  const Workspace* madeFor_ = nullptr;
  std::uint64_t request_ = 0; // the newest job's id: older jobs' results are dropped
  Eigen::VectorXd fieldFor_;
  std::vector<int> vertexPanel_; // work-surface vertex -> panel (band vertices: their nearest panel)
  int bodyPanel_ = -1;           // panel under the mouse on the body (-1: none)
  // Pan and zoom: screen = origin + scale * sheet (sheet y up), scale = fitScale * zoom.
  float zoom_ = 1.0f;
  ImVec2 pan_{0, 0};
  bool dragging_ = false;
  // Per piece, the screen centre of its largest triangle (last frame).
  std::vector<ImVec2> inside_;
};

} // namespace stylevo::gui
