#pragma once
// Bounding-volume hierarchy over a Body's faces: closest surface point (projection) and ray hits (picking).
// Built once per body; queries are const and thread-safe.
#include "core/mesh/body.h"

#include <limits>
#include <optional>
#include <vector>

namespace stylevo {

struct ClosestPoint {
  SurfacePoint point;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double distance = std::numeric_limits<double>::infinity();
};

struct RayHit {
  SurfacePoint point;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double t = 0.0; // origin + t * direction (direction need not be unit)
};

class FaceBvh {
public:
  explicit FaceBvh(const Body& body);
  FaceBvh(const FaceBvh&) = delete;
  FaceBvh& operator=(const FaceBvh&) = delete;

  // Closest point on the surface to q; only faces within maxDistance are considered (returns an invalid
  // point when none is).
  ClosestPoint closestPoint(const Eigen::Vector3d& q,
                            double maxDistance = std::numeric_limits<double>::infinity()) const;
  // First hit of the ray origin + t dir, t in (0, tMax].
  std::optional<RayHit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                  double tMax = std::numeric_limits<double>::infinity()) const;

private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int left = -1, right = -1; // children, or -1 for a leaf
    int begin = 0, end = 0;    // range in faceOrder_ for a leaf
  };
  const Body& body_;
  std::vector<Node> nodes_;
  std::vector<int> faceOrder_;
};

} // namespace stylevo
