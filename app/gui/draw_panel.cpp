#include "app/gui/draw_panel.h"

#include "app/gui/ui_widgets.h"

#include <algorithm>

namespace stylevo::gui {

DrawPanel::DrawPanel() = default;

void DrawPanel::draw(AppState& app) {
  ImGui::PushID("draw");
  CurveDrawing& d = app.drawing;
  const bool canDraw = app.workspace && app.workspace->domain();
  if (!canDraw) {
    disabledWrapped("Drawing needs a body with a garment domain.");
    ImGui::PopID();
    return;
  }
  const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2.0f;
  if (ImGui::Button("Start from the open design", ImVec2(half, 0))) app.startDrawing(true);
  ImGui::SameLine();
  if (ImGui::Button("Start empty", ImVec2(half, 0))) app.startDrawing(false);
  if (!d.started()) {
    disabledWrapped("Draw your own styling curves: click points on the body, joined by paths on the surface. A point "
                    "within a few pixels of a curve or a junction snaps to it (and makes a junction); a curve ends "
                    "where it meets a curve or the garment boundary.");
    ImGui::PopID();
    return;
  }
  ImGui::Checkbox("Left mouse button draws curves", &d.active);
  helpMarker("Add: click to add a point; a point on a curve, a junction or the garment boundary ends the curve "
             "(Enter ends it anywhere). Edit: click a point to select it, drag it to move it. Keys: Delete removes "
             "the selected point, Ctrl+Z / Ctrl+Y undo and redo, Tab switches Add / Edit.");
  int mode = d.mode == DrawMode::Add ? 0 : 1;
  ImGui::RadioButton("Add", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Edit", &mode, 1);
  d.mode = mode == 0 ? DrawMode::Add : DrawMode::Edit;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-60);
  ImGui::SliderFloat("Snap", &d.snapPixels, 2.0f, 30.0f, "%.0f px");

  const float w = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  ImGui::BeginDisabled(d.activeCurve() < 0);
  if (ImGui::Button("Finish curve", ImVec2(w, 0))) d.finishCurve(), app.drawingEdited();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!d.canUndo());
  if (ImGui::Button("Undo", ImVec2(w, 0)) && d.undo()) app.drawingEdited();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!d.canRedo());
  if (ImGui::Button("Redo", ImVec2(w, 0)) && d.redo()) app.drawingEdited();
  ImGui::EndDisabled();
  ImGui::BeginDisabled(d.selectedCurve() < 0);
  if (ImGui::Button("Delete point", ImVec2(half, 0))) {
    std::string error;
    if (d.deleteSelected(&error))
      app.drawingEdited();
    else if (!error.empty())
      app.message("drawing: " + error, true);
  }
  ImGui::SameLine();
  if (ImGui::Button("Delete curve", ImVec2(half, 0)) && d.deleteSelectedCurve()) app.drawingEdited();
  ImGui::EndDisabled();

  ImGui::Text("%zu curves drawn, %d points", d.sketch().curves.size(), d.sketch().numPoints());
  if (d.activeCurve() >= 0) {
    ImGui::SameLine();
    ImGui::TextColored(kBusyTextColor, "(drawing curve %d)", d.activeCurve() + 1);
  }
  if (app.jobs().busy("drawing")) {
    ImGui::TextColored(kBusyTextColor, "Making the panels ...");
  } else if (app.drawn) {
    const auto& s = *app.drawn;
    ImGui::Text("network: %d curves, %d junctions, %d ends on the boundary", s.curves, s.junctions, s.boundaryEnds);
    if (s.freeEnds > 0)
      ImGui::TextColored(kErrorTextColor, "%d free ends: end each curve on a curve or the garment boundary",
                         s.freeEnds);
    if (app.fitness)
      ImGui::Text("%d panels, F = %.3f", s.panels, app.fitness->F);
    else
      ImGui::Text("%d panels", s.panels);
  }
  ImGui::SetNextItemWidth(-60);
  ImGui::InputText("##drawpath", path, sizeof(path));
  ImGui::SameLine();
  if (ImGui::Button("Save")) app.saveDrawing(path);
  if (ImGui::Button("Save and add to the run's exemplars", ImVec2(-1, 0)) && app.saveDrawing(path)) {
    auto& files = app.evolutionSettings.exemplarFiles;
    if (std::find(files.begin(), files.end(), std::string(path)) == files.end()) files.push_back(path);
  }
  ImGui::PopID();
}

} // namespace stylevo::gui
