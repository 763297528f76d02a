#include "core/streamlines/anchor_stroke.h"

#include "core/util/error.h"

namespace stylevo {

AnchorStroke strokeFromPoints(const SurfacePathTracer& tracer, const std::vector<SurfacePoint>& points) {
  const Body& body = tracer.body();
  std::vector<SurfacePoint> distinct;
  for (const SurfacePoint& p : points) {
    if (p.face < 0 || p.face >= body.numFaces())
      throw Error("strokeFromPoints: point face " + std::to_string(p.face) + " out of range");
    if (!distinct.empty() && (body.position(distinct.back()) - body.position(p)).norm() < 1e-9) continue;
    distinct.push_back(p);
  }
  if (distinct.size() < 2) throw Error("strokeFromPoints: a stroke needs at least two distinct points");
  AnchorStroke stroke;
  for (size_t i = 0; i + 1 < distinct.size(); ++i) {
    SurfacePolyline piece = tracer.path(distinct[i], distinct[i + 1]);
    stroke.segments.insert(stroke.segments.end(), piece.begin(), piece.end());
  }
  return stroke;
}

} // namespace stylevo
