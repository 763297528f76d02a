#pragma once
// Free ends of the band (field -> curves, paper §3.3): where a styling curve ends inside the domain (not on a
// junction, not on the domain boundary), curves -> field puts a round cap on its band, the set of points within
// delta_d of the curve's end. The chordal axis of that cap stops at the centroid of its terminal triangle, which
// lies 0.3-0.8 delta_d beyond the curve's end: taken as the end, every round trip lengthened a free curve by about
// half a centimetre (measured on mutated designs: a 3 cm stub grew 35 cm in 50 trips and cut a new panel), so a
// design with a free end was no fixed point of regularisation.
//
// BandCaps finds the end where the field puts it, at the centre of the cap: the band's boundary is walked from the
// cap's tip both ways as far as the cap reaches (ahead of the current centre along the curve's direction), a circle
// is fitted to those points in the tangent plane (algebraic fit, radius free: the zero contour of a linearly
// interpolated distance cone lies slightly inside its circle, uniformly, which shrinks the fitted radius and
// leaves the centre), and the centre is re-fitted from the points ahead of it until it stops moving.
#include "core/mesh/trimesh.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace stylevo {

struct BandCapOptions {
  double tangentFrom = 1.0; // cm: the curve's direction at its end, from the axis point this far back from the end
  double tangentTo = 3.0;   //     to the one this far back (the last centimetre is the cap's own axis)
  double minRadius = 0.3;   // cm: a fitted cap outside these radii is no round cap (the end is left where it is)
  double maxRadius = 3.0;
  double maxShift = 3.0; // cm: nor is a centre farther than this from the axis's end
  int iterations = 6;
};

struct BandCap {
  Eigen::Vector3d centre;    // the curve's end, in the tangent plane at the axis's end
  Eigen::Vector3d direction; // the curve's unit direction there, outwards (towards the cap's tip)
  double radius = 0.0;       // the fitted cap radius (~delta_d on a round trip)
  int points = 0;            // boundary points fitted
};

class BandCaps {
public:
  // band: the decimated band mesh (its boundary is the zero contour).
  explicit BandCaps(const TriMesh& band);

  // axis: the chordal axis of one curve, its free end last; normal: the body's normal there. nullopt when the end
  // has no round cap to fit (too few boundary points, a radius or shift out of range, an axis shorter than
  // tangentFrom).
  std::optional<BandCap> fit(const std::vector<Eigen::Vector3d>& axis, const Eigen::Vector3d& normal,
                             const BandCapOptions& options = {}) const;

private:
  const TriMesh& band_;
  std::vector<TriMesh::HalfedgeHandle> boundary_; // one outgoing boundary halfedge per boundary vertex
};

} // namespace stylevo
