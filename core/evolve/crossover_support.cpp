#include "core/evolve/crossover_support.h"

#include "core/geodesic/heat_geodesics.h"
#include "core/mesh/bvh.h"
#include "core/mesh/remesh.h"
#include "core/util/error.h"

#include <limits>

namespace stylevo {

CrossoverSupport::CrossoverSupport(const WorkSurface& ws, const CrossoverSupportOptions& options) : ws_(ws) {
  const Body& fine = ws.surface();
  const Anatomy& anatomy = ws.surfaceAnatomy(); // throws without a domain
  RemeshOptions ro;
  ro.targetEdge = options.coarseEdge;
  ro.iterations = options.remeshIterations;
  coarse_ = std::make_unique<Body>(remesh(fine, ro));
  const Body& c = *coarse_;
  const Eigen::VectorXd invMass = c.vertexAreas().cwiseInverse();
  biLaplacian_ = SparseMatrix(c.cotanLaplacian() * invMass.asDiagonal() * c.cotanLaplacian());
  biLaplacian_.makeCompressed();

  coarseOnFine_.resize(static_cast<size_t>(c.numVertices()));
  coarseRegion_.resize(static_cast<size_t>(c.numVertices()));
  for (int v = 0; v < c.numVertices(); ++v) {
    const ClosestPoint cp = ws.bvh().closestPoint(c.positions().row(v).transpose());
    if (!cp.point.valid()) throw Error("crossover support: a coarse vertex has no closest point on the domain");
    coarseOnFine_[static_cast<size_t>(v)] = cp.point;
    int k = 0;
    cp.point.bary.maxCoeff(&k);
    coarseRegion_[static_cast<size_t>(v)] = anatomy.vertexRegion[static_cast<size_t>(fine.faces()(cp.point.face, k))];
  }
  const FaceBvh coarseBvh(c);
  fineOnCoarse_.resize(static_cast<size_t>(fine.numVertices()));
  for (int v = 0; v < fine.numVertices(); ++v) {
    const ClosestPoint cp = coarseBvh.closestPoint(fine.positions().row(v).transpose());
    if (!cp.point.valid()) throw Error("crossover support: a domain vertex has no closest point on the coarse copy");
    fineOnCoarse_[static_cast<size_t>(v)] = cp.point;
  }
  for (const RegionInterface& i : ws.regionInterfaces()) {
    Eigen::VectorXd d(c.numVertices());
    for (int v = 0; v < c.numVertices(); ++v)
      d[v] = interpolate(fine, i.distance, coarseOnFine_[static_cast<size_t>(v)]);
    interfaceDistance_.push_back(std::move(d));
  }
}

Eigen::VectorXd CrossoverSupport::distanceToSelectionBoundary(const std::vector<bool>& selected) const {
  if (static_cast<int>(selected.size()) != kRegionCount)
    throw Error("distanceToSelectionBoundary: expected one flag per level-3 region");
  Eigen::VectorXd d = Eigen::VectorXd::Constant(coarse_->numVertices(), std::numeric_limits<double>::infinity());
  const std::vector<RegionInterface>& interfaces = ws_.regionInterfaces();
  for (size_t k = 0; k < interfaces.size(); ++k)
    if (selected[static_cast<size_t>(interfaces[k].a)] != selected[static_cast<size_t>(interfaces[k].b)])
      d = d.cwiseMin(interfaceDistance_[k]);
  return d;
}

Eigen::VectorXd CrossoverSupport::toFine(const Eigen::VectorXd& coarseValues) const {
  if (coarseValues.size() != coarse_->numVertices())
    throw Error("crossover support: expected one value per coarse vertex");
  Eigen::VectorXd out(static_cast<Eigen::Index>(fineOnCoarse_.size()));
  for (size_t v = 0; v < fineOnCoarse_.size(); ++v)
    out[static_cast<Eigen::Index>(v)] = interpolate(*coarse_, coarseValues, fineOnCoarse_[v]);
  return out;
}

} // namespace stylevo
