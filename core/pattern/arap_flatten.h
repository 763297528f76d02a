#pragma once
// Free-boundary ARAP parameterisation of a disc-like triangle mesh: CGAL's LSCM (Surface_mesh_parameterization,
// LSCM_parameterizer_3, two pinned vertices) as the start, scaled to the 3D area, then ARAP local/global iterations
// (arap_solve.h) with one vertex pinned.
//
// Why not CGAL's ARAP_parameterizer_3 itself (measured on the ten exemplars, issue 15): on 4 of the 59 panels
// (chest_yoke's back, all three diagonal_wrap panels, 9 000-30 000 faces) its global step reported "Cannot solve
// linear system" (Eigen SparseLU on its edge-cotangent matrix with one pinned vertex), and the LSCM fallback's
// conformal map had area ratios 0.26-0.80 and, after the seam-length fit, 700-13 000 flipped triangles. This
// solver's per-triangle formulation (area |J - R|^2, an SPD matrix whatever the angles, degenerate triangles
// without weight) converges on every panel, from CGAL's LSCM start, to a map within 1 % of the 3D area; it is also
// faster (the slow exemplar test, same machine: 30 s CPU before, 25 s now with 200 Anderson-accelerated iterations).
// The CGAL headers are kept inside arap_flatten.cpp: they take long to compile.
#include <Eigen/Dense>

#include <string>

namespace stylevo {

struct ArapOptions {
  int iterations = 200;    // local/global iterations at most (Anderson-accelerated)
  double tolerance = 1e-7; // stop when the energy changes by less than this, relative
};

struct ArapReport {
  int lscmFlipped = 0; // flipped triangles of the LSCM start
  double energy = 0.0; // ARAP energy per unit area at the end (0 for an isometry)
  int iterations = 0;
};

// #v by 2 texture coordinates in the units of `positions`; counter-clockwise faces stay counter-clockwise.
// Throws Error(name + ...) when CGAL cannot build the mesh or LSCM / ARAP fail.
Eigen::MatrixX2d arapFlatten(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces, const std::string& name,
                             const ArapOptions& options = {}, ArapReport* report = nullptr);

// CGAL's LSCM map alone, scaled to the 3D area and oriented like the faces.
Eigen::MatrixX2d lscmFlatten(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces, const std::string& name);

} // namespace stylevo
