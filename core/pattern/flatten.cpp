#include "core/pattern/flatten.h"

#include "core/pattern/arap_solve.h"
#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

namespace stylevo {
namespace {

// Moves the boundary so each seam edge (sewn to another piece or to the other side of a cut) has its 3D length;
// garment edges (hems, cuffs) are not sewn and keep their ARAP direction, taking up most of the closure gap
// (weighted least squares: e_i = t_i - gap / (w_i sum 1/w), with 1/w_i the edge length, times 100 on garment
// edges). Returns the displacement (#boundary by 2).
Eigen::MatrixX2d fitBoundary(const PanelMesh& m, const Eigen::MatrixX2d& uv, const FlattenOptions& options,
                             double& worstSeam) {
  worstSeam = 0.0;
  const int n = static_cast<int>(m.boundary.size());
  std::vector<double> target(n), share(n);
  std::vector<bool> sewn(n);
  std::vector<Eigen::Vector2d> e(n);
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double sumInverse = 0.0;
  for (int i = 0; i < n; ++i) {
    const int a = m.boundary[i], b = m.boundary[(i + 1) % n];
    target[i] = (m.positions.row(b) - m.positions.row(a)).norm();
    e[i] = (uv.row(b) - uv.row(a)).transpose();
    centroid += uv.row(a).transpose();
    sewn[i] = m.boundaryNeighbour.empty() || m.boundaryNeighbour[i] != kGarmentEdge;
    // 1 / weight: proportional to length, so short edges (cut points near a corner) never reverse.
    share[i] = (sewn[i] ? 1.0 : 4.0) * std::max(target[i], 1e-9);
    sumInverse += share[i];
  }
  for (auto& s : share) s /= sumInverse;
  centroid /= n;
  // Targets per seam arc (a run of edges with one neighbour): ARAP's own edge lengths scaled so the arc's 2D
  // length is its 3D length. Forcing every edge to its 3D length instead puts back the cut's small zigzag, which
  // ARAP straightened, by bulging the boundary (measured: +17-25 % area on the large exemplar panels).
  if (!m.boundaryNeighbour.empty()) {
    // Arcs: runs of one neighbour, also split at junctions (where a seam of the pattern ends), so every seam's
    // 2D length is its 3D length.
    auto breakAt = [&](int i) {
      return m.boundaryNeighbour[(i + n - 1) % n] != m.boundaryNeighbour[i] ||
             (!m.boundaryJunction.empty() && m.boundaryJunction[i]);
    };
    int start = 0;
    while (start < n && !breakAt(start)) ++start;
    if (start == n) start = 0;
    for (int j = 0; j < n;) {
      int k = j;
      double l3 = 0.0, l2 = 0.0;
      do {
        l3 += target[(start + k) % n];
        l2 += e[(start + k) % n].norm();
        ++k;
      } while (k < n && !breakAt((start + k) % n));
      const int nb = m.boundaryNeighbour[(start + j) % n];
      if (nb != kGarmentEdge && l3 > 0.0) worstSeam = std::max(worstSeam, std::abs(l2 / l3 - 1.0));
      if (l2 > 0.0)
        for (int q = j; q < k; ++q) target[(start + q) % n] = e[(start + q) % n].norm() * (l3 / l2);
      j = k;
    }
  }
  for (int it = 0; it < options.boundaryIterations; ++it) {
    double worst = 0.0;
    for (int i = 0; i < n; ++i)
      if (sewn[i]) worst = std::max(worst, std::abs(e[i].norm() / target[i] - 1.0));
    if (worst < options.lengthTolerance) break;
    Eigen::Vector2d gap = Eigen::Vector2d::Zero();
    for (int i = 0; i < n; ++i) {
      const double len = e[i].norm();
      if (sewn[i] && len > 0.0) e[i] *= target[i] / len;
      gap += e[i];
    }
    for (int i = 0; i < n; ++i) e[i] -= share[i] * gap;
  }
  // Integrate the edges, keep the centroid.
  std::vector<Eigen::Vector2d> p(n);
  p[0] = Eigen::Vector2d::Zero();
  for (int i = 1; i < n; ++i) p[i] = p[i - 1] + e[i - 1];
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& x : p) c += x;
  c /= n;
  Eigen::MatrixX2d displacement(n, 2);
  for (int i = 0; i < n; ++i) displacement.row(i) = (p[i] - c + centroid).transpose() - uv.row(m.boundary[i]);
  return displacement;
}

// The seam arcs of a panel's boundary: runs of boundary edges (boundary[i] -> boundary[i + 1]) with one neighbour,
// split at junctions, sewn to something (not garment edges), with their 3D length.
struct SeamArc {
  int start = 0, count = 0;
  double length3d = 0.0;
};

std::vector<SeamArc> seamArcs(const PanelMesh& m) {
  std::vector<SeamArc> arcs;
  const int n = static_cast<int>(m.boundary.size());
  auto length3 = [&](int i) {
    return (m.positions.row(m.boundary[(i + 1) % n]) - m.positions.row(m.boundary[i])).norm();
  };
  if (m.boundaryNeighbour.empty()) { // one arc: the whole loop
    SeamArc a{0, n, 0.0};
    for (int i = 0; i < n; ++i) a.length3d += length3(i);
    arcs.push_back(a);
    return arcs;
  }
  auto breakAt = [&](int i) {
    return m.boundaryNeighbour[(i + n - 1) % n] != m.boundaryNeighbour[i] ||
           (!m.boundaryJunction.empty() && m.boundaryJunction[i]);
  };
  int start = 0;
  while (start < n && !breakAt(start)) ++start;
  if (start == n) start = 0;
  for (int j = 0; j < n;) {
    SeamArc a{(start + j) % n, 0, 0.0};
    do {
      a.length3d += length3((start + j) % n);
      ++a.count;
      ++j;
    } while (j < n && !breakAt((start + j) % n));
    if (m.boundaryNeighbour[a.start] != kGarmentEdge) arcs.push_back(a);
  }
  return arcs;
}

// Seam-length-constrained ARAP: all points free but one, each seam arc's edges pulled (springs of `weight`) towards
// the nearest edge vectors whose arc has its 3D length (same directions, every edge lengthened by the same amount:
// the projection onto that arc length), so the map distributes a seam's length change over the piece instead of
// scaling the boundary afterwards. Garment edges stay free.
void seamConstrainedArap(const PanelMesh& m, const std::vector<SeamArc>& arcs, double weight, int iterations,
                         const ArapOptions& arap, const std::string& name, Eigen::MatrixX2d& uv) {
  const int n = static_cast<int>(m.boundary.size());
  EdgeSprings springs;
  for (const SeamArc& a : arcs)
    for (int q = 0; q < a.count; ++q) {
      const int i = (a.start + q) % n;
      springs.edges.push_back({m.boundary[i], m.boundary[(i + 1) % n]});
      springs.weights.push_back(weight);
    }
  springs.project = [&](const Eigen::MatrixX2d& x, std::vector<Eigen::Vector2d>& targets) {
    size_t k = 0;
    for (const SeamArc& a : arcs) {
      double l2 = 0.0;
      for (int q = 0; q < a.count; ++q) l2 += (x.row(springs.edges[k + q][1]) - x.row(springs.edges[k + q][0])).norm();
      const double shift = (a.length3d - l2) / a.count;
      for (int q = 0; q < a.count; ++q, ++k) {
        const Eigen::Vector2d d = (x.row(springs.edges[k][1]) - x.row(springs.edges[k][0])).transpose();
        const double len = d.norm();
        targets[k] =
            len > 0.0 ? Eigen::Vector2d(d * (std::max(len + shift, 0.1 * len) / len)) : Eigen::Vector2d::Zero();
      }
    }
  };
  std::vector<bool> fixed(m.positions.rows(), false);
  fixed[m.boundary[0]] = true;
  arapSolve(m.positions, m.faces, fixed, uv, name, {iterations, arap.tolerance}, &springs);
}

} // namespace

PanelDistortion measureDistortion(const PanelMesh& m, const Eigen::MatrixX2d& uv, double bound) {
  PanelDistortion d;
  const int nf = static_cast<int>(m.faces.rows());
  std::vector<std::pair<double, double>> stretch; // (stretch, area)
  stretch.reserve(nf);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d a = m.positions.row(m.faces(f, 0)), b = m.positions.row(m.faces(f, 1)),
                          c = m.positions.row(m.faces(f, 2));
    const Eigen::Vector2d pa = uv.row(m.faces(f, 0)), pb = uv.row(m.faces(f, 1)), pc = uv.row(m.faces(f, 2));
    const Eigen::Vector3d e1 = b - a, e2 = c - a;
    const double area3 = 0.5 * e1.cross(e2).norm();
    const Eigen::Vector2d u1 = pb - pa, u2 = pc - pa;
    const double area2 = 0.5 * (u1.x() * u2.y() - u1.y() * u2.x());
    d.area3d += area3;
    d.area2d += area2;
    if (area2 <= 0.0) ++d.flippedTriangles;
    if (area3 <= 1e-14) continue;
    // Local 2D frame of the 3D triangle.
    const Eigen::Vector3d x = e1.normalized();
    const Eigen::Vector3d y = (e1.cross(e2)).cross(e1).normalized();
    Eigen::Matrix2d S, U;
    S << e1.dot(x), e2.dot(x), e1.dot(y), e2.dot(y);
    U << u1.x(), u2.x(), u1.y(), u2.y();
    const Eigen::Matrix2d J = U * S.inverse();
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(J);
    const double s1 = svd.singularValues()(0), s2 = svd.singularValues()(1);
    stretch.push_back({std::max(s1 - 1.0, 1.0 - s2), area3});
  }
  d.areaRatio = d.area3d > 0.0 ? d.area2d / d.area3d : 0.0;
  // Total Gaussian curvature: angle defects of the interior vertices.
  {
    std::vector<double> angleSum(m.positions.rows(), 0.0);
    std::vector<bool> onBoundary(m.positions.rows(), false);
    for (int v : m.boundary) onBoundary[v] = true;
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d p = m.positions.row(m.faces(f, k));
        const Eigen::Vector3d u = m.positions.row(m.faces(f, (k + 1) % 3)).transpose() - p;
        const Eigen::Vector3d w = m.positions.row(m.faces(f, (k + 2) % 3)).transpose() - p;
        angleSum[m.faces(f, k)] += std::atan2(u.cross(w).norm(), u.dot(w));
      }
    for (int v = 0; v < m.positions.rows(); ++v)
      if (!onBoundary[v]) d.angleDefect += 2.0 * M_PI - angleSum[v];
  }
  std::sort(stretch.begin(), stretch.end());
  double total = 0.0;
  for (const auto& s : stretch) total += s.second;
  double acc = 0.0;
  for (const auto& s : stretch) {
    acc += s.second;
    if (acc >= 0.95 * total) {
      d.p95Stretch = s.first;
      break;
    }
  }
  d.maxStretch = stretch.empty() ? 0.0 : stretch.back().first;
  const int n = static_cast<int>(m.boundary.size());
  for (int i = 0; i < n; ++i) {
    if (!m.boundaryNeighbour.empty() && m.boundaryNeighbour[i] == kGarmentEdge) continue;
    const int a = m.boundary[i], b = m.boundary[(i + 1) % n];
    const double l3 = (m.positions.row(b) - m.positions.row(a)).norm();
    if (l3 > 0.0)
      d.maxEdgeLengthError = std::max(d.maxEdgeLengthError, std::abs((uv.row(b) - uv.row(a)).norm() / l3 - 1.0));
  }
  d.flagged = std::abs(d.areaRatio - 1.0) > bound;
  return d;
}

FlatPanel flattenPanel(const PanelMesh& m, const std::string& name, const FlattenOptions& options) {
  FlatPanel out;
  const int n = static_cast<int>(m.boundary.size());
  // The seam fit from a start map: the boundary moved so every seam has its 3D length, held (but inside garment
  // edges), the interior re-solved, folds untangled. Returns the folded triangles left.
  auto fit = [&](Eigen::MatrixX2d& uv) {
    double startError = 0.0;
    const Eigen::MatrixX2d boundaryMove = fitBoundary(m, uv, options, startError);
    std::vector<bool> fixed(m.positions.rows(), false);
    for (int i = 0; i < n; ++i) {
      uv.row(m.boundary[i]) += boundaryMove.row(i);
      // Garment edges (hems, neckline, cuffs) are sewn to nothing: only their ends (seam ends) are held.
      const bool garmentBefore = !m.boundaryNeighbour.empty() && m.boundaryNeighbour[(i + n - 1) % n] == kGarmentEdge;
      const bool garmentAfter = !m.boundaryNeighbour.empty() && m.boundaryNeighbour[i] == kGarmentEdge;
      fixed[m.boundary[i]] = !(garmentBefore && garmentAfter);
    }
    if (std::find(fixed.begin(), fixed.end(), true) == fixed.end()) fixed[m.boundary[0]] = true; // no seam at all
    arapSolve(m.positions, m.faces, fixed, uv, name, {options.arap.iterations, options.arap.tolerance});
    // A few triangles by strongly saddle-shaped vertices (the crotch, the armpits) fold in ARAP's own minimum:
    // their interior corners move into the kernel of their 1-ring (the boundary, and so the seam lengths, stays).
    return untangle(m.faces, fixed, uv);
  };
  // The free-boundary ARAP map, made when it is needed: as the start of the fit when the seam-constrained solve
  // folds, and for a flagged piece's reason.
  std::optional<Eigen::MatrixX2d> freeMap;
  auto freeArap = [&]() -> const Eigen::MatrixX2d& {
    if (!freeMap) freeMap = arapFlatten(m.positions, m.faces, name, options.arap);
    return *freeMap;
  };
  const std::vector<SeamArc> arcs = options.seamSpringWeight > 0.0 ? seamArcs(m) : std::vector<SeamArc>{};
  bool constrained = false;
  if (!arcs.empty()) {
    // From CGAL's LSCM map straight into the seam-constrained ARAP (no free ARAP map first); where that folds
    // beyond what the fit untangles (large saddle-shaped pieces), again from the free ARAP map.
    for (int start = 0; start < 2 && !constrained; ++start) {
      Eigen::MatrixX2d uv = start == 0 ? lscmFlatten(m.positions, m.faces, name) : freeArap();
      seamConstrainedArap(m, arcs, options.seamSpringWeight, options.seamSpringIterations, options.arap, name, uv);
      int left = fit(uv);
      if (left > 0 && untangle(m.faces, std::vector<bool>(m.positions.rows(), false), uv) == 0) {
        // Folds with every corner held (a corner triangle of the fitted boundary at a sharp seam junction):
        // untangled with the seam points free too, then fitted again from there.
        left = fit(uv);
      }
      if (left == 0) {
        out.uv = std::move(uv);
        constrained = true;
      }
    }
    // else: the constrained maps fold where the fit cannot untangle them: the fit from the free map instead.
  }
  if (!constrained) {
    out.uv = freeArap();
    fit(out.uv);
  }
  out.distortion = measureDistortion(m, out.uv, options.areaDistortionBound);
  out.distortion.seamConstrained = constrained;
  if (out.distortion.flagged || out.distortion.flippedTriangles > 0 || !constrained) {
    const Eigen::MatrixX2d& free = freeArap();
    out.distortion.freeFlipped = countFlipped(m.faces, free);
    out.distortion.freeAreaRatio = measureDistortion(m, free, options.areaDistortionBound).areaRatio;
    for (const SeamArc& a : seamArcs(m)) {
      double l2 = 0.0;
      for (int q = 0; q < a.count; ++q) {
        const int i = (a.start + q) % n;
        l2 += (free.row(m.boundary[(i + 1) % n]) - free.row(m.boundary[i])).norm();
      }
      if (a.length3d > 0.0)
        out.distortion.freeSeamError = std::max(out.distortion.freeSeamError, std::abs(l2 / a.length3d - 1.0));
    }
    out.distortion.freeMeasured = true;
  }
  PanelDistortion& d = out.distortion;
  d.flagged = d.flagged || d.flippedTriangles > 0;
  char reason[400] = "";
  if (d.flippedTriangles > 0)
    std::snprintf(reason, sizeof reason, "%d folded triangles", d.flippedTriangles);
  else if (d.flagged)
    // Keeping the seams' 3D lengths on a curved piece: its free map's seams are short (saddle, angle defect < 0) or
    // long (dome), and the fit brings them to length by growing or shrinking the piece.
    std::snprintf(reason, sizeof reason,
                  "area %+.1f %% past the %.0f %% bound: the seams keep their 3D length on a curved piece (angle "
                  "defect %+.2f rad; the free ARAP map has area %+.1f %%, and a seam up to %.1f %% off its 3D "
                  "length%s)",
                  100.0 * (d.areaRatio - 1.0), 100.0 * options.areaDistortionBound, d.angleDefect,
                  100.0 * (d.freeAreaRatio - 1.0), 100.0 * d.freeSeamError,
                  d.seamConstrained ? ""
                                    : "; the seam-constrained solve folded, so the free map's boundary was fitted");
  d.flagReason = reason;
  return out;
}

} // namespace stylevo
