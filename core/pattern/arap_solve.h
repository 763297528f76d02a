#pragma once
// As-rigid-as-possible local/global iterations (Liu et al. 2008, "A Local/Global Approach to Mesh
// Parameterization", ARAP model) from a given start map, with a chosen set of vertices held fixed: the energy
// sum_t area_t |J_t - R_t|^2 over the triangles' 3D -> 2D Jacobians J_t, R_t the rotation nearest J_t (local step),
// then the map minimising it for fixed R_t (global step: one sparse Cholesky factorisation of the cotangent
// Laplacian restricted to the free vertices, reused by every iteration).
//
// Used twice by flattening (flatten.h): with one vertex pinned from CGAL's LSCM map (a free-boundary ARAP; CGAL's
// own ARAP_parameterizer_3 starts from a mean-value map onto a circle, which folds long pieces), and with the whole
// boundary held at its seam-length fit (the interior re-solved so it follows the fitted boundary without folding).
#include <Eigen/Dense>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace stylevo {

struct ArapSolveOptions {
  int iterations = 50;     // local/global iterations at most
  double tolerance = 1e-7; // stop when the energy changes by less than this, relative
};

struct ArapSolveResult {
  double energy = 0.0; // sum_t area_t |J_t - R_t|^2 / sum_t area_t, at the end
  int iterations = 0;
};

// Edge springs added to the ARAP energy (the seam-length-constrained solve of flatten.h): sum_e weight_e |uv_b -
// uv_a - t_e|^2 over edges a -> b, with targets t_e that the local step takes from the current map (`project`, e.g.
// the nearest edge vectors whose runs have their 3D lengths), as it takes the rotations. One factorisation still
// serves every iteration (the springs add a constant graph Laplacian).
struct EdgeSprings {
  std::vector<std::array<int, 2>> edges; // vertex a, vertex b
  std::vector<double> weights;           // per edge, > 0 (cm^2-like: compare with the triangles' areas)
  // Targets for the current map: `targets` (one per edge) is filled from uv.
  std::function<void(const Eigen::MatrixX2d& uv, std::vector<Eigen::Vector2d>& targets)> project;
};

// Updates uv (#v by 2) in place; vertices with fixed[v] keep their coordinates (at least one must be fixed).
// Throws Error(name + ...) when the system cannot be factorised (a vertex set not connected to a fixed vertex).
// `springs` (optional) adds the edge springs above; the reported energy then includes them.
ArapSolveResult arapSolve(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces,
                          const std::vector<bool>& fixed, Eigen::MatrixX2d& uv, const std::string& name,
                          const ArapSolveOptions& options = {}, const EdgeSprings* springs = nullptr);

// Untangling: every free vertex of a flipped triangle moves to the centre of the kernel of its 1-ring (the points
// from which every incident triangle is counter-clockwise: the intersection of the half-planes left of the incident
// triangles' opposite edges), when that kernel is not empty; repeated while it helps. Returns the flipped triangles
// left.
int untangle(const Eigen::MatrixX3i& faces, const std::vector<bool>& fixed, Eigen::MatrixX2d& uv, int rounds = 10);

// Triangles with 2D signed area <= 0 (a counter-clockwise face mapped clockwise or to a point).
int countFlipped(const Eigen::MatrixX3i& faces, const Eigen::MatrixX2d& uv);

} // namespace stylevo
