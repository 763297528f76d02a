#include "core/evolve/erosion.h"

#include "core/util/error.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

namespace stylevo {

std::vector<int> sagittalPanels(const Body& surface, const PanelSet& panels, const Eigen::Vector4d& plane) {
  const Eigen::Vector3d n = plane.head<3>();
  std::vector<int> out;
  for (int i = 0; i < panels.count(); ++i) {
    bool left = false, right = false;
    for (int v : panels.panels[static_cast<size_t>(i)].vertices) {
      const double s = n.dot(surface.positions().row(v).transpose()) + plane(3);
      left = left || s > 0.0;
      right = right || s < 0.0;
      if (left && right) break;
    }
    if (left && right) out.push_back(i);
  }
  std::stable_sort(out.begin(), out.end(), [&](int a, int b) {
    return panels.panels[static_cast<size_t>(a)].area > panels.panels[static_cast<size_t>(b)].area;
  });
  return out;
}

void erodePanel(DesignField& field, const Panel& panel, double alpha, const Eigen::VectorXd& trunkDistance,
                double shoulderWidth) {
  if (trunkDistance.size() != field.size())
    throw Error("patch erosion: D_c has " + std::to_string(trunkDistance.size()) + " values, the field " +
                std::to_string(field.size()));
  if (!(shoulderWidth > 0.0)) throw Error("patch erosion: the shoulder width D_s is not positive");
  if (panel.vertices.empty()) return;
  double dMax = -std::numeric_limits<double>::infinity();
  for (int v : panel.vertices) dMax = std::max(dMax, field[v]);
  for (int v : panel.vertices) field[v] -= alpha * dMax * (1.0 - 4.0 * trunkDistance[v] / shoulderWidth);
}

ErosionResult erodeRandomPanels(const WorkSurface& ws, const DesignField& field, const PanelSet& panels, Rng& rng,
                                const MutationOptions& options) {
  ErosionResult r;
  r.field = field;
  const std::vector<int> candidates = sagittalPanels(ws.surface(), panels, ws.surfaceAnatomy().sagittalPlane);
  const bool two = bernoulli(rng, options.twoPanelsProbability);
  if (candidates.empty()) return r;
  const size_t count = two && candidates.size() >= 2 ? 2 : 1;
  const Eigen::VectorXd& dc = ws.trunkDistance();
  const double ds = ws.shoulderWidth();
  for (size_t i = 0; i < count; ++i) {
    const double alpha = uniformReal(rng, options.alphaMin, options.alphaMax);
    erodePanel(r.field, panels.panels[static_cast<size_t>(candidates[i])], alpha, dc, ds);
    r.panels.push_back(candidates[i]);
    r.alphas.push_back(alpha);
  }
  return r;
}

} // namespace stylevo
