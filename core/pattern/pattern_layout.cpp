#include "core/pattern/pattern_layout.h"

#include "core/util/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace stylevo {
namespace {

// Per grid column of a piece (column c covers x in cutMin.x + [c cell, (c + 1) cell)): the lowest and highest
// rows its cut line reaches in that column (rows from cutMin.y), empty when it has none. Exact for a closed
// outline: the extremes of the enclosed region within a vertical strip lie on the outline clipped to the strip.
struct Profile {
  int columns = 0;
  std::vector<int> bottom, top; // top exclusive; bottom > top: empty column
};

Profile profileOf(const std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& origin, double cell) {
  double width = 0.0;
  for (const auto& q : outline) width = std::max(width, q.x() - origin.x());
  Profile p;
  p.columns = std::max(1, static_cast<int>(std::ceil(width / cell - 1e-9)));
  std::vector<double> lo(p.columns, std::numeric_limits<double>::infinity()), hi(p.columns, -lo[0]);
  auto touch = [&](int c, double y) {
    c = std::clamp(c, 0, p.columns - 1);
    lo[c] = std::min(lo[c], y);
    hi[c] = std::max(hi[c], y);
  };
  const size_t n = outline.size();
  for (size_t i = 0; i < n; ++i) {
    Eigen::Vector2d a = (outline[i] - origin) / cell, b = (outline[(i + 1) % n] - origin) / cell;
    if (a.x() > b.x()) std::swap(a, b);
    const int c0 = static_cast<int>(std::floor(a.x())), c1 = static_cast<int>(std::floor(b.x()));
    touch(c0, a.y());
    touch(c1, b.y());
    for (int c = c0 + 1; c <= c1; ++c) {
      // The edge crosses the column line x = c: both columns it separates reach that point.
      const double t = (c - a.x()) / (b.x() - a.x());
      const double y = a.y() + t * (b.y() - a.y());
      touch(c - 1, y);
      touch(c, y);
    }
  }
  p.bottom.resize(p.columns);
  p.top.resize(p.columns);
  for (int c = 0; c < p.columns; ++c) {
    p.bottom[c] = std::isfinite(lo[c]) ? static_cast<int>(std::floor(lo[c])) : 1;
    p.top[c] = std::isfinite(hi[c]) ? static_cast<int>(std::floor(hi[c])) + 1 : 0;
  }
  return p;
}

struct Candidate {
  std::vector<Eigen::Vector2d> outline; // cut line in this orientation
  Profile profile;
  std::vector<int> grownBottom; // bottom over columns -k .. columns - 1 + k, grown by k cells (the gap)
};

struct Placement {
  int turn = 0, x = 0, y = 0;
};

// One packing run: pieces in `order`, each placed where its top (score 0) or its bottom (score 1) is lowest.
std::vector<Placement> pack(const std::vector<std::array<Candidate, 2>>& cand, const std::vector<int>& order,
                            int sheetColumns, int k, int turns, int score, int& height) {
  std::vector<int> skyline(sheetColumns, 0);
  std::vector<Placement> out(cand.size());
  height = 0;
  for (int i : order) {
    long best = std::numeric_limits<long>::max();
    for (int t = 0; t < turns; ++t) {
      const Candidate& c = cand[i][t];
      const int w = c.profile.columns;
      int pieceTop = 0;
      for (int col = 0; col < w; ++col) pieceTop = std::max(pieceTop, c.profile.top[col]);
      for (int x = 0; x + w <= sheetColumns; ++x) {
        int y = 0;
        for (int col = -k; col < w + k; ++col) {
          const int sx = x + col;
          if (sx < 0 || sx >= sheetColumns) continue;
          y = std::max(y, skyline[sx] - c.grownBottom[col + k]);
        }
        const long primary = score == 0 ? y + pieceTop : y;
        const long key = (primary * 4096 + (score == 0 ? y : y + pieceTop)) * 4096 + x;
        if (key < best) {
          best = key;
          out[i] = {t, x, y};
        }
      }
    }
    const Placement& p = out[i];
    const Candidate& c = cand[i][p.turn];
    for (int col = 0; col < c.profile.columns; ++col)
      if (c.profile.top[col] > c.profile.bottom[col])
        skyline[p.x + col] = std::max(skyline[p.x + col], p.y + c.profile.top[col]);
    for (int col = 0; col < c.profile.columns; ++col) height = std::max(height, p.y + c.profile.top[col]);
  }
  return out;
}

double finish(std::vector<PatternPiece>& pieces, PatternLayout& layout) {
  double cutArea = 0.0;
  layout.length = 0.0;
  for (const PatternPiece& p : pieces) {
    layout.length = std::max(layout.length, p.cutMax.y() + p.offset.y());
    cutArea += p.cutArea;
  }
  layout.utilisation = layout.length > 0.0 ? cutArea / (layout.sheetWidth * layout.length) : 0.0;
  return layout.length;
}

} // namespace

void turnPiece(PatternPiece& p) {
  const Eigen::Vector2d centre2 = p.cutMin + p.cutMax;
  for (auto& q : p.sewLine) q = centre2 - q;
  for (auto& q : p.cutLine) q = centre2 - q;
  for (Notch& n : p.notches) {
    n.position = centre2 - n.position;
    n.direction = -n.direction;
  }
  p.grainFrom = centre2 - p.grainFrom;
  p.grainTo = centre2 - p.grainTo;
  for (int v = 0; v < p.meshUv.rows(); ++v) p.meshUv.row(v) = centre2.transpose() - p.meshUv.row(v);
  p.turned = !p.turned;
}

PatternLayout layoutPieces(std::vector<PatternPiece>& pieces, const LayoutOptions& options) {
  PatternLayout layout;
  layout.sheetWidth = options.sheetWidth;
  if (pieces.empty()) return layout;
  const double cell = options.cell;
  const int sheetColumns = static_cast<int>(std::floor(options.sheetWidth / cell + 1e-9));
  const int k = std::max(0, static_cast<int>(std::ceil(options.gap / cell - 1e-9)));
  const int turns = options.allowTurn ? 2 : 1;
  std::vector<std::array<Candidate, 2>> cand(pieces.size());
  for (size_t i = 0; i < pieces.size(); ++i) {
    const PatternPiece& p = pieces[i];
    if (p.cutMax.x() - p.cutMin.x() > options.sheetWidth) throw Error("piece " + p.name + " is wider than the sheet");
    for (int t = 0; t < 2; ++t) {
      Candidate& c = cand[i][t];
      c.outline = p.cutLine;
      if (t == 1)
        for (auto& q : c.outline) q = p.cutMin + p.cutMax - q;
      c.profile = profileOf(c.outline, p.cutMin, cell);
      if (c.profile.columns > sheetColumns) throw Error("piece " + p.name + " is wider than the sheet");
      const int w = c.profile.columns;
      c.grownBottom.assign(w + 2 * k, std::numeric_limits<int>::max() / 4);
      for (int col = 0; col < w; ++col) {
        if (c.profile.top[col] <= c.profile.bottom[col]) continue;
        for (int d = -k; d <= k; ++d)
          c.grownBottom[col + d + k] = std::min(c.grownBottom[col + d + k], c.profile.bottom[col] - k);
      }
    }
  }
  // Orders: by height, by area, by width (largest first); scores: lowest top, lowest bottom.
  std::vector<std::vector<int>> orders;
  std::vector<int> base(pieces.size());
  std::iota(base.begin(), base.end(), 0);
  auto byKey = [&](auto key) {
    std::vector<int> o = base;
    std::stable_sort(o.begin(), o.end(), [&](int a, int b) { return key(a) > key(b); });
    orders.push_back(std::move(o));
  };
  byKey([&](int i) { return pieces[i].cutMax.y() - pieces[i].cutMin.y(); });
  byKey([&](int i) { return pieces[i].cutArea; });
  byKey([&](int i) { return pieces[i].cutMax.x() - pieces[i].cutMin.x(); });
  int bestHeight = std::numeric_limits<int>::max();
  std::vector<Placement> best;
  for (const auto& order : orders)
    for (int score = 0; score < 2; ++score) {
      int height = 0;
      std::vector<Placement> placed = pack(cand, order, sheetColumns, k, turns, score, height);
      if (height < bestHeight) {
        bestHeight = height;
        best = std::move(placed);
      }
    }
  for (size_t i = 0; i < pieces.size(); ++i) {
    PatternPiece& p = pieces[i];
    if (best[i].turn == 1) turnPiece(p);
    p.offset = Eigen::Vector2d(best[i].x * cell, best[i].y * cell) - p.cutMin;
  }
  finish(pieces, layout);
  return layout;
}

PatternLayout layoutPiecesByBox(std::vector<PatternPiece>& pieces, double sheetWidth, double gap) {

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
