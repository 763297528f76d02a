#include "core/evolve/curve_removal.h"

#include "core/design/fitness.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace stylevo {
namespace {

bool sameSegments(const SurfacePolyline& a, const SurfacePolyline& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].face != b[i].face || a[i].a != b[i].a || a[i].b != b[i].b) return false;
  return true;
}

bool sameCurve(const SurfacePolyline& a, const SurfacePolyline& b) {
  return sameSegments(a, b) || (a.size() == b.size() && sameSegments(a, reversed(b)));
}

// The point at fraction t of segment s.
SurfacePoint along(const FaceSegment& s, double t) {
  return SurfacePoint(s.face, s.a + t * (s.b - s.a));
}

// Where arc length `at` falls on the polyline: segment index and fraction in it (at clamped to [0, length]).
std::pair<size_t, double> locate(const Body& body, const SurfacePolyline& p, double at) {
  double s = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double len = (body.position(p[i].end()) - body.position(p[i].start())).norm();
    if (s + len >= at && len > 0.0) return {i, std::clamp((at - s) / len, 0.0, 1.0)};
    s += len;
  }
  return {p.size() - 1, 1.0};
}

// p with its part between arc lengths s0 < s1 replaced by tracer.path between the two points. Unchanged when the
// path cannot be traced.
SurfacePolyline reroute(const Body& body, const SurfacePathTracer& tracer, const SurfacePolyline& p, double s0,
                        double s1) {
  const auto [i0, t0] = locate(body, p, s0);
  const auto [i1, t1] = locate(body, p, s1);
  if (i1 < i0 || (i0 == i1 && t1 <= t0)) return p;
  const SurfacePoint a = along(p[i0], t0), b = along(p[i1], t1);
  SurfacePolyline middle;
  try {
    middle = tracer.path(a, b);
  } catch (const Error&) {
    return p;
  }
  SurfacePolyline out(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(i0));
  if (t0 > 0.0) out.push_back(FaceSegment{p[i0].face, p[i0].a, a.bary});
  out.insert(out.end(), middle.begin(), middle.end());
  if (t1 < 1.0) out.push_back(FaceSegment{p[i1].face, b.bary, p[i1].b});
  out.insert(out.end(), p.begin() + static_cast<std::ptrdiff_t>(i1) + 1, p.end());
  return out;
}

} // namespace

std::vector<PanelMerge> panelMerges(const PanelSet& before, const PanelSet& after) {
  std::map<int, std::vector<int>> groups; // new panel -> old panels
  for (int i = 0; i < before.count(); ++i) {
    std::vector<int> votes(static_cast<size_t>(after.count()), 0);
    for (int v : before.panels[static_cast<size_t>(i)].vertices)
      if (v < after.vertexPanel.size() && after.vertexPanel[v] >= 0) ++votes[static_cast<size_t>(after.vertexPanel[v])];
    if (votes.empty()) continue;
    const auto best = std::max_element(votes.begin(), votes.end());
    if (*best == 0) continue;
    groups[static_cast<int>(best - votes.begin())].push_back(i);
  }
  std::vector<PanelMerge> out;
  for (const auto& [np, olds] : groups) {
    if (olds.size() < 2) continue;
    PanelMerge m;
    m.newPanel = np;
    m.oldPanels = olds;
    m.newCompactness = after.panels[static_cast<size_t>(np)].compactness;
    for (int o : olds) {
      const double c = before.panels[static_cast<size_t>(o)].compactness;
      m.oldCompactness.push_back(c);
      m.worstRatio = std::max(m.worstRatio, m.newCompactness / c);
    }
    out.push_back(std::move(m));
  }
  return out;
}

CurveNetwork removeCurve(const Body& surface, const SurfacePathTracer& tracer, const CurveNetwork& network, int curve,
                         double straightenRadius, int* joined) {
  std::vector<SurfacePolyline> lines = network.polylines();
  const Curve& removed = network.curves.at(static_cast<size_t>(curve));
  lines[static_cast<size_t>(curve)].clear();
  std::vector<int> nodes;
  for (int n : {removed.startNode, removed.endNode})
    if (n >= 0 && std::find(nodes.begin(), nodes.end(), n) == nodes.end()) nodes.push_back(n);
  const double near = 2.0 * JunctionGraphOptions{}.weldDistance;
  int count = 0;
  for (int n : nodes) {
    const CurveNode& node = network.nodes[static_cast<size_t>(n)];
    if (node.kind != CurveNodeKind::Junction) continue;
    // The curve ends left at the node (found by position: an earlier join may have moved curves between indices).
    struct End {
      size_t line;
      bool start;
    };
    std::vector<End> ends;
    for (size_t k = 0; k < lines.size(); ++k) {
      if (lines[k].empty()) continue;
      if ((surface.position(lines[k].front().start()) - node.position).norm() < near) ends.push_back({k, true});
      if ((surface.position(lines[k].back().end()) - node.position).norm() < near) ends.push_back({k, false});
    }
    if (ends.size() != 2 || ends[0].line == ends[1].line) continue;
    // a runs into the node, b out of it.
    SurfacePolyline a = ends[0].start ? reversed(lines[ends[0].line]) : lines[ends[0].line];
    const SurfacePolyline b = ends[1].start ? lines[ends[1].line] : reversed(lines[ends[1].line]);
    const double la = polylineLength(surface, a), lb = polylineLength(surface, b);
    a.insert(a.end(), b.begin(), b.end());
    // Cut within straightenRadius of the junction, but never more than half of either curve.
    const double s0 = la - std::min(straightenRadius, 0.5 * la), s1 = la + std::min(straightenRadius, 0.5 * lb);
    lines[ends[0].line] = straightenRadius > 0.0 ? reroute(surface, tracer, a, s0, s1) : a;
    lines[ends[1].line].clear();
    ++count;
  }
  if (joined) *joined = count;
  return CurveNetwork::fromPolylines(surface, lines);
}

CurveRemovalResult removeCurves(const WorkSurface& ws, const CurveNetwork& curves, const DesignField& curvesField,
                                const PanelSet& panels, const DirectionField& field, const MutationOptions& options,
                                const StopToken& stop) {
  const Body& surface = ws.surface();
  CurveRemovalResult r;
  r.curves = curves;
  r.field = curvesField;
  r.panels = panels;
  r.totalLength = curves.totalLength(surface);
  const FitnessOptions fo = ws.fitnessOptions();
  std::vector<SurfacePolyline> refused;
  while (r.removedLength <= options.removalFraction * r.totalLength && !r.curves.empty()) {
    stop.throwIfStopped();
    // Scores of the current curves (a join makes a new curve, so they are recomputed after every removal).
    const std::vector<double> scores = evaluateFitness(surface, field, r.curves.polylines(), fo).curveScores;
    std::vector<int> order(scores.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return scores[a] > scores[b]; });
    int pick = -1;
    for (int k : order) {
      const SurfacePolyline& seg = r.curves.curves[static_cast<size_t>(k)].segments;
      if (std::none_of(refused.begin(), refused.end(), [&](const SurfacePolyline& q) { return sameCurve(q, seg); })) {
        pick = k;
        break;
      }
    }
    if (pick < 0) break;
    CurveRemovalTrial trial;
    trial.score = scores[static_cast<size_t>(pick)];
    trial.length = polylineLength(surface, r.curves.curves[static_cast<size_t>(pick)].segments);
    int joined = 0;
    CurveNetwork next = removeCurve(surface, ws.tracer(), r.curves, pick, options.straightenRadius, &joined);
    bool accept = !next.empty();
    DesignField nextField;
    PanelSet nextPanels;
    if (accept) {
      Eigen::VectorXi components; // from the field's scaling: no second flood fill
      nextField = ws.converter().toField(next, &components);
      nextPanels = computePanels(surface, nextField, components);
      trial.merges = panelMerges(r.panels, nextPanels);
      for (const PanelMerge& m : trial.merges) trial.worstRatio = std::max(trial.worstRatio, m.worstRatio);
      accept = trial.worstRatio <= options.compactnessRatio;
    }
    trial.removed = accept;
    if (accept) {
      r.curves = std::move(next);
      r.field = std::move(nextField);
      r.panels = std::move(nextPanels);
      r.removedLength += trial.length;
      ++r.removed;
      r.joined += joined;
    } else {
      refused.push_back(r.curves.curves[static_cast<size_t>(pick)].segments);
      ++r.refused;
    }
    r.trials.push_back(std::move(trial));
  }
  return r;
}

} // namespace stylevo
