#pragma once
// The styling-curve drawing tool's editor (issue 13): a CurveSketch (core/design/curve_sketch.h) on the workspace's
// surface with undo / redo, the curve being drawn and the selected control point. GL-free: the viewer hands it
// picked surface points with a snap radius in cm (its few pixels at the picked depth), the Draw panel its buttons,
// and AppState::drawingEdited turns each new revision into the open design (panels and F) in the background.
//
// Add mode: a click appends a (snapped) control point to the curve being drawn, or starts one. A curve is finished
// by a point that snapped onto a curve, a control point or the domain boundary (other than its start), by Enter or
// by "Finish curve". Edit mode: a click selects the nearest control point, a drag moves it (snapping), Delete
// removes it; "Delete curve" removes the selected point's curve.
#include "app/gui/workspace.h"
#include "core/design/curve_sketch.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace stylevo::gui {

enum class DrawMode { Add, Edit };

class CurveDrawing {
public:
  bool active = false; // the tool is on: left clicks in the viewport edit the drawing
  DrawMode mode = DrawMode::Add;
  float snapPixels = 8.0f;   // snapping tolerance on screen
  std::optional<Snap> hover; // where the point under the mouse would land (drawn as a marker)

  // Starts a drawing on this workspace: empty, or from a network's curves (e.g. the open design's). Clears history.
  void begin(std::shared_ptr<const Workspace> ws, const CurveNetwork* from = nullptr);
  void clear(); // no workspace, no drawing (a new body)
  // The same drawing on a rebuilt body of the same connectivity (its points are barycentric on the same faces).
  void rebase(std::shared_ptr<const Workspace> ws) { workspace_ = std::move(ws), changed(); }
  bool started() const { return workspace_ != nullptr; }
  const std::shared_ptr<const Workspace>& workspace() const { return workspace_; }
  const CurveSketch& sketch() const { return sketch_; }
  int activeCurve() const { return active_; }
  int selectedCurve() const { return selectedCurve_; }
  int selectedPoint() const { return selectedPoint_; }
  std::uint64_t revision() const { return revision_; } // changes with every edit, undo and redo

  // Where `picked` lands with snapping within radius cm (the active curve's own spans are not snapped to).
  Snap snap(const SurfacePoint& picked, double radius) const;
  // Add mode click. False (and `error`) when the point cannot be joined to the curve; the drawing is then unchanged.
  bool addPoint(const SurfacePoint& picked, double radius, std::string* error = nullptr);
  void finishCurve(); // a one-point curve is dropped
  // Edit mode: selects the control point within radius cm of `picked` (false, nothing selected, when none is).
  bool select(const SurfacePoint& picked, double radius);
  bool moveSelected(const SurfacePoint& picked, double radius, std::string* error = nullptr);
  bool deleteSelected(std::string* error = nullptr);
  bool deleteSelectedCurve();

  bool undo();
  bool redo();
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }

  // The network the drawing stands for (curve_sketch.h sketchNetwork).
  CurveNetwork network() const;

private:
  struct State {
    CurveSketch sketch;
    int active = -1;
  };
  // Runs an edit on a copy; commits it with an undo entry when it succeeds.
  template <class Edit>
  bool edit(Edit&& change, std::string* error);
  void changed();
  bool step(std::vector<State>& from, std::vector<State>& to); // undo (undo_ -> redo_) or redo

  std::shared_ptr<const Workspace> workspace_;
  CurveSketch sketch_;
  int active_ = -1;
  int selectedCurve_ = -1, selectedPoint_ = -1;
  std::vector<State> undo_, redo_;
  std::uint64_t revision_ = 0;
};

} // namespace stylevo::gui
