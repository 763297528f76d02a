#pragma once
// Heat-method geodesic distance (Crane, Weischedel, Wardetzky 2013, "Geodesics in Heat") from sources that are
// surface points and curve segments inside faces (ALGORITHMS.md "Heat-method distance from curves").
// The factorisations of M + tL (and, on open surfaces, of its interior block) and of L are computed once per
// body; each query is then a few back-substitutions. On a surface with boundary the heat step averages the
// Neumann and Dirichlet solutions (Crane et al. section 3.4) unless options say otherwise.
#include "core/mesh/body.h"
#include "core/mesh/face_segment.h"

#include <memory>
#include <vector>

namespace stylevo {

struct HeatGeodesicOptions {
  double timeScale = 1.0;                // t = timeScale * (mean edge length)^2
  bool averageBoundaryConditions = true; // on open surfaces: mean of Neumann and Dirichlet heat solutions
  bool parallelFactorisation = true;     // factor the heat operator on a second thread while L is factored
  // Heat step on the intrinsic Delaunay triangulation's Laplacian (all weights >= 0: the maximum principle holds on
  // meshes with obtuse triangles); false: the mesh's cotan Laplacian with negative weights set to 0.
  bool intrinsicDelaunay = true;
};

class HeatGeodesicSolver {
public:
  // Factors the heat and Poisson operators of the body (which must outlive the solver). Throws Error when the
  // body has no edges of positive length or a factorisation fails.
  explicit HeatGeodesicSolver(const Body& body, HeatGeodesicOptions options = {});
  ~HeatGeodesicSolver();
  HeatGeodesicSolver(const HeatGeodesicSolver&) = delete;
  HeatGeodesicSolver& operator=(const HeatGeodesicSolver&) = delete;

  // #V distances in cm, >= 0; +infinity on connected components that hold no source.
  // Near the sources: in a face holding sources X is the exact direction away from them (the heat gradient cannot
  // resolve the kink inside one face), and the additive constant is fitted so that the vertices of the source faces
  // and of the faces around them get their exact (straight, that close) distances to those sources on average. So a
  // source at a vertex gets ~0 there, and interpolated at a source inside a face the result is the linear interpolant
  // of the true distances of its corners (< half an edge), not 0. Negative values are clamped to 0. Heat deposited
  // (integrals of the hat functions against the source measure):
  // - a segment p->q of length l in face f adds l (b_p[v] + b_q[v]) / 2 to its three corners: a curve carries one
  //   unit of heat per cm;
  // - a point adds w * b[v], with w = pointWeight() = sqrt(40 pi t) cm: the heat of a point of that mass and of a
  //   unit-density line then match at distance 20 sqrt(t) (see the .cpp), so mixing points and curves gives the
  //   distance to their union rather than favouring either kind.
  // A segment shorter than 1e-9 mean edge lengths counts as a point at its start.
  // Cost: the heat and Poisson back-substitutions (three on open bodies when averaging boundary conditions), done in
  // the factors' permuted orders (the heat right-hand side scattered once into the heated corners), one pass over
  // the faces that forms the Poisson right-hand side -div X straight from u (no gradient or divergence matrix), and
  // the near-source corrections, O(1) per source face on precomputed face rings and packed positions (prefetched for
  // random sources): the exact direction in closed form (edge integrals; sampled 64 times in faces holding several
  // elements) and the exact distances of its ring's vertices (about 12). Measured (bench/heat_geodesics_bench, CPU
  // medians, same run, loaded machine) on the shared 23,752-vertex male body: one back-substitution pair 3.0 ms;
  // 1 / 20 / 200 / 1000 random face points 2.7 / 2.8 / 3.1 / 3.7 ms (before: 4.4 / 4.5 / 5.3 / 7.2); on the default
  // body (34k vertices): pair 5.3, 1000 points 5.9 (before 9.9); raglan's 2046 segments on its garment domain: pair
  // 4.1-4.5, query 5.1 (before 9.4); few sources come in under the pair (the forward substitution skips the zeros
  // of a sparse right-hand side). The face pass costs ~0.45 ms whatever the sources. The corrections cost
  // ~0.33 us per random point (0.12 ms directions + 0.21 ms ring fit for 1000) and ~0.41 us per curve segment
  // (0.48 + 0.35 ms for raglan's 2046: ~19 % of a pair); they buy a zero set at the exact curve inside its faces
  // instead of at the nearest vertices (the heat gradient cannot resolve the kink within one face), and an additive
  // constant that gives the near-source vertices their straight distances (the heat step alone is off by a few mm
  // to cm there: at junctions, in creases, at the boundary).
  // Throws Error when there is no source or a source is not a valid point of this body. Const and thread-safe.
  Eigen::VectorXd distance(const std::vector<SurfacePoint>& points, const SurfacePolyline& segments = {}) const;
  Eigen::VectorXd distance(const SurfacePolyline& segments) const { return distance({}, segments); }

  // Building blocks, exposed for benchmarks and for callers needing heat diffusion itself.
  // Neumann heat step: solves (M + tL+) u = rhs (#V), L+ = the intrinsic Delaunay cotan Laplacian (or L with its
  // negative weights set to 0, see options); identical to L on a Delaunay mesh. The Poisson step uses L itself.
  Eigen::VectorXd solveHeat(const Eigen::VectorXd& rhs) const;
  // Dirichlet heat step (u = 0 on boundary vertices): solves the interior block; equals solveHeat on a closed body.
  Eigen::VectorXd solveHeatDirichlet(const Eigen::VectorXd& rhs) const;
  // Poisson step: a solution of L phi = rhs (#V; rhs is projected to zero sum per connected component).
  Eigen::VectorXd solvePoisson(const Eigen::VectorXd& rhs) const;

  double time() const { return time_; }                                  // t, cm^2
  int intrinsicFlips() const { return intrinsicFlips_; }                 // edges flipped for the heat Laplacian
  double pointWeight() const;                                            // sqrt(40 pi t), cm
  bool averagesBoundaryConditions() const { return averageBoundaries_; } // true on open bodies when asked
  const Body& body() const { return body_; }

private:
  struct Factors;
  const Body& body_;
  HeatGeodesicOptions options_;
  double time_ = 0.0;
  int intrinsicFlips_ = 0;
  bool averageBoundaries_ = false;
  std::unique_ptr<Factors> factors_;
};

// Value of a per-vertex field at a surface point (barycentric interpolation).
double interpolate(const Body& body, const Eigen::VectorXd& vertexValues, const SurfacePoint& p);

} // namespace stylevo
