#pragma once
// Diversity of a set of designs (the engine's per-generation statistic and the general scheme's test): the mean over
// all pairs of the symmetric mean closest-point distance between their curves, and the number of distinct panel
// counts.
#include "core/design/curve_network.h"
#include "core/mesh/body.h"

#include <vector>

namespace stylevo {

// Sample spacing (cm) along the curves for the diversity measure: coarser than curveDistance's default, since the
// mean over a generation's pairs moves by well under a millimetre at this spacing and it costs a fifth.
constexpr double kDiversitySpacing = 1.0;

// (mean closest-point distance from a to b + from b to a) / 2, cm. Infinite when exactly one of them is empty,
// 0 when both are.
double symmetricCurveDistance(const Body& body, const CurveNetwork& a, const CurveNetwork& b,
                              double spacing = kDiversitySpacing);

// Mean of symmetricCurveDistance over all pairs (0 for fewer than two designs). Pairs with an infinite distance (an
// empty design) are left out.
double meanPairwiseDistance(const Body& body, const std::vector<const CurveNetwork*>& designs,
                            double spacing = kDiversitySpacing);

// Number of distinct values in panels.
int distinctCount(const std::vector<int>& panels);

} // namespace stylevo
