#include "core/design/curves_to_field.h"

#include "core/design/panels.h"
#include "core/util/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace stylevo {

DesignField scaleDesignField(const Body& body, const Eigen::VectorXd& distance, const DesignFieldOptions& options,
                             Eigen::VectorXi* components) {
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
  if (components) *components = std::move(comp);
  return d;
}

HeatGeodesicOptions designFieldHeatOptions() {
  HeatGeodesicOptions o;
  o.averageBoundaryConditions = false;
  return o;
}

void correctNearCurves(const Body& body, const SurfacePolyline& segments, double radius, Eigen::VectorXd& g) {
  if (radius <= 0.0 || segments.empty()) return;
  // Every segment is listed in the cells its box touches and in their neighbours, so a vertex finds all the
  // segments within radius of it in its own cell: one look-up per vertex, and vertices in no listed cell (most of
  // the body) cost only that look-up. The cells form a flat grid over the listed region (compressed rows of segment
  // indices); were that grid far larger than the lists, the cells grow (each still lists every segment within
  // radius of its vertices, so the result is the same).
  std::vector<Eigen::Vector3d> A(segments.size()), B(segments.size());
  Eigen::Vector3d boxLo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d boxHi = -boxLo;
  for (size_t i = 0; i < segments.size(); ++i) {
    A[i] = body.position(segments[i].start());
    B[i] = body.position(segments[i].end());
    boxLo = boxLo.cwiseMin(A[i].cwiseMin(B[i]));
    boxHi = boxHi.cwiseMax(A[i].cwiseMax(B[i]));
  }
  double cell = radius;
  const double maxCells = 64.0 * static_cast<double>(segments.size()) + 4096.0;
  auto cellCount = [&](double c) {
    const Eigen::Vector3d n = ((boxHi - boxLo) / c).array() + 3.0;
    return n.x() * n.y() * n.z();
  };
  while (cellCount(cell) > maxCells) cell *= 2.0;
  // floor(x / cell) as an int (the cast rounds towards zero; one down for negative non-integers).
  auto cellIndex = [&](double x) {
    const double q = x / cell;
    const int i = static_cast<int>(q);
    return static_cast<double>(i) > q ? i - 1 : i;
  };
  auto cellOf = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3i(cellIndex(p.x()), cellIndex(p.y()), cellIndex(p.z()));
  };
  const Eigen::Vector3i lo = cellOf(boxLo).array() - 1, hi = cellOf(boxHi).array() + 1;
  const Eigen::Vector3i dim = (hi - lo).array() + 1;
  auto flatIndex = [&](int x, int y, int z) {
    return ((z - lo.z()) * dim.y() + (y - lo.y())) * dim.x() + (x - lo.x());
  };
  const int numCells = dim.x() * dim.y() * dim.z();
  std::vector<int> cellStart(numCells + 1, 0), cellSegments;
  std::vector<std::array<Eigen::Vector3i, 2>> segCells(segments.size());
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      for (int c = 0; c < numCells; ++c) cellStart[c + 1] += cellStart[c];
      fill.assign(cellStart.begin(), cellStart.end() - 1);
      cellSegments.resize(static_cast<size_t>(cellStart[numCells]));
    }
    for (size_t i = 0; i < segments.size(); ++i) {
      if (pass == 0) segCells[i] = {cellOf(A[i].cwiseMin(B[i])), cellOf(A[i].cwiseMax(B[i]))};
      const auto& [slo, shi] = segCells[i];
      for (int z = slo.z() - 1; z <= shi.z() + 1; ++z)
        for (int y = slo.y() - 1; y <= shi.y() + 1; ++y)
          for (int x = slo.x() - 1; x <= shi.x() + 1; ++x) {
            const int c = flatIndex(x, y, z);
            if (pass == 0)
              ++cellStart[c + 1];
            else
              cellSegments[fill[c]++] = static_cast<int>(i);
          }
    }
  }
  const auto& FN = body.faceNormals();
  // Per segment: the start, direction, 1 / squared length, midpoint and half length (a bounding sphere for a cheap
  // rejection), and its face's normal.
  struct Seg {
    Eigen::Vector3d a, ab, mid, n;
    double invL2, reach2;
  };
  std::vector<Seg> segs(segments.size());
  for (size_t i = 0; i < segments.size(); ++i) {
    Seg& q = segs[i];
    q.a = A[i];
    q.ab = B[i] - A[i];
    const double l2 = q.ab.squaredNorm();
    q.invL2 = l2 > 0.0 ? 1.0 / l2 : 0.0;
    q.mid = 0.5 * (A[i] + B[i]);
    const double reach = radius + 0.5 * std::sqrt(l2);
    q.reach2 = reach * reach;
    q.n = FN.row(segments[i].face).transpose();
  }
  const double r2 = radius * radius;
  for (int v = 0; v < body.numVertices(); ++v) {
    const Eigen::Vector3d p = body.positions().row(v).transpose();
    const Eigen::Vector3i c = cellOf(p);
    if ((c.array() < lo.array()).any() || (c.array() > hi.array()).any()) continue;
    const int ci = flatIndex(c.x(), c.y(), c.z());
    if (cellStart[ci] == cellStart[ci + 1]) continue;
    const Eigen::Vector3d n = body.vertexNormals().row(v).transpose();
    double best2 = r2; // the exact distance replaces the heat distance, also where the heat distance is smaller
    bool found = false;
    for (int m = cellStart[ci]; m < cellStart[ci + 1]; ++m) {
      const int i = cellSegments[m];
      const Seg& q = segs[i];
      if ((p - q.mid).squaredNorm() >= q.reach2) continue;
      if (q.n.dot(n) < 0.5) continue; // the other side of a crease
      const double t = std::clamp((p - q.a).dot(q.ab) * q.invL2, 0.0, 1.0);
      const double d2 = (q.a + t * q.ab - p).squaredNorm();
      if (d2 < best2) {
        best2 = d2;
        found = true;
      }
    }
    if (found) g[v] = std::sqrt(best2);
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
                          const CurvesToFieldOptions& options, Eigen::VectorXd* distance, Eigen::VectorXi* components) {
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
  DesignField d = scaleDesignField(solver.body(), g, options.field, components);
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
