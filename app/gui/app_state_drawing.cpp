// AppState's drawing-tool actions: the designer's own styling curves become the open design (panels and F after
// every edit, in the background) and can be saved as a design file, e.g. to be an exemplar of a run.
#include "app/gui/app_state.h"

#include "core/design/design_io.h"
#include "core/util/error.h"

namespace stylevo::gui {

namespace {
constexpr const char* kDrawnLabel = "drawn design";
}

void AppState::startDrawing(bool fromOpenDesign) {
  if (!workspace || !workspace->domain()) {
    message("drawing: this body has no garment domain to draw on", true);
    return;
  }
  const bool fromDesign = fromOpenDesign && design && design->workspace == workspace;
  drawing.begin(workspace, fromDesign ? &design->design.curves : nullptr);
  drawing.active = true;
  drawn.reset();
  dirty.overlays = true;
  drawingEdited();
}

void AppState::drawingEdited() {
  dirty.overlays = true;
  if (!drawing.started()) return;
  jobs_.submit("drawing", "Making panels of the drawing ...",
               [this]() -> JobScheduler::Work {
                 if (!drawing.started() || drawing.workspace() != workspace) return {};
                 return [this, ws = workspace, sketch = drawing.sketch(),
                         revision = drawing.revision()](const CancelToken& cancel) -> JobScheduler::Apply {
                   auto summary = std::make_shared<DrawnSummary>();
                   summary->revision = revision;
                   Design d;
                   d.name = "drawn";
                   d.curves = sketchNetwork(ws->surface(), sketch);
                   summary->curves = d.curves.numCurves();
                   summary->junctions = d.curves.numJunctions();
                   summary->freeEnds = d.curves.numTerminals();
                   summary->boundaryEnds = d.curves.count(CurveNodeKind::Boundary);
                   std::shared_ptr<DesignView> view;
                   if (!d.curves.empty() && !cancel.cancelled()) {
                     view = std::make_shared<DesignView>(finishDesign(ws, std::move(d), kDrawnLabel));
                     summary->panels = view->panels.count();
                   }
                   return [this, ws, summary, view] {
                     if (ws != workspace || !drawing.started()) return;
                     drawn = *summary;
                     if (view) {
                       selectedEntry.reset();
                       design = std::move(*view);
                       dirty.colors = dirty.overlays = true;
                       evaluateDesignFitness();
                     } else if (design && design->path == kDrawnLabel) {
                       closeDesign(); // every drawn curve deleted
                     }
                   };
                 };
               },
               JobScheduler::Running::Cancel, {"body"});
}

bool AppState::saveDrawing(const std::string& path) {
  if (path.empty()) {
    message("drawing: no file name to save it to", true);
    return false;
  }
  if (!drawing.started() || drawing.workspace() != workspace) {
    message("drawing: nothing drawn on this body", true);
    return false;
  }
  Design d;
  d.name = "drawn";
  d.curves = drawing.network();
  if (d.curves.empty()) {
    message("drawing: no curve with two points to save", true);
    return false;
  }
  // F when the open design is this very drawing, scored.
  if (drawn && drawn->revision == drawing.revision() && design && design->path == kDrawnLabel && fitness)
    d.fitness = fitness->F;
  try {
    writeDesign(path, d, workspace->surface());
  } catch (const std::exception& e) {
    message(std::string("drawing: ") + e.what(), true);
    return false;
  }
  message("drawing saved to " + path + ": " + std::to_string(d.curves.numCurves()) + " curves, " +
              std::to_string(d.curves.numJunctions()) + " junctions",
          false);
  return true;
}

} // namespace stylevo::gui
