#include "core/evolve/regularize.h"

#include "core/evolve/close_network.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <sstream>

namespace stylevo {

Regularized regularize(const WorkSurface& ws, const DesignField& field, const RegularizeOptions& options) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const DesignConverter& converter = ws.converter();
  const double minPanelArea = converter.fieldToCurves().options().minPanelArea;
  Regularized r;
  r.minPanelArea = minPanelArea;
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
    r.field = converter.toField(r.curves);
    r.panels = computePanels(ws.surface(), r.field);
    r.toFieldSeconds += seconds(t);
    r.smallPanels = static_cast<int>(std::count_if(r.panels.panels.begin(), r.panels.panels.end(),
                                                   [&](const Panel& p) { return p.area < minPanelArea; }));
    r.smallestArea = 0.0;
    for (const Panel& p : r.panels.panels)
      r.smallestArea = r.smallestArea == 0.0 ? p.area : std::min(r.smallestArea, p.area);
    if (r.smallPanels == 0 || r.passes == std::max(options.maxPasses, 1)) break;
    input = &r.field;
  }
  return r;
}

std::string regularizedPanelsFault(const Regularized& r) {
  const int n = r.panels.count();
  if (n == 0) return "no panels";
  if (n == 1) return "one panel (the curves cut nothing)";
  if (r.smallPanels == 0) return "";
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  if (r.smallPanels == 1)
    out << "a " << r.smallestArea << " cm^2 panel";
  else
    out << r.smallPanels << " small panels (smallest " << r.smallestArea << " cm^2)";
  out << " after " << r.passes << (r.passes == 1 ? " regularisation pass" : " regularisation passes") << ", under the "
      << r.minPanelArea << " cm^2 minimum";
  return out.str();
}

} // namespace stylevo
