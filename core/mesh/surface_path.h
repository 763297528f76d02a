#pragma once
// Paths on the surface between two surface points, as face-coupled segments (core/mesh/face_segment.h).
// - straight walk: start in a's face heading for b (direction projected into each face), crossing edges until
//   the face holding b is reached; good for nearby points on a smooth surface.
// - shortest path: Dijkstra on the edge graph seeded at a's corners, then straightened inside the strip of faces
//   it crosses (funnel / edge-flip shortening), so the result is a polyline inside faces, not along edges.
// `path` uses the straight walk when a and b are close (within nearDistance * mean edge length) and the walk
// succeeds, the shortest path otherwise.
#include "core/mesh/body.h"
#include "core/mesh/face_segment.h"

#include <optional>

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

  // Never empty for a != b on a connected surface; consecutive segments join; first starts at a, last ends at b.
  // Throws Error when b cannot be reached (different components).
  SurfacePolyline path(const SurfacePoint& a, const SurfacePoint& b) const;
  std::optional<SurfacePolyline> straightWalk(const SurfacePoint& a, const SurfacePoint& b) const;
  SurfacePolyline shortestPath(const SurfacePoint& a, const SurfacePoint& b) const;

  const Body& body() const { return body_; }

private:
  const Body& body_;
  SurfacePathOptions options_;
};

// Length in cm of a polyline of face segments.
double polylineLength(const Body& body, const SurfacePolyline& segments);

} // namespace stylevo
