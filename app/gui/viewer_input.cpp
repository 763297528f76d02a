// Mouse and keyboard in the viewport: camera gestures, drawing strokes on the surface, picking a stroke.
#include "app/gui/viewer.h"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <cmath>
#include <imgui.h>
#include <iostream>

namespace stylevo::gui {

int Viewer::pickStroke(const Eigen::Vector3d& position) const {
  if (!app_.workspace) return -1;
  const Body& s = app_.workspace->surface();
  int best = -1;
  double bestDistance = 3.0; // cm
  const auto& set = app_.strokes.strokes().strokes;
  for (int i = 0; i < static_cast<int>(set.size()); ++i)
    for (const FaceSegment& seg : set[i].segments) {
      const Eigen::Vector3d a = s.position(seg.start()), b = s.position(seg.end());
      const Eigen::Vector3d ab = b - a;
      const double t = ab.squaredNorm() > 0 ? std::clamp((position - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      const double d = (a + t * ab - position).norm();
      if (d < bestDistance) bestDistance = d, best = i;
    }
  return best;
}

void Viewer::finishSketch() {
  std::vector<SurfacePoint> points;
  points.swap(sketchPoints_);
  sketchPositions_.clear();
  app_.dirty.overlays = true;
  if (!app_.workspace || points.size() < 2) {
    app_.endStrokePreview(false);
    return;
  }
  try {
    AnchorStroke stroke = strokeFromPoints(app_.workspace->tracer(), points);
    if (stroke.segments.empty()) {
      app_.endStrokePreview(false);
      return;
    }
    app_.strokes.add(std::move(stroke));
    app_.endStrokePreview(true);
    app_.strokesEdited();
  } catch (const std::exception& e) {
    app_.endStrokePreview(false);
    app_.message(std::string("stroke: ") + e.what(), true);
  }
}

std::optional<RayHit> Viewer::pickSurface(float px, float py) const {
  if (!app_.workspace) return std::nullopt;
  const render::Ray r = camera_.ray(px, py, viewportRect());
  return app_.workspace->surfaceBvh().intersect(Eigen::Vector3d(r.origin.x, r.origin.y, r.origin.z),
                                                Eigen::Vector3d(r.direction.x, r.direction.y, r.direction.z));
}

bool Viewer::sketchAlong(const std::vector<float>& xy) {
  sketchPoints_.clear();
  sketchPositions_.clear();
  // Image pixels (origin top-left) to viewport pixels.
  int fbw = 1, fbh = 1;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  const render::Viewport vp = viewportRect();
  const float ox = float(vp.x), oy = float(fbh - vp.y - vp.height);
  for (size_t i = 0; i + 3 < xy.size(); i += 2) {
    const float x0 = xy[i] - ox, y0 = xy[i + 1] - oy, x1 = xy[i + 2] - ox, y1 = xy[i + 3] - oy;
    const int steps = std::max(1, int(std::hypot(x1 - x0, y1 - y0) / 4.0f));
    for (int k = (i == 0 ? 0 : 1); k <= steps; ++k) {
      const float t = float(k) / float(steps);
      if (auto hit = pickSurface(x0 + t * (x1 - x0), y0 + t * (y1 - y0))) {
        sketchPoints_.push_back(hit->point);
        sketchPositions_.push_back(hit->position);
      }
    }
  }
  // As a live drag: the field of the stroke half drawn, previewed in the background, then the finished stroke.
  if (sketchPoints_.size() >= 4) {
    app_.previewStroke(
        std::vector<SurfacePoint>(sketchPoints_.begin(), sketchPoints_.begin() + sketchPoints_.size() / 2));
    if (!settle("--sketch preview")) return false;
    if (app_.strokePreview)
      std::cout << "stroke preview: " << app_.strokePreview->streamlines.size() << " streamlines, "
                << app_.strokePreview->field.iterations << " CG iterations, " << app_.strokePreview->seconds << " s\n";
  }
  const int before = app_.strokes.count();
  finishSketch();
  return app_.strokes.count() > before;
}

void Viewer::handleInput() {
  ImGuiIO& io = ImGui::GetIO();
  const render::Viewport vp = viewportRect();
  int ww = 1, wh = 1, fbw = 1, fbh = 1;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  const float sx = float(fbw) / float(std::max(1, ww)), sy = float(fbh) / float(std::max(1, wh));
  // Mouse in viewport pixels, origin top-left.
  const float mx = io.MousePos.x * sx - float(vp.x);
  const float my = io.MousePos.y * sy - float(fbh - vp.y - vp.height);
  const bool inside = mx >= 0 && my >= 0 && mx < vp.width && my < vp.height;
  StrokeHistory& strokes = app_.strokes;
  bool& sketchMode = strokesPanel_.sketchMode;
  // The drawing tool takes the left button while it is on (and drawn on this body, not on a preview).
  const bool drawing =
      app_.drawing.active && app_.drawing.started() && app_.drawing.workspace() == app_.workspace && !app_.shownPreview;

  if (!io.WantCaptureKeyboard) {
    const std::pair<int, render::ViewPreset> keys[] = {{GLFW_KEY_1, render::ViewPreset::Front},
                                                       {GLFW_KEY_2, render::ViewPreset::Back},
                                                       {GLFW_KEY_3, render::ViewPreset::Side},
                                                       {GLFW_KEY_4, render::ViewPreset::Top}};
    if (ImGui::IsKeyPressed(GLFW_KEY_F)) fitView();
    for (const auto& [key, preset] : keys)
      if (ImGui::IsKeyPressed(key)) setView(&preset);
    if (ImGui::IsKeyPressed(GLFW_KEY_W)) renderOptions_.wireframe = !renderOptions_.wireframe;
    if (drawing) {
      handleDrawingKeys();
    } else {
      if (ImGui::IsKeyPressed(GLFW_KEY_D)) sketchMode = !sketchMode;
      handleStrokeKeys();
    }
  }

  auto pick = [&](float px, float py) { return pickSurface(px, py); };
  if (patternView_.open) { // the panel under the mouse finds its piece in the pattern view
    const auto hit = inside && drag_ == Drag::None && !io.WantCaptureMouse ? pick(mx, my) : std::nullopt;
    patternView_.hoverBody(app_, hit ? hit->point.face : -1);
  }

  if (drag_ == Drag::None && inside && !io.WantCaptureMouse) {
    if (io.MouseWheel != 0.0f) camera_.zoom(io.MouseWheel);
    const bool left = ImGui::IsMouseClicked(ImGuiMouseButton_Left);
    const bool right = ImGui::IsMouseClicked(ImGuiMouseButton_Right);
    const bool middle = ImGui::IsMouseClicked(ImGuiMouseButton_Middle);
    if (left || right || middle) {
      pressX_ = lastX_ = mx;
      pressY_ = lastY_ = my;
      if (middle || (left && io.KeyShift))
        drag_ = Drag::Pan;
      else if (right)
        drag_ = Drag::Orbit;
      else if (drawing && left && anatomyPanel_.placing < 0) // a landmark being placed takes the click
        beginDrawingGesture(mx, my);
      else if (sketchMode && anatomyPanel_.placing < 0 && app_.workspace && !app_.shownPreview &&
               pick(mx, my)) // no drawing on a preview nor while placing a landmark
        drag_ = Drag::Sketch;
      else
        drag_ = Drag::Orbit;
    }
  }
  const float dx = mx - lastX_, dy = my - lastY_;
  if (drawing && inside && !io.WantCaptureMouse && (drag_ == Drag::None || drag_ == Drag::Draw) &&
      (dx != 0.0f || dy != 0.0f || !app_.drawing.hover))
    updateDrawingHover(mx, my);
  switch (drag_) {
  case Drag::Draw:
    // An Add-mode press that moves is an orbit after all; an Edit-mode drag moves the selected point on release.
    if (app_.drawing.mode == DrawMode::Add && std::hypot(mx - pressX_, my - pressY_) >= 3.0f) {
      drag_ = Drag::Orbit;
      camera_.orbit(mx - pressX_, my - pressY_);
    }
    break;
  case Drag::Orbit:
    camera_.orbit(dx, dy);
    break;
  case Drag::Pan:
    camera_.pan(dx, dy, float(vp.height));
    break;
  case Drag::Sketch:
    if (sketchPoints_.empty() || std::hypot(dx, dy) >= 3.0f) {
      if (auto hit = pick(mx, my)) {
        const Body& s = app_.workspace->surface();
        if (sketchPositions_.empty() || (hit->position - sketchPositions_.back()).norm() > 0.25 * s.meanEdgeLength()) {
          sketchPoints_.push_back(hit->point);
          sketchPositions_.push_back(hit->position +
                                     s.faceNormals().row(hit->point.face).transpose() * (0.15 * s.meanEdgeLength()));
          app_.dirty.overlays = true;
          app_.previewStroke(sketchPoints_);
        }
      }
    } else {
      return; // keep lastX_/lastY_ at the last sample so slow drags still add points
    }
    break;
  case Drag::None:
    break;
  }
  lastX_ = mx;
  lastY_ = my;
  const bool anyDown = io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2];
  if (drag_ != Drag::None && !anyDown) {
    const bool click = std::hypot(mx - pressX_, my - pressY_) < 3.0f;
    if (drag_ == Drag::Draw) {
      endDrawingGesture(mx, my, click);
    } else if (drag_ == Drag::Sketch && sketchPoints_.size() >= 2 && !click) {
      finishSketch();
    } else {
      if (drag_ == Drag::Sketch) app_.endStrokePreview(false);
      sketchPoints_.clear();
      if (!sketchPositions_.empty()) app_.dirty.overlays = true;
      sketchPositions_.clear();
      if (click && inside) {
        if (auto hit = pick(mx, my); hit && anatomyPanel_.placing >= 0)
          anatomyPanel_.place(app_, *hit); // the Anatomy panel's chosen landmark goes where the body was clicked
        else if (hit)
          strokes.select(pickStroke(hit->position));
        else
          strokes.select(-1);
        app_.dirty.overlays = true;
      }
    }
    drag_ = Drag::None;
  }
}

void Viewer::handleStrokeKeys() {
  ImGuiIO& io = ImGui::GetIO();
  StrokeHistory& strokes = app_.strokes;
  if (ImGui::IsKeyPressed(GLFW_KEY_DELETE) || ImGui::IsKeyPressed(GLFW_KEY_BACKSPACE)) {
    if (strokes.selected() >= 0) strokes.remove(strokes.selected()), app_.strokesEdited();
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) {
    if (io.KeyShift ? strokes.redo() : strokes.undo()) app_.strokesEdited();
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Y)) {
    if (strokes.redo()) app_.strokesEdited();
  }
}

void Viewer::handleDrawingKeys() {
  ImGuiIO& io = ImGui::GetIO();
  CurveDrawing& d = app_.drawing;
  std::string error;
  if (ImGui::IsKeyPressed(GLFW_KEY_ENTER) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE))
    d.finishCurve(), app_.drawingEdited();
  if (ImGui::IsKeyPressed(GLFW_KEY_TAB)) d.mode = d.mode == DrawMode::Add ? DrawMode::Edit : DrawMode::Add;
  if (ImGui::IsKeyPressed(GLFW_KEY_DELETE) || ImGui::IsKeyPressed(GLFW_KEY_BACKSPACE)) {
    if (d.deleteSelected(&error))
      app_.drawingEdited();
    else if (!error.empty())
      app_.message("drawing: " + error, true);
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) {
    if (io.KeyShift ? d.redo() : d.undo()) app_.drawingEdited();
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Y)) {
    if (d.redo()) app_.drawingEdited();
  }
}

double Viewer::pixelsToCm(float px, float py, const Eigen::Vector3d& at, float pixels) const {
  const render::Viewport vp = viewportRect();
  const render::Ray a = camera_.ray(px, py, vp), b = camera_.ray(px + pixels, py, vp);
  const Eigen::Vector3d oa(a.origin.x, a.origin.y, a.origin.z), ob(b.origin.x, b.origin.y, b.origin.z);
  const Eigen::Vector3d db = Eigen::Vector3d(b.direction.x, b.direction.y, b.direction.z).normalized();
  // The second ray at the same distance from the eye as the picked point.
  return (ob + db * (at - oa).norm() - at).norm();
}

void Viewer::updateDrawingHover(float mx, float my) {
  CurveDrawing& d = app_.drawing;
  std::optional<Snap> hover;
  if (auto hit = pickSurface(mx, my)) {
    if (d.mode == DrawMode::Add || drag_ == Drag::Draw)
      hover = d.snap(hit->point, pixelsToCm(mx, my, hit->position, d.snapPixels));
  }
  const bool was = d.hover.has_value();
  if (hover || was) {
    d.hover = hover;
    app_.dirty.overlays = true;
  }
}

void Viewer::beginDrawingGesture(float mx, float my) {
  drag_ = Drag::Draw;
  CurveDrawing& d = app_.drawing;
  if (d.mode != DrawMode::Edit) return;
  if (auto hit = pickSurface(mx, my))
    d.select(hit->point, pixelsToCm(mx, my, hit->position, d.snapPixels));
  else
    d.select(SurfacePoint(), 0.0);
  app_.dirty.overlays = true;
}

void Viewer::endDrawingGesture(float mx, float my, bool click) {
  CurveDrawing& d = app_.drawing;
  const auto hit = pickSurface(mx, my);
  std::string error;
  bool edited = false;
  if (hit && d.mode == DrawMode::Add && click)
    edited = d.addPoint(hit->point, pixelsToCm(mx, my, hit->position, d.snapPixels), &error);
  else if (hit && d.mode == DrawMode::Edit && !click && d.selectedCurve() >= 0)
    edited = d.moveSelected(hit->point, pixelsToCm(mx, my, hit->position, d.snapPixels), &error);
  if (edited) app_.drawingEdited();
  if (!error.empty()) app_.message("drawing: " + error, true);
  d.hover.reset();
  app_.dirty.overlays = true;
}

} // namespace stylevo::gui
