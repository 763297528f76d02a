#include "core/design/curves_to_field.h"

#include "core/design/panels.h"
#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace stylevo {

DesignField scaleDesignField(const Body& body, const Eigen::VectorXd& distance, const DesignFieldOptions& options) {
  const double delta = options.deltaD;
  DesignField d = distance.cwiseMax(0.0).array() - delta;
  Eigen::VectorXi comp;
  const int n = positiveComponents(body, d, comp);
  // A surface component that holds no curve has distance +inf (the heat solve never reaches it): it is one panel at
  // dMax, and the finite peak of a component ignores such vertices (inf * dMax / inf would be NaN).
  std::vector<double> peak(n, 0.0);
  for (int v = 0; v < d.size(); ++v)
    if (comp[v] >= 0 && std::isfinite(d[v])) peak[comp[v]] = std::max(peak[comp[v]], d[v]);
  for (int v = 0; v < d.size(); ++v) {
    if (comp[v] >= 0)
      d[v] = std::isfinite(d[v]) ? d[v] * options.dMax / peak[comp[v]] // peak > 0: the component has d[v] > 0
                                 : options.dMax;
    else if (d[v] < 0.0)
      d[v] *= options.dMin / delta;
    // d[v] == 0 exactly (g == deltaD) stays 0: on the band's edge.
  }
  return d;
}

HeatGeodesicOptions designFieldHeatOptions() {
  HeatGeodesicOptions o;
  o.averageBoundaryConditions = false;
  return o;
}

void correctNearCurves(const Body& body, const SurfacePolyline& segments, double radius, Eigen::VectorXd& g) {
  if (radius <= 0.0 || segments.empty()) return;
  const double cell = radius;
  auto cellOf = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell)), static_cast<int>(std::floor(p.y() / cell)),
                           static_cast<int>(std::floor(p.z() / cell)));
  };
  auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<std::int64_t>(c.x() + 100000) * 200003 + (c.y() + 100000)) * 200003 + (c.z() + 100000);
  };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  std::vector<Eigen::Vector3d> A(segments.size()), B(segments.size());
  for (size_t i = 0; i < segments.size(); ++i) {
    A[i] = body.position(segments[i].start());
    B[i] = body.position(segments[i].end());
    const Eigen::Vector3i lo = cellOf(A[i].cwiseMin(B[i])), hi = cellOf(A[i].cwiseMax(B[i]));
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) grid[key(Eigen::Vector3i(x, y, z))].push_back(static_cast<int>(i));
  }
  // Vertex normals: area-weighted face normals.
  Eigen::MatrixX3d vn = Eigen::MatrixX3d::Zero(body.numVertices(), 3);
  for (int f = 0; f < body.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) vn.row(body.faces()(f, k)) += body.faceAreas()[f] * body.faceNormals().row(f);
  for (int v = 0; v < body.numVertices(); ++v) {
    const Eigen::Vector3d p = body.positions().row(v).transpose();
    const Eigen::Vector3d n = vn.row(v).normalized().transpose();
    const Eigen::Vector3i c = cellOf(p);
    double best = g[v];
    for (int x = c.x() - 1; x <= c.x() + 1; ++x)
      for (int y = c.y() - 1; y <= c.y() + 1; ++y)
        for (int z = c.z() - 1; z <= c.z() + 1; ++z) {
          auto it = grid.find(key(Eigen::Vector3i(x, y, z)));
          if (it == grid.end()) continue;
          for (int i : it->second) {
            if (body.faceNormals().row(segments[i].face).dot(n) < 0.5) continue; // the other side of a crease
            const Eigen::Vector3d ab = B[i] - A[i];
            const double l2 = ab.squaredNorm();
            const double t = l2 > 0.0 ? std::clamp((p - A[i]).dot(ab) / l2, 0.0, 1.0) : 0.0;
            const double d = (A[i] + t * ab - p).norm();
            if (d < radius) best = std::min(best, d);
          }
        }
    g[v] = best;
  }
  // The corners of every face a segment runs through get their exact distance to it whatever their normal:
  // inside one face the straight distance is the surface distance. In a sharp fold (the front of the armpit on
  // the default body, face normals 90 degrees apart) the normal test above skipped them, their heat distance
  // stayed above deltaD, the band had a hole on the curve itself and two panels leaked into one (princess
  // lines).
  for (size_t i = 0; i < segments.size(); ++i) {
    const Eigen::Vector3d ab = B[i] - A[i];
    const double l2 = ab.squaredNorm();
    for (int k = 0; k < 3; ++k) {
      const int v = body.faces()(segments[i].face, k);
      const Eigen::Vector3d p = body.positions().row(v).transpose();
      const double t = l2 > 0.0 ? std::clamp((p - A[i]).dot(ab) / l2, 0.0, 1.0) : 0.0;
      g[v] = std::min(g[v], (A[i] + t * ab - p).norm());
    }
  }
}

DesignField curvesToField(const HeatGeodesicSolver& solver, const CurveNetwork& curves,
                          const CurvesToFieldOptions& options, Eigen::VectorXd* distance) {
  if (curves.empty()) throw Error("curves to field: the design has no curves");
  const SurfacePolyline segments = curves.allSegments();
  Eigen::VectorXd g = solver.distance(segments);
  correctNearCurves(solver.body(), segments, options.nearRadius, g);
  // A curve must cut every mesh edge it crosses out of its panels: where both ends of a crossed edge are more
  // than deltaD from the curve (edges longer than the band, e.g. slivers in the fold at the front of the
  // armpit), the end closer to the crossing is pulled into the band (to 0.9 deltaD). Without it the two
  // positive ends stay joined across the curve and the panels on its two sides count as one.
  const Body& body = solver.body();
  const double inside = 0.9 * options.field.deltaD;
  for (const FaceSegment& seg : segments)
    for (const Eigen::Vector3d& bary : {seg.a, seg.b}) {
      int zero = -1;
      for (int k = 0; k < 3; ++k)
        if (std::abs(bary[k]) < 1e-9) zero = k;
      if (zero < 0) continue; // not on an edge
      const int k1 = (zero + 1) % 3, k2 = (zero + 2) % 3;
      const int v1 = body.faces()(seg.face, k1), v2 = body.faces()(seg.face, k2);
      if (g[v1] <= inside || g[v2] <= inside) continue;
      const int v = bary[k1] >= bary[k2] ? v1 : v2;
      g[v] = inside;
    }
  DesignField d = scaleDesignField(solver.body(), g, options.field);
  if (distance) *distance = std::move(g);
  return d;
}

DesignField curvesToField(const HeatGeodesicSolver& solver, const CurveNetwork& curves,
                          const DesignFieldOptions& options, Eigen::VectorXd* distance) {
  CurvesToFieldOptions o;
  o.field = options;
  return curvesToField(solver, curves, o, distance);
}

} // namespace stylevo
