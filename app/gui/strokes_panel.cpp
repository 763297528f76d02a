#include "app/gui/strokes_panel.h"

#include "app/gui/ui_widgets.h"

#include <cstdio>

namespace stylevo::gui {

StrokesPanel::StrokesPanel(const AppOptions& options) {
  std::snprintf(path, sizeof(path), "%s",
                options.streamlinesPath.empty() ? "strokes.json" : options.streamlinesPath.c_str());
}

void StrokesPanel::draw(AppState& app) {
  ImGui::PushID("strokes");
  StrokeHistory& strokes = app.strokes;
  ImGui::Checkbox("Draw strokes with the left mouse button", &sketchMode);
  helpMarker("Drag on the body to draw an anchor streamline that hugs the surface. Click a stroke to select it. "
             "Keys: D toggles drawing, Delete removes the selection, Ctrl+Z / Ctrl+Y undo and redo.");
  ImGui::Text("%d strokes", strokes.count());
  if (strokes.selected() >= 0) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0f, 0.9f, 0.2f, 1.0f), "(stroke %d selected)", strokes.selected() + 1);
  }
  const float w = (ImGui::GetContentRegionAvail().x - 3 * ImGui::GetStyle().ItemSpacing.x) / 4.0f;
  ImGui::BeginDisabled(!strokes.canUndo());
  if (ImGui::Button("Undo", ImVec2(w, 0)) && strokes.undo()) app.strokesEdited();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!strokes.canRedo());
  if (ImGui::Button("Redo", ImVec2(w, 0)) && strokes.redo()) app.strokesEdited();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(strokes.selected() < 0);
  if (ImGui::Button("Delete", ImVec2(w, 0))) strokes.remove(strokes.selected()), app.strokesEdited();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(strokes.count() == 0);
  if (ImGui::Button("Clear", ImVec2(w, 0)))
    strokes.replace(StrokeSet{{}, strokes.strokes().symmetry}), app.strokesEdited();
  ImGui::EndDisabled();
  if (ImGui::Button("Start from the default streamlines", ImVec2(-1, 0))) app.loadDefaultStrokes();
  ImGui::SetNextItemWidth(-120);
  ImGui::InputText("##strokespath", path, sizeof(path));
  ImGui::SameLine();
  if (ImGui::Button("Load")) app.openStrokes(path);
  ImGui::SameLine();
  if (ImGui::Button("Save")) app.saveStrokes(path);
  int sym = strokes.strokes().symmetry == FieldSymmetry::Four ? 0 : 1;
  const char* syms[] = {"4-direction (cross) field", "2-direction (line) field"};
  ImGui::SetNextItemWidth(-110);
  if (ImGui::Combo("Symmetry", &sym, syms, 2)) {
    strokes.setSymmetry(sym == 0 ? FieldSymmetry::Four : FieldSymmetry::Two);
    app.requestField();
  }
  helpMarker("Eq. (1) scores a direction modulo 90 degrees, so the default field is a 4-direction field.");
  float sep = float(app.traceOptions.separation);
  ImGui::SetNextItemWidth(-110);
  if (ImGui::SliderFloat("Spacing", &sep, 1.5f, 8.0f, "%.1f cm")) app.traceOptions.separation = sep;
  if (ImGui::IsItemDeactivatedAfterEdit()) app.requestField();
  helpMarker("Distance between traced streamlines.");
  if (app.jobs().busy("field")) {
    ImGui::TextColored(kBusyTextColor, "Solving the field ...");
  } else if (app.field) {
    ImGui::TextDisabled("field: %zu streamlines, %d iterations, stroke error %.2f deg, %.2f s",
                        app.field->streamlines.size(), app.field->field.iterations,
                        app.field->field.maxStrokeErrorDegrees, app.field->seconds);
  }
  ImGui::PopID();
}

} // namespace stylevo::gui
