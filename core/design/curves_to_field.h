#pragma once
// Curves -> field (paper §3.3, ALGORITHMS.md "Curves -> field"): g = heat-method distance to the curve
// segments, d = g - deltaD; every patch (connected component of positive vertices) is scaled so its positive
// values peak at dMax, and the band's negative values are scaled by dMin / deltaD so its trough is -dMin.
// The heat solver's factorisation is reused: each conversion is two back-substitutions plus O(#V) work.
#include "core/design/curve_network.h"
#include "core/design/design_field.h"
#include "core/geodesic/heat_geodesics.h"

namespace stylevo {

// The raw distance g is returned through `distance` when non-null. Throws Error when the network is empty.
DesignField curvesToField(const HeatGeodesicSolver& solver, const CurveNetwork& curves,
                          const DesignFieldOptions& options = {}, Eigen::VectorXd* distance = nullptr);

// The scaling step alone, from a distance field g (>= 0) to a design field.
DesignField scaleDesignField(const Body& body, const Eigen::VectorXd& distance, const DesignFieldOptions& options = {});

} // namespace stylevo
