#pragma once
// Repeated curves -> field -> curves conversion (paper Fig. 7): the drift of the curves from the original after
// each round trip, the panel count and the time of each conversion. Used by stylevo-cli convert, the
// conversion benchmark and the exemplar tests.
#include "core/design/curves_to_field.h"
#include "core/design/field_to_curves.h"
#include "core/design/panels.h"

#include <functional>

namespace stylevo {

// Both conversions on one body, sharing the heat factorisation, the BVH and the path tracer.
class DesignConverter {
public:
  explicit DesignConverter(const Body& body, CurvesToFieldOptions toField = {}, FieldToCurvesOptions toCurves = {});
  DesignConverter(const DesignConverter&) = delete;
  DesignConverter& operator=(const DesignConverter&) = delete;

  // components: the field's positive components when non-null (for computePanels).
  DesignField toField(const CurveNetwork& curves, Eigen::VectorXi* components = nullptr) const {
    return curvesToField(solver_, curves, toFieldOptions_, nullptr, components);
  }
  CurveNetwork toCurves(const DesignField& field) const { return fieldToCurves_.convert(field).curves; }
  // Panels of a network through its design field.
  PanelSet panels(const CurveNetwork& curves) const { return computePanels(body_, toField(curves)); }
  const Body& body() const { return body_; }
  const HeatGeodesicSolver& heatSolver() const { return solver_; }
  const FieldToCurves& fieldToCurves() const { return fieldToCurves_; }

private:
  const Body& body_;
  CurvesToFieldOptions toFieldOptions_;
  HeatGeodesicSolver solver_;
  FieldToCurves fieldToCurves_;
};

struct RoundTripStep {
  int round = 0;       // 1-based
  CurveDistance drift; // from the curves after this round to the original curves (cm)
  int panels = 0;      // panels of the design field made from the curves after this round
  int junctions = 0;
  double toFieldSeconds = 0.0, toCurvesSeconds = 0.0;
  CurveNetwork curves; // the curves after this round
};

struct RoundTripResult {
  int panelsBefore = 0;             // panels of the original curves' field
  std::vector<RoundTripStep> steps; // one per round (curves kept only for the last one)
};

// `rounds` round trips starting from `original`. `panels` of a step counts the panels of the field built in
// the NEXT conversion (i.e. of the curves after this round); the last step gets one extra curves -> field.
// onStep (optional) is called after each round, with that round's curves in the step (only the last step keeps
// them). An empty network after a round ends the run early. Panels are
// counted with panelOptions.
RoundTripResult runRoundTrips(const DesignConverter& converter, const CurveNetwork& original, int rounds,
                              const std::function<void(const RoundTripStep&)>& onStep = {},
                              const PanelOptions& panelOptions = {});

} // namespace stylevo
