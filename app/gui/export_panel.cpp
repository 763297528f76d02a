#include "app/gui/export_panel.h"

#include "app/gui/design_export.h"
#include "app/gui/ui_widgets.h"
#include "render/body_geometry.h"

namespace stylevo::gui {

void ExportPanel::draw(AppState& app) {
  ImGui::PushID("export");
  const bool have = app.design && app.workspace && app.design->workspace == app.workspace;
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##stem", stem, sizeof(stem));
  helpMarker("Path stem: <stem>.json (design file), <stem>_curves.obj (curves as polylines, cm), <stem>.glb (panels "
             "and curves, metres, +Y up, F and lineage in extras).");
  ImGui::BeginDisabled(!have || stem[0] == 0);
  const float w = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  const std::string base = stem;
  auto attempt = [&](const char* what, const std::string& path, auto&& write) {
    try {
      write(path);
      app.message(std::string("exported ") + what + " to " + path, false);
    } catch (const std::exception& e) {
      app.message(e.what(), true);
    }
  };
  if (ImGui::Button("Design JSON", ImVec2(w, 0)))
    attempt("the design", base + ".json", [&](const std::string& p) {
      Design d = app.design->design;
      if (app.fitness) d.fitness = app.fitness->F;
      exportDesignJson(p, d, app.workspace->surface());
    });
  ImGui::SameLine();
  if (ImGui::Button("Curves OBJ", ImVec2(w, 0)))
    attempt("the curves", base + "_curves.obj",
            [&](const std::string& p) { exportCurvesObj(p, app.design->design, app.workspace->surface()); });
  ImGui::SameLine();
  if (ImGui::Button("GLB", ImVec2(w, 0)))
    attempt("the GLB", base + ".glb", [&](const std::string& p) {
      GlbExportOptions options;
      if (app.fitness) options.fitness = app.fitness->F;
      for (int i = 0; i < std::max(1, app.design->panels.count()); ++i) {
        const glm::vec4 c = render::panelColor(i);
        options.panelColors.push_back({c.r, c.g, c.b, c.a});
      }
      exportDesignGlb(p, app.design->design, app.design->panels, app.workspace->surface(), options);
    });
  ImGui::EndDisabled();
  if (!have) ImGui::TextDisabled("Open a design (or click a thumbnail) to export it.");
  ImGui::PopID();
}

} // namespace stylevo::gui
