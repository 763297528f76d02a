#include "core/work/size_run.h"

#include "core/design/panels.h"
#include "core/util/error.h"

#include <chrono>

namespace stylevo {

SizedDesign carryToSize(const WorkSurface& base, std::shared_ptr<const WorkSurface> sized, const Design& design,
                        const StrokeSet& strokes, const std::string& size) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!sized) throw Error("size run: no body for size " + size);
  const Body& from = base.surface();
  const Body& to = sized->surface();
  if (!from.fingerprint().sameConnectivity(to.fingerprint()))
    throw Error("size run: the body at size " + size + " (" + std::to_string(to.numVertices()) +
                " vertices) does not share the connectivity of " + from.name() + " (" +
                std::to_string(from.numVertices()) + " vertices): only generated bodies of one template do");
  SizedDesign out;
  out.size = size;
  out.surface = std::move(sized);
  out.design = design;
  // Same faces and barycentric weights: the curves are the same face-coupled segments on the new positions. The field
  // of the base body does not carry (distances change with the shape): it is computed again from the curves.
  out.design.field.reset();
  out.design.fitness.reset();
  if (out.design.curves.empty()) throw Error("size run: the design has no curves to carry");
  for (CurveNode& n : out.design.curves.nodes) n.position = to.position(n.point);
  out.design.field = out.surface->fieldOf(out.design);
  out.panels = computePanels(to, *out.design.field);
  const DirectionField field = out.surface->solveField(strokes);
  out.fitness = out.surface->score(field, out.design.curves);
  out.design.fitness = out.fitness.F;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

BodySource sizedSource(const WorkSurface& base, const SizeChart::Size& size) {
  if (base.source().kind != BodySource::Kind::Generated)
    throw Error("size run: " + base.source().describe() +
                " is not a generated body; sizes are made by the body generator from measurements");
  BodySource s = BodySource::generated(size.measurements, base.source().garment);
  s.measurements.preset = base.source().measurements.preset;
  return s;
}

} // namespace stylevo
