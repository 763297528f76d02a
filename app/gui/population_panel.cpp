#include "app/gui/population_panel.h"

#include "app/gui/ui_widgets.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace stylevo::gui {

void PopulationPanel::draw(AppState& app, const ThumbnailCache& thumbnails, float left, float top, float width,
                           float height) {
  cells.clear();
  cellEntries.clear();
  starButtons.clear();
  ImGui::SetNextWindowPos(ImVec2(left, top));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin("Population", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  EvolutionRun& run = app.evolution;
  if (run.active()) {
    // The generation browser.
    const int newest = run.newest();
    int g = run.shownGeneration();
    ImGui::BeginDisabled(g <= 0);
    if (ImGui::ArrowButton("##older", ImGuiDir_Left)) app.showGeneration(g - 1);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 150);
    if (ImGui::SliderInt("##generation", &g, 0, std::max(1, newest), g == 0 ? "S^0" : "generation %d"))
      app.showGeneration(std::min(g, newest));
    ImGui::SameLine();
    ImGui::BeginDisabled(g >= newest);
    if (ImGui::ArrowButton("##newer", ImGuiDir_Right)) app.showGeneration(g + 1);
    ImGui::EndDisabled();
    ImGui::SameLine();
    bool follow = run.shown < 0;
    if (ImGui::Checkbox("newest", &follow)) app.showGeneration(follow ? -1 : g);
    helpMarker("Browse the generations of the session. With 'newest' ticked the grid moves on to each new "
               "generation as it lands.");
  }
  if (!app.population) {
    if (app.jobs().busy("population"))
      ImGui::TextColored(kBusyTextColor, "Preparing the designs ...");
    else
      ImGui::TextDisabled("No population.");
    ImGui::End();
    return;
  }
  const Population& pop = *app.population;
  if (run.active() && pop.source && pop.source->index != run.shownGeneration())
    ImGui::TextColored(kBusyTextColor, "Preparing generation %d ...", run.shownGeneration());
  if (run.active() && run.progress.fieldPending) {
    // The engine applies new streamlines between generations (the one in flight finishes with the old field).
    if (run.progress.state == RunState::Running)
      ImGui::TextColored(kBusyTextColor, "New streamlines: applied when generation %d is done",
                         run.progress.generation);
    else
      ImGui::TextColored(kBusyTextColor, "Re-scoring generation %d against the new streamlines ...",
                         run.progress.published);
  }
  if (run.active()) {
    ImGui::Checkbox("design space", &designSpace);
    helpMarker("Every design of the session: F (Eq. 2) against the total seam length, coloured by generation (blue "
               "early, orange late). Hover for the design, click to open it.");
    if (designSpace) {
      drawDesignSpace(app, thumbnails);
      ImGui::End();
      return;
    }
  }
  ImGui::Text("%s: %zu designs", pop.title.c_str(), pop.entries.size());
  if (pop.source && pop.source->index > 0)
    ImGui::TextDisabled("best %.3f, mean %.3f, worst %.3f, diversity %.1f cm", pop.source->stats.bestF,
                        pop.source->stats.meanF, pop.source->stats.worstF, pop.source->stats.diversity);
  const char* sorts[] = {"as made", "by F", "by panel count", "by seam length"};
  int sortIndex = static_cast<int>(sort);
  ImGui::SetNextItemWidth(150);
  if (ImGui::Combo("Sort", &sortIndex, sorts, 4)) sort = static_cast<Sort>(sortIndex);
  helpMarker("Order of the grid: as the designs were made, by fitness F (best first), by panel count, or by total "
             "seam length (shortest first: the cheapest to sew, Sec. 5.5).");

  std::vector<int> order(pop.entries.size());
  std::iota(order.begin(), order.end(), 0);
  auto fitnessOf = [&](int i) { return pop.entries[i].fitness ? pop.entries[i].fitness->F : -1e9; };
  if (sort == Sort::Fitness)
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return fitnessOf(a) > fitnessOf(b); });
  else if (sort == Sort::Panels)
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return pop.entries[a].view->panels.count() < pop.entries[b].view->panels.count();
    });
  else if (sort == Sort::SeamLength)
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      auto length = [&](int i) { return pop.entries[i].fitness ? pop.entries[i].fitness->totalLength : 1e30; };
      return length(a) < length(b);
    });

  const float cellW = float(thumbnails.width()), cellH = float(thumbnails.height());
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const int columns = std::max(1, int((ImGui::GetContentRegionAvail().x + spacing) / (cellW + spacing)));
  ImGui::BeginChild("grid", ImVec2(0, 0), false);
  const DesignView* shown = app.design ? app.selectedEntry.get() : nullptr;
  for (size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    const PopulationEntry& e = pop.entries[static_cast<size_t>(i)];
    ImGui::PushID(i);
    if (k % static_cast<size_t>(columns) != 0) ImGui::SameLine();
    ImGui::BeginGroup();
    const unsigned tex = thumbnails.texture(e.view.get());
    const bool selected = shown == e.view.get();
    if (selected) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(1.0f, 0.58f, 0.15f, 1.0f));
    bool clicked = false;
    if (tex) {
      ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(2, 2));
      // GL textures run bottom to top: flip v.
      clicked = ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(tex)),
                                   ImVec2(cellW - 4, cellH - 4), ImVec2(0, 1), ImVec2(1, 0));
      ImGui::PopStyleVar();
    } else {
      clicked = ImGui::Button("rendering ...", ImVec2(cellW, cellH));
    }
    if (selected) ImGui::PopStyleColor();
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    cells.push_back(ImVec4(lo.x, lo.y, hi.x, hi.y));
    cellEntries.push_back(i);
    if (clicked) app.showPopulationDesign(static_cast<size_t>(i));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: click to open it in the viewport", e.label.c_str());
    if (e.fitness)
      ImGui::Text("F %.3f  %d panels", e.fitness->F, e.view->panels.count());
    else
      ImGui::TextDisabled("F -  %d panels", e.view->panels.count());
    if (run.active() && pop.source) {
      const bool starred = run.steering.isFavourite(e.label), banned = run.steering.isBanned(e.label);
      if (starred) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.85f, 0.65f, 0.1f, 1.0f));
      if (ImGui::SmallButton(starred ? "starred" : "star")) app.toggleFavourite(e.label);
      if (starred) ImGui::PopStyleColor();
      const ImVec2 slo = ImGui::GetItemRectMin(), shi = ImGui::GetItemRectMax();
      starButtons.push_back(ImVec4(slo.x, slo.y, shi.x, shi.y));
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("A favourite survives into every next generation and is drawn as a parent more often.");
      ImGui::SameLine();
      if (banned) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.75f, 0.2f, 0.2f, 1.0f));
      if (ImGui::SmallButton(banned ? "banned" : "ban")) app.toggleBan(e.label);
      if (banned) ImGui::PopStyleColor();
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("A banned design is never a parent again.");
      ImGui::SameLine();
      ImGui::TextDisabled("%s", e.origin == Origin::Favourite ? "kept" : e.label.c_str());
    }
    ImGui::EndGroup();
    ImGui::PopID();
  }
  ImGui::EndChild();
  ImGui::End();
}

void PopulationPanel::drawDesignSpace(AppState& app, const ThumbnailCache& thumbnails) {
  const EvolutionRun& run = app.evolution;
  const auto& pts = run.space;
  const ImVec2 size(ImGui::GetContentRegionAvail().x, std::min(ImGui::GetContentRegionAvail().y - 30.0f, 420.0f));
  const ImVec2 lo = ImGui::GetCursorScreenPos(), hi(lo.x + size.x, lo.y + size.y);
  ImGui::InvisibleButton("space", size);
  const bool hovered = ImGui::IsItemHovered(), clicked = ImGui::IsItemClicked();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(lo, hi, IM_COL32(30, 32, 38, 255));
  dl->AddRect(lo, hi, IM_COL32(90, 94, 105, 255));
  if (pts.empty()) return;
  double fMin = 1e30, fMax = -1e30, lMin = 1e30, lMax = -1e30;
  for (const auto& p : pts) {
    fMin = std::min(fMin, p.F);
    fMax = std::max(fMax, p.F);
    lMin = std::min(lMin, p.length);
    lMax = std::max(lMax, p.length);
  }
  const double fSpan = std::max(0.1, fMax - fMin), lSpan = std::max(1.0, lMax - lMin);
  const float pad = 12.0f;
  auto px = [&](double l) { return lo.x + pad + (size.x - 2 * pad) * float((l - lMin) / lSpan); };
  auto py = [&](double f) { return hi.y - pad - (size.y - 2 * pad) * float((f - fMin) / fSpan); };
  const int last = std::max(1, run.newest());
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  int nearest = -1;
  float nearestD2 = 64.0f; // within 8 px
  for (size_t i = 0; i < pts.size(); ++i) {
    const float t = float(pts[i].generation) / float(last);
    const ImU32 c = IM_COL32(int(70 + 185 * t), int(140 + 20 * t), int(240 - 200 * t), 230);
    const ImVec2 q(px(pts[i].length), py(pts[i].F));
    dl->AddCircleFilled(q, 3.5f, c);
    const float d2 = (q.x - mouse.x) * (q.x - mouse.x) + (q.y - mouse.y) * (q.y - mouse.y);
    if (hovered && d2 < nearestD2) {
      nearestD2 = d2;
      nearest = static_cast<int>(i);
    }
  }
  char label[64];
  std::snprintf(label, sizeof label, "F %.2f", fMax);
  dl->AddText(ImVec2(lo.x + 4, lo.y + 2), IM_COL32(160, 165, 175, 255), label);
  std::snprintf(label, sizeof label, "F %.2f", fMin);
  dl->AddText(ImVec2(lo.x + 4, hi.y - 34), IM_COL32(160, 165, 175, 255), label);
  std::snprintf(label, sizeof label, "seams %.0f - %.0f cm", lMin, lMax);
  dl->AddText(ImVec2(hi.x - ImGui::CalcTextSize(label).x - 4, hi.y - 18), IM_COL32(160, 165, 175, 255), label);
  ImGui::TextDisabled("%zu designs over %d generations", pts.size(), run.newest() + 1);
  if (nearest < 0) return;
  const auto& p = pts[static_cast<size_t>(nearest)];
  dl->AddCircle(ImVec2(px(p.length), py(p.F)), 6.0f, IM_COL32(255, 255, 255, 255), 0, 2.0f);
  ImGui::BeginTooltip();
  ImGui::Text("%s (generation %d)\nF %.3f, seams %.0f cm", p.id.c_str(), p.generation, p.F, p.length);
  // Its thumbnail when its generation is the one prepared for the grid.
  if (app.population) {
    const int entry = app.population->find(p.id);
    if (entry >= 0) {
      const unsigned tex = thumbnails.texture(app.population->entries[static_cast<size_t>(entry)].view.get());
      if (tex)
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(tex)),
                     ImVec2(float(thumbnails.width()), float(thumbnails.height())), ImVec2(0, 1), ImVec2(1, 0));
    }
  }
  ImGui::TextDisabled("click to open it");
  ImGui::EndTooltip();
  if (clicked) app.goToDesign(p.id);
}

} // namespace stylevo::gui
