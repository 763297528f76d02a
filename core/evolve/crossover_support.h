#pragma once
// Per-surface data for a fast crossover blend (ALGORITHMS.md "Bounded biharmonic blend"): w is a smooth blending
// weight, so the bounded biharmonic problem is solved on a coarse copy of the garment domain (isotropic remesh to
// ~2.5 cm edges, a tenth of the vertices) and interpolated back to the domain's vertices. Built once per work surface
// (~0.4 s on the default body), then immutable and shared const by every crossover, from any thread.
#include "core/anatomy/anatomy.h"
#include "core/mesh/body.h"
#include "core/mesh/surface_point.h"
#include "core/work/work_surface.h"

#include <memory>
#include <vector>

namespace stylevo {

struct CrossoverSupportOptions {
  double coarseEdge = 2.5; // cm: target edge length of the coarse domain (ALGORITHMS.md: 2-3 cm)
  int remeshIterations = 5;
};

class CrossoverSupport {
public:
  // Throws Error when the work surface has no domain.
  explicit CrossoverSupport(const WorkSurface& ws, const CrossoverSupportOptions& options = {});
  CrossoverSupport(const CrossoverSupport&) = delete;
  CrossoverSupport& operator=(const CrossoverSupport&) = delete;

  const WorkSurface& workSurface() const { return ws_; }
  const Body& coarse() const { return *coarse_; }
  // Q = L M^-1 L of the coarse domain.
  const SparseMatrix& biLaplacian() const { return biLaplacian_; }
  // Per coarse vertex: its closest point on ws.surface() and the level-3 region there (of the nearest corner).
  const std::vector<SurfacePoint>& coarseOnFine() const { return coarseOnFine_; }
  const std::vector<Region>& coarseRegion() const { return coarseRegion_; }
  // Per vertex of ws.surface(): its closest point on the coarse domain.
  const std::vector<SurfacePoint>& fineOnCoarse() const { return fineOnCoarse_; }
  // WorkSurface::distanceToSelectionBoundary at the coarse vertices (the interface distances interpolated there).
  Eigen::VectorXd distanceToSelectionBoundary(const std::vector<bool>& selected) const;
  // Coarse vertex values -> the value at every vertex of ws.surface() (barycentric at fineOnCoarse()).
  Eigen::VectorXd toFine(const Eigen::VectorXd& coarseValues) const;

private:
  const WorkSurface& ws_;
  std::unique_ptr<Body> coarse_;
  SparseMatrix biLaplacian_;
  std::vector<SurfacePoint> coarseOnFine_;
  std::vector<Region> coarseRegion_;
  std::vector<SurfacePoint> fineOnCoarse_;
  std::vector<Eigen::VectorXd> interfaceDistance_; // per ws.regionInterfaces(), #V of coarse()
};

} // namespace stylevo
