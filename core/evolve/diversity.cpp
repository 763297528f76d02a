#include "core/evolve/diversity.h"

#include <cmath>
#include <limits>
#include <set>

namespace stylevo {

double symmetricCurveDistance(const Body& body, const CurveNetwork& a, const CurveNetwork& b, double spacing) {
  if (a.empty() && b.empty()) return 0.0;
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  return 0.5 * (curveDistance(body, a, b, spacing).mean + curveDistance(body, b, a, spacing).mean);
}

double meanPairwiseDistance(const Body& body, const std::vector<const CurveNetwork*>& designs, double spacing) {
  double sum = 0.0;
  int pairs = 0;
  for (size_t i = 0; i < designs.size(); ++i)
    for (size_t j = i + 1; j < designs.size(); ++j) {
      const double d = symmetricCurveDistance(body, *designs[i], *designs[j], spacing);
      if (!std::isfinite(d)) continue;
      sum += d;
      ++pairs;
    }
  return pairs ? sum / pairs : 0.0;
}

int distinctCount(const std::vector<int>& panels) {
  return static_cast<int>(std::set<int>(panels.begin(), panels.end()).size());
}

} // namespace stylevo
