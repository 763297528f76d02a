#pragma once
// Paths on the surface between two surface points, as face-coupled segments (core/mesh/face_segment.h).
// - straight walk: start in a's face heading for b (direction projected into each face), crossing edges until
//   the face holding b is reached; good for nearby points on a smooth surface.
// - shortest path: A* (Dijkstra with a Euclidean heuristic) on the edge graph seeded at a's corners, then pulled
//   taut inside the strip of faces around it (unfolding + funnel algorithm, re-routing the strip around vertices
//   whose far-side angle is below pi), so the result is a locally shortest polyline inside faces, not along edges.
// `path` uses the straight walk when a and b are close (within nearDistance * mean edge length) and the walk
// succeeds, the shortest path otherwise.
#include "core/mesh/body.h"
#include "core/mesh/face_segment.h"

#include <optional>
#include <vector>

namespace stylevo {

struct SurfacePathOptions {
  double nearDistance = 4.0; // in mean edge lengths: below this, try the straight walk first
  int maxWalkFaces = 2000;   // give up a straight walk after crossing this many faces
};

class SurfacePathTracer {
public:
  explicit SurfacePathTracer(const Body& body, SurfacePathOptions options = {});
  SurfacePathTracer(const SurfacePathTracer&) = delete;
  SurfacePathTracer& operator=(const SurfacePathTracer&) = delete;

  // Never empty for a != b on a connected surface (empty when a and b are the same point); consecutive segments join;
  // the first starts at a, the last ends at b (in 3D: when a lies on an edge or a vertex the first segment may sit in
  // a neighbouring face). Segments of zero length are left out. Throws Error when b cannot be reached (different
  // components) or a point is invalid (face out of range, barycentrics not a convex combination).
  SurfacePolyline path(const SurfacePoint& a, const SurfacePoint& b) const;
  // nullopt when the walk hits a boundary, turns back, wanders off or exceeds maxWalkFaces.
  std::optional<SurfacePolyline> straightWalk(const SurfacePoint& a, const SurfacePoint& b) const;
  // Locally shortest path (a geodesic), found from the shortest edge path; const and thread-safe.
  SurfacePolyline shortestPath(const SurfacePoint& a, const SurfacePoint& b) const;

  const Body& body() const { return body_; }

private:
  const Body& body_;
  SurfacePathOptions options_;
};

// Length in cm of a polyline of face segments.
double polylineLength(const Body& body, const SurfacePolyline& segments);

// Path through consecutive points (tracer.path between each pair), concatenated; empty for fewer than two points.
SurfacePolyline joinPoints(const SurfacePathTracer& tracer, const std::vector<SurfacePoint>& points);

} // namespace stylevo
