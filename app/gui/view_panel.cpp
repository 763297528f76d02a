#include "app/gui/view_panel.h"

#include "app/gui/ui_widgets.h"

namespace stylevo::gui {

void ViewPanel::draw(AppState& app, ViewSettings& view, render::RenderOptions& options, bool sketchMode,
                     const std::function<void(const render::ViewPreset*)>& setView) {
  ImGui::PushID("view");
  const float w = (ImGui::GetContentRegionAvail().x - 4 * ImGui::GetStyle().ItemSpacing.x) / 5.0f;
  const std::pair<const char*, render::ViewPreset> presets[] = {{"Front", render::ViewPreset::Front},
                                                                {"Back", render::ViewPreset::Back},
                                                                {"Side", render::ViewPreset::Side},
                                                                {"Top", render::ViewPreset::Top}};
  for (const auto& [label, preset] : presets) {
    if (ImGui::Button(label, ImVec2(w, 0))) setView(&preset);
    ImGui::SameLine();
  }
  if (ImGui::Button("Fit", ImVec2(w, 0))) setView(nullptr);
  ImGui::Checkbox("Wireframe", &options.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("Shadows", &options.shadows);
  ImGui::SameLine();
  ImGui::Checkbox("Ground", &options.ground);
  bool changed = false;
  changed |= ImGui::Checkbox("Domain boundary", &view.showBoundary);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Streamlines", &view.showStreamlines);
  changed |= ImGui::Checkbox("Field crosses", &view.showCrosses);
  helpMarker("Short crosses per face showing the interpolated 4-direction field.");
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Strokes", &view.showStrokes);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Curves", &view.showCurves);
  if (changed) app.dirty.overlays = true;
  int coloring = static_cast<int>(view.coloring);
  const char* modes[] = {"Garment domain", "Design panels", "Design field"};
  ImGui::SetNextItemWidth(-110);
  if (ImGui::Combo("Surface", &coloring, modes, 3)) {
    view.coloring = static_cast<SurfaceColoring>(coloring);
    app.dirty.colors = true;
  }
  helpMarker("Colour the garment by its domain, the open design's panels, or the design field (blue: band around "
             "the curves, orange: panel interiors) with its zero contour.");
  ImGui::TextDisabled("Left drag: %s | right drag: orbit | middle / shift-drag: pan | wheel: zoom",
                      sketchMode ? "draw" : "orbit");
  ImGui::PopID();
}

} // namespace stylevo::gui
