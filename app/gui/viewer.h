#pragma once
// The desktop viewer: a GLFW window with a fixed ImGui side panel and the 3D viewport. Owns the GL renderer, the
// camera, the workspace (body, domain, solvers), the stroke history, the traced field and the open design.
// Slow work (building a body, solving the field, preparing a design, previewing a body size) runs on std::async
// jobs over immutable inputs; the UI thread picks up finished results each frame and never waits (except in
// screenshot mode).
//
// Live measurements: while a slider moves, preview jobs (at most one in flight, the newest slider values next,
// warm-started from the previous fit) return the template's positions for the new size; the viewport moves the
// body, the domain and every overlay that is a surface point (strokes, streamlines, design curves) onto them. When
// the drag ends the workspace is rebuilt, and strokes and the open design carry over to it by their barycentric
// coordinates (same connectivity), then the field is solved again.
#include "app/gui/app_options.h"
#include "app/gui/display_mesh.h"
#include "app/gui/stroke_history.h"
#include "app/gui/workspace.h"
#include "core/anatomy/body_generator.h"
#include "core/design/design.h"
#include "core/design/fitness.h"
#include "core/design/panels.h"
#include "core/streamlines/direction_field.h"
#include "core/streamlines/streamline_tracer.h"
#include "render/body_geometry.h"
#include "render/camera.h"
#include "render/scene_renderer.h"

#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace stylevo::gui {

// The traced field for one revision of the strokes.
struct FieldResult {
  std::shared_ptr<const Workspace> workspace; // the surface it was solved on (results for a replaced body are dropped)
  std::uint64_t revision = 0;
  DirectionField field;
  std::vector<SurfacePolyline> streamlines;
  double seconds = 0.0;
};

// A live preview of the body at other measurements: the template's positions for the request, and the display
// posed on them.
struct PreviewResult {
  std::shared_ptr<const Workspace> workspace; // the body it was posed for (the pose is dropped for a replaced body)
  BodyMeasurements requested;
  BodyPreview preview;
  std::optional<DisplayPose> pose; // absent when the workspace is not a body of the generator's template
  double seconds = 0.0;            // generator + pose
};

// An open design prepared for display: its field (from the file or computed from the curves) and panels.
struct DesignView {
  std::shared_ptr<const Workspace> workspace;
  std::string path;     // file, or "exemplar <name>"
  std::string exemplar; // recipe name when it is an exemplar
  Design design;
  DesignField field;
  PanelSet panels;
};

class Viewer {
public:
  explicit Viewer(AppOptions options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // Interactive loop until the window closes, or the screenshot. Returns the process exit code.
  int run();

private:
  // setup and jobs
  void createWindow(bool visible);
  void startWorkspace(const BodySource& source);
  void pollJobs(bool wait);
  void onWorkspaceReady(std::shared_ptr<const Workspace> ws);
  void requestField();
  // Live measurements: the sliders changed (preview them), the drag ended (rebuild the workspace at them).
  void onMeasurementsEdited();
  void requestRebuild();
  void onPreviewReady(PreviewResult result);
  bool liveMeasurements() const;                // the workspace is a generated body, so the sliders preview on it
  const BodyMeasurements& shownRequest() const; // the measurements the shown positions are for
  const render::MeshPose& shownSurface() const; // the work surface as shown (preview or the workspace's own)
  const BodyMeasurements* shownMeasured() const;
  void openDesign(const std::string& path);
  void openExemplar(const std::string& name);
  void openDefaultDesign();                  // --design, else the default exemplar when there is a domain
  bool openStrokes(const std::string& path); // false (and a message) when the file cannot be used
  void saveStrokes(const std::string& path);
  void loadDefaultStrokes();
  void evaluateDesignFitness();

  // scene
  void syncScene();
  void fitView();
  render::Viewport viewportRect() const;

  // input and UI
  void handleInput();
  void finishSketch();
  // Picks along a polyline in image pixels (origin top-left) and adds the stroke, as a mouse drag would.
  bool sketchAlong(const std::vector<float>& xy);
  std::optional<RayHit> pickSurface(float px, float py) const;
  int pickStroke(const Eigen::Vector3d& position) const;
  void drawUi();
  void drawBodyPanel();
  void drawViewPanel();
  void drawStrokesPanel();
  void drawDesignPanel();
  void drawStatusBar();
  void frame(bool withUi);
  void message(const std::string& text, bool error);

  int runScreenshot();
  bool applyScreenshotMeasures(); // --measure (and --measure-rebuild); false after printing an error

  AppOptions options_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<render::SceneRenderer> renderer_;
  render::OrbitCamera camera_;
  render::RenderOptions renderOptions_;
  bool imguiReady_ = false;
  float panelWidth_ = 420.0f;

  BodySource bodySource_;
  std::shared_ptr<const Workspace> workspace_;
  std::future<std::shared_ptr<const Workspace>> workspaceJob_;
  std::string workspaceStatus_;
  DisplayMesh displayMesh_;

  StrokeHistory strokes_;
  std::optional<FieldResult> field_;
  std::future<FieldResult> fieldJob_;
  std::uint64_t fieldJobRevision_ = 0;
  bool fieldWanted_ = false;
  TraceOptions traceOptions_;

  std::optional<DesignView> design_;
  std::future<DesignView> designJob_;
  bool designCarryWanted_ = false; // move the open design onto a rebuilt body of the same connectivity

  // live measurements
  std::future<PreviewResult> previewJob_;
  bool previewWanted_ = false;
  BodyFitState lastFit_;                      // where the newest fit ended: the next request starts there
  std::optional<PreviewResult> shownPreview_; // what the viewport shows instead of the workspace's own positions
  render::MeshPose workspaceSurface_;         // the work surface at the workspace's own positions
  std::optional<BodySource> pendingSource_;   // a rebuild asked for while another one runs (newest wins)
  double lastPreviewSeconds_ = 0.0;
  std::string measurementError_;
  std::optional<FitnessReport> fitness_;
  std::uint64_t fitnessRevision_ = 0;

  // what is shown
  SurfaceColoring coloring_ = SurfaceColoring::Panels;
  bool showStrokes_ = true, showStreamlines_ = true, showCurves_ = true, showBoundary_ = true, showCrosses_ = false;
  bool sketchMode_ = true;
  bool surfaceDirty_ = true, colorsDirty_ = true, overlaysDirty_ = true;
  bool poseDirty_ = false;  // upload the shown positions (preview or the workspace's own) into the renderer
  bool keepCamera_ = false; // the next surface upload keeps the camera (a rebuild at other measurements)

  // sketching and camera gestures
  enum class Drag { None, Orbit, Pan, Sketch } drag_ = Drag::None;
  float pressX_ = 0, pressY_ = 0, lastX_ = 0, lastY_ = 0;
  std::vector<SurfacePoint> sketchPoints_;
  std::vector<Eigen::Vector3d> sketchPositions_;

  // UI text fields and messages
  char bodyPathBuf_[512] = "";
  char strokesPathBuf_[512] = "";
  char designPathBuf_[512] = "";
  int garmentIndex_ = 0;
  int exemplarIndex_ = 0;
  int presetIndex_ = 1;
  std::string message_;
  bool messageIsError_ = false;
  std::chrono::steady_clock::time_point messageTime_;
};

} // namespace stylevo::gui
