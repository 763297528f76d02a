#pragma once
// ARAP parameterisation of a disc-like triangle mesh through CGAL's Surface_mesh_parameterization
// (ARAP_parameterizer_3, Liu et al. 2008 local/global, LSCM initialisation, free boundary). The CGAL headers are
// kept inside arap_flatten.cpp: they take long to compile.
#include <Eigen/Dense>

#include <string>

namespace stylevo {

struct ArapOptions {
  int iterations = 50;     // local/global iterations at most (CGAL's default)
  double tolerance = 1e-6; // stop when the energy changes less than this
};

// #v by 2 texture coordinates, in the units of `positions` (ARAP keeps the scale); counter-clockwise faces stay
// counter-clockwise. When ARAP's linear system cannot be solved and usedLscm is given, CGAL's LSCM result is
// returned instead and *usedLscm set. Throws Error(name + ...) when CGAL cannot build the mesh or both fail.
Eigen::MatrixX2d arapFlatten(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces, const std::string& name,
                             const ArapOptions& options = {}, bool* usedLscm = nullptr);

} // namespace stylevo
