#include "app/gui/evolution_panel.h"

#include "app/gui/ui_widgets.h"
#include "core/design/exemplars.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stylevo::gui {

namespace {

const ImU32 kBestColor = IM_COL32(120, 220, 120, 255);
const ImU32 kMeanColor = IM_COL32(240, 200, 90, 255);
const ImU32 kWorstColor = IM_COL32(230, 110, 100, 255);

bool inputDouble(const char* label, double* v, double step, const char* format = "%.2f") {
  ImGui::SetNextItemWidth(110);
  return ImGui::InputDouble(label, v, step, step * 10, format);
}

} // namespace

void EvolutionPanel::draw(AppState& app) {
  plotPoints = 0;
  if (app.jobs().busy("evolution")) ImGui::TextColored(kBusyTextColor, "%s", app.jobs().label("evolution").c_str());
  if (app.evolution.active())
    drawRun(app);
  else
    drawSettings(app);
}

void EvolutionPanel::drawSettings(AppState& app) {
  EvolutionSettings& s = app.evolutionSettings;
  EvolutionOptions& o = s.options;
  ImGui::TextUnformatted("Exemplars (S^0)");
  helpMarker("The designs the evolution starts from (paper Sec. 3.1). Tick any of the ten recipes, made on this "
             "body, and add your own design files.");
  const auto& catalogue = exemplarCatalogue();
  for (size_t i = 0; i < catalogue.size(); ++i) {
    bool on = s.ticked(catalogue[i].name);
    if (i % 2) ImGui::SameLine(200.0f);
    if (ImGui::Checkbox(catalogue[i].name.c_str(), &on)) s.tick(catalogue[i].name, on);
  }
  for (size_t i = 0; i < s.exemplarFiles.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::SmallButton("x")) {
      s.exemplarFiles.erase(s.exemplarFiles.begin() + static_cast<long>(i));
      ImGui::PopID();
      break;
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(s.exemplarFiles[i].c_str());
    ImGui::PopID();
  }
  ImGui::SetNextItemWidth(-60);
  ImGui::InputTextWithHint("##exfile", "design file or folder", exemplarFile, sizeof exemplarFile);
  ImGui::SameLine();
  if (ImGui::Button("Add") && exemplarFile[0]) {
    s.exemplarFiles.emplace_back(exemplarFile);
    exemplarFile[0] = 0;
  }

  ImGui::Separator();
  int scheme = o.scheme == SelectionScheme::Optimal ? 0 : 1;
  const char* schemes[] = {"optimal inspiration", "general inspiration"};
  ImGui::SetNextItemWidth(180);
  if (ImGui::Combo("Scheme", &scheme, schemes, 2))
    o.scheme = scheme == 0 ? SelectionScheme::Optimal : SelectionScheme::General;
  helpMarker("Sec. 3.1 step 4. Optimal: 80 % of the survivors are the best by F, the rest drawn from the others. "
             "General: the 5n offspring in equal bins of F, one from each, plus exemplars kept from S^0.");
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("Population n", &o.population);
  o.population = std::clamp(o.population, 2, 1000);
  float pm = static_cast<float>(o.mutationRate), ps = static_cast<float>(o.symmetrizeRate);
  ImGui::SetNextItemWidth(180);
  if (ImGui::SliderFloat("P_m mutation", &pm, 0.0f, 1.0f, "%.2f")) o.mutationRate = pm;
  ImGui::SetNextItemWidth(180);
  if (ImGui::SliderFloat("P_s symmetrisation", &ps, 0.0f, 1.0f, "%.2f")) o.symmetrizeRate = ps;
  if (o.scheme == SelectionScheme::Optimal) {
    float bf = static_cast<float>(o.bestFraction);
    ImGui::SetNextItemWidth(180);
    if (ImGui::SliderFloat("Best fraction", &bf, 0.0f, 1.0f, "%.2f")) o.bestFraction = bf;
  } else {
    ImGui::SetNextItemWidth(110);
    ImGui::InputInt("Exemplars kept", &o.exemplarsKept);
    o.exemplarsKept = std::clamp(o.exemplarsKept, 0, std::max(0, o.population - 1));
  }
  if (ImGui::TreeNode("Operators (Table 1)")) {
    inputDouble("Buffer min (cm)", &o.crossover.bufferMin, 0.5, "%.1f");
    inputDouble("Buffer max (cm)", &o.crossover.bufferMax, 0.5, "%.1f");
    ImGui::SetNextItemWidth(110);
    ImGui::InputInt("Max panels", &o.crossover.maxPanels);
    inputDouble("Alpha min", &o.mutation.alphaMin, 0.05);
    inputDouble("Alpha max", &o.mutation.alphaMax, 0.05);
    inputDouble("Compactness ratio", &o.mutation.compactnessRatio, 0.1);
    inputDouble("Removal fraction", &o.mutation.removalFraction, 0.01);
    ImGui::TreePop();
  }
  if (ImGui::Button("Reset to the paper's defaults")) {
    const int threads = o.threads;
    o = EvolutionOptions{};
    o.threads = threads;
  }
  ImGui::Separator();
  int seed = static_cast<int>(s.seed);
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputInt("Run seed", &seed)) s.seed = static_cast<std::uint64_t>(std::max(0, seed));
  helpMarker("Every random choice of the run comes from this seed: the same seed, exemplars and streamlines make "
             "the same generations on any number of threads.");
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("Generations", &s.generations);
  s.generations = std::max(0, s.generations);
  helpMarker("The run pauses after this generation (0: no limit); Continue goes on.");
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("Worker threads", &o.threads);
  o.threads = std::clamp(o.threads, 0, 256);
  helpMarker("0: every hardware thread. The default leaves one core to the interface.");
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##session", "session folder (default: stylevo-sessions/session-<time>)", sessionDir,
                           sizeof sessionDir);
  s.sessionDir = sessionDir;
  const bool ready = app.workspace && app.workspace->domain() && app.field && app.field->workspace == app.workspace &&
                     app.strokes.count() > 0;
  ImGui::BeginDisabled(!ready || app.jobs().busy("evolution"));
  if (ImGui::Button("Start", ImVec2(-1, 0))) app.startEvolution();
  ImGui::EndDisabled();
  if (!ready) disabledWrapped("Start needs a body with a garment domain and its streamline field.");
  ImGui::SetNextItemWidth(-60);
  ImGui::InputTextWithHint("##open", "session folder to open", openDir, sizeof openDir);
  ImGui::SameLine();
  if (ImGui::Button("Open") && openDir[0]) app.openSession(openDir);
}

void EvolutionPanel::drawRun(AppState& app) {
  const EvolutionRun& run = app.evolution;
  const EngineProgress& p = run.progress;
  ImGui::TextWrapped("Session %s", run.dir.c_str());
  ImGui::Text("%s, generation %d of %s", runStateName(p.state).c_str(), run.newest(),
              app.evolutionSettings.generations > 0 ? std::to_string(app.evolutionSettings.generations).c_str()
                                                    : "no limit");
  if (p.state == RunState::Failed) ImGui::TextColored(kErrorTextColor, "%s", p.error.c_str());
  if (p.state == RunState::Running && p.total > 0) {
    char overlay[128];
    std::snprintf(overlay, sizeof overlay, "gen %d: %d / %d offspring, %s, %.1f s", p.generation, p.done, p.total,
                  stageName(p.stage).c_str(), p.elapsed);
    ImGui::ProgressBar(float(p.done) / float(p.total), ImVec2(-1, 0), overlay);
  } else {
    ImGui::ProgressBar(0.0f, ImVec2(-1, 0), runStateName(p.state).c_str());
  }
  if (!run.generations.empty() && run.generations.back()->timing.wall > 0.0) {
    const GenerationTiming& t = run.generations.back()->timing;
    ImGui::TextDisabled("last generation %.1f s on %d threads", t.wall, t.threads);
  }
  const float w = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  if (p.state == RunState::Running) {
    if (ImGui::Button("Pause", ImVec2(w, 0))) app.pauseEvolution();
  } else {
    if (ImGui::Button(run.newest() == 0 ? "Start" : "Continue", ImVec2(w, 0))) app.continueEvolution();
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(p.state == RunState::Running);
  if (ImGui::Button("Step", ImVec2(w, 0))) app.stepEvolution();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Stop", ImVec2(w, 0))) {
    app.stopEvolution();
    return;
  }
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("Run until", &app.evolutionSettings.generations);
  app.evolutionSettings.generations = std::max(0, app.evolutionSettings.generations);
  if (!run.generations.empty()) {
    const GenerationStats& st = run.generations.back()->stats;
    ImGui::TextColored(ImVec4(0.47f, 0.86f, 0.47f, 1), "best %.3f", st.bestF);
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.94f, 0.78f, 0.35f, 1), "mean %.3f", st.meanF);
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.9f, 0.43f, 0.39f, 1), "worst %.3f", st.worstF);
    ImGui::SameLine();
    ImGui::TextDisabled("diversity %.1f cm", st.diversity);
  }
  if (run.streamlines > 0)
    ImGui::TextDisabled("streamlines changed %d time%s (blue lines)", run.streamlines, run.streamlines == 1 ? "" : "s");
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const ImVec2 size(ImGui::GetContentRegionAvail().x, 140);
  const int clicked = drawFitnessPlot(run, size);
  plotRect = ImVec4(at.x, at.y, at.x + size.x, at.y + size.y);
  plotPoints = static_cast<int>(run.generations.size());
  if (clicked >= 0) app.showGeneration(clicked);
}

int drawFitnessPlot(const EvolutionRun& run, ImVec2 size) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  const ImVec2 hi(lo.x + size.x, lo.y + size.y);
  ImGui::InvisibleButton("fitness plot", size);
  const bool hovered = ImGui::IsItemHovered();
  const bool clicked = ImGui::IsItemClicked();
  dl->AddRectFilled(lo, hi, IM_COL32(30, 32, 38, 255));
  dl->AddRect(lo, hi, IM_COL32(90, 94, 105, 255));
  const auto& gens = run.generations;
  if (gens.empty()) return -1;
  double fMin = 1e30, fMax = -1e30;
  for (const auto& g : gens) {
    fMin = std::min(fMin, g->stats.worstF);
    fMax = std::max(fMax, g->stats.bestF);
  }
  if (fMax - fMin < 0.5) {
    const double mid = 0.5 * (fMax + fMin);
    fMin = mid - 0.25;
    fMax = mid + 0.25;
  }
  const float pad = 8.0f, left = lo.x + 34.0f;
  const int last = std::max(1, gens.back()->index);
  auto px = [&](int g) { return left + (hi.x - pad - left) * float(g) / float(last); };
  auto py = [&](double f) { return hi.y - pad - (hi.y - lo.y - 2 * pad) * float((f - fMin) / (fMax - fMin)); };
  char label[32];
  std::snprintf(label, sizeof label, "%.2f", fMax);
  dl->AddText(ImVec2(lo.x + 3, lo.y + 2), IM_COL32(160, 165, 175, 255), label);
  std::snprintf(label, sizeof label, "%.2f", fMin);
  dl->AddText(ImVec2(lo.x + 3, hi.y - 16), IM_COL32(160, 165, 175, 255), label);
  const int shown = run.shownGeneration();
  dl->AddLine(ImVec2(px(shown), lo.y + 2), ImVec2(px(shown), hi.y - 2), IM_COL32(255, 150, 40, 160), 2.0f);
  // Where the designer changed the streamlines: the generations on either side are scored against different ones.
  for (size_t i = 1; i < gens.size(); ++i)
    if (gens[i]->streamlines != gens[i - 1]->streamlines) {
      const float x = 0.5f * (px(gens[i - 1]->index) + px(gens[i]->index));
      for (float y = lo.y + 2; y < hi.y - 2; y += 8.0f)
        dl->AddLine(ImVec2(x, y), ImVec2(x, std::min(y + 4.0f, hi.y - 2)), IM_COL32(110, 170, 255, 220), 1.5f);
    }
  const double GenerationStats::*series[] = {&GenerationStats::worstF, &GenerationStats::meanF,
                                             &GenerationStats::bestF};
  const ImU32 colors[] = {kWorstColor, kMeanColor, kBestColor};
  for (int s = 0; s < 3; ++s) {
    for (size_t i = 0; i < gens.size(); ++i) {
      const ImVec2 q(px(gens[i]->index), py(gens[i]->stats.*series[s]));
      if (i > 0) {
        const ImVec2 prev(px(gens[i - 1]->index), py(gens[i - 1]->stats.*series[s]));
        dl->AddLine(prev, q, colors[s], 2.0f);
      }
      dl->AddCircleFilled(q, 3.0f, colors[s]);
    }
  }
  if (!hovered) return -1;
  const float mx = ImGui::GetIO().MousePos.x;
  const int g = std::clamp(int(std::lround((mx - left) / (hi.x - pad - left) * float(last))), 0, last);
  if (auto gen = run.generation(g))
    ImGui::SetTooltip("generation %d: best %.3f, mean %.3f, worst %.3f (streamlines %d)\nclick to show it in the grid",
                      g, gen->stats.bestF, gen->stats.meanF, gen->stats.worstF, gen->streamlines);
  return clicked ? g : -1;
}

} // namespace stylevo::gui
