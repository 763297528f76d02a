#include "app/gui/size_run_panel.h"

#include "app/gui/ui_widgets.h"

#include <cstdint>
#include <cstdio>

namespace stylevo::gui {

SizeRunPanel::SizeRunPanel() = default;

void SizeRunPanel::draw(AppState& app, const std::map<const DesignView*, unsigned>& textures, float x, float y,
                        float width, float height) {
  cells.clear();
  if (!open) return;
  ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_Always);
  if (!ImGui::Begin("Size run", &open, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize)) {
    ImGui::End();
    return;
  }
  SizeChart& chart = app.sizeChart;
  ImGui::TextDisabled("size chart (%s), cm", presetName(chart.preset).c_str());
  const std::pair<const char*, double BodyMeasurements::*> shown[] = {{"height", &BodyMeasurements::height},
                                                                      {"chest", &BodyMeasurements::chest},
                                                                      {"waist", &BodyMeasurements::waist},
                                                                      {"hip", &BodyMeasurements::hip}};
  if (ImGui::BeginTable("chart", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame)) {
    ImGui::TableSetupColumn("size");
    for (const auto& [name, member] : shown) ImGui::TableSetupColumn(name);
    ImGui::TableHeadersRow();
    for (size_t i = 0; i < chart.sizes.size(); ++i) {
      SizeChart::Size& s = chart.sizes[i];
      ImGui::PushID(static_cast<int>(i));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.name.c_str());
      for (const auto& [name, member] : shown) {
        ImGui::TableNextColumn();
        ImGui::SetNextItemWidth(-1);
        double v = s.measurements.*member;
        ImGui::PushID(name);
        if (ImGui::InputDouble("##v", &v, 0.0, 0.0, "%.1f")) {
          BodyMeasurements m = s.measurements;
          m.*member = v;
          try {
            validateMeasurements(m);
            s.measurements = m;
          } catch (const std::exception& e) {
            app.message("size " + s.name + ": " + e.what(), true);
          }
        }
        ImGui::PopID();
      }
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::SetNextItemWidth(-110);
  ImGui::InputText("##chartpath", path, sizeof(path));
  ImGui::SameLine();
  if (ImGui::Button("Load")) app.openSizeChart(path);
  ImGui::SameLine();
  if (ImGui::Button("Save")) app.saveSizeChart(path);
  if (ImGui::Button("Reset to the default chart")) chart = defaultSizeChart(chart.preset);
  helpMarker("S, M, L, XL graded from the preset one step a size (chest and waist 5 cm, height 4 cm, ...); the other "
             "measurements of a size are in the chart's JSON.");
  const bool canRun = app.design && app.workspace && app.design->workspace == app.workspace;
  ImGui::BeginDisabled(!canRun || app.jobs().busy("size-run"));
  if (ImGui::Button("Make the open design at every size", ImVec2(-1, 0))) app.runSizes();
  ImGui::EndDisabled();
  if (app.jobs().busy("size-run")) ImGui::TextColored(kBusyTextColor, "Building the bodies ...");

  if (app.sizeRun && !app.sizeRun->entries.empty()) {
    ImGui::Separator();
    ImGui::Text("%s at %zu sizes", app.sizeRun->design.c_str(), app.sizeRun->entries.size());
    const float avail = ImGui::GetContentRegionAvail().x;
    const int columns = 2;
    const float cellW = (avail - (columns - 1) * ImGui::GetStyle().ItemSpacing.x) / columns;
    const float cellH = cellW * 150.0f / 176.0f;
    for (size_t k = 0; k < app.sizeRun->entries.size(); ++k) {
      const AppState::SizeRunEntry& e = app.sizeRun->entries[k];
      if (k % columns != 0) ImGui::SameLine();
      ImGui::BeginGroup();
      auto it = textures.find(e.view.get());
      if (it != textures.end() && it->second) {
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(it->second)), ImVec2(cellW, cellH),
                     ImVec2(0, 1), ImVec2(1, 0));
      } else {
        ImGui::Button("rendering ...", ImVec2(cellW, cellH));
      }
      const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
      cells.push_back({e.size.name, lo.x, lo.y, hi.x, hi.y});
      ImGui::Text("%s  F %.3f  %d panels", e.size.name.c_str(), e.fitness.F, e.view->panels.count());
      ImGui::TextDisabled("%.0f cm, chest %.0f, %.1f s", e.size.measurements.height, e.size.measurements.chest,
                          e.seconds);
      ImGui::EndGroup();
    }
  }
  ImGui::End();
}

} // namespace stylevo::gui
