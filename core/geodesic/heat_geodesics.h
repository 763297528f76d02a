#pragma once
// Heat-method geodesic distance (Crane, Weischedel, Wardetzky 2013) from sources that are surface points and
// curve segments inside faces. The factorisations of M + tL and of L are computed once per body; each query is
// then a pair of back-substitutions. On a surface with boundary the heat step averages the Neumann and
// Dirichlet solutions (Crane et al. section 3.4) unless options say otherwise.
#include "core/mesh/body.h"
#include "core/mesh/face_segment.h"

#include <memory>
#include <vector>

namespace stylevo {

struct HeatGeodesicOptions {
  double timeScale = 1.0;          // t = timeScale * (mean edge length)^2
  bool averageBoundaryConditions = true; // on open surfaces: mean of Neumann and Dirichlet heat solutions
};

class HeatGeodesicSolver {
public:
  explicit HeatGeodesicSolver(const Body& body, HeatGeodesicOptions options = {});
  ~HeatGeodesicSolver();
  HeatGeodesicSolver(const HeatGeodesicSolver&) = delete;
  HeatGeodesicSolver& operator=(const HeatGeodesicSolver&) = delete;

  // #V distances in cm, >= 0, ~0 on the sources. Heat is deposited length-weighted along segments
  // (integral of the hat functions) and unit-weighted at points. Throws Error when there is no source.
  // Const and thread-safe.
  Eigen::VectorXd distance(const std::vector<SurfacePoint>& points, const SurfacePolyline& segments = {}) const;
  Eigen::VectorXd distance(const SurfacePolyline& segments) const { return distance({}, segments); }

  const Body& body() const { return body_; }

private:
  struct Factors;
  const Body& body_;
  HeatGeodesicOptions options_;
  std::unique_ptr<Factors> factors_;
};

// Value of a per-vertex field at a surface point (barycentric interpolation).
double interpolate(const Body& body, const Eigen::VectorXd& vertexValues, const SurfacePoint& p);

} // namespace stylevo
