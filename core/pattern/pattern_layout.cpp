#include "core/pattern/pattern_layout.h"

#include "core/util/error.h"

#include <algorithm>
#include <numeric>

namespace stylevo {

PatternLayout layoutPieces(std::vector<PatternPiece>& pieces, double sheetWidth, double gap) {
  PatternLayout layout;
  layout.sheetWidth = sheetWidth;
  std::vector<int> order(pieces.size());
  std::iota(order.begin(), order.end(), 0);
  auto height = [&](int i) { return pieces[i].cutMax.y() - pieces[i].cutMin.y(); };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return height(a) > height(b); });
  // Skyline: x breakpoints and the height of each span [xs[i], xs[i+1]).
  std::vector<double> xs{0.0, sheetWidth};
  std::vector<double> hs{0.0};
  double cutArea = 0.0;
  for (int i : order) {
    PatternPiece& p = pieces[i];
    const double w = p.cutMax.x() - p.cutMin.x() + gap;
    const double h = height(i) + gap;
    if (w - gap > sheetWidth) throw Error("piece " + p.name + " is wider than the sheet");
    double bestX = 0.0, bestY = 1e300;
    std::vector<double> candidates;
    for (size_t s = 0; s + 1 < xs.size(); ++s) {
      candidates.push_back(xs[s]);
      candidates.push_back(xs[s + 1] - w);
    }
    for (double x : candidates) {
      if (x < -1e-9 || x + w - gap > sheetWidth + 1e-9) continue;
      x = std::max(0.0, x);
      double y = 0.0;
      for (size_t s = 0; s + 1 < xs.size(); ++s)
        if (xs[s + 1] > x + 1e-9 && xs[s] < x + w - 1e-9) y = std::max(y, hs[s]);
      if (y < bestY - 1e-9 || (y < bestY + 1e-9 && x < bestX)) {
        bestY = y;
        bestX = x;
      }
    }
    p.offset = Eigen::Vector2d(bestX, bestY) - p.cutMin;
    // Raise the skyline over [x0, x1): keep the parts of the old spans outside it, insert the new span.
    const double x0 = bestX, x1 = std::min(sheetWidth, bestX + w), top = bestY + h;
    std::vector<double> nx, nh;
    auto push = [&](double a, double spanHeight) {
      if (!nh.empty() && nh.back() == spanHeight) return; // merge with the previous span
      nx.push_back(a);
      nh.push_back(spanHeight);
    };
    bool inserted = false;
    for (size_t s = 0; s + 1 < xs.size(); ++s) {
      const double a = xs[s], b = xs[s + 1];
      if (a < x0) push(a, hs[s]);
      if (!inserted && b > x0) {
        push(x0, top);
        inserted = true;
      }
      if (b > x1) push(std::max(a, x1), hs[s]);
    }
    nx.push_back(sheetWidth);
    xs = nx;
    hs = nh;
    layout.length = std::max(layout.length, bestY + h - gap);
    cutArea += p.cutArea;
  }
  layout.utilisation = layout.length > 0.0 ? cutArea / (sheetWidth * layout.length) : 0.0;
  return layout;
}

} // namespace stylevo
