#pragma once
// Cut lines: a piece's sew line offset outward by the seam allowance, edge by edge (Clipper, Angus Johnson's
// polygon offsetting: each sew line edge run is offset as an open path by its own allowance and the results are
// unioned with the sew polygon, so seams and hems may have different allowances).
#include <Eigen/Dense>

#include <vector>

namespace stylevo {

struct AllowanceRun {
  int first = 0, count = 0; // sew line points first .. first + count (cyclic)
  double allowance = 1.0;   // cm
};

// Closed counter-clockwise outline. Throws Error when the offset does not give one outer polygon.
std::vector<Eigen::Vector2d> offsetSewLine(const std::vector<Eigen::Vector2d>& sewLine,
                                           const std::vector<AllowanceRun>& runs, bool roundJoins);

// Signed area (positive counter-clockwise) of a closed polygon.
double polygonArea(const std::vector<Eigen::Vector2d>& polygon);

} // namespace stylevo
