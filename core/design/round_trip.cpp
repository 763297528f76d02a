#include "core/design/round_trip.h"

#include <chrono>

namespace stylevo {

DesignConverter::DesignConverter(const Body& body, CurvesToFieldOptions toField, FieldToCurvesOptions toCurves)
    : body_(body), toFieldOptions_(std::move(toField)), solver_(body, designFieldHeatOptions()),
      fieldToCurves_(body, std::move(toCurves)) {}

RoundTripResult runRoundTrips(const DesignConverter& converter, const CurveNetwork& original, int rounds,
                              const std::function<void(const RoundTripStep&)>& onStep,
                              const PanelOptions& panelOptions) {
  using Clock = std::chrono::steady_clock;
  RoundTripResult result;
  const Body& body = converter.body();
  CurveNetwork current = original;
  auto t0 = Clock::now();
  DesignField field = converter.toField(current);
  double toFieldSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
  result.panelsBefore = computePanels(body, field, panelOptions).count();
  for (int r = 1; r <= rounds; ++r) {
    RoundTripStep step;
    step.round = r;
    step.toFieldSeconds = toFieldSeconds;
    auto t1 = Clock::now();
    current = converter.toCurves(field);
    step.toCurvesSeconds = std::chrono::duration<double>(Clock::now() - t1).count();
    step.drift = curveDistance(body, current, original);
    step.junctions = current.numJunctions();
    if (current.empty()) {
      step.panels = 0;
      result.steps.push_back(step);
      if (onStep) onStep(result.steps.back());
      break;
    }
    auto t2 = Clock::now();
    field = converter.toField(current);
    toFieldSeconds = std::chrono::duration<double>(Clock::now() - t2).count();
    step.panels = computePanels(body, field, panelOptions).count();
    step.curves = current; // for onStep; kept only in the last step
    result.steps.push_back(std::move(step));
    if (onStep) onStep(result.steps.back());
    if (r < rounds) result.steps.back().curves = CurveNetwork{};
  }
  return result;
}

} // namespace stylevo
