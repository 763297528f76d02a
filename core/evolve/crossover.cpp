#include "core/evolve/crossover.h"

#include "core/evolve/regularize.h"
#include "core/geodesic/heat_geodesics.h"
#include "core/util/error.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>

namespace stylevo {

namespace {

using Clock = std::chrono::steady_clock;

// A level-2 part of the hierarchy: its name and its level-3 regions present on the domain (enum order).
struct Part {
  std::string name;
  std::vector<Region> regions;
};

// Level-2 part of a region: the paper's three (upper body, arms, legs) or, split, each limb its own. Regions outside
// the garment (no vertex on a domain) follow the part they hang from.
int partIndex(Region r, bool split) {
  switch (level2(r)) {
  case RegionGroup::UpperBody:
  case RegionGroup::Head:
    return 0;
  case RegionGroup::LeftArm:
    return 1;
  case RegionGroup::RightArm:
    return split ? 2 : 1;
  case RegionGroup::LeftLeg:
    return split ? 3 : 2;
  case RegionGroup::RightLeg:
    return split ? 4 : 2;
  case RegionGroup::Hands:
    return r == Region::LeftHand ? 1 : (split ? 2 : 1);
  case RegionGroup::Feet:
    return r == Region::LeftFoot ? (split ? 3 : 2) : (split ? 4 : 2);
  }
  return 0;
}

std::vector<bool> presentRegions(const WorkSurface& ws) {
  std::vector<bool> present(kRegionCount, false);
  for (Region r : ws.surfaceAnatomy().vertexRegion) present[static_cast<size_t>(r)] = true;
  return present;
}

// The parts with at least one region on the domain, in canonical order.
std::vector<Part> presentParts(const WorkSurface& ws, bool split) {
  static const char* paper[] = {"upper_body", "arms", "legs"};
  static const char* sides[] = {"upper_body", "left_arm", "right_arm", "left_leg", "right_leg"};
  const int n = split ? 5 : 3;
  std::vector<Part> parts(static_cast<size_t>(n));
  for (int p = 0; p < n; ++p) parts[static_cast<size_t>(p)].name = split ? sides[p] : paper[p];
  const std::vector<bool> present = presentRegions(ws);
  for (int r = 0; r < kRegionCount; ++r)
    if (present[static_cast<size_t>(r)])
      parts[static_cast<size_t>(partIndex(static_cast<Region>(r), split))].regions.push_back(static_cast<Region>(r));
  parts.erase(std::remove_if(parts.begin(), parts.end(), [](const Part& p) { return p.regions.empty(); }), parts.end());
  return parts;
}

// "upper_body+legs[left_thigh+right_thigh]": whole parts by name, portions with their regions.
std::string describeRegions(const std::vector<Part>& parts, const std::vector<bool>& in) {
  std::string out;
  for (const Part& p : parts) {
    std::vector<Region> picked;
    for (Region r : p.regions)
      if (in[static_cast<size_t>(r)]) picked.push_back(r);
    if (picked.empty()) continue;
    if (!out.empty()) out += "+";
    out += p.name;
    if (picked.size() < p.regions.size()) {
      out += "[";
      for (size_t i = 0; i < picked.size(); ++i) out += (i ? "+" : "") + regionName(picked[i]);
      out += "]";
    }
  }
  return out.empty() ? "none" : out;
}

std::string cm(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", x);
  return buf;
}

std::vector<bool> sourceFlags(const CrossoverPlan& plan, CrossoverSource s) {
  std::vector<bool> f(kRegionCount, false);
  for (int r = 0; r < kRegionCount; ++r) f[static_cast<size_t>(r)] = plan.source[static_cast<size_t>(r)] == s;
  return f;
}

// Undefined vertices for per-vertex regions and a distance-to-selection-boundary function (fine or coarse).
std::vector<bool> buffersOn(const std::vector<Region>& vertexRegion, const CrossoverPlan& plan,
                            const std::function<Eigen::VectorXd(const std::vector<bool>&)>& distance) {
  std::vector<bool> undefined(vertexRegion.size(), false);
  for (CrossoverSource s : {CrossoverSource::A, CrossoverSource::B, CrossoverSource::Unselected}) {
    const std::vector<bool> sel = sourceFlags(plan, s);
    if (std::find(sel.begin(), sel.end(), true) == sel.end()) continue;
    const Eigen::VectorXd d = distance(sel);
    for (size_t v = 0; v < vertexRegion.size(); ++v) {
      const auto r = static_cast<size_t>(vertexRegion[v]);
      if (plan.source[r] == s && d[static_cast<Eigen::Index>(v)] < plan.bufferWidth[r]) undefined[v] = true;
    }
  }
  return undefined;
}

void checkDesign(const WorkSurface& ws, const Design& d, const char* which) {
  const Body& s = ws.surface();
  if (d.field && d.field->size() != 0 && d.field->size() != s.numVertices())
    throw Error(std::string("crossover: design ") + which + " ('" + d.name + "') has a field of " +
                std::to_string(d.field->size()) + " values for a surface of " + std::to_string(s.numVertices()) +
                " vertices");
  for (const Curve& c : d.curves.curves)
    for (const FaceSegment& seg : c.segments)
      if (seg.face < 0 || seg.face >= s.numFaces())
        throw Error(std::string("crossover: design ") + which + " ('" + d.name + "') is not on this surface");
}

OperatorResult runCrossover(const WorkSurface& ws, const Design& a, const Design& b,
                            const std::function<CrossoverPlan()>& makePlan, const CrossoverOptions& options,
                            const StopToken& stop) {
  checkDesign(ws, a, "A");
  checkDesign(ws, b, "B");
  OperatorResult res;
  auto t = Clock::now();
  auto stage = [&](const char* name) {
    const auto now = Clock::now();
    res.stages.push_back({name, std::chrono::duration<double>(now - t).count()});
    t = now;
  };

  const CrossoverPlan plan = makePlan();
  res.description = plan.description;
  stage("selection");
  stop.throwIfStopped();

  const std::vector<bool> undefined = crossoverBuffers(ws, plan);
  stage("buffers");
  if (std::find(undefined.begin(), undefined.end(), true) == undefined.end()) {
    res.rejection = "no undefined vertices";
    return res;
  }
  stop.throwIfStopped();

  const CrossoverWeights w = crossoverWeights(ws, plan, undefined, options);
  res.activeSetIterations = w.iterations;
  stage("biharmonic");
  stop.throwIfStopped();

  const DesignField da = ws.fieldOf(a), db = ws.fieldOf(b);
  if (da.size() != db.size() || da.size() != w.w.size())
    throw Error("crossover: parent fields do not match the surface");
  const DesignField dc = (1.0 - w.w.array()) * da.array() + w.w.array() * db.array();
  stage("blend");
  stop.throwIfStopped();

  RegularizeOptions regOptions;
  regOptions.closeNetwork = options.closeNetwork;
  Regularized r = regularize(ws, dc, regOptions);
  if (!r.curves.empty() && r.curves.numTerminals() > 0) {
    res.panels = r.panels.count();
    res.rejection = "open network (" + std::to_string(r.curves.numTerminals()) + " free curve ends)";
    stage("regularise");
    return res;
  }
  stage("regularise");
  res.panels = r.panels.count();
  if (r.curves.empty()) {
    res.rejection = "empty result (no curves)";
    return res;
  }
  res.rejection = regularizedPanelsFault(r);
  if (!res.rejection.empty()) return res;
  if (res.panels > options.maxPanels) {
    res.rejection = std::to_string(res.panels) + " panels > " + std::to_string(options.maxPanels);
    return res;
  }
  Design c;
  c.curves = std::move(r.curves);
  c.field = std::move(r.field);
  c.lineage.parents = {a.name, b.name};
  c.lineage.operators = {res.description};
  c.lineage.generation = a.lineage.generation;
  res.design = std::move(c);
  return res;
}

} // namespace

CrossoverPlan drawCrossoverPlan(const WorkSurface& ws, Rng& rng, const CrossoverOptions& options) {
  if (!(options.bufferMin > 0.0 && options.bufferMin <= options.bufferMax))
    throw Error("crossover: buffer widths must satisfy 0 < bufferMin <= bufferMax");
  const std::vector<Part> parts = presentParts(ws, options.splitArms);
  const int n = static_cast<int>(parts.size());
  if (n == 0) throw Error("crossover: the domain has no garment region");
  CrossoverPlan plan;
  plan.source.assign(kRegionCount, CrossoverSource::None);
  plan.bufferWidth.assign(kRegionCount, 0.0);
  // k of the level-2 parts from A (at least one from each parent when there are two parts or more).
  plan.k = n >= 2 ? uniformInt(rng, 1, n - 1) : uniformInt(rng, 0, 1);
  std::vector<int> order(static_cast<size_t>(n));
  for (int p = 0; p < n; ++p) order[static_cast<size_t>(p)] = p;
  shuffle(rng, order);
  std::vector<bool> fromA(static_cast<size_t>(n), false);
  for (int i = 0; i < plan.k; ++i) fromA[static_cast<size_t>(order[static_cast<size_t>(i)])] = true;

  std::string widths;
  for (int p = 0; p < n; ++p) {
    const Part& part = parts[static_cast<size_t>(p)];
    const CrossoverSource src = fromA[static_cast<size_t>(p)] ? CrossoverSource::A : CrossoverSource::B;
    const double width = uniformReal(rng, options.bufferMin, options.bufferMax);
    widths += (widths.empty() ? "" : "/") + cm(width);
    // Level 3 choice units: a region with its mirror image when both are in this part (both arms as one part).
    std::vector<std::vector<Region>> units;
    std::vector<bool> used(kRegionCount, false);
    for (Region r : part.regions) {
      if (used[static_cast<size_t>(r)]) continue;
      std::vector<Region> unit{r};
      used[static_cast<size_t>(r)] = true;
      const Region m = mirrorRegion(r);
      if (m != r && std::find(part.regions.begin(), part.regions.end(), m) != part.regions.end()) {
        unit.push_back(m);
        used[static_cast<size_t>(m)] = true;
      }
      units.push_back(std::move(unit));
    }
    const int nu = static_cast<int>(units.size());
    int take = nu;
    if (nu > 1 && !bernoulli(rng, options.wholePartProbability)) {
      take = uniformInt(rng, 1, nu - 1);
      shuffle(rng, units);
    }
    for (int u = 0; u < nu; ++u)
      for (Region r : units[static_cast<size_t>(u)]) {
        plan.source[static_cast<size_t>(r)] = u < take ? src : CrossoverSource::Unselected;
        plan.bufferWidth[static_cast<size_t>(r)] = width;
      }
  }
  plan.description = "crossover(k=" + std::to_string(plan.k) +
                     ", parts=" + describeRegions(parts, sourceFlags(plan, CrossoverSource::A)) +
                     ", rest=" + describeRegions(parts, sourceFlags(plan, CrossoverSource::B)) + ", buffer=" + widths +
                     "cm)";
  return plan;
}

CrossoverPlan crossoverPlan(const WorkSurface& ws, const CrossoverSelection& selection, Rng& rng,
                            const CrossoverOptions& options) {
  const std::vector<Part> parts = presentParts(ws, options.splitArms);
  const std::vector<bool> present = presentRegions(ws);
  CrossoverPlan plan;
  plan.source.assign(kRegionCount, CrossoverSource::None);
  plan.bufferWidth.assign(kRegionCount, 0.0);
  for (int r = 0; r < kRegionCount; ++r)
    if (present[static_cast<size_t>(r)]) plan.source[static_cast<size_t>(r)] = CrossoverSource::Unselected;
  for (Region r : selection.fromA)
    if (present[static_cast<size_t>(r)]) plan.source[static_cast<size_t>(r)] = CrossoverSource::A;
  for (Region r : selection.fromB) {
    if (std::find(selection.fromA.begin(), selection.fromA.end(), r) != selection.fromA.end())
      throw Error("crossover: region " + regionName(r) + " selected from both A and B");
    if (present[static_cast<size_t>(r)]) plan.source[static_cast<size_t>(r)] = CrossoverSource::B;
  }
  std::string widths;
  for (const Part& part : parts) {
    double width = selection.bufferWidth;
    if (!(width > 0.0)) {
      if (!(options.bufferMin > 0.0 && options.bufferMin <= options.bufferMax))
        throw Error("crossover: buffer widths must satisfy 0 < bufferMin <= bufferMax");
      width = uniformReal(rng, options.bufferMin, options.bufferMax);
      widths += (widths.empty() ? "" : "/") + cm(width);
    }
    for (Region r : part.regions) plan.bufferWidth[static_cast<size_t>(r)] = width;
  }
  if (selection.bufferWidth > 0.0) widths = cm(selection.bufferWidth);
  plan.description = "crossover(parts=" + describeRegions(parts, sourceFlags(plan, CrossoverSource::A)) +
                     ", rest=" + describeRegions(parts, sourceFlags(plan, CrossoverSource::B)) + ", buffer=" + widths +
                     "cm)";
  return plan;
}

double crossoverPrescribed(const CrossoverPlan& plan, Region r, const CrossoverOptions& options) {
  switch (plan.source[static_cast<size_t>(r)]) {
  case CrossoverSource::A:
    return 0.0;
  case CrossoverSource::B:
    return 1.0;
  case CrossoverSource::Unselected:
  case CrossoverSource::None:
    break;
  }
  return options.unselectedWeight;
}

std::vector<bool> crossoverBuffers(const WorkSurface& ws, const CrossoverPlan& plan) {
  return buffersOn(ws.surfaceAnatomy().vertexRegion, plan,
                   [&](const std::vector<bool>& sel) { return ws.distanceToSelectionBoundary(sel); });
}

CrossoverWeights crossoverWeights(const WorkSurface& ws, const CrossoverPlan& plan, const std::vector<bool>& undefined,
                                  const CrossoverOptions& options) {
  const std::vector<Region>& regions = ws.surfaceAnatomy().vertexRegion;
  const int n = ws.surface().numVertices();
  if (static_cast<int>(undefined.size()) != n) throw Error("crossover: expected one buffer flag per vertex");
  Eigen::VectorXd prescribed(n);
  for (int v = 0; v < n; ++v) prescribed[v] = crossoverPrescribed(plan, regions[static_cast<size_t>(v)], options);

  CrossoverWeights out;
  if (!options.support) {
    std::vector<bool> fixed(undefined.size());
    for (size_t v = 0; v < fixed.size(); ++v) fixed[v] = !undefined[v];
    BoundedBiharmonicResult r = solveBoundedBiharmonic(ws.biLaplacian(), fixed, prescribed, options.biharmonic);
    out.w = std::move(r.w);
    out.unknowns = r.unknowns;
    out.iterations = r.iterations;
    out.converged = r.converged;
    return out;
  }

  const CrossoverSupport& sup = *options.support;
  if (&sup.workSurface() != &ws) throw Error("crossover: the crossover support belongs to another work surface");
  const std::vector<bool> coarseUndefined = buffersOn(
      sup.coarseRegion(), plan, [&](const std::vector<bool>& sel) { return sup.distanceToSelectionBoundary(sel); });
  const int nc = sup.coarse().numVertices();
  std::vector<bool> fixed(static_cast<size_t>(nc));
  Eigen::VectorXd values(nc);
  for (int v = 0; v < nc; ++v) {
    fixed[static_cast<size_t>(v)] = !coarseUndefined[static_cast<size_t>(v)];
    values[v] = crossoverPrescribed(plan, sup.coarseRegion()[static_cast<size_t>(v)], options);
  }
  const BoundedBiharmonicResult r = solveBoundedBiharmonic(sup.biLaplacian(), fixed, values, options.biharmonic);
  out.unknowns = r.unknowns;
  out.iterations = r.iterations;
  out.converged = r.converged;
  // Defined vertices keep their value; undefined ones take the coarse solution at their point (a convex combination
  // of values within the bounds, so the bounds hold on the fine vertices too; the clamp only removes rounding).
  out.w = prescribed;
  for (int v = 0; v < n; ++v)
    if (undefined[static_cast<size_t>(v)])
      out.w[v] = std::clamp(interpolate(sup.coarse(), r.w, sup.fineOnCoarse()[static_cast<size_t>(v)]),
                            options.biharmonic.lower, options.biharmonic.upper);
  return out;
}

OperatorResult crossover(const WorkSurface& ws, const Design& a, const Design& b, Rng& rng,
                         const CrossoverOptions& options, const StopToken& stop) {
  return runCrossover(
      ws, a, b, [&] { return drawCrossoverPlan(ws, rng, options); }, options, stop);
}

OperatorResult crossover(const WorkSurface& ws, const Design& a, const Design& b, const CrossoverSelection& selection,
                         Rng& rng, const CrossoverOptions& options, const StopToken& stop) {
  return runCrossover(
      ws, a, b, [&] { return crossoverPlan(ws, selection, rng, options); }, options, stop);
}

} // namespace stylevo
