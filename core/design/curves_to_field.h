#pragma once
// Curves -> field (paper §3.3, ALGORITHMS.md "Curves -> field"): g = heat-method distance to the curve
// segments, d = g - deltaD; every patch (connected component of positive vertices) is scaled so its positive
// values peak at dMax, and the band's negative values are scaled by dMin / deltaD so its trough is -dMin.
// The heat solver's factorisation is reused: each conversion is two back-substitutions plus O(#V) work.
//
// Near the curves (within nearRadius) the heat distance is replaced by the exact distance to the segments when
// that is smaller (g = min(g_heat, |x - curve|), counting only segments whose face normal agrees with the
// vertex's side of the surface): with t = h^2 the heat method smooths the distance by a few mm to cm at
// junctions, along concave creases (the crotch) and at the domain boundary, which narrows or breaks the band.
// Measured on the default body: without it the band broke at the crotch (heat distance 3 cm on the curve)
// and the side-seam design lost its front/back split.
#include "core/design/curve_network.h"
#include "core/design/design_field.h"
#include "core/geodesic/heat_geodesics.h"

namespace stylevo {

// Options for the heat solver of design fields: the Neumann heat step alone (the Dirichlet average bends the
// distance up near the domain boundary, so bands running into a cuff would stop short of it).
HeatGeodesicOptions designFieldHeatOptions();

struct CurvesToFieldOptions {
  DesignFieldOptions field;
  double nearRadius = 3.0; // cm: exact distance correction within this distance of the curves (0: heat only)
};

// The raw distance g is returned through `distance` when non-null. Throws Error when the network is empty.
DesignField curvesToField(const HeatGeodesicSolver& solver, const CurveNetwork& curves,
                          const DesignFieldOptions& options = {}, Eigen::VectorXd* distance = nullptr);
DesignField curvesToField(const HeatGeodesicSolver& solver, const CurveNetwork& curves,
                          const CurvesToFieldOptions& options, Eigen::VectorXd* distance = nullptr);

// g = min(g, exact distance to the segments) for vertices within radius (see above). In place.
void correctNearCurves(const Body& body, const SurfacePolyline& segments, double radius, Eigen::VectorXd& g);

// The scaling step alone, from a distance field g (>= 0) to a design field.
DesignField scaleDesignField(const Body& body, const Eigen::VectorXd& distance, const DesignFieldOptions& options = {});

} // namespace stylevo
