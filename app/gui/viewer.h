#pragma once
// The desktop viewer: a GLFW window with a fixed ImGui side panel and the 3D viewport. It owns the window, the GL
// renderer, the camera, the input gestures and the panels; what the app works on (workspace, strokes, field,
// design, background jobs) is the AppState, turned into renderer buffers by the scene builder. In screenshot mode
// it draws offscreen headless, after the jobs have settled (the screenshot harness, viewer_screenshot.cpp).
#include "app/gui/anatomy_panel.h"
#include "app/gui/app_options.h"
#include "app/gui/app_state.h"
#include "app/gui/body_panel.h"
#include "app/gui/design_panel.h"
#include "app/gui/draw_panel.h"
#include "app/gui/evolution_panel.h"
#include "app/gui/export_panel.h"
#include "app/gui/pattern_view.h"
#include "app/gui/population_panel.h"
#include "app/gui/scene_builder.h"
#include "app/gui/size_run_panel.h"
#include "app/gui/strokes_panel.h"
#include "app/gui/thumbnails.h"
#include "app/gui/view_panel.h"
#include "core/mesh/bvh.h"
#include "core/mesh/surface_path.h"
#include "render/camera.h"
#include "render/offscreen_target.h"
#include "render/scene_renderer.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;
struct ImVec2;

namespace stylevo::gui {

class Viewer {
public:
  explicit Viewer(AppOptions options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // Interactive loop until the window closes, or the screenshot. Returns the process exit code.
  int run();

private:
  void createWindow(bool visible);
  BodySource initialSource() const;
  void applyDefaults(); // strokes and design of the command line, once the first body is ready

  // scene
  void syncScene();
  void fitView();
  void setView(const render::ViewPreset* preset);
  render::Viewport viewportRect() const;

  // input (viewer_input.cpp)
  void handleInput();
  void finishSketch();
  // Picks along a polyline in image pixels (origin top-left) and adds the stroke, as a mouse drag would.
  bool sketchAlong(const std::vector<float>& xy);
  std::optional<RayHit> pickSurface(float px, float py) const;
  int pickStroke(const Eigen::Vector3d& position) const;
  void handleStrokeKeys();
  // The drawing tool (Draw curves panel): keys, the snap marker under the mouse, a press and its release.
  void handleDrawingKeys();
  void updateDrawingHover(float mx, float my);
  void beginDrawingGesture(float mx, float my);
  void endDrawingGesture(float mx, float my, bool click);
  // How many cm `pixels` screen pixels span at the surface point `at` seen at viewport pixel (px, py).
  double pixelsToCm(float px, float py, const Eigen::Vector3d& at, float pixels) const;

  void drawUi();
  // The shown generation's thumbnails (grid order) on one PNG with labels (contact_sheet.h). Throws Error / InputError.
  void writeContactSheet(const std::string& path);
  int evolvingFlags() const; // header flags of the sketching panels: folded during an evolution
  void drawGridToggle();
  void frame(bool withUi);
  // The 3D viewport into sceneCache_ (width x height framebuffer pixels), redrawn only when the scene, camera, viewport
  // or render options changed since the last call: a frame where only the panels change (a run's progress) costs the
  // UI alone, which on software GL is what keeps the frame time low while evolving.
  void drawSceneCached(int width, int height);
  void showGrid(bool show);
  void updateThumbnails(int budget); // renders a few missing thumbnails of the shown population

  // screenshot harness (viewer_screenshot.cpp)
  int runScreenshot();
  bool settle(const char* what);         // polls the jobs until none is busy (5 minutes at most); false after a message
  bool settleGrid();                     // --grid: the population made and every thumbnail rendered
  bool replayClick(int cell);            // --click-cell: a left click on a grid cell through ImGui's input
  bool replayStar(int cell);             // --star: a left click on a grid cell's star toggle
  bool replayButton(const ImVec4& rect); // hover, press, release over a rectangle (screen pixels)
  bool replayDrawing();                  // --draw: left clicks in the viewport with the drawing tool on
  bool runEvolutionHeadless();           // --evolve G: start or continue the run, draw frames until G is published
  bool sessionGiven() const;             // --session names a folder with a session.json
  void uiFrame(const ImVec2* mouse, bool mouseDown); // one headless frame of the UI (optionally with the mouse)
  bool applyScreenshotMeasures();                    // --measure (and --measure-rebuild); false after printing an error
  bool settlePatternView();                          // --pattern-view: open, the pattern made and laid out
  bool replayPlaceLandmarks(); // --place-landmark, --save-landmarks: Place button, then a click on the body

  AppOptions options_;
  AppState app_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<render::SceneRenderer> renderer_;
  std::unique_ptr<render::OffscreenTarget> sceneCache_;
  std::vector<float> sceneKey_; // what the cached frame was drawn with
  // Compare mode: the pinned design's colours and curves, drawn in the right half of the viewport.
  std::unique_ptr<render::SurfacePaint> comparePaint_;
  const DesignView* comparePaintFor_ = nullptr;
  render::OrbitCamera camera_;
  render::RenderOptions renderOptions_;
  ViewSettings view_;
  bool imguiReady_ = false;
  float panelWidth_ = 420.0f;
  float statusHeight_ = 26.0f;

  BodyPanel bodyPanel_;
  ViewPanel viewPanel_;
  StrokesPanel strokesPanel_;
  DesignPanel designPanel_;
  DrawPanel drawPanel_;
  EvolutionPanel evolutionPanel_;
  ExportPanel exportPanel_;
  PopulationPanel populationPanel_;
  PatternView patternView_;
  AnatomyPanel anatomyPanel_;
  ThumbnailCache thumbnails_;
  ThumbnailCache parentThumbnails_{132, 112}; // the open design's parents (Design panel's lineage)
  // The size run: one thumbnail cache per size (each renders with the display posed on that size's body).
  SizeRunPanel sizeRunPanel_;
  std::vector<std::unique_ptr<ThumbnailCache>> sizeThumbnails_;
  std::map<const DesignView*, unsigned> sizeTextures() const;
  void restoreShownPositions(); // the renderer's surface back at what the viewport shows
  bool replaySizeRun();         // --size-run: the open design at every size, thumbnails rendered, cells logged
  bool showGrid_ = false;
  float gridWidth_ = 400.0f;

  // sketching and camera gestures
  enum class Drag { None, Orbit, Pan, Sketch, Draw } drag_ = Drag::None;
  float pressX_ = 0, pressY_ = 0, lastX_ = 0, lastY_ = 0;
  std::vector<SurfacePoint> sketchPoints_;
  std::vector<Eigen::Vector3d> sketchPositions_;
};

} // namespace stylevo::gui
