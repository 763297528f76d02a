#pragma once
// The implicit representation of a styling design (paper §3.3): the design field, one value per vertex of the
// domain surface, negative in the band around the curves, scaled patch by patch into [-dMin, dMax].
#include <Eigen/Dense>

namespace stylevo {

// #V values; negative on the band of half-width deltaD around the curves.
using DesignField = Eigen::VectorXd;

// Table 1 parameters of the design field.
struct DesignFieldOptions {
  double deltaD = 1.0; // cm: half-width of the band around the curves (d = g - deltaD)
  double dMax = 5.0;   // every patch's positive peak
  double dMin = 10.0;  // the band's trough is -dMin (d_min = 2 d_max, §3.3 Remarks)
};

} // namespace stylevo
