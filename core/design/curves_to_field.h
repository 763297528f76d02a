#pragma once
// Curves -> field (paper §3.3, ALGORITHMS.md "Curves -> field"): g = heat-method distance to the curve
// segments, d = g - deltaD; every patch (connected component of positive vertices) is scaled so its positive
// values peak at dMax, and the band's negative values are scaled by dMin / deltaD so its trough is -dMin.
// The heat solver's factorisation is reused: each conversion is two back-substitutions plus O(#V) work.
//
// Near the curves (within nearRadius) the heat distance is replaced by the exact distance to the segments
// (g = |x - curve|, counting only segments whose face normal agrees with the vertex's side of the surface; vertices
// with no such segment within nearRadius keep the heat distance): with t = h^2 the heat method smooths the distance
// by a few mm to cm at junctions, along concave creases (the crotch) and at the domain boundary. Where it is too
// large it narrows or breaks the band (measured on the default body: without the correction the band broke at the
// crotch, heat distance 3 cm on the curve, and the side-seam design lost its front/back split). Where it is too small
// it swells the band: up to ~0.6 cm from an X junction the heat distance is <= 0 (chest_yoke's side X), and kept
// there (g = min(g_heat, exact), as before) it put the band's concave corners off the curves, the chordal axis ran
// 0.05-0.2 cm off the branches 1-4 cm from the junction, the junction fits followed it, and the junctions crept by
// 0.03-0.07 cm a trip (0.8-2.8 cm in 100 round trips on eight exemplars). In the band d = (g - deltaD) dMin / deltaD
// then holds the exact distance.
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

// The raw distance g is returned through `distance` when non-null, the field's positive components (the labels of
// positiveComponents, panels.h) through `components`. Throws Error when the network is empty.
DesignField curvesToField(const HeatGeodesicSolver& solver, const CurveNetwork& curves,
                          const DesignFieldOptions& options = {}, Eigen::VectorXd* distance = nullptr);
DesignField curvesToField(const HeatGeodesicSolver& solver, const CurveNetwork& curves,
                          const CurvesToFieldOptions& options, Eigen::VectorXd* distance = nullptr,
                          Eigen::VectorXi* components = nullptr);

// g = exact distance to the segments for vertices with a segment within radius on their side (see above). In place.
void correctNearCurves(const Body& body, const SurfacePolyline& segments, double radius, Eigen::VectorXd& g);

// The scaling step alone, from a distance field g (>= 0) to a design field; its positive components through
// `components` when non-null (the scaling keeps every value's sign).
DesignField scaleDesignField(const Body& body, const Eigen::VectorXd& distance, const DesignFieldOptions& options = {},
                             Eigen::VectorXi* components = nullptr);

} // namespace stylevo
