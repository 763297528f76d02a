#include "app/gui/anatomy_panel.h"

#include "app/gui/ui_widgets.h"
#include "core/util/error.h"

#include <cstdio>

namespace stylevo::gui {

namespace {

bool fileBody(const AppState& app) {
  return app.workspace && app.workspace->source().kind == BodySource::Kind::File &&
         app.workspace->work().landmarkSearch().has_value();
}

// Every landmark usable with the placed ones: the search's usable set plus what was placed since.
bool allUsable(const AppState& app) {
  for (const LandmarkView& v : landmarkViews(app))
    if (!v.placed && v.source != LandmarkSource::Detected && v.source != LandmarkSource::Given) return false;
  return true;
}

// Rebuilds the body with the placed landmarks (the rest detected); the defaults follow once it has a domain.
void rebuild(AppState& app) {
  BodySource src = app.workspace->source();
  src.placedLandmarks = app.bodySource.placedLandmarks;
  app.defaultsOnDomain = !app.workspace->domain();
  app.startWorkspace(src);
}

ImVec4 sourceColor(const LandmarkView& v) {
  if (v.placed) return ImVec4(0.45f, 0.75f, 1.0f, 1.0f);
  switch (v.source) {
  case LandmarkSource::Given:
  case LandmarkSource::Detected:
    return kOkTextColor;
  case LandmarkSource::Missing:
    return kBusyTextColor;
  case LandmarkSource::Implausible:
    return kErrorTextColor;
  }
  return kErrorTextColor;
}

std::string sourceLabel(const LandmarkView& v) {
  if (v.pending) return "placed (not yet used)";
  if (v.placed) return "placed by hand";
  if (v.source == LandmarkSource::Given) return "from the file";
  return landmarkSourceName(v.source);
}

} // namespace

std::vector<LandmarkView> landmarkViews(const AppState& app) {
  std::vector<LandmarkView> out;
  if (!fileBody(app)) return out;
  const LandmarkSearch& search = *app.workspace->work().landmarkSearch();
  const auto& placed = app.bodySource.placedLandmarks;
  const auto& built = app.workspace->source().placedLandmarks;
  for (const LandmarkStatus& st : search.status) {
    LandmarkView v;
    v.name = st.name;
    v.source = st.source;
    v.fault = st.fault;
    v.confidence = st.confidence;
    if (st.landmark) v.position = st.landmark->position;
    const auto p = placed.find(st.name);
    if (p != placed.end()) {
      v.placed = true;
      const auto b = built.find(st.name);
      v.pending = b == built.end() || b->second != p->second;
      if (v.pending) v.position = p->second, v.fault.clear(), v.confidence = 0.0;
    }
    out.push_back(std::move(v));
  }
  return out;
}

void placeLandmark(AppState& app, const std::string& name, const Eigen::Vector3d& position) {
  if (!fileBody(app)) return;
  landmarkIndex(name); // throws for an unknown name
  app.bodySource.placedLandmarks[name] = position;
  app.dirty.overlays = true;
  char text[160];
  std::snprintf(text, sizeof text, "%s placed at (%.1f, %.1f, %.1f) cm", name.c_str(), position.x(), position.y(),
                position.z());
  if (allUsable(app)) {
    app.message(std::string(text) + "; every landmark is there: rebuilding the body's anatomy", false);
    rebuild(app);
  } else {
    app.message(text, false);
  }
}

void detectLandmarksAgain(AppState& app) {
  if (!fileBody(app)) return;
  app.message("detecting the landmarks not placed by hand ...", false);
  rebuild(app);
}

bool loadLandmarks(AppState& app, const std::string& path) {
  if (!fileBody(app)) return false;
  try {
    const std::map<std::string, Eigen::Vector3d> points = readLandmarkPositions(path);
    if (points.empty()) throw InputError(path, "no landmarks in the file");
    for (const auto& [name, p] : points) app.bodySource.placedLandmarks[name] = p;
    app.dirty.overlays = true;
    app.message("landmarks: " + std::to_string(points.size()) + " read from " + path, false);
    rebuild(app); // projected onto the body and checked there
    return true;
  } catch (const std::exception& e) {
    app.message(std::string("landmarks: ") + e.what(), true);
    return false;
  }
}

bool saveLandmarks(AppState& app, const std::string& path) {
  if (!fileBody(app)) return false;
  PartialLandmarks out;
  for (const LandmarkView& v : landmarkViews(app))
    if (v.position && (v.placed || v.source == LandmarkSource::Detected || v.source == LandmarkSource::Given)) {
      Landmark l;
      l.position = *v.position;
      out[v.name] = l;
    }
  try {
    writeLandmarksJson(path, out);
    app.message("landmarks: " + std::to_string(out.count()) + " written to " + path, false);
    return true;
  } catch (const std::exception& e) {
    app.message(std::string("landmarks: ") + e.what(), true);
    return false;
  }
}

std::vector<render::Polyline> landmarkMarkers(const AppState& app, double size) {
  std::vector<render::Polyline> out;
  if (!fileBody(app) || (app.workspace->domain() && app.bodySource.placedLandmarks.empty())) return out;
  for (const LandmarkView& v : landmarkViews(app)) {
    if (!v.position) continue;
    const ImVec4 c = sourceColor(v);
    const glm::vec4 color(c.x, c.y, c.z, 1.0f);
    const Eigen::Vector3d& p = *v.position;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[k] = 0.5 * size;
      const Eigen::Vector3d a = p - d, b = p + d;
      out.push_back(
          {{glm::vec3(float(a.x()), float(a.y()), float(a.z())), glm::vec3(float(b.x()), float(b.y()), float(b.z()))},
           color,
           5.0f});
    }
  }
  return out;
}

AnatomyPanel::AnatomyPanel(const AppOptions& options) {
  if (!options.landmarksPath.empty()) std::snprintf(path, sizeof(path), "%s", options.landmarksPath.c_str());
}

void AnatomyPanel::drawSection(AppState& app) {
  placeButtons.clear();
  detectAgainButton = ImVec4(0, 0, 0, 0);
  if (!fileBody(app)) {
    placing = -1;
    return;
  }
  if (!app.workspace->domain() && !opened) {
    ImGui::SetNextItemOpen(true);
    opened = true;
  }
  if (ImGui::CollapsingHeader("Anatomy")) draw(app);
}

void AnatomyPanel::draw(AppState& app) {
  ImGui::PushID("anatomy");
  const std::vector<LandmarkView> views = landmarkViews(app);
  const LandmarkSearch& search = *app.workspace->work().landmarkSearch();
  const bool building = app.jobs().busy("body");
  if (app.workspace->domain())
    ImGui::TextColored(kOkTextColor, "Anatomy complete: D_s %.1f cm", app.workspace->work().shoulderWidth());
  else
    ImGui::TextColored(kErrorTextColor, "No anatomy yet: place the missing landmarks on the body");
  if (!search.error.empty()) disabledWrapped(search.error.c_str());
  placeButtons.assign(views.size(), ImVec4(0, 0, 0, 0));
  if (ImGui::BeginTable("landmarks", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("Landmark", ImGuiTableColumnFlags_WidthStretch, 1.2f);
    ImGui::TableSetupColumn("Status", ImGuiTableColumnFlags_WidthStretch, 1.3f);
    ImGui::TableSetupColumn("Conf.", ImGuiTableColumnFlags_WidthStretch, 0.45f);
    ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthStretch, 0.6f);
    ImGui::TableHeadersRow();
    for (size_t i = 0; i < views.size(); ++i) {
      const LandmarkView& v = views[i];
      ImGui::PushID(static_cast<int>(i));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(v.name.c_str());
      ImGui::TableNextColumn();
      ImGui::TextColored(sourceColor(v), "%s", sourceLabel(v).c_str());
      if (!v.fault.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", v.fault.c_str());
      ImGui::TableNextColumn();
      if (v.position && !v.pending)
        ImGui::Text("%.2f", v.confidence);
      else
        ImGui::TextDisabled("-");
      ImGui::TableNextColumn();
      const bool chosen = placing == static_cast<int>(i);
      if (chosen) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.85f, 0.55f, 0.1f, 1.0f));
      ImGui::BeginDisabled(building);
      if (ImGui::SmallButton(chosen ? "click body" : "Place")) placing = chosen ? -1 : static_cast<int>(i);
      ImGui::EndDisabled();
      if (reveal == static_cast<int>(i)) {
        ImGui::SetScrollHereY(0.5f);
        reveal = -1;
      }
      const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
      placeButtons[i] = ImVec4(a.x, a.y, b.x, b.y);
      if (chosen) ImGui::PopStyleColor();
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  // the reasons of the unusable ones, in full
  for (const LandmarkView& v : views)
    if (!v.placed && !v.fault.empty() &&
        (v.source == LandmarkSource::Missing || v.source == LandmarkSource::Implausible)) {
      ImGui::PushStyleColor(ImGuiCol_Text, sourceColor(v));
      ImGui::TextWrapped("%s: %s", v.name.c_str(), v.fault.c_str());
      ImGui::PopStyleColor();
    }
  if (placing >= 0)
    ImGui::TextColored(kBusyTextColor, "Click the body where %s is", views[static_cast<size_t>(placing)].name.c_str());
  ImGui::BeginDisabled(building);
  if (ImGui::Button("Detect again", ImVec2(-1, 0))) detectLandmarksAgain(app);
  {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    detectAgainButton = ImVec4(a.x, a.y, b.x, b.y);
  }
  ImGui::EndDisabled();
  helpMarker("Keeps the landmarks placed by hand and detects the others, guided by them (a placed armpit starts the "
             "shoulder point's search, a placed crotch sets the legs' split).");
  ImGui::BeginDisabled(app.bodySource.placedLandmarks.empty());
  if (ImGui::Button("Forget the placed ones", ImVec2(-1, 0))) {
    app.bodySource.placedLandmarks.clear();
    detectLandmarksAgain(app);
  }
  ImGui::EndDisabled();
  ImGui::SetNextItemWidth(-120);
  ImGui::InputText("##landmarkspath", path, sizeof(path));
  ImGui::SameLine();
  if (ImGui::Button("Load")) loadLandmarks(app, path);
  ImGui::SameLine();
  if (ImGui::Button("Save")) saveLandmarks(app, path);
  helpMarker("Landmarks JSON: {\"units\":\"cm\",\"landmarks\":{\"crotch\":[x,y,z],...}} in the body file's "
             "coordinates (the same file `stylevo-cli --landmarks` reads; it may name only some).");
  ImGui::PopID();
}

bool AnatomyPanel::place(AppState& app, const RayHit& hit) {
  if (placing < 0 || placing >= kLandmarkCount || !fileBody(app)) return false;
  const std::string name = landmarkNames()[static_cast<size_t>(placing)];
  placing = -1;
  placeLandmark(app, name, hit.position);
  return true;
}

} // namespace stylevo::gui
