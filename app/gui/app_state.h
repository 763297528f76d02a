#pragma once
// What the app works on, apart from the window: the workspace (body, domain, solvers) and its display mesh, the
// stroke history, the traced field, the open design and its fitness, the live measurement preview, the job
// scheduler that prepares all of them off the UI thread, and the status message. Panels edit it through its
// actions; the scene builder reads it and the `SceneDirty` flags it sets ("write, then mark dirty").
//
// Lanes of the scheduler: "body" (build a workspace), "field" (solve and trace, after "body"), "design" (open or
// carry a design, after "body"), "preview" (the body at other measurements), "stroke-preview" (the field of the
// stroke being drawn), "operator" (crossover / mutation / symmetrisation on the open design). Results for a workspace
// that was replaced meanwhile are dropped or carried.
//
// Live measurements: while a slider moves, preview jobs (one in flight, the newest values next, warm-started from
// the previous fit) return the template's positions for the new size; the viewport moves the body, the domain and
// every overlay that is a surface point onto them. When the drag ends the workspace is rebuilt, and strokes and the
// open design carry over by their barycentric coordinates (same connectivity), then the field is solved again.
#include "app/gui/app_options.h"
#include "app/gui/curve_drawing.h"
#include "app/gui/design_view.h"
#include "app/gui/display_mesh.h"
#include "app/gui/evolution_state.h"
#include "app/gui/job_scheduler.h"
#include "app/gui/population.h"
#include "app/gui/stroke_history.h"
#include "app/gui/workspace.h"
#include "core/anatomy/body_generator.h"
#include "core/anatomy/size_chart.h"
#include "core/design/fitness.h"
#include "render/body_geometry.h"

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace stylevo::gui {

// A live preview of the body at other measurements: the template's positions for the request, and the display
// posed on them.
struct PreviewResult {
  std::shared_ptr<const Workspace> workspace; // the body it was posed for (the pose is dropped for a replaced body)
  BodyMeasurements requested;
  BodyPreview preview;
  std::optional<DisplayPose> pose; // absent when the workspace is not a body of the generator's template
  double seconds = 0.0;            // generator + pose
};

// The evolution operators a designer can try by hand on the open design (paper §4).
enum class OperatorKind { Crossover, Mutation, Symmetrisation };

// What the last operator did: before / after, what it chose, or why it made nothing.
struct OperatorOutcome {
  OperatorKind kind = OperatorKind::Mutation;
  std::string description; // the operator and its random choices
  std::string rejection;   // empty on success
  std::optional<double> fBefore, fAfter;
  int panelsBefore = 0, panelsAfter = 0;
  double seconds = 0.0;
  std::optional<DesignView> before; // to go back to
};

// What the scene builder must upload again.
struct SceneDirty {
  bool surface = true;     // a new workspace: geometry, occlusion
  bool colors = true;      // panel colours / field scalars
  bool overlays = true;    // line layers
  bool pose = false;       // the shown positions (preview or the workspace's own)
  bool keepCamera = false; // the next surface upload keeps the camera (a rebuild at other measurements)
};

struct StatusMessage {
  std::string text;
  bool error = false;
  std::chrono::steady_clock::time_point time;
};

class AppState {
public:
  explicit AppState(const AppOptions& options);
  AppState(const AppState&) = delete;
  AppState& operator=(const AppState&) = delete;

  // --- jobs
  JobScheduler& jobs() { return jobs_; }
  // The one busy test: a job running or pending (the screenshot harness waits for it to be false).
  bool busy() const { return jobs_.busy(); }
  // Once a frame, on the UI thread: applies finished jobs, starts pending ones. Never blocks.
  void poll() {
    jobs_.poll();
    pollEvolution();
  }

  // --- body
  void startWorkspace(const BodySource& source);
  // Live measurements: the sliders changed (preview them), the drag ended (rebuild the workspace at them).
  void onMeasurementsEdited();
  void requestRebuild();
  bool liveMeasurements() const; // the workspace is a generated body, so the sliders preview on it
  const BodyMeasurements& shownRequest() const;
  const render::MeshPose& shownSurface() const; // the work surface as shown (preview or the workspace's own)
  const BodyMeasurements* shownMeasured() const;

  // --- strokes and field
  void requestField();
  bool openStrokes(const std::string& path); // false (and a message) when the file cannot be used
  void saveStrokes(const std::string& path);
  void loadDefaultStrokes();
  // Edits of the stroke history that change the field.
  void strokesEdited();
  // While a stroke is drawn: the field and streamlines of the strokes plus the partial stroke through `points`,
  // solved in the background ("stroke-preview" lane: one in flight, the newest points next; DirectionFieldSolver::
  // solveEdit from the shown field) into strokePreview, which the viewport shows instead of `field`.
  void previewStroke(const std::vector<SurfacePoint>& points);
  // The drag ended: pending previews are dropped; the last one stays shown until the field of the finished stroke
  // arrives (`added`), or goes now (the stroke was not added).
  void endStrokePreview(bool added);

  // --- design
  void openDesign(const std::string& path);
  void openExemplar(const std::string& name);
  void openDefaultDesign(); // --design, else the default exemplar when there is a domain
  void closeDesign();
  // Runs an operator on the open design as a background job ("operator" lane); the result (regularised, with its
  // lineage) becomes the open design and `lastOperator` holds before / after. Crossover takes the exemplar
  // `partner` as B. `seed` seeds the operator's generator (same seed, same result).
  void runOperator(OperatorKind kind, std::uint64_t seed, const std::string& partner = "");
  void undoOperator(); // back to the design before the last operator
  void evaluateDesignFitness();

  // --- drawing tool (app_state_drawing.cpp): the designer's own styling curves, as the open design
  // Starts a drawing on the current body: from the open design's curves, or empty.
  void startDrawing(bool fromOpenDesign);
  // After every edit of `drawing`: its network becomes the open design ("drawing" lane, newest wins): field from the
  // curves, panels, F; `drawn` summarises it.
  void drawingEdited();
  // Writes the drawn design (curves; F when scored) as a design file; false (and a message) when it cannot.
  bool saveDrawing(const std::string& path);

  // --- size run (app_state_sizes.cpp): the open design on the generated body at every size of `sizeChart`
  // Builds each size's body in the "size-run" lane (a few seconds each), carries the design and the strokes there
  // (core/work/size_run.h) and re-scores F; `sizeRun` holds the results. Needs a generated body and an open design.
  void runSizes();
  bool openSizeChart(const std::string& path); // false (and a message naming the file) when it cannot be used
  bool saveSizeChart(const std::string& path);

  // --- population (the grid): the ten exemplars for now, re-made on every new body and re-scored with the field
  void requestExemplarPopulation();
  void showPopulationDesign(size_t entry); // opens an entry of the population in the viewport

  // --- evolution (app_state_evolution.cpp): one run at a time, its engine on worker threads, never waited for
  // A new run from `evolutionSettings` on the current body and streamline field, into a new session folder.
  void startEvolution();
  // Opens a session folder (made by the app or `stylevo-cli evolve`): builds its body when it is not the current one,
  // loads its streamlines and every generation; paused at its last one (continueEvolution goes on).
  void openSession(const std::string& dir);
  void pauseEvolution();      // after the generation in flight
  void continueEvolution();   // start again (up to evolutionSettings.generations; further when it was reached)
  void stepEvolution();       // one generation, then paused
  void stopEvolution();       // drops the generation in flight and ends the run (the session stays on disk)
  void showGeneration(int g); // the grid shows generation g; -1 follows the newest
  // Runs up to generation g: the open run (or the session being opened) goes on to g; without one a new run starts
  // from evolutionSettings once the body and field are ready.
  void evolveTo(int g);
  // Shows the design `id` of the run (any generation, e.g. a parent in the lineage): the grid moves to its generation
  // and the viewport opens it once that generation is prepared.
  void goToDesign(const std::string& id);
  // The parents of the open design (a design of the run), prepared in the "lineage" lane for their thumbnails; called
  // from pollEvolution whenever the open design's parents are not the ones prepared.
  void requestLineage();
  void toggleFavourite(const std::string& id);
  void toggleBan(const std::string& id);
  // Once a frame (from poll): copies the engine's snapshots and progress, prepares the shown generation's grid.
  void pollEvolution();

  void message(const std::string& text, bool error);

  // --- state (read by panels and the scene builder; edited through the actions above)
  const AppOptions& options() const { return options_; }
  std::shared_ptr<const Workspace> workspace;
  BodySource bodySource; // the body the panel edits (its measurements follow the sliders)
  DisplayMesh displayMesh;
  render::MeshPose workspaceSurface; // the work surface at the workspace's own positions
  StrokeHistory strokes;
  TraceOptions traceOptions;
  std::optional<FieldResult> field;
  std::optional<FieldResult> strokePreview; // the field of the stroke being drawn (see previewStroke)
  std::optional<DesignView> design;
  std::optional<FitnessReport> fitness;
  std::optional<PreviewResult> shownPreview; // what the viewport shows instead of the workspace's own positions
  BodyFitState lastFit;                      // where the newest fit ended: the next request starts there
  double lastPreviewSeconds = 0.0;
  std::string measurementError;
  std::optional<OperatorOutcome> lastOperator;
  std::optional<Population> population;
  std::optional<Population> lineage; // the open design's parents (title: the design's id), see requestLineage
  bool populationWanted = false;     // re-make the exemplar population on a new body
  // The next workspace with a domain gets the default streamlines and design (a loaded body whose anatomy the
  // Anatomy panel completed: the command line's defaults could not be applied to it without one).
  bool defaultsOnDomain = false;
  std::shared_ptr<const DesignView> selectedEntry; // the population entry shown in the viewport, if any
  // Compare mode: the pinned design beside the open one, in split viewports with a shared camera.
  std::shared_ptr<const DesignView> compared;
  bool compare = false;
  GarmentKind garment = GarmentKind::FullSuit;
  // One size of a size run: its body, the design there (field, panels), F, and the display posed on that body.
  struct SizeRunEntry {
    SizeChart::Size size;
    std::shared_ptr<const Workspace> workspace;
    std::shared_ptr<const DesignView> view;
    FitnessReport fitness;
    DisplayPose pose;
    double seconds = 0.0; // body build + carry + score
  };
  struct SizeRun {
    std::shared_ptr<const Workspace> base; // the body the design was made on
    std::string design;                    // the design's name or path
    std::vector<SizeRunEntry> entries;
  };
  SizeChart sizeChart = defaultSizeChart(BodyPreset::Male);
  std::optional<SizeRun> sizeRun;
  CurveDrawing drawing;
  // What the drawing's network is, for the Draw panel: counts of the revision last made into the open design.
  struct DrawnSummary {
    std::uint64_t revision = 0;
    int curves = 0, junctions = 0, freeEnds = 0, boundaryEnds = 0, panels = 0;
  };
  std::optional<DrawnSummary> drawn;
  EvolutionSettings evolutionSettings;
  EvolutionRun evolution;
  SceneDirty dirty;
  StatusMessage status;

private:
  void onWorkspaceReady(std::shared_ptr<const Workspace> ws);
  void onPreviewReady(PreviewResult result);
  void onDesignReady(DesignView view, bool carried);
  void requestPreview();
  void requestCarry();
  void requestGenerationPopulation(int g);
  void endEvolution(const std::string& why); // hands the engine to a worker to be joined there
  void toggleSteering(const std::string& id, bool favourite);
  std::string lineageFor_;         // the design whose parents are in `lineage` or being prepared
  int pendingEvolveTo_ = -1;       // evolveTo's target until a run exists
  std::string pendingSelect_;      // goToDesign's id until its generation's grid is ready
  bool showBestOnArrival_ = false; // an opened session shows its best design when its grid is ready

  AppOptions options_;
  JobScheduler jobs_;
  bool sketching_ = false; // between the first previewStroke and endStrokePreview
};

bool sameMeasurements(const BodyMeasurements& a, const BodyMeasurements& b);

} // namespace stylevo::gui
