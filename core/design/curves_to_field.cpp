#include "core/design/curves_to_field.h"

#include "core/design/panels.h"
#include "core/util/error.h"

#include <algorithm>

namespace stylevo {

DesignField scaleDesignField(const Body& body, const Eigen::VectorXd& distance, const DesignFieldOptions& options) {
  const double delta = options.deltaD;
  DesignField d = distance.cwiseMax(0.0).array() - delta;
  Eigen::VectorXi comp;
  const int n = positiveComponents(body, d, comp);
  std::vector<double> peak(n, 0.0);
  for (int v = 0; v < d.size(); ++v)
    if (comp[v] >= 0) peak[comp[v]] = std::max(peak[comp[v]], d[v]);
  for (int v = 0; v < d.size(); ++v) {
    if (comp[v] >= 0)
      d[v] *= options.dMax / peak[comp[v]]; // peak > 0: the component has d[v] > 0
    else if (d[v] < 0.0)
      d[v] *= options.dMin / delta;
    // d[v] == 0 exactly (g == deltaD) stays 0: on the band's edge.
  }
  return d;
}

DesignField curvesToField(const HeatGeodesicSolver& solver, const CurveNetwork& curves,
                          const DesignFieldOptions& options, Eigen::VectorXd* distance) {
  if (curves.empty()) throw Error("curves to field: the design has no curves");
  Eigen::VectorXd g = solver.distance(curves.allSegments());
  DesignField d = scaleDesignField(solver.body(), g, options);
  if (distance) *distance = std::move(g);
  return d;
}

} // namespace stylevo
