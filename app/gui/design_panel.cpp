#include "app/gui/design_panel.h"

#include <cstdint>

#include "app/gui/ui_widgets.h"
#include "core/design/exemplars.h"

#include <algorithm>
#include <cstdio>

namespace stylevo::gui {

DesignPanel::DesignPanel(const AppOptions& options) {
  for (size_t i = 0; i < exemplarCatalogue().size(); ++i)
    if (exemplarCatalogue()[i].name == options.exemplar) exemplarIndex = static_cast<int>(i);
  std::snprintf(path, sizeof(path), "%s", options.designPath.c_str());
}

void DesignPanel::drawOperators(AppState& app) {
  ImGui::Separator();
  ImGui::TextUnformatted("Evolution operators (paper Sec. 4)");
  ImGui::SetNextItemWidth(120);
  ImGui::InputInt("Seed", &seed);
  helpMarker("Seeds the operators' random choices: the same seed on the same design gives the same result.");
  const bool running = app.jobs().busy("operator");
  const bool haveField = app.field && app.field->workspace == app.workspace;
  const auto& catalogue = exemplarCatalogue();
  std::vector<const char*> names;
  for (const ExemplarInfo& e : catalogue) names.push_back(e.name.c_str());
  partnerIndex = std::clamp(partnerIndex, 0, std::max(0, static_cast<int>(names.size()) - 1));
  const std::uint64_t s = static_cast<std::uint64_t>(static_cast<std::uint32_t>(seed));
  ImGui::BeginDisabled(running || names.empty());
  if (ImGui::Button("Crossover with")) app.runOperator(OperatorKind::Crossover, s, catalogue[partnerIndex].name);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-30);
  ImGui::Combo("##partner", &partnerIndex, names.data(), static_cast<int>(names.size()));
  helpMarker("Sec. 4.1: random parts of the body's region hierarchy from this design (A) and the rest from the "
             "exemplar (B), blended by a bounded biharmonic confidence, then regularised.");
  ImGui::EndDisabled();
  const float w = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2.0f;
  ImGui::BeginDisabled(running || !haveField);
  if (ImGui::Button("Mutate", ImVec2(w, 0))) app.runOperator(OperatorKind::Mutation, s);
  ImGui::SameLine();
  if (ImGui::Button("Symmetrise", ImVec2(w, 0))) app.runOperator(OperatorKind::Symmetrisation, s);
  ImGui::EndDisabled();
  if (!haveField) ImGui::TextDisabled("Mutation and symmetrisation need the streamline field.");
  if (running) ImGui::TextColored(kBusyTextColor, "%s", app.jobs().label("operator").c_str());
  if (app.lastOperator) {
    const OperatorOutcome& o = *app.lastOperator;
    ImGui::TextWrapped("%s (%.2f s)", o.description.c_str(), o.seconds);
    char before[64] = "-", after[64] = "-";
    if (o.fBefore) std::snprintf(before, sizeof(before), "%.3f", *o.fBefore);
    if (o.fAfter) std::snprintf(after, sizeof(after), "%.3f", *o.fAfter);
    if (o.rejection.empty()) {
      ImGui::Text("F %s -> %s, panels %d -> %d", before, after, o.panelsBefore, o.panelsAfter);
      if (ImGui::Button("Back to the design before", ImVec2(-1, 0))) app.undoOperator();
    } else {
      ImGui::TextColored(kErrorTextColor, "No design: %s", o.rejection.c_str());
    }
  }
  ImGui::Separator();
}

void DesignPanel::drawPanels(const DesignView& view) {
  if (!ImGui::TreeNode("panels", "Panels (%d)", view.panels.count())) return;
  if (ImGui::BeginTable("panels", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchSame)) {
    ImGui::TableSetupColumn("#");
    ImGui::TableSetupColumn("area cm^2");
    ImGui::TableSetupColumn("seam cm");
    ImGui::TableSetupColumn("L^2/A");
    ImGui::TableHeadersRow();
    for (int i = 0; i < view.panels.count(); ++i) {
      const Panel& p = view.panels.panels[static_cast<size_t>(i)];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%d", i + 1);
      ImGui::TableNextColumn();
      ImGui::Text("%.0f", p.area);
      ImGui::TableNextColumn();
      ImGui::Text("%.0f", p.boundaryLength);
      ImGui::TableNextColumn();
      ImGui::Text("%.1f", p.compactness);
    }
    ImGui::EndTable();
  }
  helpMarker("Each panel's area, boundary length (seams and garment edge) and compactness C = L^2 / A (Sec. 4.2: a "
             "disc has 4 pi = 12.6; long thin panels score high).");
  ImGui::TreePop();
}

void DesignPanel::drawLineage(AppState& app, const Design& d) {
  if (d.lineage.generation == 0 && d.lineage.parents.empty()) return;
  ImGui::Text("Made in generation %d", d.lineage.generation);
  std::string ops;
  for (const std::string& o : d.lineage.operators) ops += (ops.empty() ? "" : ", ") + o;
  if (!ops.empty()) ImGui::TextWrapped("by %s", ops.c_str());
  if (d.lineage.parents.empty()) return;
  ImGui::TextUnformatted("Parents:");
  const Population* parents = app.lineage && app.lineage->title == d.name ? &*app.lineage : nullptr;
  for (size_t i = 0; i < d.lineage.parents.size(); ++i) {
    const std::string& parent = d.lineage.parents[i];
    ImGui::PushID(static_cast<int>(i));
    const int entry = parents ? parents->find(parent) : -1;
    const unsigned texture =
        entry >= 0 && parentThumbnails ? parentThumbnails->texture(parents->entries[entry].view.get()) : 0;
    if (i > 0) ImGui::SameLine();
    ImGui::BeginGroup();
    bool clicked = false;
    ImGui::BeginDisabled(!app.evolution.active());
    if (texture) {
      const float w = float(parentThumbnails->width()), h = float(parentThumbnails->height());
      // The offscreen texture is bottom-up: flip it.
      clicked = ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture)), ImVec2(w, h),
                                   ImVec2(0, 1), ImVec2(1, 0), 1);
    } else {
      clicked = ImGui::SmallButton(parent.c_str());
    }
    ImGui::EndDisabled();
    if (texture) {
      const auto& f = parents->entries[entry].fitness;
      ImGui::Text("%s", parent.c_str());
      if (f) ImGui::TextDisabled("F %.3f", f->F);
    }
    ImGui::EndGroup();
    if (clicked) app.goToDesign(parent);
    ImGui::PopID();
  }
  helpMarker("Click a parent to show its generation in the grid and open it.");
}

void DesignPanel::draw(AppState& app) {
  ImGui::PushID("design");
  ImGui::SetNextItemWidth(-70);
  ImGui::InputText("##designpath", path, sizeof(path));
  helpMarker("A stylevo design file (JSON) for this body's garment domain.");
  ImGui::SameLine();
  ImGui::BeginDisabled(!app.workspace || path[0] == 0);
  if (ImGui::Button("Open")) app.openDesign(path);
  ImGui::EndDisabled();
  {
    const auto& catalogue = exemplarCatalogue();
    std::vector<const char*> names;
    for (const ExemplarInfo& e : catalogue) names.push_back(e.name.c_str());
    exemplarIndex = std::clamp(exemplarIndex, 0, std::max(0, static_cast<int>(names.size()) - 1));
    ImGui::SetNextItemWidth(-70);
    ImGui::Combo("##exemplar", &exemplarIndex, names.data(), static_cast<int>(names.size()));
    helpMarker("The ten exemplar recipes (paper Sec. 5), built from this body's anatomy.");
    ImGui::SameLine();
    ImGui::BeginDisabled(!app.workspace || !app.workspace->domain() || names.empty());
    if (ImGui::Button("Show")) app.openExemplar(catalogue[exemplarIndex].name);
    ImGui::EndDisabled();
  }
  if (app.jobs().busy("design")) ImGui::TextColored(kBusyTextColor, "Preparing the design ...");
  if (app.design) {
    const DesignView& view = *app.design;
    const Design& d = view.design;
    ImGui::Text("%s", d.name.empty() ? view.path.c_str() : d.name.c_str());
    ImGui::Text("%d curves, %d junctions, %d panels", d.curves.numCurves(), d.curves.numJunctions(),
                view.panels.count());
    if (app.fitness) {
      const FitnessReport& fitness = *app.fitness;
      ImGui::Text("Fitness F = %.3f", fitness.F);
      helpMarker("Eq. (2) against the current streamline field; a perfect design scores about 5.32.");
      ImGui::SameLine();
      ImGui::TextDisabled("(L = %.0f cm)", fitness.totalLength);
      std::vector<float> h(fitness.histogram.begin(), fitness.histogram.end());
      char overlay[64];
      std::snprintf(overlay, sizeof(overlay), "E(l) in [0, pi/4], %zu bins", h.size());
      // Paper Fig. 4: share of the curve length per bin of the segment score E(l), from 0 (aligned with the field
      // modulo 90 degrees) to pi/4 (diagonal to it).
      const float width = ImGui::GetContentRegionAvail().x;
      const float top = h.empty() ? 1.0f : std::max(0.25f, *std::max_element(h.begin(), h.end()) * 1.1f);
      ImGui::PlotHistogram("##hist", h.data(), static_cast<int>(h.size()), 0, overlay, 0.0f, top, ImVec2(width, 110));
      ImGui::TextDisabled("E(l) = 0");
      ImGui::SameLine(width - ImGui::CalcTextSize("pi/4").x);
      ImGui::TextDisabled("pi/4");
      ImGui::TextDisabled("left F = %.3f, right F = %.3f", fitness.leftF, fitness.rightF);
    } else if (d.fitness) {
      ImGui::Text("Fitness (stored) F = %.3f", *d.fitness);
    } else {
      ImGui::TextDisabled("Fitness appears once the streamline field is solved.");
    }
    drawPanels(view);
    drawLineage(app, d);
    if (ImGui::Button("Pin for comparison")) {
      app.compared = std::make_shared<const DesignView>(view);
      app.compare = true;
      app.dirty.overlays = true;
    }
    helpMarker("Keeps this design beside the one you open next: the viewport splits in two with one camera.");
    if (app.compared) {
      ImGui::SameLine();
      if (ImGui::Checkbox("side by side", &app.compare)) app.dirty.overlays = true;
      ImGui::TextDisabled("pinned: %s", app.compared->design.name.empty() ? app.compared->path.c_str()
                                                                          : app.compared->design.name.c_str());
    }
    drawOperators(app);
    if (sizeRunOpen) {
      ImGui::Checkbox("Size run window", sizeRunOpen);
      helpMarker("The design on the body at other sizes (S, M, L, XL from an editable size chart), side by side, each "
                 "with its F re-scored on that body.");
    }
    if (ImGui::Button("Close design", ImVec2(-1, 0))) app.closeDesign();
  } else {
    ImGui::TextDisabled("No design open.");
  }
  ImGui::PopID();
}

} // namespace stylevo::gui
