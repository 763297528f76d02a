#include "app/gui/export_panel.h"

#include "app/gui/design_export.h"
#include "app/gui/ui_widgets.h"
#include "core/pattern/pattern_export.h"
#include "core/util/error.h"
#include "render/body_geometry.h"

#include <cstdio>
#include <filesystem>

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
  // Pattern pieces: flattening takes seconds, so it runs as a job ("pattern" lane) on the design as it is now.
  const bool haveDomain = have && app.workspace->domain();
  ImGui::BeginDisabled(!haveDomain || app.jobs().busy("pattern"));
  if (ImGui::Button("Pattern (SVG / DXF / PDF)", ImVec2(-1, 0))) {
    auto ws = app.design->workspace;
    auto design = std::make_shared<const Design>(app.design->design);
    auto field = std::make_shared<const DesignField>(app.design->field);
    const std::string dir = base + "_pattern";
    app.jobs().submit("pattern", "pattern -> " + dir, [&app, ws, design, field, dir]() -> JobScheduler::Work {
      return [&app, ws, design, field, dir](const CancelToken&) -> JobScheduler::Apply {
        const GarmentDomain* domain = ws->domain();
        if (!domain) throw Error("pattern: the body has no garment domain");
        Design named = *design;
        if (named.name.empty()) named.name = dir;
        const BodyMeasurements size = ws->measured() ? *ws->measured() : presetMeasurements(BodyPreset::Male);
        const Pattern pattern = makePattern({domain, &named, field.get(), measurementsLabel(size)});
        exportPattern(pattern, dir);
        int flagged = 0;
        for (const PatternPiece& p : pattern.pieces) flagged += p.distortion.flagged;
        char text[300];
        std::snprintf(text, sizeof text,
                      "exported the pattern to %s/ (%zu pieces, %d flagged, marker %.0f cm, %.0f %%)", dir.c_str(),
                      pattern.pieces.size(), flagged, pattern.layout.length, 100.0 * pattern.layout.utilisation);
        return [&app, message = std::string(text)] { app.message(message, false); };
      };
    });
  }
  ImGui::EndDisabled();
  helpMarker("<stem>_pattern/: pieces.svg, pieces.dxf (DXF-AAMA), pieces.pdf, pieces-tiled-a4.pdf, "
             "pieces-tiled-letter.pdf, sewing.json (the design's panels flattened, 1 cm allowance, notches every "
             "10 cm, packed on a 150 cm sheet; as stylevo-cli pattern).");
  ImGui::EndDisabled();
  if (!have) ImGui::TextDisabled("Open a design (or click a thumbnail) to export it.");
  if (app.evolution.active()) drawRun(app);
  ImGui::PopID();
}

void ExportPanel::drawRun(AppState& app) {
  ImGui::Separator();
  const EvolutionRun& run = app.evolution;
  ImGui::SetNextItemWidth(-150);
  ImGui::InputText("##starred", starredDir, sizeof starredDir);
  ImGui::SameLine();
  ImGui::BeginDisabled(run.steering.favourites.empty() || starredDir[0] == 0);
  if (ImGui::Button("Starred designs", ImVec2(-1, 0))) {
    try {
      std::filesystem::create_directories(starredDir);
      int written = 0;
      for (const std::string& id : run.steering.favourites)
        for (const auto& gen : run.generations) {
          const int i = gen->find(id);
          if (i < 0) continue;
          exportDesignJson((std::filesystem::path(starredDir) / (id + ".json")).string(),
                           gen->designs[static_cast<size_t>(i)], run.workspace->surface());
          ++written;
          break;
        }
      app.message("exported " + std::to_string(written) + " starred designs to " + starredDir, false);
    } catch (const std::exception& e) {
      app.message(e.what(), true);
    }
  }
  ImGui::EndDisabled();
  helpMarker("Every starred design of the session as a design file <folder>/<id>.json (F and lineage inside).");
  ImGui::SetNextItemWidth(-150);
  ImGui::InputText("##sheet", sheetPath, sizeof sheetPath);
  ImGui::SameLine();
  ImGui::BeginDisabled(!app.population || sheetPath[0] == 0);
  if (ImGui::Button("Contact sheet", ImVec2(-1, 0))) contactSheetWanted = sheetPath;
  ImGui::EndDisabled();
  helpMarker("The shown generation's thumbnails in the grid's order on one PNG, each with its id, F and panels.");
}

} // namespace stylevo::gui
