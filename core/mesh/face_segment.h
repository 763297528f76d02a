#pragma once
// A piece of a curve that lies inside one face: both end points are barycentric coordinates in that face.
// Consecutive segments of a curve meet on a shared edge (or at a vertex): end of one == start of the next in 3D.
// Curves, strokes and paths are all std::vector<FaceSegment>.
#include "core/mesh/surface_point.h"

#include <vector>

namespace stylevo {

struct FaceSegment {
  int face = -1;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(); // barycentric start
  Eigen::Vector3d b = Eigen::Vector3d::Zero(); // barycentric end

  SurfacePoint start() const { return SurfacePoint(face, a); }
  SurfacePoint end() const { return SurfacePoint(face, b); }
};

using SurfacePolyline = std::vector<FaceSegment>;

} // namespace stylevo
