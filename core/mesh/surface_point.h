#pragma once
// A point on a triangle mesh: a face index and barycentric coordinates with respect to its three corners
// (faces()(face, 0..2)). A valid point has face in range, bary >= 0 and bary.sum() == 1.
#include <Eigen/Dense>

namespace stylevo {

struct SurfacePoint {
  int face = -1;
  Eigen::Vector3d bary = Eigen::Vector3d(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);

  SurfacePoint() = default;
  SurfacePoint(int f, const Eigen::Vector3d& b) : face(f), bary(b) {}
  bool valid() const { return face >= 0; }
};

} // namespace stylevo
