#include "app/gui/curve_drawing.h"

#include <exception>

namespace stylevo::gui {

void CurveDrawing::begin(std::shared_ptr<const Workspace> ws, const CurveNetwork* from) {
  workspace_ = std::move(ws);
  sketch_ = from && workspace_ ? sketchFromNetwork(workspace_->surface(), *from) : CurveSketch{};
  active_ = selectedCurve_ = selectedPoint_ = -1;
  undo_.clear();
  redo_.clear();
  hover.reset();
  changed();
}

void CurveDrawing::clear() {
  workspace_.reset();
  sketch_ = {};
  active_ = selectedCurve_ = selectedPoint_ = -1;
  undo_.clear();
  redo_.clear();
  hover.reset();
  active = false;
  changed();
}

void CurveDrawing::changed() {
  ++revision_;
}

template <class Edit>
bool CurveDrawing::edit(Edit&& change, std::string* error) {
  if (!workspace_) {
    if (error) *error = "no drawing on this body";
    return false;
  }
  State next{sketch_, active_};
  try {
    change(next);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
  undo_.push_back(State{std::move(sketch_), active_});
  redo_.clear();
  sketch_ = std::move(next.sketch);
  active_ = next.active;
  changed();
  return true;
}

Snap CurveDrawing::snap(const SurfacePoint& picked, double radius) const {
  SnapOptions options;
  options.radius = radius;
  options.skipCurve = active_;
  return snapPoint(workspace_->surface(), sketch_, picked, options);
}

bool CurveDrawing::addPoint(const SurfacePoint& picked, double radius, std::string* error) {
  if (!workspace_) return false;
  const Snap s = snap(picked, radius);
  const SurfacePathTracer& tracer = workspace_->tracer();
  selectedCurve_ = selectedPoint_ = -1;
  return edit(
      [&](State& st) {
        const bool starting = st.active < 0;
        st.active = appendPoint(st.sketch, tracer, st.active, s.point);
        // A curve ends where it meets the network or the garment boundary (its own first point closes it).
        if (!starting && s.kind != SnapKind::None) st.active = -1;
      },
      error);
}

void CurveDrawing::finishCurve() {
  if (active_ < 0) return;
  const bool single = sketch_.curves[active_].points.size() < 2;
  edit(
      [&](State& st) {
        if (single) deleteCurve(st.sketch, st.active);
        st.active = -1;
      },
      nullptr);
}

bool CurveDrawing::select(const SurfacePoint& picked, double radius) {
  selectedCurve_ = selectedPoint_ = -1;
  if (!workspace_) return false;
  const Body& surface = workspace_->surface();
  const Eigen::Vector3d p = surface.position(picked);
  double best = radius;
  for (int c = 0; c < static_cast<int>(sketch_.curves.size()); ++c)
    for (int i = 0; i < static_cast<int>(sketch_.curves[c].points.size()); ++i) {
      const double d = (surface.position(sketch_.curves[c].points[i]) - p).norm();
      if (d <= best) best = d, selectedCurve_ = c, selectedPoint_ = i;
    }
  return selectedCurve_ >= 0;
}

bool CurveDrawing::moveSelected(const SurfacePoint& picked, double radius, std::string* error) {
  if (!workspace_ || selectedCurve_ < 0) return false;
  SnapOptions options;
  options.radius = radius;
  // Snap to the other curves only (not onto the point's own neighbours, which would make an empty span).
  CurveSketch others = sketch_;
  others.curves.erase(others.curves.begin() + selectedCurve_);
  const Snap s = snapPoint(workspace_->surface(), others, picked, options);
  const int c = selectedCurve_, i = selectedPoint_;
  return edit([&](State& st) { movePoint(st.sketch, workspace_->tracer(), c, i, s.point); }, error);
}

bool CurveDrawing::deleteSelected(std::string* error) {
  if (!workspace_ || selectedCurve_ < 0) return false;
  const int c = selectedCurve_, i = selectedPoint_;
  const bool ok = edit(
      [&](State& st) {
        const bool removesCurve = st.sketch.curves[c].points.size() == 1;
        deletePoint(st.sketch, workspace_->tracer(), c, i);
        if (removesCurve && st.active == c)
          st.active = -1;
        else if (removesCurve && st.active > c)
          --st.active;
      },
      error);
  if (ok) selectedCurve_ = selectedPoint_ = -1;
  return ok;
}

bool CurveDrawing::deleteSelectedCurve() {
  if (!workspace_ || selectedCurve_ < 0) return false;
  const int c = selectedCurve_;
  const bool ok = edit(
      [&](State& st) {
        deleteCurve(st.sketch, c);
        if (st.active == c)
          st.active = -1;
        else if (st.active > c)
          --st.active;
      },
      nullptr);
  if (ok) selectedCurve_ = selectedPoint_ = -1;
  return ok;
}

bool CurveDrawing::step(std::vector<State>& from, std::vector<State>& to) {
  if (from.empty()) return false;
  to.push_back(State{std::move(sketch_), active_});
  sketch_ = std::move(from.back().sketch);
  active_ = from.back().active;
  from.pop_back();
  selectedCurve_ = selectedPoint_ = -1;
  changed();
  return true;
}

bool CurveDrawing::undo() {
  return step(undo_, redo_);
}

bool CurveDrawing::redo() {
  return step(redo_, undo_);
}

CurveNetwork CurveDrawing::network() const {
  if (!workspace_) return {};
  return sketchNetwork(workspace_->surface(), sketch_);
}

} // namespace stylevo::gui
