#include "app/gui/design_view.h"

#include "core/design/design_io.h"
#include "core/evolve/evolution_run.h"
#include "core/util/error.h"

#include <chrono>

namespace stylevo::gui {

DesignView finishDesign(std::shared_ptr<const Workspace> ws, Design design, const std::string& label) {
  DesignView view;
  view.workspace = ws;
  view.path = label;
  view.design = std::move(design);
  const Body& surface = ws->surface();
  const bool ownField = view.design.field && view.design.field->size() == surface.numVertices();
  if (!ownField && view.design.curves.empty()) throw InputError(label, "the design has no curves and no field");
  // The work surface's converter: the design-field heat options the CLI and the operators use.
  view.field = ws->work().fieldOf(view.design);
  view.panels = computePanels(surface, view.field);
  return view;
}

DesignView prepareDesign(std::shared_ptr<const Workspace> ws, const std::string& path) {
  return finishDesign(ws, readDesign(path, ws->surface()), path);
}

DesignView prepareExemplar(std::shared_ptr<const Workspace> ws, const std::string& name) {
  if (!ws->domain()) throw Error("exemplar " + name + ": needs a garment domain (" + ws->domainError() + ")");
  DesignView view = finishDesign(ws, exemplarDesign(ws->work(), name), "exemplar " + name);
  view.exemplar = name;
  return view;
}

DesignView carryDesign(std::shared_ptr<const Workspace> ws, Design design, std::string label, std::string exemplar) {
  if (!design.curves.empty()) design.field.reset();
  DesignView view = finishDesign(ws, std::move(design), label);
  view.exemplar = std::move(exemplar);
  return view;
}

FieldResult solveField(std::shared_ptr<const Workspace> ws, const StrokeSet& strokes, std::uint64_t revision,
                       const TraceOptions& trace) {
  const auto t0 = std::chrono::steady_clock::now();
  FieldResult r;
  r.workspace = ws;
  r.revision = revision;
  r.field = ws->work().solveField(strokes);
  if (!strokes.strokes.empty()) r.streamlines = traceStreamlines(ws->surface(), r.field, trace);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

} // namespace stylevo::gui
