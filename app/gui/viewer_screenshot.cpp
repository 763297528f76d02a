// The screenshot harness: the same jobs as the interactive app, polled until they settle (headless, so waiting
// here stalls no UI), then a few frames offscreen and the PNG.
#include "app/gui/viewer.h"

#include "render/body_geometry.h"
#include "render/gl.h"
#include "render/offscreen_target.h"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <chrono>
#include <cstdio>
#include <imgui.h>
#include <iostream>
#include <stb/stb_image_write.h>
#include <thread>

namespace stylevo::gui {

bool Viewer::settle(const char* what) {
  const auto start = std::chrono::steady_clock::now();
  while (app_.busy()) {
    if (std::chrono::steady_clock::now() - start > std::chrono::minutes(5)) {
      std::cerr << "error: " << what << ": the jobs did not settle within 5 minutes\n";
      return false;
    }
    app_.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  app_.poll();
  return true;
}

bool Viewer::applyScreenshotMeasures() {
  if (!app_.liveMeasurements()) {
    std::cerr << "error: --measure: needs a generated body (not --body or --sphere)\n";
    return false;
  }
  fitView(); // frame the default body: the shot then compares with one without --measure
  // Each --measure is one step of a slider drag, a frame apart, through the same non-blocking jobs as the
  // interactive app (newest request wins); with --measure-rebuild each step is also a release.
  auto step = [this] {
    app_.poll();
    syncScene();
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
  };
  std::vector<std::string> names;
  BodyMeasurements& m = app_.bodySource.measurements;
  for (const auto& changes : options_.measures) {
    for (const auto& [name, value] : changes) {
      m.*measurementMember(name) = value;
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
    app_.onMeasurementsEdited();
    if (!app_.measurementError.empty()) {
      std::cerr << "error: --measure: " << app_.measurementError << "\n";
      return false;
    }
    if (options_.measureRebuild) app_.requestRebuild();
    step();
  }
  const auto start = std::chrono::steady_clock::now();
  while (app_.busy()) {
    if (std::chrono::steady_clock::now() - start > std::chrono::minutes(5)) {
      std::cerr << "error: --measure: the body did not settle within 5 minutes\n";
      return false;
    }
    step();
  }
  const BodyMeasurements* measured = app_.shownMeasured();
  if (!measured) {
    std::cerr << "error: --measure: no measured values for the body shown\n";
    return false;
  }
  const bool rebuilt = sameMeasurements(app_.workspace->source().measurements, m);
  if (options_.measureRebuild && !rebuilt) {
    std::cerr << "error: --measure-rebuild: the body was not rebuilt\n";
    return false;
  }
  std::string line = options_.measureRebuild ? "rebuilt:"
                     : app_.shownPreview     ? "preview:"
                                             : "preview (the body's own):";
  for (const std::string& name : names) {
    char text[128];
    std::snprintf(text, sizeof(text), " %s %.1f (measured %.1f)", name.c_str(), m.*measurementMember(name),
                  measured->*measurementMember(name));
    line += text;
  }
  std::cout << line << "; last preview " << app_.lastPreviewSeconds << " s; "
            << (options_.measureRebuild ? "kept" : "moved") << " " << app_.strokes.count() << " strokes, "
            << (app_.field ? app_.field->streamlines.size() : 0) << " streamlines, "
            << (app_.design ? app_.design->design.curves.numCurves() : 0) << " design curves"
            << (app_.design ? " (" + app_.design->path + ")" : std::string()) << "\n";
  return true;
}

void Viewer::uiFrame(const ImVec2* mouse, bool mouseDown) {
  syncScene();
  updateThumbnails(4);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  if (mouse) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = *mouse;
    io.MouseDown[0] = mouseDown;
  }
  ImGui::NewFrame();
  if (mouse) handleInput(); // replayed mouse input goes through the viewport's gestures too
  drawUi();
  ImGui::Render();
  app_.poll();
}

bool Viewer::replayPlaceLandmarks() {
  auto report = [this](const char* when) {
    for (const LandmarkView& v : landmarkViews(app_)) {
      char line[320];
      std::snprintf(line, sizeof line, "anatomy %s: %s %s confidence %.2f", when, v.name.c_str(),
                    v.placed ? (v.pending ? "placed-pending" : "placed") : landmarkSourceName(v.source).c_str(),
                    v.confidence);
      std::cout << line << (v.fault.empty() ? "" : " (" + v.fault + ")") << "\n";
    }
  };
  uiFrame(nullptr, false); // lays out the Anatomy panel
  if (anatomyPanel_.placeButtons.size() != static_cast<size_t>(kLandmarkCount)) {
    std::cerr << "error: --place-landmark: no Anatomy panel (the landmarks are placed on a body loaded with --body)\n";
    return false;
  }
  report("before");
  for (const auto& [name, p] : options_.placeLandmarks) {
    const int i = landmarkIndex(name);
    anatomyPanel_.reveal = i; // the row in view (the side panel scrolls on a small window)
    uiFrame(nullptr, false);
    uiFrame(nullptr, false);
    replayButton(anatomyPanel_.placeButtons[static_cast<size_t>(i)]);
    if (anatomyPanel_.placing != i) {
      std::cerr << "error: --place-landmark " << name << ": its Place button did not choose it\n";
      return false;
    }
    // Where the point is seen in the viewport, in window coordinates (as the mouse reports them).
    const render::Viewport vp = viewportRect();
    const glm::vec4 c =
        camera_.projection(vp.aspect()) * camera_.view() * glm::vec4(float(p.x()), float(p.y()), float(p.z()), 1.0f);
    int ww = 1, wh = 1, fbw = 1, fbh = 1;
    glfwGetWindowSize(window_, &ww, &wh);
    glfwGetFramebufferSize(window_, &fbw, &fbh);
    if (c.w <= 0.0f) {
      std::cerr << "error: --place-landmark " << name << ": the point is behind the camera\n";
      return false;
    }
    const float px = (c.x / c.w + 1.0f) * 0.5f * float(vp.width), py = (1.0f - c.y / c.w) * 0.5f * float(vp.height);
    const ImVec2 mouse((px + float(vp.x)) * float(ww) / float(fbw),
                       (py + float(fbh - vp.y - vp.height)) * float(wh) / float(fbh));
    // hover, press, release over the body: a click through the viewport's input handling (uiFrame runs it)
    uiFrame(&mouse, false);
    uiFrame(&mouse, true);
    uiFrame(&mouse, false);
    const ImVec2 away(-1000.0f, -1000.0f);
    uiFrame(&away, false);
    const auto placed = app_.bodySource.placedLandmarks.find(name);
    if (anatomyPanel_.placing >= 0 || placed == app_.bodySource.placedLandmarks.end()) {
      std::cerr << "error: --place-landmark " << name << ": the click at (" << mouse.x << ", " << mouse.y
                << ") did not place it (not on the body?)\n";
      return false;
    }
    std::printf("placed %s by a click at (%.0f, %.0f): (%.1f, %.1f, %.1f) cm\n", name.c_str(), mouse.x, mouse.y,
                placed->second.x(), placed->second.y(), placed->second.z());
    if (!settle("--place-landmark")) return false;
  }
  uiFrame(nullptr, false);
  if (!options_.placeLandmarks.empty()) report("after");
  if (options_.detectAgain) {
    // the button in view (its row: the panel scrolls to the last landmark's), then a click on it
    anatomyPanel_.reveal = kLandmarkCount - 1;
    uiFrame(nullptr, false);
    uiFrame(nullptr, false);
    const ImVec4 r = anatomyPanel_.detectAgainButton;
    if (r.z <= r.x) {
      std::cerr << "error: --detect-again: the Anatomy panel shows no Detect again button\n";
      return false;
    }
    const auto before = app_.workspace;
    replayButton(r);
    if (!settle("--detect-again")) return false;
    uiFrame(nullptr, false);
    if (app_.workspace == before) {
      std::cerr << "error: --detect-again: the click did not rebuild the body\n";
      return false;
    }
    std::printf("detected again: the body rebuilt with %zu placed landmarks\n", app_.bodySource.placedLandmarks.size());
    report("again");
  }
  if (app_.workspace->domain())
    std::cout << "anatomy complete: D_s " << app_.workspace->work().shoulderWidth() << " cm, " << app_.strokes.count()
              << " strokes, " << (app_.field ? app_.field->streamlines.size() : 0) << " streamlines\n";
  if (!options_.saveLandmarksPath.empty() && !saveLandmarks(app_, options_.saveLandmarksPath)) return false;
  return true;
}

bool Viewer::replaySizeRun() {
  sizeRunPanel_.open = true;
  app_.runSizes();
  if (!settle("--size-run")) return false;
  if (!app_.sizeRun) {
    std::cerr << "error: --size-run: no size run was made (" << app_.status.text << ")\n";
    return false;
  }
  // Thumbnails a few per frame, then a frame that lays the window out with all of them.
  const auto start = std::chrono::steady_clock::now();
  auto done = [this] {
    const auto textures = sizeTextures();
    for (const auto& e : app_.sizeRun->entries) {
      auto it = textures.find(e.view.get());
      if (it == textures.end() || it->second == 0) return false;
    }
    return true;
  };
  while (!done() && std::chrono::steady_clock::now() - start < std::chrono::minutes(2)) uiFrame(nullptr, false);
  uiFrame(nullptr, false);
  for (const SizeRunPanel::Cell& c : sizeRunPanel_.cells)
    for (const auto& e : app_.sizeRun->entries)
      if (e.size.name == c.size)
        std::printf("size cell %s: %d %d %d %d F=%.6f panels=%d height=%.1f\n", c.size.c_str(), int(c.x0), int(c.y0),
                    int(c.x1), int(c.y1), e.fitness.F, e.view->panels.count(), e.size.measurements.height);
  return done();
}

bool Viewer::replayDrawing() {
  app_.startDrawing(!options_.drawEmpty);
  if (!app_.drawing.started()) return false;
  app_.drawing.active = true;
  {
    const CurveNetwork start = app_.drawing.network();
    std::printf("drawing started: %zu sketch curves, %d points; network %d curves, %d junctions\n",
                app_.drawing.sketch().curves.size(), app_.drawing.sketch().numPoints(), start.numCurves(),
                start.numJunctions());
  }
  uiFrame(nullptr, false); // lays out the side panel, so the viewport knows which pixels are not its own
  for (const std::vector<float>& xy : options_.drawClicks) {
    for (size_t i = 0; i + 1 < xy.size(); i += 2) {
      const ImVec2 at(xy[i], xy[i + 1]);
      uiFrame(&at, false);
      uiFrame(&at, true);
      uiFrame(&at, false);
    }
    if (app_.drawing.activeCurve() >= 0) {
      app_.drawing.finishCurve();
      app_.drawingEdited();
    }
  }
  const ImVec2 away(-1000.0f, -1000.0f);
  uiFrame(&away, false);
  app_.drawing.hover.reset();
  if (!settle("--draw")) return false;
  if (!app_.drawn) {
    std::cerr << "error: --draw: the clicks made no curve\n";
    return false;
  }
  const AppState::DrawnSummary& d = *app_.drawn;
  std::printf("drawn design: %zu sketch curves, %d points; network %d curves, %d junctions, %d free ends, %d boundary "
              "ends, %d panels, F %.6f\n",
              app_.drawing.sketch().curves.size(), app_.drawing.sketch().numPoints(), d.curves, d.junctions, d.freeEnds,
              d.boundaryEnds, d.panels, app_.fitness ? app_.fitness->F : -1.0);
  if (!options_.saveDrawnPath.empty() && !app_.saveDrawing(options_.saveDrawnPath)) {
    std::cerr << "error: --save-drawn: " << app_.status.text << "\n";
    return false;
  }
  app_.dirty.overlays = true;
  return true;
}

bool Viewer::settleGrid() {
  const auto start = std::chrono::steady_clock::now();
  // During a run the grid must show the generation chosen (the newest unless browsing), scored against the newest
  // streamlines: a sketched stroke reaches the engine as a setField that re-publishes the generation re-scored, and
  // the grid is made again when it lands, so a grid shown before that is about to go away.
  auto shownMatches = [this] {
    if (!app_.evolution.active()) return true;
    const EngineProgress p = app_.evolution.engine->progress();
    return !p.fieldPending && p.streamlines == app_.evolution.streamlines && app_.population->source &&
           app_.population->source->index == app_.evolution.shownGeneration();
  };
  while (app_.busy() || !app_.population || !shownMatches() || !thumbnails_.complete(*app_.population)) {
    if (std::chrono::steady_clock::now() - start > std::chrono::minutes(5)) {
      std::cerr << "error: --grid: the population did not settle within 5 minutes\n";
      return false;
    }
    if (!app_.busy() && !app_.population) {
      std::cerr << "error: --grid: no population could be made on this body\n";
      return false;
    }
    uiFrame(nullptr, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  uiFrame(nullptr, false); // lays out the grid with every texture
  return true;
}

bool Viewer::replayButton(const ImVec4& r) {
  const ImVec2 centre(0.5f * (r.x + r.z), 0.5f * (r.y + r.w));
  // Hover, press, release: ImGui's buttons fire on release over the item.
  uiFrame(&centre, false);
  uiFrame(&centre, true);
  uiFrame(&centre, false);
  const ImVec2 away(-1000.0f, -1000.0f);
  uiFrame(&away, false);
  return true;
}

bool Viewer::replayStar(int cell) {
  if (cell < 0 || cell >= static_cast<int>(populationPanel_.starButtons.size())) {
    std::cerr << "error: --star: no star toggle in cell " << cell << " (the grid has "
              << populationPanel_.starButtons.size() << "; stars exist during an evolution)\n";
    return false;
  }
  const int entry = populationPanel_.cellEntries[static_cast<size_t>(cell)];
  const std::string id = app_.population->entries[static_cast<size_t>(entry)].label;
  replayButton(populationPanel_.starButtons[static_cast<size_t>(cell)]);
  if (!app_.evolution.steering.isFavourite(id)) {
    std::cerr << "error: --star: clicking the star of cell " << cell << " did not make " << id << " a favourite\n";
    return false;
  }
  std::cout << "starred cell " << cell << ": " << id << "\n";
  return true;
}

bool Viewer::runEvolutionHeadless() {
  const int target = options_.evolveGenerations;
  app_.evolveTo(target);
  // Frames as the interactive app draws them (UI, scene, a few thumbnails), each timed, until the run has made
  // generation `target` and its grid is ready. Between frames the loop sleeps to a 60 Hz pace, as vsync would.
  std::vector<double> frameMs;
  render::OffscreenTarget window(options_.width, options_.height, 1); // stands in for the window's framebuffer
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const auto t0 = std::chrono::steady_clock::now();
    syncScene();
    updateThumbnails(2);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawUi();
    drawSceneCached(options_.width, options_.height);
    sceneCache_->blitTo(window.framebuffer());
    window.bind();
    glViewport(0, 0, options_.width, options_.height);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glFinish();
    app_.poll();
    const auto t1 = std::chrono::steady_clock::now();
    frameMs.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    const EvolutionRun& run = app_.evolution;
    const bool idle = !app_.jobs().busy("evolution") && !app_.jobs().busy("body") && !app_.jobs().busy("field");
    if (run.active() && run.newest() >= target) break;
    if (run.active() && run.progress.state == RunState::Failed) {
      std::cerr << "error: --evolve: the run failed: " << run.progress.error << "\n";
      return false;
    }
    if (!run.active() && idle && frameMs.size() > 30) {
      std::cerr << "error: --evolve: no run could be started (" << app_.status.text << ")\n";
      return false;
    }
    if (t1 - start > std::chrono::minutes(20)) {
      std::cerr << "error: --evolve: generation " << target << " not made within 20 minutes\n";
      return false;
    }
    const auto pace = t0 + std::chrono::microseconds(16667);
    if (pace > t1) std::this_thread::sleep_until(pace);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const EvolutionRun& run = app_.evolution;
  for (const auto& g : run.generations)
    std::printf("generation %d: best F %.3f, mean F %.3f, worst F %.3f, %zu designs\n", g->index, g->stats.bestF,
                g->stats.meanF, g->stats.worstF, g->designs.size());
  std::cout << "session " << run.dir << "\n";
  if (options_.evolveBench && !frameMs.empty()) {
    std::vector<double> sorted = frameMs;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    const double p99 = sorted[std::min(sorted.size() - 1, static_cast<size_t>(0.99 * double(sorted.size())))];
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("frames while evolving: %zu in %.1f s, median %.2f ms, p99 %.2f ms, max %.2f ms\n", frameMs.size(),
                wall, median, p99, sorted.back());
  }
  return true;
}

bool Viewer::settlePatternView() {
  patternView_.open = true;
  const auto start = std::chrono::steady_clock::now();
  do {
    uiFrame(nullptr, false); // starts the pattern job for the open design, then applies it
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (std::chrono::steady_clock::now() - start > std::chrono::minutes(5)) {
      std::cerr << "error: --pattern-view: the pattern was not made within 5 minutes\n";
      return false;
    }
  } while (app_.busy() || (!patternView_.pattern && patternView_.error.empty() && app_.design));
  uiFrame(nullptr, false); // lays the pieces out
  if (!patternView_.pattern) {
    std::cerr << "error: --pattern-view: no pattern: "
              << (patternView_.error.empty() ? std::string("no design open") : patternView_.error) << "\n";
    return false;
  }
  // Where the pieces are (image pixels) and what they are, for tests.
  const Pattern& pat = *patternView_.pattern;
  const ImVec4 c = patternView_.canvas;
  std::printf("pattern canvas: %d %d %d %d pieces=%zu panels=%d\n", int(c.x), int(c.y), int(c.z), int(c.w),
              pat.pieces.size(), app_.design ? app_.design->panels.count() : 0);
  for (size_t i = 0; i < pat.pieces.size() && i < patternView_.pieceRects.size(); ++i) {
    const ImVec4 r = patternView_.pieceRects[i];
    const PatternPiece& p = pat.pieces[i];
    std::printf("pattern piece %zu: %d %d %d %d panel=%d flagged=%d area=%+.2f%% name=%s\n", i, int(r.x), int(r.y),
                int(r.z), int(r.w), p.panel, int(p.distortion.flagged), 100.0 * (p.distortion.areaRatio - 1.0),
                p.name.c_str());
  }
  std::fflush(stdout);
  return true;
}

bool Viewer::replayClick(int cell) {
  if (cell < 0 || cell >= static_cast<int>(populationPanel_.cells.size())) {
    std::cerr << "error: --click-cell: no cell " << cell << " (the grid has " << populationPanel_.cells.size() << ")\n";
    return false;
  }
  replayButton(populationPanel_.cells[static_cast<size_t>(cell)]);
  if (!settle("--click-cell")) return false;
  std::cout << "clicked cell " << cell << ": "
            << (app_.design ? (app_.design->design.name.empty() ? app_.design->path : app_.design->design.name)
                            : std::string("no design"))
            << "\n";
  return true;
}

int Viewer::runScreenshot() {
  if (!settle("body")) return 1;
  if (!app_.workspace) return 1; // message already printed
  if (sessionGiven()) {
    app_.openSession(options_.sessionPath);
    if (!settle("--session")) return 1;
    if (!app_.evolution.active()) {
      std::cerr << "error: --session " << options_.sessionPath << ": " << app_.status.text << "\n";
      return 1;
    }
  } else if (!options_.streamlinesPath.empty()) {
    if (!app_.openStrokes(options_.streamlinesPath)) return 1;
  } else if (options_.defaultStreamlines && app_.workspace->domain()) {
    app_.loadDefaultStrokes();
  }
  if (!settle("strokes")) return 1;
  if (!sessionGiven()) app_.openDefaultDesign(); // a session shows its best design
  if (!settle("design")) return 1;
  if (!options_.designPath.empty() && !app_.design) return 1;
  camera_.setView(options_.view);
  syncScene();
  fitView();
  if ((!options_.placeLandmarks.empty() || !options_.saveLandmarksPath.empty() || options_.detectAgain) &&
      !replayPlaceLandmarks())
    return 1;
  for (const std::vector<float>& xy : options_.sketches) {
    if (!sketchAlong(xy)) {
      std::cerr << "error: --sketch: the stroke does not hit the surface\n";
      return 1;
    }
  }
  if (!options_.sketches.empty()) {
    app_.strokes.select(-1); // a screenshot shows no selection
    std::cout << "sketched " << options_.sketches.size() << " strokes, " << app_.strokes.count() << " in all\n";
    if (!settle("sketch")) return 1;
  }
  if (!options_.drawClicks.empty() && !replayDrawing()) return 1;
  if (options_.sizeRun && !replaySizeRun()) return 1;
  if (!options_.measures.empty() && !applyScreenshotMeasures()) return 1;
  for (const std::string& op : options_.operators) {
    if (op == "mutate")
      app_.runOperator(OperatorKind::Mutation, static_cast<std::uint64_t>(options_.seed));
    else if (op == "symmetrise")
      app_.runOperator(OperatorKind::Symmetrisation, static_cast<std::uint64_t>(options_.seed));
    else
      app_.runOperator(OperatorKind::Crossover, static_cast<std::uint64_t>(options_.seed), op.substr(10));
    if (!settle("--operator")) return 1;
    if (!app_.lastOperator) {
      std::cerr << "error: --operator " << op << ": the operator did not run\n";
      return 1;
    }
    const OperatorOutcome& o = *app_.lastOperator;
    std::cout << "operator " << op << ": " << o.description << "; F " << (o.fBefore ? *o.fBefore : -1.0) << " -> "
              << (o.fAfter ? *o.fAfter : -1.0) << "; panels " << o.panelsBefore << " -> " << o.panelsAfter
              << (o.rejection.empty() ? "" : "; rejected: " + o.rejection) << "\n";
    app_.lastOperator->before.reset(); // the next operator starts from this result
  }
  if (options_.grid) {
    showGrid(true);
    if (!settleGrid()) return 1;
    for (int cell : options_.starCells)
      if (!replayStar(cell)) return 1;
    if (options_.evolveGenerations >= 0) {
      if (!runEvolutionHeadless() || !settleGrid()) return 1;
    }
    if (options_.showGeneration >= 0) {
      if (!app_.evolution.active() || options_.showGeneration > app_.evolution.newest()) {
        std::cerr << "error: --show-generation " << options_.showGeneration << ": the session has generations 0-"
                  << app_.evolution.newest() << "\n";
        return 1;
      }
      app_.showGeneration(options_.showGeneration);
      if (!settleGrid()) return 1;
    }
    if (options_.pinCell >= 0) {
      if (!replayClick(options_.pinCell)) return 1;
      app_.compared = std::make_shared<const DesignView>(*app_.design);
      app_.compare = true;
    }
    for (int cell : options_.clickCells)
      if (!replayClick(cell)) return 1;
    if (!options_.clickCells.empty() && app_.design && !app_.design->design.lineage.parents.empty()) {
      // The opened design's parents: prepared in the lineage lane, then their thumbnails rendered a few per frame.
      const auto start = std::chrono::steady_clock::now();
      auto ready = [this] {
        return !app_.busy() && app_.lineage && app_.lineage->title == app_.design->design.name &&
               parentThumbnails_.complete(*app_.lineage);
      };
      while (!ready() && std::chrono::steady_clock::now() - start < std::chrono::minutes(2)) {
        uiFrame(nullptr, false);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      int textures = 0;
      if (app_.lineage)
        for (const PopulationEntry& e : app_.lineage->entries) textures += parentThumbnails_.texture(e.view.get()) != 0;
      std::cout << "lineage of " << app_.design->design.name << ": " << app_.design->design.lineage.parents.size()
                << " parents, " << textures << " thumbnails\n";
    }
    if (app_.compare && app_.compared && app_.design)
      std::cout << "compare: pinned " << app_.compared->design.name << ", shown " << app_.design->design.name << "\n";
    uiFrame(nullptr, false);
    if (!options_.contactSheetPath.empty()) {
      try {
        writeContactSheet(options_.contactSheetPath);
      } catch (const std::exception& e) {
        std::cerr << "error: --contact-sheet: " << e.what() << "\n";
        return 1;
      }
    }
  }
  if (options_.patternView && !settlePatternView()) return 1;
  // The shot: a few frames offscreen as the window draws them, with the mouse at `mouse` (ImGui's input).
  render::OffscreenTarget target(options_.width, options_.height, 4);
  auto shoot = [&](const std::string& path, const ImVec2* mouse) {
    for (int i = 0; i < 3; ++i) {
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      if (mouse) ImGui::GetIO().MousePos = *mouse;
      ImGui::NewFrame();
      if (options_.withUi) drawUi();
      syncScene();
      if (options_.measures.empty()) fitView(); // with --measure: the default body's framing, to compare with it
      drawSceneCached(options_.width, options_.height); // as the window draws it (split when comparing)
      sceneCache_->blitTo(target.framebuffer());
      target.bind();
      glViewport(0, 0, options_.width, options_.height);
      ImGui::Render();
      if (options_.withUi) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      glFinish();
    }
    const std::vector<std::uint8_t> rgba = target.readRgba();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    std::vector<std::uint8_t> rgb(rgba.size() / 4 * 3); // opaque image: drop the blended alpha
    for (size_t i = 0, n = rgba.size() / 4; i < n; ++i)
      for (int c = 0; c < 3; ++c) rgb[3 * i + c] = rgba[4 * i + c];
    if (!stbi_write_png(path.c_str(), options_.width, options_.height, 3, rgb.data(), options_.width * 3)) {
      std::cerr << "error: " << path << ": cannot write the PNG\n";
      return false;
    }
    return true;
  };
  const ImVec2 away(-1000.0f, -1000.0f);
  if (!shoot(options_.screenshotPath, options_.patternView ? &away : nullptr)) return 1;
  // Hovers of the pattern view, each its own PNG beside the screenshot.
  const std::string stem = options_.screenshotPath.size() > 4 &&
                                   options_.screenshotPath.compare(options_.screenshotPath.size() - 4, 4, ".png") == 0
                               ? options_.screenshotPath.substr(0, options_.screenshotPath.size() - 4)
                               : options_.screenshotPath;
  if (options_.hoverPiece >= 0) {
    const std::optional<ImVec2> at = patternView_.pointInPiece(options_.hoverPiece);
    if (!at) {
      std::cerr << "error: --hover-piece: no piece " << options_.hoverPiece << " in the pattern view\n";
      return 1;
    }
    const std::string path = stem + "-hover-piece.png";
    if (!shoot(path, &*at)) return 1;
    const glm::vec4 c = render::panelColor(view_.highlightPanel);
    std::printf("hover piece %d at %d %d: hovered piece %d, highlighted panel %d rgb %d %d %d; wrote %s\n",
                options_.hoverPiece, int(at->x), int(at->y), patternView_.hoveredPiece, view_.highlightPanel,
                int(255 * c.r), int(255 * c.g), int(255 * c.b), path.c_str());
  }
  if (!options_.hoverBody.empty()) {
    // Image pixels to viewport pixels (origin top-left), as the mouse over the viewport.
    int fbw = 1, fbh = 1;
    glfwGetFramebufferSize(window_, &fbw, &fbh);
    const render::Viewport vp = viewportRect();
    const auto hit =
        pickSurface(options_.hoverBody[0] - float(vp.x), options_.hoverBody[1] - float(fbh - vp.y - vp.height));
    patternView_.hoverBody(app_, hit ? hit->point.face : -1);
    const std::string path = stem + "-hover-body.png";
    if (!shoot(path, &away)) return 1;
    std::printf("hover body %d %d: face %d, hovered piece %d, highlighted panel %d; wrote %s\n",
                int(options_.hoverBody[0]), int(options_.hoverBody[1]), hit ? hit->point.face : -1,
                patternView_.hoveredPiece, view_.highlightPanel, path.c_str());
  }
  std::fflush(stdout);
  if (showGrid_ && app_.population) {
    // Where each cell is (image pixels, the grid's order) and what it shows, for tests.
    const Population& pop = *app_.population;
    std::cout << "grid: " << pop.title << ", " << pop.entries.size() << " designs\n";
    for (size_t k = 0; k < populationPanel_.cells.size(); ++k) {
      const ImVec4 r = populationPanel_.cells[k];
      const PopulationEntry& e = pop.entries[static_cast<size_t>(populationPanel_.cellEntries[k])];
      char line[256];
      std::snprintf(line, sizeof(line), "cell %zu: %d %d %d %d %s F=%.4f panels=%d origin=%s\n", k, int(r.x), int(r.y),
                    int(r.z), int(r.w), e.label.c_str(), e.fitness ? e.fitness->F : -1.0, e.view->panels.count(),
                    originName(e.origin).c_str());
      std::cout << line;
    }
  }
  if (evolutionPanel_.plotPoints > 0) {
    const ImVec4 r = evolutionPanel_.plotRect;
    std::printf("plot: %d %d %d %d points=%d\n", int(r.x), int(r.y), int(r.z), int(r.w), evolutionPanel_.plotPoints);
    std::fflush(stdout);
  }
  std::cout << "wrote " << options_.screenshotPath << " (" << options_.width << "x" << options_.height << ")\n";
  return 0;
}

} // namespace stylevo::gui
