#pragma once
// Internal to core/anatomy: the openings of a loaded body (boundary loops: a body exported without its head, hands or
// feet, or cut open at the neck or wrists) and the body with each of them capped by a fan round its centroid, on
// which the slices of detection run (a slice of an open mesh breaks at the hole). The capped body keeps the
// original's vertices and faces first, so a surface point on an original face means the same on both.
#include "core/mesh/body.h"

#include <Eigen/Dense>
#include <optional>
#include <vector>

namespace stylevo::anatomy_detail {

struct Opening {
  std::vector<int> loop;                              // boundary vertices in order
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(); // of the loop's vertices
  double perimeter = 0;                               // cm
};

struct CappedBody {
  std::optional<Body> capped;    // none when the body has no openings
  int originalFaces = 0;         // faces [0, originalFaces) are the original's
  std::vector<Opening> openings; // one per capped hole
  // The body detection slices: the capped one, or `original` when it had no openings.
  const Body& body(const Body& original) const { return capped ? *capped : original; }
};

// Every boundary loop of the body, and the body with each closed by a fan of triangles round its centroid (oriented
// as the faces beside it).
CappedBody capOpenings(const Body& body);

// Of the openings' centres (in any frame), the one nearest `p`, within `within` cm; -1 when none.
int openingNear(const std::vector<Eigen::Vector3d>& centres, const Eigen::Vector3d& p, double within);

} // namespace stylevo::anatomy_detail
