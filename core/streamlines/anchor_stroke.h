#pragma once
// Anchor streamlines (paper §3.2): strokes the designer draws on the body. Each stroke is a polyline of
// face-coupled segments; the direction field (direction_field.h) interpolates their tangents.
#include "core/mesh/face_segment.h"
#include "core/mesh/surface_path.h"

#include <vector>

namespace stylevo {

// Symmetry of the interpolated field: Four = a direction modulo 90° (the default: Eq. (1) scores θ and π/2 − θ
// alike), Two = a line field (direction modulo 180°).
enum class FieldSymmetry { Four, Two };

// N of the N-direction field: 4 or 2.
inline int symmetryOrder(FieldSymmetry s) {
  return s == FieldSymmetry::Four ? 4 : 2;
}

struct AnchorStroke {
  SurfacePolyline segments;
  double weight = 1.0; // relative weight of this stroke's targets (> 0)
};

// Joins consecutive picked points by surface paths (SurfacePathTracer::path). Coincident consecutive points are
// skipped. Throws Error for fewer than two distinct points.
AnchorStroke strokeFromPoints(const SurfacePathTracer& tracer, const std::vector<SurfacePoint>& points);

struct StrokeSet {
  std::vector<AnchorStroke> strokes;
  FieldSymmetry symmetry = FieldSymmetry::Four;
};

} // namespace stylevo
