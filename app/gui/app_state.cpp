#include "app/gui/app_state.h"

#include "core/evolve/crossover.h"
#include "core/evolve/mutation.h"
#include "core/evolve/rng.h"
#include "core/evolve/symmetrize.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/error.h"

#include <chrono>
#include <initializer_list>
#include <iostream>

namespace stylevo::gui {

namespace {

// The template's positions for `m` (warm-started from `start`) and the display of `ws` posed on them.
PreviewResult previewBody(std::shared_ptr<const Workspace> ws, BodyMeasurements m, BodyFitState start) {
  const auto t0 = std::chrono::steady_clock::now();
  PreviewResult r;
  r.workspace = ws;
  r.requested = m;
  r.preview = BodyGenerator::shared().preview(m, start.valid ? &start : nullptr);
  if (ws && ws->source().kind == BodySource::Kind::Generated &&
      ws->body().numVertices() == static_cast<int>(r.preview.positions.rows()))
    r.pose = poseDisplayMesh(*ws, r.preview.positions);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

} // namespace

bool sameMeasurements(const BodyMeasurements& a, const BodyMeasurements& b) {
  return a.preset == b.preset && a.height == b.height && a.chest == b.chest && a.waist == b.waist && a.hip == b.hip &&
         a.thigh == b.thigh && a.neck == b.neck && a.shoulderWidth == b.shoulderWidth && a.armLength == b.armLength &&
         a.inseam == b.inseam;
}

AppState::AppState(const AppOptions& options)
    : options_(options), jobs_([this](const std::string& text) { message(text, true); }) {
  garment = parseGarmentKind(options_.garment);
  sizeChart = defaultSizeChart(parsePreset(options_.preset));
}

void AppState::message(const std::string& text, bool error) {
  status.text = text;
  status.error = error;
  status.time = std::chrono::steady_clock::now();
  (error ? std::cerr : std::cout) << (error ? "error: " : "") << text << "\n";
}

// ---------------------------------------------------------------------------------------------------------- body

void AppState::startWorkspace(const BodySource& source) {
  bodySource = source;
  const std::string label =
      source.kind == BodySource::Kind::File ? "Loading " + source.path + " ..." : "Generating body ...";
  jobs_.submit("body", label, [this, source]() -> JobScheduler::Work {
    // A rebuild at the measurements the workspace already has (the sliders came back) has nothing to do.
    if (workspace && source.kind == BodySource::Kind::Generated &&
        workspace->source().kind == BodySource::Kind::Generated && workspace->source().garment == source.garment &&
        sameMeasurements(workspace->source().measurements, source.measurements))
      return {};
    return [this, source, previous = workspace](const CancelToken& token) -> JobScheduler::Apply {
      std::shared_ptr<const Workspace> ws = Workspace::build(source, previous);
      if (token.cancelled()) return {};
      return [this, ws] { onWorkspaceReady(ws); };
    };
  });
}

void AppState::onWorkspaceReady(std::shared_ptr<const Workspace> ws) {
  // Strokes and designs carry over only to a surface with the same connectivity.
  const bool sameSurface =
      workspace && workspace->surface().fingerprint().sameConnectivity(ws->surface().fingerprint());
  // A generated body rebuilt at other measurements keeps the camera where the designer left it.
  const bool resized = sameSurface && workspace->source().kind == BodySource::Kind::Generated &&
                       ws->source().kind == BodySource::Kind::Generated;
  workspace = std::move(ws);
  displayMesh = buildDisplayMesh(*workspace);
  workspaceSurface = render::meshPose(workspace->surface());
  if (!lastFit.valid && workspace->fit().valid) lastFit = workspace->fit();
  // A preview newer than this body (the sliders moved on while it was built) stays shown, posed on the new body.
  if (shownPreview) {
    const bool newer = liveMeasurements() &&
                       !sameMeasurements(shownPreview->requested, workspace->source().measurements) &&
                       !sameMeasurements(bodySource.measurements, workspace->source().measurements) &&
                       shownPreview->preview.positions.rows() == workspace->body().numVertices();
    if (newer) {
      shownPreview->workspace = workspace;
      shownPreview->pose = poseDisplayMesh(*workspace, shownPreview->preview.positions);
    } else {
      shownPreview.reset();
    }
  }
  if (liveMeasurements() && !sameMeasurements(bodySource.measurements, shownRequest())) requestPreview();
  sizeRun.reset(); // made for the body that was replaced
  jobs_.cancel("size-run");
  if (workspace->source().kind == BodySource::Kind::Generated &&
      workspace->source().measurements.preset != sizeChart.preset)
    sizeChart = defaultSizeChart(workspace->source().measurements.preset);
  if (!sameSurface) {
    drawing.clear();
    drawn.reset();
    jobs_.cancel("drawing");
    strokes.reset();
    field.reset();
    strokePreview.reset();
    design.reset();
    fitness.reset();
    jobs_.cancel("design");
    jobs_.cancel("operator");
  } else if (drawing.started()) {
    drawing.rebase(workspace);
  }
  if (sameSurface && design) {
    // Strokes stay as they are (barycentric on the same faces); the old streamlines stay shown until the field
    // is solved again on the new body; the design's curves move over and get their field and panels there.
    requestCarry();
  }
  dirty.keepCamera = resized;
  dirty.surface = dirty.colors = dirty.overlays = true;
  requestField();
  population.reset();
  selectedEntry.reset();
  if (populationWanted) requestExemplarPopulation();
  if (defaultsOnDomain && workspace->domain()) {
    defaultsOnDomain = false;
    if (options_.defaultStreamlines && options_.streamlinesPath.empty()) loadDefaultStrokes();
    openDefaultDesign();
  }
  if (!workspace->domainError().empty() && workspace->source().kind != BodySource::Kind::Sphere) {
    message("no garment domain: " + workspace->domainError(), true);
  } else {
    std::string t;
    for (const std::string& s : workspace->timings()) t += (t.empty() ? "" : ", ") + s;
    message("body ready: " + workspace->description() + " (" + t + ")", false);
  }
}

bool AppState::liveMeasurements() const {
  return workspace && workspace->source().kind == BodySource::Kind::Generated;
}

const BodyMeasurements& AppState::shownRequest() const {
  return shownPreview ? shownPreview->requested : workspace->source().measurements;
}

const render::MeshPose& AppState::shownSurface() const {
  return shownPreview && shownPreview->pose ? shownPreview->pose->surface : workspaceSurface;
}

const BodyMeasurements* AppState::shownMeasured() const {
  if (shownPreview) return &shownPreview->preview.measured;
  if (workspace && workspace->measured()) return &*workspace->measured();
  return nullptr;
}

void AppState::onMeasurementsEdited() {
  try {
    validateMeasurements(bodySource.measurements);
    measurementError.clear();
  } catch (const std::exception& e) {
    measurementError = e.what();
    return;
  }
  if (liveMeasurements()) requestPreview();
}

void AppState::requestRebuild() {
  BodySource src = bodySource;
  src.kind = BodySource::Kind::Generated;
  src.garment = garment;
  src.fit = lastFit;
  try {
    validateMeasurements(src.measurements);
  } catch (const std::exception& e) {
    message(e.what(), true);
    return;
  }
  startWorkspace(src); // while another build runs, this one follows it (newest wins)
}

void AppState::requestPreview() {
  jobs_.submit("preview", "Previewing ...", [this]() -> JobScheduler::Work {
    if (!liveMeasurements() || !measurementError.empty()) return {};
    return
        [this, ws = workspace, m = bodySource.measurements, fit = lastFit](const CancelToken&) -> JobScheduler::Apply {
          auto result = std::make_shared<PreviewResult>(previewBody(ws, m, fit));
          return [this, result] { onPreviewReady(std::move(*result)); };
        };
  });
}

void AppState::onPreviewReady(PreviewResult r) {
  lastPreviewSeconds = r.seconds;
  if (r.preview.fit.valid) lastFit = r.preview.fit;
  if (r.workspace != workspace || !r.pose) {
    // The body was replaced while this ran: keep its fit as the next start, preview the sliders on the new body.
    if (liveMeasurements() && !sameMeasurements(bodySource.measurements, shownRequest())) requestPreview();
    return;
  }
  if (sameMeasurements(r.requested, workspace->source().measurements)) {
    // Back at the body's own measurements: show its own positions.
    if (shownPreview) shownPreview.reset(), dirty.pose = true;
    return;
  }
  shownPreview = std::move(r);
  dirty.pose = true;
}

// ------------------------------------------------------------------------------------------- strokes and field

namespace {

// A warm start for an edit's field: the first of `fields` solved on `ws` (nullptr: none).
std::shared_ptr<const DirectionField> warmStart(const std::shared_ptr<const Workspace>& ws,
                                                std::initializer_list<const std::optional<FieldResult>*> fields) {
  for (const std::optional<FieldResult>* r : fields)
    if (*r && (*r)->workspace == ws) return std::make_shared<const DirectionField>((*r)->field);
  return nullptr;
}

} // namespace

void AppState::requestField() {
  jobs_.submit(
      "field", "Solving the field ...",
      [this]() -> JobScheduler::Work {
        if (!workspace) return {};
        return [this, ws = workspace, set = strokes.strokes(), revision = strokes.revision(),
                // A finished stroke starts from its preview; other edits (undo, delete, a loaded set) solve anew.
                trace = traceOptions,
                previous = warmStart(workspace, {&strokePreview})](const CancelToken&) -> JobScheduler::Apply {
          auto result = std::make_shared<FieldResult>(solveField(ws, set, revision, trace, previous.get()));
          return [this, result] {
            if (result->workspace != workspace) return;
            field = std::move(*result);
            if (!sketching_) strokePreview.reset();
            dirty.overlays = true;
            evaluateDesignFitness();
          };
        };
      },
      JobScheduler::Running::Keep, {"body"});
}

void AppState::previewStroke(const std::vector<SurfacePoint>& points) {
  if (!workspace || points.size() < 2) return;
  sketching_ = true;
  jobs_.submit("stroke-preview", "Previewing the stroke ...",
               [this, points]() -> JobScheduler::Work {
                 if (!workspace || !sketching_) return {};
                 return [this, ws = workspace, set = strokes.strokes(), revision = strokes.revision(), points,
                         trace = traceOptions, previous = warmStart(workspace, {&strokePreview, &field})](
                            const CancelToken&) -> JobScheduler::Apply {
                   StrokeSet withStroke = set;
                   try {
                     AnchorStroke stroke = strokeFromPoints(ws->tracer(), points);
                     if (!stroke.segments.empty()) withStroke.strokes.push_back(std::move(stroke));
                   } catch (const Error&) {
                     return {}; // the points picked so far are not a stroke yet (e.g. all coincident)
                   }
                   auto result =
                       std::make_shared<FieldResult>(solveField(ws, withStroke, revision, trace, previous.get()));
                   return [this, result] {
                     if (result->workspace != workspace || !sketching_) return;
                     strokePreview = std::move(*result);
                     dirty.overlays = true;
                   };
                 };
               },
               JobScheduler::Running::Keep, {"body"});
}

void AppState::endStrokePreview(bool added) {
  sketching_ = false;
  jobs_.cancel("stroke-preview");
  if (!added && strokePreview) strokePreview.reset(), dirty.overlays = true;
}

void AppState::strokesEdited() {
  requestField();
  dirty.overlays = true;
}

bool AppState::openStrokes(const std::string& path) {
  if (!workspace) return false;
  try {
    StrokeSet set = readStrokes(path, workspace->surface());
    const size_t n = set.strokes.size();
    strokes.replace(std::move(set));
    strokesEdited();
    message(path + ": " + std::to_string(n) + " strokes", false);
    return true;
  } catch (const std::exception& e) {
    message(e.what(), true);
    return false;
  }
}

void AppState::saveStrokes(const std::string& path) {
  if (!workspace) return;
  try {
    writeStrokes(path, workspace->surface(), strokes.strokes());
    message("saved " + std::to_string(strokes.count()) + " strokes to " + path, false);
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

void AppState::loadDefaultStrokes() {
  if (!workspace) return;
  if (!workspace->domain()) {
    message("default streamlines need a garment domain: " + workspace->domainError(), true);
    return;
  }
  try {
    // The stored assets/streamlines/default.json when it matches the domain, else rebuilt from the anatomy.
    StrokeSet set = workspace->work().defaultStrokes();
    const size_t n = set.strokes.size();
    strokes.replace(std::move(set));
    strokesEdited();
    message("default streamlines: " + std::to_string(n) + " strokes", false);
  } catch (const std::exception& e) {
    message(std::string("default streamlines: ") + e.what(), true);
  }
}

// ------------------------------------------------------------------------------------------------------- design

void AppState::openDesign(const std::string& path) {
  jobs_.submit("design", "Opening " + path + " ...",
               [this, path]() -> JobScheduler::Work {
                 if (!workspace) return {};
                 return [this, ws = workspace, path](const CancelToken&) -> JobScheduler::Apply {
                   auto view = std::make_shared<DesignView>(prepareDesign(ws, path));
                   return [this, view] { onDesignReady(std::move(*view), false); };
                 };
               },
               JobScheduler::Running::Cancel, {"body"});
}

void AppState::openExemplar(const std::string& name) {
  jobs_.submit("design", "Preparing exemplar " + name + " ...",
               [this, name]() -> JobScheduler::Work {
                 if (!workspace) return {};
                 return [this, ws = workspace, name](const CancelToken&) -> JobScheduler::Apply {
                   auto view = std::make_shared<DesignView>(prepareExemplar(ws, name));
                   return [this, view] { onDesignReady(std::move(*view), false); };
                 };
               },
               JobScheduler::Running::Cancel, {"body"});
}

void AppState::requestCarry() {
  jobs_.submit("design", "Moving the design to the new body ...",
               [this]() -> JobScheduler::Work {
                 if (!design || !workspace || design->workspace == workspace) return {};
                 return [this, ws = workspace, d = design->design, path = design->path,
                         exemplar = design->exemplar](const CancelToken&) -> JobScheduler::Apply {
                   auto view = std::make_shared<DesignView>(carryDesign(ws, d, path, exemplar));
                   return [this, view] { onDesignReady(std::move(*view), true); };
                 };
               },
               JobScheduler::Running::Keep, {"body"});
}

void AppState::onDesignReady(DesignView view, bool carried) {
  if (!carried) selectedEntry.reset();
  if (view.workspace == workspace) {
    design = std::move(view);
    dirty.colors = dirty.overlays = true;
    evaluateDesignFitness();
    if (!carried)
      message("design " + design->path + ": " + std::to_string(design->design.curves.numCurves()) + " curves, " +
                  std::to_string(design->panels.count()) + " panels",
              false);
    return;
  }
  // Opened on a body that was rebuilt meanwhile: with the same connectivity it is shown now and moves to the new
  // body next; otherwise it is dropped.
  if (!workspace || !view.workspace->surface().fingerprint().sameConnectivity(workspace->surface().fingerprint())) {
    message(view.path + ": the body changed while it was opened", true);
    return;
  }
  design = std::move(view);
  fitness.reset();
  dirty.colors = dirty.overlays = true;
  requestCarry();
}

void AppState::openDefaultDesign() {
  if (!options_.designPath.empty())
    openDesign(options_.designPath);
  else if (options_.defaultDesign && workspace && workspace->domain())
    openExemplar(options_.exemplar);
}

void AppState::requestExemplarPopulation() {
  populationWanted = true;
  jobs_.submit("population", "Preparing the exemplars ...",
               [this]() -> JobScheduler::Work {
                 if (!workspace || !workspace->domain()) return {};
                 std::shared_ptr<const DirectionField> f;
                 if (field && field->workspace == workspace) f = std::make_shared<DirectionField>(field->field);
                 return [this, ws = workspace, f](const CancelToken&) -> JobScheduler::Apply {
                   auto errors = std::make_shared<std::vector<std::string>>();
                   auto pop = std::make_shared<Population>(exemplarPopulation(ws, f.get(), errors.get()));
                   return [this, pop, errors] {
                     if (pop->workspace != workspace || evolution.active()) return; // the run's grid is shown
                     population = std::move(*pop);
                     // The field may have landed while the exemplars were made.
                     if (field && field->workspace == workspace) rescore(*population, field->field);
                     for (const std::string& e : *errors) message("exemplar " + e, true);
                   };
                 };
               },
               JobScheduler::Running::Cancel, {"body", "field"});
}

void AppState::showPopulationDesign(size_t entry) {
  if (!population || entry >= population->entries.size() || population->workspace != workspace) return;
  jobs_.cancel("design");
  selectedEntry = population->entries[entry].view;
  design = *selectedEntry;
  dirty.colors = dirty.overlays = true;
  evaluateDesignFitness();
  message("showing " + population->entries[entry].label + " of " + population->title, false);
}

void AppState::runOperator(OperatorKind kind, std::uint64_t seed, const std::string& partner) {
  const char* names[] = {"Crossover", "Mutation", "Symmetrisation"};
  jobs_.submit("operator", std::string(names[static_cast<int>(kind)]) + " ...",
               [this, kind, seed, partner]() -> JobScheduler::Work {
                 if (!workspace || !design || design->workspace != workspace) {
                   message("operators need an open design on this body", true);
                   return {};
                 }
                 if (!workspace->domain()) {
                   message("operators need a garment domain: " + workspace->domainError(), true);
                   return {};
                 }
                 if (kind != OperatorKind::Crossover && !(field && field->workspace == workspace)) {
                   message("mutation and symmetrisation need the streamline field: wait for it to be solved", true);
                   return {};
                 }
                 std::shared_ptr<const DirectionField> f;
                 if (field && field->workspace == workspace) f = std::make_shared<DirectionField>(field->field);
                 auto before = std::make_shared<DesignView>(*design);
                 return [this, ws = workspace, kind, seed, partner, f,
                         before](const CancelToken& token) -> JobScheduler::Apply {
                   const StopToken stop(token.flag());
                   auto outcome = std::make_shared<OperatorOutcome>();
                   outcome->kind = kind;
                   outcome->panelsBefore = before->panels.count();
                   if (f) outcome->fBefore = ws->work().score(*f, before->design.curves).F;
                   Design a = before->design;
                   a.field = before->field;
                   if (a.name.empty()) a.name = before->exemplar.empty() ? "design" : before->exemplar;
                   Rng rng(seed);
                   OperatorResult r;
                   try {
                     switch (kind) {
                     case OperatorKind::Crossover: {
                       DesignView b = prepareExemplar(ws, partner);
                       Design bd = b.design;
                       bd.field = b.field;
                       if (bd.name.empty()) bd.name = partner;
                       r = crossover(ws->work(), a, bd, rng, {}, stop);
                       break;
                     }
                     case OperatorKind::Mutation:
                       r = mutate(ws->work(), a, *f, rng, {}, stop);
                       break;
                     case OperatorKind::Symmetrisation:
                       r = symmetrize(ws->work(), a, *f, {}, stop);
                       break;
                     }
                   } catch (const Cancelled&) {
                     return {};
                   }
                   outcome->description = r.description;
                   outcome->rejection = r.rejection;
                   outcome->seconds = r.seconds();
                   outcome->panelsAfter = r.panels;
                   std::shared_ptr<DesignView> after;
                   if (r.design) {
                     Design d = std::move(*r.design);
                     if (d.name.empty()) d.name = a.name + "'";
                     after = std::make_shared<DesignView>(finishDesign(ws, std::move(d), r.description));
                     outcome->panelsAfter = after->panels.count();
                     if (f) outcome->fAfter = ws->work().score(*f, after->design.curves).F;
                   }
                   outcome->before = *before;
                   return [this, ws, outcome, after] {
                     if (ws != workspace) return;
                     if (after) {
                       selectedEntry.reset();
                       design = std::move(*after);
                       dirty.colors = dirty.overlays = true;
                       evaluateDesignFitness();
                       message(outcome->description + ": " + std::to_string(outcome->panelsAfter) + " panels", false);
                     } else {
                       message(outcome->description + " made no design: " + outcome->rejection, true);
                     }
                     lastOperator = std::move(*outcome);
                   };
                 };
               },
               JobScheduler::Running::Cancel, {"body", "design"});
}

void AppState::undoOperator() {
  if (!lastOperator || !lastOperator->before || lastOperator->before->workspace != workspace) return;
  design = std::move(*lastOperator->before);
  lastOperator.reset();
  selectedEntry.reset();
  dirty.colors = dirty.overlays = true;
  evaluateDesignFitness();
}

void AppState::closeDesign() {
  selectedEntry.reset();
  jobs_.cancel("design");
  design.reset();
  fitness.reset();
  dirty.colors = dirty.overlays = true;
}

void AppState::evaluateDesignFitness() {
  fitness.reset();
  if (!design || !field || !workspace || design->workspace != workspace) return;
  // A field solved from no strokes (the first solve, before the default streamlines arrive, or after Clear) has no
  // direction to score against: F stays unset instead of an error message on every such solve.
  if (field->field.magnitudes.size() == 0 || field->field.magnitudes.maxCoeff() <= 0.0) return;
  try {
    // Left / right F against the body's fitted sagittal plane (the work surface's fitness options).
    fitness = workspace->work().score(field->field, design->design.curves);
  } catch (const std::exception& e) {
    message(std::string("fitness: ") + e.what(), true);
  }
}

} // namespace stylevo::gui
