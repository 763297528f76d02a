#include "core/evolve/mutation.h"

#include "core/evolve/curve_removal.h"
#include "core/evolve/erosion.h"
#include "core/evolve/regularize.h"

#include <chrono>
#include <cstdio>

namespace stylevo {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

} // namespace

OperatorResult mutate(const WorkSurface& ws, const Design& design, const DirectionField& field, Rng& rng,
                      const MutationOptions& options, const StopToken& stop) {
  const Body& surface = ws.surface();
  ws.requireDomain();
  OperatorResult result;
  auto t = Clock::now();
  // The design's curves and the field they make (the field stored with a design may come from a file; the merge
  // test of curve removal compares panels of one conversion, so both come from the curves when there are any).
  CurveNetwork curves = design.curves;
  DesignField d = ws.fieldOf(design);
  if (curves.empty()) curves = ws.converter().toCurves(d);
  if (curves.empty()) {
    result.rejection = "the design has no curves";
    return result;
  }
  PanelSet panels = computePanels(surface, d);
  result.stages.push_back({"panels", since(t)});
  stop.throwIfStopped();

  std::string erosionText = "erode=off";
  bool regularised = false;
  std::string panelsFault; // of the last regularisation
  if (options.erosion) {
    t = Clock::now();
    const ErosionResult e = erodeRandomPanels(ws, d, panels, rng, options);
    result.stages.push_back({"erosion", since(t)});
    if (e.panels.empty()) {
      erosionText = "erode=none";
    } else {
      erosionText = "erode=" + std::to_string(e.panels.size()) + (e.panels.size() == 1 ? " panel" : " panels") +
                    ", alpha=" + fixed(e.alphas[0], 2);
      if (e.alphas.size() > 1) erosionText += "/" + fixed(e.alphas[1], 2);
      stop.throwIfStopped();
      const Regularized reg = regularize(ws, e.field);
      result.stages.push_back({"regularise erosion", reg.toCurvesSeconds + reg.toFieldSeconds});
      if (reg.curves.empty()) {
        result.description = "mutate(" + erosionText + ")";
        result.rejection = "erosion left no curves";
        return result;
      }
      curves = reg.curves;
      d = reg.field;
      panels = reg.panels;
      panelsFault = regularizedPanelsFault(reg);
      regularised = true;
    }
  }
  if (!regularised && design.field) {
    // Curve removal compares panels of curves -> field conversions: start from one.
    t = Clock::now();
    d = ws.converter().toField(curves);
    panels = computePanels(surface, d);
    result.stages.push_back({"curves to field", since(t)});
  }
  stop.throwIfStopped();

  std::string removalText = "remove=off";
  if (options.curveRemoval) {
    t = Clock::now();
    const CurveRemovalResult cr = removeCurves(ws, curves, d, panels, field, options, stop);
    result.stages.push_back({"curve removal", since(t)});
    removalText = "removed=" + std::to_string(cr.removed) + (cr.removed == 1 ? " curve " : " curves ") +
                  fixed(cr.totalLength > 0.0 ? 100.0 * cr.removedLength / cr.totalLength : 0.0, 1) + "%";
    if (cr.refused > 0) removalText += ", refused=" + std::to_string(cr.refused);
    if (cr.removed > 0) {
      curves = cr.curves;
      d = cr.field;
      regularised = false;
    }
  }
  result.description = "mutate(" + erosionText + "; " + removalText + ")";
  stop.throwIfStopped();

  if (!regularised) {
    const Regularized reg = regularize(ws, d);
    result.stages.push_back({"regularise", reg.toCurvesSeconds + reg.toFieldSeconds});
    if (reg.curves.empty()) {
      result.rejection = "regularisation left no curves";
      return result;
    }
    curves = reg.curves;
    d = reg.field;
    panels = reg.panels;
    panelsFault = regularizedPanelsFault(reg);
  }
  result.panels = panels.count();
  if (!panelsFault.empty()) {
    result.rejection = panelsFault;
    return result;
  }
  Design out;
  out.curves = std::move(curves);
  out.field = std::move(d);
  out.name = design.name.empty() ? "" : design.name + "+mutate";
  out.lineage.parents = {design.name};
  out.lineage.operators = {result.description};
  out.lineage.generation = design.lineage.generation;
  result.design = std::move(out);
  return result;
}

} // namespace stylevo
