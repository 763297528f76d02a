#pragma once
// Level-set curves on a surface: the zero set of a per-vertex function (exactly the zero set of a function
// that is linear over each face, e.g. a plane's signed distance) as face-coupled polylines, and clipping of
// polylines to where another such function is >= 0. Used to author designs from planes through landmarks
// (exemplars) and to build test networks.
#include "core/mesh/body.h"
#include "core/mesh/face_segment.h"

#include <vector>

namespace stylevo {

// #V values of n.x + d for the plane (n, d) (n need not be unit).
Eigen::VectorXd planeFunction(const Body& body, const Eigen::Vector3d& normal, double offset);
Eigen::VectorXd planeThrough(const Body& body, const Eigen::Vector3d& point, const Eigen::Vector3d& normal);

// Connected pieces of { f = 0 }: closed loops (front().a == back().b in 3D) and open chains ending on the
// domain boundary. Vertices with f == 0 count as positive, so every piece crosses faces cleanly.
std::vector<SurfacePolyline> levelSetCurves(const Body& body, const Eigen::VectorXd& f);

// The parts of a polyline where h >= 0 (h interpolated linearly inside each face; each segment is cut at its
// crossing). Pieces shorter than minLength (cm) are dropped.
std::vector<SurfacePolyline> clipPolyline(const Body& body, const SurfacePolyline& line, const Eigen::VectorXd& h,
                                          double minLength = 0.0);
std::vector<SurfacePolyline> clipPolylines(const Body& body, const std::vector<SurfacePolyline>& lines,
                                           const Eigen::VectorXd& h, double minLength = 0.0);

} // namespace stylevo
