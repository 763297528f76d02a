#include "core/evolve/regularize.h"

#include "core/evolve/close_network.h"

#include <algorithm>
#include <chrono>

namespace stylevo {

Regularized regularize(const WorkSurface& ws, const DesignField& field, const RegularizeOptions& options) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const DesignConverter& converter = ws.converter();
  const double minPanelArea = converter.fieldToCurves().options().minPanelArea;
  Regularized r;
  const DesignField* input = &field;
  for (r.passes = 1; r.passes <= std::max(options.maxPasses, 1); ++r.passes) {
    auto t = Clock::now();
    r.curves = converter.toCurves(*input);
    if (options.closeNetwork && r.curves.numTerminals() > 0) {
      ClosedNetwork closed = removeOpenCurves(ws.surface(), r.curves, converter.fieldToCurves().options().graph);
      r.removedOpenCurves += closed.removedCurves;
      r.curves = std::move(closed.curves);
    }
    r.toCurvesSeconds += seconds(t);
    if (r.curves.empty()) {
      r.field.resize(0);
      r.panels = PanelSet{};
      return r;
    }
    t = Clock::now();
    Eigen::VectorXi components; // the field's positive components, from its scaling: no second flood fill
    r.field = converter.toField(r.curves, &components);
    r.panels = computePanels(ws.surface(), r.field, components);
    r.toFieldSeconds += seconds(t);
    const bool small = std::any_of(r.panels.panels.begin(), r.panels.panels.end(),
                                   [&](const Panel& p) { return p.area < minPanelArea; });
    if (!small || r.passes == std::max(options.maxPasses, 1)) break;
    input = &r.field;
  }
  return r;
}

} // namespace stylevo
