#include "app/gui/viewer.h"

#include "app/gui/contact_sheet.h"
#include "app/gui/status_bar.h"
#include "app/gui/ui_widgets.h"
#include "core/evolve/session.h"
#include "core/util/error.h"
#include "render/gl.h"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <filesystem>
#include <imgui.h>
#include <iostream>

namespace stylevo::gui {

namespace fs = std::filesystem;

namespace {

void applyStyle() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0.0f;
  s.FrameRounding = 4.0f;
  s.GrabRounding = 4.0f;
  s.FramePadding = ImVec2(8, 4);
  s.ItemSpacing = ImVec2(8, 6);
  s.WindowPadding = ImVec2(12, 10);
  s.WindowBorderSize = 0.0f;
  ImVec4* c = s.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.105f, 0.11f, 0.125f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.20f, 0.24f, 0.30f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.26f, 0.32f, 0.40f, 1.0f);
  c[ImGuiCol_HeaderActive] = ImVec4(0.30f, 0.38f, 0.48f, 1.0f);
  c[ImGuiCol_FrameBg] = ImVec4(0.17f, 0.18f, 0.21f, 1.0f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.22f, 0.24f, 0.28f, 1.0f);
  c[ImGuiCol_Button] = ImVec4(0.20f, 0.25f, 0.32f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.27f, 0.34f, 0.44f, 1.0f);
  c[ImGuiCol_ButtonActive] = ImVec4(0.32f, 0.41f, 0.53f, 1.0f);
  c[ImGuiCol_CheckMark] = ImVec4(1.00f, 0.58f, 0.15f, 1.0f);
  c[ImGuiCol_SliderGrab] = ImVec4(1.00f, 0.58f, 0.15f, 0.85f);
  c[ImGuiCol_SliderGrabActive] = ImVec4(1.00f, 0.66f, 0.25f, 1.0f);
  c[ImGuiCol_PlotHistogram] = ImVec4(0.95f, 0.52f, 0.14f, 1.0f);
  c[ImGuiCol_Separator] = ImVec4(0.25f, 0.27f, 0.31f, 1.0f);
}

} // namespace

Viewer::Viewer(AppOptions options)
    : options_(std::move(options)), app_(options_), bodyPanel_(options_), strokesPanel_(options_),
      designPanel_(options_), anatomyPanel_(options_) {
  designPanel_.parentThumbnails = &parentThumbnails_;
  designPanel_.sizeRunOpen = &sizeRunPanel_.open;
  view_.coloring = options_.coloring;
  view_.showCrosses = options_.crosses;
  renderOptions_.wireframe = options_.wireframe;
  camera_.setView(options_.view);
  const bool evolving = options_.evolveGenerations >= 0 || !options_.sessionPath.empty();
  if (evolving) options_.grid = true;        // a session is shown as its grid
  if (options_.grid) options_.withUi = true; // the grid is part of the UI
  patternView_.open = options_.patternView;
  if (options_.patternView) options_.withUi = true;
  populationPanel_.designSpace = options_.designSpace;
  EvolutionSettings& s = app_.evolutionSettings;
  s.seed = static_cast<std::uint64_t>(options_.seed);
  s.options.population = options_.population;
  s.options.scheme = parseScheme(options_.scheme);
  if (options_.threads >= 0) s.options.threads = options_.threads;
  if (options_.evolveGenerations >= 0) s.generations = options_.evolveGenerations;
  if (!options_.sessionPath.empty()) {
    s.sessionDir = options_.sessionPath;
    std::snprintf(evolutionPanel_.sessionDir, sizeof evolutionPanel_.sessionDir, "%s", options_.sessionPath.c_str());
  }
}

bool Viewer::sessionGiven() const {
  std::error_code ec;
  return !options_.sessionPath.empty() && fs::is_regular_file(fs::path(options_.sessionPath) / "session.json", ec);
}

Viewer::~Viewer() {
  // Jobs hold only shared workspaces and copies; the scheduler (in app_) cancels and joins them after this.
  sceneCache_.reset();
  renderer_.reset();
  if (imguiReady_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void Viewer::createWindow(bool visible) {
  glfwSetErrorCallback([](int code, const char* text) { std::cerr << "glfw error " << code << ": " << text << "\n"; });
  if (!glfwInit()) throw Error("glfw: cannot initialise (no display? run under xvfb-run for headless use)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(options_.width, options_.height, "stylevo", nullptr, nullptr);
  if (!window_) throw Error("glfw: cannot create an OpenGL 3.3 core window");
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  applyStyle();
  // A proportional font when the system has one; ImGui's built-in bitmap font otherwise.
  for (const char* font :
       {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf"}) {
    std::error_code ec;
    if (fs::is_regular_file(font, ec) && ImGui::GetIO().Fonts->AddFontFromFileTTF(font, 15.0f)) break;
  }
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330");
  imguiReady_ = true;
  renderer_ = std::make_unique<render::SceneRenderer>();
}

BodySource Viewer::initialSource() const {
  BodySource source;
  if (sessionGiven()) {
    try {
      return readSessionInfo(options_.sessionPath).body; // the session's body (a bad file is reported on opening it)
    } catch (const std::exception&) {
    }
  }
  if (options_.sphere) {
    source.kind = BodySource::Kind::Sphere;
  } else if (!options_.bodyPath.empty()) {
    source.kind = BodySource::Kind::File;
    source.path = options_.bodyPath;
    source.landmarksPath = options_.landmarksPath;
  } else {
    source.kind = BodySource::Kind::Generated;
    source.measurements = presetMeasurements(parsePreset(options_.preset));
  }
  source.garment = parseGarmentKind(options_.garment);
  return source;
}

void Viewer::applyDefaults() {
  if (sessionGiven()) {
    app_.openSession(options_.sessionPath); // its streamlines, generations and best design
    showGrid(true);
    if (options_.evolveGenerations >= 0) app_.evolveTo(options_.evolveGenerations);
    return;
  }
  if (!options_.streamlinesPath.empty())
    app_.openStrokes(options_.streamlinesPath);
  else if (options_.defaultStreamlines && app_.workspace->domain())
    app_.loadDefaultStrokes();
  app_.openDefaultDesign();
  if (options_.grid) showGrid(true);
  if (options_.evolveGenerations >= 0) app_.evolveTo(options_.evolveGenerations);
  if (!options_.measures.empty() && app_.liveMeasurements()) {
    for (const auto& changes : options_.measures)
      for (const auto& [name, value] : changes) app_.bodySource.measurements.*measurementMember(name) = value;
    app_.onMeasurementsEdited();
    app_.requestRebuild();
  }
}

int Viewer::run() {
  const bool screenshot = !options_.screenshotPath.empty();
  createWindow(!screenshot);
  app_.startWorkspace(initialSource());
  if (screenshot) return runScreenshot();

  bool defaultsApplied = false;
  while (!glfwWindowShouldClose(window_)) {
    // Idle: sleep until input (or a quarter second, to pick up finished jobs; a tenth during a run, for its
    // progress); busy: keep drawing.
    if (app_.busy() || drag_ != Drag::None)
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(app_.evolution.progress.state == RunState::Running ? 0.1 : 0.25);
    app_.poll();
    if (!defaultsApplied && app_.workspace) {
      defaultsApplied = true;
      applyDefaults();
    }
    syncScene();
    updateThumbnails(2);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    handleInput();
    drawUi();
    frame(true);
    glfwSwapBuffers(window_);
  }
  return 0;
}

void Viewer::showGrid(bool show) {
  showGrid_ = show;
  if (show && !app_.population && !app_.jobs().busy("population")) app_.requestExemplarPopulation();
  if (!show) app_.populationWanted = false;
}

void Viewer::updateThumbnails(int budget) {
  if (!app_.workspace) return;
  if (showGrid_ && app_.population)
    budget -= thumbnails_.update(*app_.population, app_.displayMesh, *renderer_, budget);
  if (app_.lineage && app_.lineage->workspace == app_.workspace && budget > 0)
    budget -= parentThumbnails_.update(*app_.lineage, app_.displayMesh, *renderer_, budget);
  if (!app_.sizeRun || app_.sizeRun->base != app_.workspace) {
    sizeThumbnails_.clear();
    return;
  }
  const auto& entries = app_.sizeRun->entries;
  sizeThumbnails_.resize(entries.size());
  bool moved = false;
  for (size_t i = 0; i < entries.size() && budget > 0; ++i) {
    if (!sizeThumbnails_[i]) sizeThumbnails_[i] = std::make_unique<ThumbnailCache>();
    Population one;
    one.workspace = entries[i].workspace;
    one.entries.push_back(PopulationEntry{entries[i].view, entries[i].fitness, entries[i].size.name});
    if (sizeThumbnails_[i]->complete(one)) continue;
    // The same display mesh (one template) at that size's positions.
    renderer_->setSurfacePositions(entries[i].pose.positions, entries[i].pose.normals);
    moved = true;
    budget -= sizeThumbnails_[i]->update(one, app_.displayMesh, *renderer_, 1);
  }
  if (moved) restoreShownPositions();
}

void Viewer::restoreShownPositions() {
  if (app_.shownPreview && app_.shownPreview->pose)
    renderer_->setSurfacePositions(app_.shownPreview->pose->positions, app_.shownPreview->pose->normals);
  else
    renderer_->setSurfacePositions(app_.displayMesh.geometry.positions, app_.displayMesh.geometry.normals);
}

std::map<const DesignView*, unsigned> Viewer::sizeTextures() const {
  std::map<const DesignView*, unsigned> out;
  if (!app_.sizeRun) return out;
  for (size_t i = 0; i < app_.sizeRun->entries.size() && i < sizeThumbnails_.size(); ++i)
    if (sizeThumbnails_[i]) {
      const DesignView* v = app_.sizeRun->entries[i].view.get();
      out[v] = sizeThumbnails_[i]->texture(v);
    }
  return out;
}

int Viewer::evolvingFlags() const {
  const bool evolving = app_.evolution.active() || options_.evolveGenerations >= 0 || !options_.sessionPath.empty();
  return evolving ? 0 : ImGuiTreeNodeFlags_DefaultOpen;
}

void Viewer::drawGridToggle() {
  bool grid = showGrid_;
  if (ImGui::Checkbox("Show the population grid", &grid)) showGrid(grid);
  helpMarker("The designs of the shown population (the ten exemplars, S^0, before a run; then the generation chosen "
             "in the grid's browser) as thumbnails, front and back; click one to open it in the viewport.");
}

void Viewer::drawUi() {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(panelWidth_, io.DisplaySize.y));
  ImGui::Begin("stylevo", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.95f, 0.96f, 1.0f, 1.0f));
  ImGui::SetWindowFontScale(1.25f);
  ImGui::TextUnformatted("stylevo");
  ImGui::SetWindowFontScale(1.0f);
  ImGui::PopStyleColor();
  ImGui::SameLine();
  ImGui::TextDisabled("styling curves for tight-fitting garments");
  if (ImGui::CollapsingHeader("Body", evolvingFlags())) bodyPanel_.draw(app_);
  anatomyPanel_.drawSection(app_);
  // With a run, the evolution comes first and the sketching panels fold (they stay one click away).
  const bool evolving = app_.evolution.active() || options_.evolveGenerations >= 0 || !options_.sessionPath.empty();
  if (evolving) {
    if (ImGui::CollapsingHeader("Evolution", ImGuiTreeNodeFlags_DefaultOpen)) {
      drawGridToggle();
      evolutionPanel_.draw(app_);
    }
  }
  const int sketching = evolvingFlags();
  if (ImGui::CollapsingHeader("View", sketching))
    viewPanel_.draw(app_, view_, renderOptions_, strokesPanel_.sketchMode,
                    [this](const render::ViewPreset* preset) { setView(preset); });
  if (ImGui::CollapsingHeader("Anchor streamlines", sketching)) strokesPanel_.draw(app_);
  if (ImGui::CollapsingHeader("Design", sketching)) {
    designPanel_.draw(app_);
    bool pattern = patternView_.open;
    if (ImGui::Checkbox("Show the pattern pieces", &pattern)) {
      if (pattern)
        patternView_.open = true;
      else
        patternView_.close(app_, view_);
    }
    helpMarker("The open design's panels flattened into pattern pieces, as laid on the fabric, beside the viewport; "
               "hover a piece to find its panel on the body, and the other way round.");
  }
  if (ImGui::CollapsingHeader("Draw curves", app_.drawing.started() ? ImGuiTreeNodeFlags_DefaultOpen : sketching))
    drawPanel_.draw(app_);
  if (!evolving && ImGui::CollapsingHeader("Evolution")) {
    drawGridToggle();
    evolutionPanel_.draw(app_);
  }
  if (ImGui::CollapsingHeader("Export")) exportPanel_.draw(app_);
  ImGui::End();
  if (showGrid_)
    populationPanel_.draw(app_, thumbnails_, io.DisplaySize.x - gridWidth_, 0, gridWidth_,
                          io.DisplaySize.y - statusHeight_);
  float right = io.DisplaySize.x - (showGrid_ ? gridWidth_ : 0.0f); // windows docked at the right, side by side
  if (patternView_.open) {
    right -= patternView_.width;
    patternView_.draw(app_, view_, right, 0, patternView_.width, io.DisplaySize.y - statusHeight_);
  }
  if (sizeRunPanel_.open) {
    const float w = 380.0f;
    sizeRunPanel_.draw(app_, sizeTextures(), right - w, 0.0f, w, io.DisplaySize.y - statusHeight_);
  }
  drawStatusBar(app_, panelWidth_, statusHeight_);
  if (!exportPanel_.contactSheetWanted.empty()) {
    const std::string path = std::move(exportPanel_.contactSheetWanted);
    exportPanel_.contactSheetWanted.clear();
    try {
      writeContactSheet(path);
      app_.message("contact sheet written to " + path, false);
    } catch (const std::exception& e) {
      app_.message(e.what(), true);
    }
  }
}

void Viewer::writeContactSheet(const std::string& path) {
  if (!app_.population) throw Error("contact sheet: no population shown");
  const Population& pop = *app_.population;
  if (!thumbnails_.complete(pop)) throw Error("contact sheet: the thumbnails are still being rendered; try again");
  std::vector<int> order = populationPanel_.cellEntries; // the grid's order, when it was drawn
  if (order.size() != pop.entries.size()) {
    order.resize(pop.entries.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  }
  std::vector<SheetCell> cells;
  for (int i : order) {
    const PopulationEntry& e = pop.entries[static_cast<size_t>(i)];
    SheetCell c;
    c.image.width = thumbnails_.width();
    c.image.height = thumbnails_.height();
    std::vector<std::uint8_t> rows(static_cast<size_t>(c.image.width) * c.image.height * 4);
    glBindTexture(GL_TEXTURE_2D, thumbnails_.texture(e.view.get()));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    glBindTexture(GL_TEXTURE_2D, 0);
    // GL rows run bottom to top.
    c.image.rgba.resize(rows.size());
    const size_t stride = static_cast<size_t>(c.image.width) * 4;
    for (int y = 0; y < c.image.height; ++y)
      std::copy_n(rows.data() + static_cast<size_t>(c.image.height - 1 - y) * stride, stride,
                  c.image.rgba.data() + static_cast<size_t>(y) * stride);
    for (size_t k = 3; k < c.image.rgba.size(); k += 4) c.image.rgba[k] = 255;
    char label[160];
    std::snprintf(label, sizeof label, "%s\nF %.3f\n%d panels", e.label.c_str(), e.fitness ? e.fitness->F : 0.0,
                  e.view->panels.count());
    c.label = label;
    cells.push_back(std::move(c));
  }
  std::string title = pop.title;
  if (pop.source) {
    char stats[160];
    std::snprintf(stats, sizeof stats, ": best F %.3f, mean F %.3f, worst F %.3f", pop.source->stats.bestF,
                  pop.source->stats.meanF, pop.source->stats.worstF);
    title += stats;
  }
  if (app_.evolution.active()) title = app_.evolution.dir + "  " + title;
  const ContactSheet sheet = composeContactSheet(cells, title);
  writePng(path, sheet.image);
  std::printf("contact sheet %s: %zu cells, %d columns, %dx%d\n", path.c_str(), cells.size(), sheet.columns,
              sheet.image.width, sheet.image.height);
  for (size_t k = 0; k < sheet.cells.size(); ++k)
    std::printf("sheet cell %zu: %d %d %d %d\n", k, sheet.cells[k][0], sheet.cells[k][1], sheet.cells[k][2],
                sheet.cells[k][3]);
  std::fflush(stdout);
}

void Viewer::frame(bool withUi) {
  syncScene();
  int fbw = 1, fbh = 1;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  drawSceneCached(fbw, fbh);
  sceneCache_->blitTo(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fbw, fbh);
  if (withUi) {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }
}

void Viewer::drawSceneCached(int width, int height) {
  const render::Viewport vp = viewportRect();
  const render::RenderOptions& o = renderOptions_;
  const std::vector<float> key = {float(renderer_->revision() & 0xffffff),
                                  float(renderer_->revision() >> 24),
                                  float(width),
                                  float(height),
                                  float(vp.x),
                                  float(vp.y),
                                  float(vp.width),
                                  float(vp.height),
                                  camera_.yaw,
                                  camera_.pitch,
                                  camera_.distance,
                                  camera_.fovY,
                                  camera_.target.x,
                                  camera_.target.y,
                                  camera_.target.z,
                                  camera_.sceneRadius,
                                  float(o.wireframe),
                                  float(o.ground),
                                  float(o.shadows),
                                  float(o.contour),
                                  o.contourWidth,
                                  o.lineEyeOffset,
                                  o.lightYaw,
                                  o.lightElevation,
                                  float(app_.compare && app_.compared),
                                  float(reinterpret_cast<std::uintptr_t>(app_.compared.get()) & 0xffffff)};
  if (!sceneCache_ || sceneCache_->width() != width || sceneCache_->height() != height) {
    sceneCache_ = std::make_unique<render::OffscreenTarget>(width, height, 4);
    sceneKey_.clear();
  }
  if (key == sceneKey_) return;
  sceneKey_ = key;
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  sceneCache_->bind();
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.105f, 0.11f, 0.125f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const bool split = app_.compare && app_.compared && app_.workspace && app_.compared->workspace == app_.workspace;
  if (!split) {
    renderer_->draw(camera_, vp, renderOptions_);
  } else {
    if (comparePaintFor_ != app_.compared.get()) {
      // The pinned design painted like a thumbnail: panel colours and its curves.
      const Body& surface = app_.workspace->surface();
      comparePaint_ = std::make_unique<render::SurfacePaint>();
      comparePaint_->setCornerColors(displayCornerColors(app_.displayMesh, panelVertexColors(surface, *app_.compared)));
      comparePaint_->setLineLayer(
          "30_curves", designCurveLines(app_.shownSurface(), app_.compared->design, overlayLift(surface), 4.0f));
      comparePaintFor_ = app_.compared.get();
    }
    const render::Viewport left{vp.x, vp.y, vp.width / 2, vp.height};
    const render::Viewport right{vp.x + vp.width / 2, vp.y, vp.width - vp.width / 2, vp.height};
    // One camera for both halves, pulled back so a half frames the body as the whole viewport did.
    render::OrbitCamera whole = camera_, half = camera_, shared = camera_;
    whole.fit(renderer_->boundsMin(), renderer_->boundsMax(), vp.aspect());
    half.fit(renderer_->boundsMin(), renderer_->boundsMax(), left.aspect());
    shared.distance *= half.distance / std::max(1e-3f, whole.distance);
    renderer_->draw(shared, left, renderOptions_);
    renderer_->draw(shared, right, renderOptions_, comparePaint_.get());
  }
  sceneCache_->resolve();
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

void Viewer::syncScene() {
  if (gui::syncScene(app_, view_, sketchPositions_, *renderer_, renderOptions_)) fitView();
}

render::Viewport Viewer::viewportRect() const {
  int fbw = 1, fbh = 1, ww = 1, wh = 1;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  glfwGetWindowSize(window_, &ww, &wh);
  const bool screenshotWithoutUi = !options_.screenshotPath.empty() && !options_.withUi;
  const float scale = ww > 0 ? float(fbw) / float(ww) : 1.0f;
  const int panel = screenshotWithoutUi ? 0 : int(panelWidth_ * scale);
  const int status = screenshotWithoutUi ? 0 : int(statusHeight_ * scale);
  const int grid =
      screenshotWithoutUi
          ? 0
          : int(((showGrid_ ? gridWidth_ : 0.0f) + (patternView_.open ? patternView_.width : 0.0f)) * scale);
  return render::Viewport{panel, status, std::max(1, fbw - panel - grid), std::max(1, fbh - status)};
}

void Viewer::fitView() {
  if (!renderer_->hasSurface()) return;
  camera_.fit(renderer_->boundsMin(), renderer_->boundsMax(), viewportRect().aspect());
}

void Viewer::setView(const render::ViewPreset* preset) {
  if (preset) camera_.setView(*preset);
  fitView();
}

} // namespace stylevo::gui
