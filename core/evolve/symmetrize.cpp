#include "core/evolve/symmetrize.h"

#include "core/design/fitness.h"
#include "core/evolve/regularize.h"
#include "core/util/error.h"

#include <chrono>
#include <cstdio>

namespace stylevo {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

} // namespace

DesignField mirrorHalf(const WorkSurface& ws, const DesignField& d, bool keepLeft) {
  const Body& surface = ws.surface();
  const Anatomy& anatomy = ws.surfaceAnatomy();
  const int nv = surface.numVertices();
  if (d.size() != nv)
    throw Error("symmetrise: the field has " + std::to_string(d.size()) + " values, the surface " + std::to_string(nv) +
                " vertices");
  const bool exact = static_cast<int>(anatomy.mirrorVertex.size()) == nv;
  if (static_cast<int>(anatomy.mirror.size()) != nv)
    throw Error("symmetrise: the anatomy has no left<->right map for this surface");
  const Eigen::Vector3d n = anatomy.sagittalPlane.head<3>();
  const double off = anatomy.sagittalPlane(3);
  DesignField out = d;
  for (int v = 0; v < nv; ++v) {
    const double s = n.dot(surface.positions().row(v).transpose()) + off;
    if (keepLeft ? !(s < 0.0) : !(s > 0.0)) continue; // on the kept side or on the plane
    if (exact && anatomy.mirrorVertex[static_cast<size_t>(v)] >= 0) {
      out[v] = d[anatomy.mirrorVertex[static_cast<size_t>(v)]];
    } else {
      const SurfacePoint& p = anatomy.mirror[static_cast<size_t>(v)];
      double x = 0.0;
      for (int k = 0; k < 3; ++k) x += p.bary[k] * d[surface.faces()(p.face, k)];
      out[v] = x; // a vertex with no exact mirror (cut vertices of the domain) or a loaded body
    }
  }
  return out;
}

OperatorResult symmetrize(const WorkSurface& ws, const Design& design, const DirectionField& field,
                          const SymmetrizeOptions& options, const StopToken& stop) {
  ws.requireDomain();
  OperatorResult result;
  auto t = Clock::now();
  const DesignField d = ws.fieldOf(design);
  const CurveNetwork curves = design.curves.empty() ? ws.converter().toCurves(d) : design.curves;
  if (curves.empty()) {
    result.description = "symmetrize()";
    result.rejection = "the design has no curves";
    return result;
  }
  const FitnessReport report = ws.score(field, curves);
  bool keepLeft = report.leftF >= report.rightF;
  if (options.keep == SymmetrySide::Left) keepLeft = true;
  if (options.keep == SymmetrySide::Right) keepLeft = false;
  result.stages.push_back({"halves", since(t)});
  result.description = std::string("symmetrize(keep=") + (keepLeft ? "left" : "right") +
                       ", F_left=" + fixed(report.leftF) + ", F_right=" + fixed(report.rightF) + ")";
  stop.throwIfStopped();

  t = Clock::now();
  const DesignField mirrored = mirrorHalf(ws, d, keepLeft);
  result.stages.push_back({"mirror", since(t)});
  stop.throwIfStopped();

  const Regularized reg = regularize(ws, mirrored);
  result.stages.push_back({"regularise", reg.toCurvesSeconds + reg.toFieldSeconds});
  result.panels = reg.panels.count();
  if (reg.curves.empty()) {
    result.rejection = "regularisation left no curves";
    return result;
  }
  result.rejection = regularizedPanelsFault(reg);
  if (!result.rejection.empty()) return result;
  Design out;
  out.curves = reg.curves;
  out.field = reg.field;
  out.name = design.name.empty() ? "" : design.name + "+symmetrize";
  out.lineage.parents = {design.name};
  out.lineage.operators = {result.description};
  out.lineage.generation = design.lineage.generation;
  result.design = std::move(out);
  return result;
}

} // namespace stylevo
