#include "core/evolve/close_network.h"

#include "core/mesh/surface_path.h"

namespace stylevo {

ClosedNetwork removeOpenCurves(const Body& body, const CurveNetwork& curves, const JunctionGraphOptions& graph) {
  ClosedNetwork out;
  out.curves = curves;
  // Each pass removes at least one curve, so this ends; the bound only guards against a graph that never settles.
  for (int pass = 0; pass <= curves.numCurves() && out.curves.numTerminals() > 0; ++pass) {
    std::vector<SurfacePolyline> kept;
    for (const Curve& c : out.curves.curves) {
      const bool open =
          !c.closed() && (out.curves.nodes[static_cast<size_t>(c.startNode)].kind == CurveNodeKind::Terminal ||
                          out.curves.nodes[static_cast<size_t>(c.endNode)].kind == CurveNodeKind::Terminal);
      if (open) {
        ++out.removedCurves;
        out.removedLength += polylineLength(body, c.segments);
        continue;
      }
      kept.push_back(c.segments);
    }
    out.curves = CurveNetwork::fromPolylines(body, kept, graph);
  }
  return out;
}

} // namespace stylevo
