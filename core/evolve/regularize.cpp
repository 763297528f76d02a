#include "core/evolve/regularize.h"

#include <chrono>

namespace stylevo {

Regularized regularize(const WorkSurface& ws, const DesignField& field) {
  using Clock = std::chrono::steady_clock;
  Regularized r;
  auto t0 = Clock::now();
  r.curves = ws.converter().toCurves(field);
  auto t1 = Clock::now();
  r.toCurvesSeconds = std::chrono::duration<double>(t1 - t0).count();
  if (r.curves.empty()) return r;
  r.field = ws.converter().toField(r.curves);
  r.panels = computePanels(ws.surface(), r.field);
  r.toFieldSeconds = std::chrono::duration<double>(Clock::now() - t1).count();
  return r;
}

} // namespace stylevo
