#pragma once
// Test helpers: strokes traced along analytic direction functions (a latitude, a meridian, an axis), and the
// angle between a field and a tangent modulo the field's symmetry.
#include "core/streamlines/anchor_stroke.h"
#include "core/streamlines/direction_field.h"
#include "core/streamlines/streamline_tracer.h"

#include <cmath>
#include <functional>

namespace stylevo::test {

inline Eigen::Vector3d faceCentroid(const Body& body, int f) {
  return (body.corner(f, 0) + body.corner(f, 1) + body.corner(f, 2)) / 3.0;
}

inline int nearestVertex(const Body& body, const Eigen::Vector3d& p) {
  int best = 0;
  (body.positions().rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return best;
}

inline SurfacePoint nearestCentroid(const Body& body, const Eigen::Vector3d& p) {
  int best = 0;
  double bestD = 1e300;
  for (int f = 0; f < body.numFaces(); ++f) {
    const double d = (faceCentroid(body, f) - p).squaredNorm();
    if (d < bestD) bestD = d, best = f;
  }
  return SurfacePoint(best, Eigen::Vector3d::Constant(1.0 / 3.0));
}

// A stroke from the face centroid nearest to `from`, following dir(centroid of the current face) for `length` cm.
inline AnchorStroke strokeAlong(const Body& body, const Eigen::Vector3d& from,
                                const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& dir, double length) {
  const SurfacePoint start = nearestCentroid(body, from);
  DirectionChooser chooser = [&](int f, const Eigen::Vector3d&) { return dir(faceCentroid(body, f)); };
  CurveTrace t = traceCurve(body, start, dir(body.position(start)), chooser, length);
  return AnchorStroke{t.segments, 1.0};
}

// Angle in degrees between the field in face f and tangent t, modulo 360/N.
inline double fieldAngleDegrees(const DirectionField& field, int f, const Eigen::Vector3d& t) {
  const double c = std::min(1.0, std::abs(field.direction(f).dot(t.normalized())));
  double a = std::acos(c) * 180.0 / M_PI; // modulo 180
  if (field.symmetry == 4) a = std::min(a, 90.0 - a);
  return a;
}

} // namespace stylevo::test
