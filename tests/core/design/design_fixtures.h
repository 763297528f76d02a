#pragma once
// Test networks on analytic surfaces, built from plane sections (core/design/level_set_curves.h).
#include "core/design/curve_network.h"
#include "core/design/level_set_curves.h"
#include "core/mesh/primitives.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace stylevo::test {

// Plane n.x = c cut with the surface, optionally clipped to where clip.x >= clipOffset.
inline std::vector<SurfacePolyline> section(const Body& body, const Eigen::Vector3d& n, double c) {
  return levelSetCurves(body, planeFunction(body, n, -c));
}

inline std::vector<SurfacePolyline> clippedSection(const Body& body, const Eigen::Vector3d& n, double c,
                                                   const Eigen::Vector3d& clipNormal, double clipOffset) {
  return clipPolylines(body, section(body, n, c), planeFunction(body, clipNormal, -clipOffset));
}

// The distance from p to the nearest junction of net (infinity: none).
inline double nearestJunction(const CurveNetwork& net, const Eigen::Vector3d& p) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& node : net.nodes)
    if (node.kind == CurveNodeKind::Junction) nearest = std::min(nearest, (node.position - p).norm());
  return nearest;
}

inline std::vector<SurfacePolyline> concat(std::vector<SurfacePolyline> a, const std::vector<SurfacePolyline>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Splits every polyline at points where another polyline's segment ends (so T and X crossings become curve ends).
// The plane-section fixtures cross at points that are not segment ends, so we build crossings by clipping instead:
// an X on a sphere is the equator (y = 0) clipped into x >= 0 and x <= 0 halves plus the meridian (x = 0) clipped
// into y >= 0 and y <= 0 halves; all four pieces end at the two crossing points.
inline std::vector<SurfacePolyline> sphereX(const Body& s) {
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY();
  auto eq = section(s, Y, 0.0);
  auto mer = section(s, X, 0.0);
  auto out = clipPolylines(s, eq, planeFunction(s, X, 0.0));
  out = concat(out, clipPolylines(s, eq, planeFunction(s, -X, 0.0)));
  out = concat(out, clipPolylines(s, mer, planeFunction(s, Y, 0.0)));
  out = concat(out, clipPolylines(s, mer, planeFunction(s, -Y, 0.0)));
  return out;
}

// A T on a sphere: the equator (split at x = 0) and the northern half of the meridian x = 0: two T junctions.
inline std::vector<SurfacePolyline> sphereT(const Body& s) {
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY();
  auto eq = section(s, Y, 0.0);
  auto out = clipPolylines(s, eq, planeFunction(s, X, 0.0));
  out = concat(out, clipPolylines(s, eq, planeFunction(s, -X, 0.0)));
  out = concat(out, clipPolylines(s, section(s, X, 0.0), planeFunction(s, Y, 0.0)));
  return out;
}

} // namespace stylevo::test
