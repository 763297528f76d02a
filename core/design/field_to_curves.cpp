#include "core/design/field_to_curves.h"

#include "core/design/panels.h"
#include "core/geodesic/heat_geodesics.h"
#include "core/mesh/bvh.h"
#include "core/mesh/surface_path.h"
#include "core/util/cpu_timer.h"
#include "core/util/error.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

namespace stylevo {
namespace {

struct AxisCurve {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::optional<SurfacePoint>> exact; // points already on the surface (boundary snaps)
  int startNode = -1, endNode = -1;               // -1: closed
  bool closed() const { return startNode < 0; }
};

// Joins the axis chains through nodes of degree 2 into curves between nodes of degree != 2.
std::vector<AxisCurve> joinChains(const ChordalAxis& axis) {
  const int nc = static_cast<int>(axis.chains.size());
  std::vector<std::vector<int>> incid(axis.nodePositions.size()); // 2 * chain + end
  for (int i = 0; i < nc; ++i) {
    const auto& c = axis.chains[i];
    if (c.startNode < 0) continue;
    incid[c.startNode].push_back(2 * i);
    incid[c.endNode].push_back(2 * i + 1);
  }
  std::vector<bool> used(nc, false);
  std::vector<AxisCurve> out;
  auto nodeAt = [&](int e) { return e % 2 == 0 ? axis.chains[e / 2].startNode : axis.chains[e / 2].endNode; };
  auto walk = [&](int e, bool stopAtStart) {
    AxisCurve curve;
    const int startNode = nodeAt(e);
    int cur = e;
    while (true) {
      const int i = cur / 2;
      used[i] = true;
      auto pts = axis.chains[i].points;
      if (cur % 2 == 1) std::reverse(pts.begin(), pts.end());
      // Passing through a node of degree 2 (a J whose spur was pruned): its centroid sits off the axis, next
      // to the pruned ear, so both copies of it are dropped and the edge midpoints on either side are joined.
      if (!curve.points.empty() && pts.size() > 2 && curve.points.size() > 2) {
        curve.points.pop_back();
        pts.erase(pts.begin());
      } else if (!curve.points.empty()) {
        pts.erase(pts.begin());
      }
      curve.points.insert(curve.points.end(), pts.begin(), pts.end());
      const int other = cur ^ 1;
      const int node = nodeAt(other);
      if (incid[node].size() != 2 || (stopAtStart && node == startNode)) {
        curve.endNode = incid[node].size() != 2 ? node : -1;
        break;
      }
      const int next = incid[node][0] == other ? incid[node][1] : incid[node][0];
      if (used[next / 2]) break;
      cur = next;
    }
    return curve;
  };
  for (size_t node = 0; node < incid.size(); ++node) {
    if (incid[node].size() == 2) continue;
    for (int e : incid[node]) {
      if (used[e / 2]) continue;
      AxisCurve c = walk(e, false);
      c.startNode = static_cast<int>(node);
      out.push_back(std::move(c));
    }
  }
  for (int i = 0; i < nc; ++i) {
    if (used[i]) continue;
    AxisCurve c;
    if (axis.chains[i].startNode < 0) {
      used[i] = true;
      c.points = axis.chains[i].points;
    } else {
      c = walk(2 * i, true);
      c.startNode = c.endNode = -1; // a cycle through degree-2 nodes
    }
    out.push_back(std::move(c));
  }
  for (auto& c : out) c.exact.assign(c.points.size(), std::nullopt);
  return out;
}

// The curve ends at each node where `at(node)` holds, by node (numNodes of them).
struct JunctionEnd {
  AxisCurve* curve;
  bool atStart;
};
template <class At>
std::vector<std::vector<JunctionEnd>> nodeEnds(std::vector<AxisCurve>& curves, size_t numNodes, At&& at) {
  std::vector<std::vector<JunctionEnd>> ends(numNodes);
  for (auto& c : curves) {
    if (c.closed()) continue;
    if (at(c.startNode)) ends[c.startNode].push_back({&c, true});
    if (at(c.endNode)) ends[c.endNode].push_back({&c, false});
  }
  return ends;
}
// The curve ends at each junction node (degree >= 3), by node.
std::vector<std::vector<JunctionEnd>> junctionEnds(std::vector<AxisCurve>& curves, const std::vector<int>& degree) {
  return nodeEnds(curves, degree.size(), [&](int node) { return degree[node] >= 3; });
}

// Moves every junction (degree >= 3) to the least-squares intersection of lines fitted to its branches, and drops
// the branch points near it: the J-triangle centroids sit where the band's corners happen to put them, the
// branches' continuation is the better estimate.
// - Where two branches meet at an acute angle theta their bands overlap for about deltaD / sin(theta / 2) and the
//   axis there runs down the middle of the overlap: points closer than trim / sin(theta_min / 2) are left out of
//   the fits (and dropped), and the fits are repeated from each new estimate. Fitted with a fixed trim around the
//   J centroid (which sits up to ~1 cm into the acute angle), the lines kept part of that offset and every round
//   trip moved the junction further into the angle (2-3 cm in 40 trips on diagonal_wrap and back_yoke).
// - The lines are fitted in the tangent plane at the junction: fitted in 3D each would run along the chord of its
//   branch's bend around the body and pass above the surface by its own amount, and the least-squares point of such
//   skew lines slides along the branch that bends most.
void relocateJunctions(std::vector<AxisCurve>& curves, const std::vector<int>& degree, double trim, double reach,
                       const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& normalAt) {
  const std::vector<std::vector<JunctionEnd>> ends = junctionEnds(curves, degree);
  const double maxTrim = 0.5 * reach;
  for (size_t node = 0; node < ends.size(); ++node) {
    if (ends[node].size() < 3) continue;
    const Eigen::Vector3d x0 =
        ends[node][0].atStart ? ends[node][0].curve->points.front() : ends[node][0].curve->points.back();
    const Eigen::Vector3d n = normalAt(x0);
    const Eigen::Matrix3d N = n * n.transpose();
    const Eigen::Matrix3d T = Eigen::Matrix3d::Identity() - N;
    // Branch points from the junction outwards, in the tangent plane, with their arc lengths.
    std::vector<std::vector<Eigen::Vector3d>> branchPoints;
    for (const JunctionEnd& e : ends[node]) {
      std::vector<Eigen::Vector3d> pts = e.curve->points;
      if (!e.atStart) std::reverse(pts.begin(), pts.end());
      std::vector<Eigen::Vector3d> out;
      double s = 0.0;
      for (size_t i = 1; i < pts.size(); ++i) {
        s += (pts[i] - pts[i - 1]).norm();
        if (s > reach + maxTrim + 2.0) break;
        out.push_back(x0 + T * (pts[i] - x0));
      }
      branchPoints.push_back(std::move(out));
    }
    Eigen::Vector3d x = x0;
    double cut = trim;
    bool moved = false;
    for (int iter = 0; iter < 4; ++iter) {
      Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
      Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
      std::vector<Eigen::Vector3d> dirs;
      for (const auto& pts : branchPoints) {
        std::vector<Eigen::Vector3d> sel;
        for (const auto& p : pts) {
          const double r = (p - x).norm();
          if (r >= cut && r <= reach + cut - trim) sel.push_back(p);
        }
        if (sel.size() < 2) continue;
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const auto& p : sel) mean += p;
        mean /= static_cast<double>(sel.size());
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (const auto& p : sel) cov += (p - mean) * (p - mean).transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
        Eigen::Vector3d d = eig.eigenvectors().col(2);
        if (d.dot(mean - x) < 0.0) d = -d;
        dirs.push_back(d);
        const Eigen::Matrix3d P = T - d * d.transpose(); // across the line, within the plane (d lies in it)
        A += P;
        rhs += P * mean;
      }
      if (dirs.size() < 2) break;
      const double lambda = 0.05;
      A += lambda * T + N;
      rhs += lambda * T * x0 + N * x0;
      const Eigen::Vector3d next = A.ldlt().solve(rhs);
      if (!next.allFinite() || (next - x0).norm() > reach) break;
      x = next;
      moved = true;
      double minSin = 1.0;
      for (size_t i = 0; i < dirs.size(); ++i)
        for (size_t j = i + 1; j < dirs.size(); ++j) {
          const double angle = std::acos(std::clamp(dirs[i].dot(dirs[j]), -1.0, 1.0));
          minSin = std::min(minSin, std::sin(0.5 * angle));
        }
      cut = std::min(maxTrim, trim / std::max(minSin, 1e-3));
    }
    if (!moved) continue;
    for (const JunctionEnd& e : ends[node]) {
      auto& pts = e.curve->points;
      auto& ex = e.curve->exact;
      if (!e.atStart) {
        std::reverse(pts.begin(), pts.end());
        std::reverse(ex.begin(), ex.end());
      }
      // Drop the points before the last one within the cut of the new junction or within trim (arc length) of the
      // old one (keep at least the far end).
      size_t drop = 1;
      double s = 0.0;
      for (size_t i = 1; i + 1 < pts.size(); ++i) {
        s += (pts[i] - pts[i - 1]).norm();
        if (s > reach + maxTrim + 2.0) break;
        if ((pts[i] - x).norm() < cut || s < trim) drop = i + 1;
      }
      pts.erase(pts.begin() + 1, pts.begin() + static_cast<long>(drop));
      ex.erase(ex.begin() + 1, ex.begin() + static_cast<long>(drop));
      pts.front() = x;
      ex.front() = std::nullopt;
      if (!e.atStart) {
        std::reverse(pts.begin(), pts.end());
        std::reverse(ex.begin(), ex.end());
      }
    }
  }
}

// Fits every junction (degree >= 3) to the distances the field holds. In the band d = (g - deltaD) dMin / deltaD and
// near the curves g is the exact distance to them (curves_to_field.h), so every band vertex knows how far it is from
// the curves the field was made from. The junction x is placed (in its tangent plane) so that the star of straight
// segments from x to each branch's first axis point at least `radius` cm out (its anchor, kept) predicts g at the
// band vertices within radius of x best (Gauss-Newton on the squared differences); the axis points between x and
// the anchors go. The line fits of relocateJunctions use the chordal axis 1-4 cm from the junction, which the band's
// concave corners still pull off the branches (up to 0.1 cm), and at a T of spiral_legs' hip they put the junction
// 1.3 cm from where its curves meet; fitted to the distances a junction made from curves through x comes back within
// ~0.02 cm of x (measured on chest_yoke's and spiral_legs' X and T junctions). A fit is applied only where the
// distances agree with a star of segments (root mean square difference at most maxRms, e.g. not at the forks of a
// flat end at the domain boundary, nor on fields the operators blended) and when it moves x at most maxMove. Returns
// how many it fitted. The branch fits (fitJunctionBranches) start from here for every junction.
int fitJunctionsToDistance(std::vector<AxisCurve>& curves, const std::vector<int>& degree, const Body& body,
                           const std::vector<int>& bandVertices, const std::vector<double>& bandDistance, double radius,
                           double maxMove, double maxRms,
                           const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& surfacePoint,
                           const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& normalAt) {
  const std::vector<std::vector<JunctionEnd>> ends = junctionEnds(curves, degree);
  const auto& V = body.positions();
  int fitted = 0;
  for (size_t node = 0; node < ends.size(); ++node) {
    const auto& es = ends[node];
    if (es.size() < 3) continue;
    const Eigen::Vector3d x0 = surfacePoint(es[0].atStart ? es[0].curve->points.front() : es[0].curve->points.back());
    const Eigen::Vector3d n = normalAt(x0);
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    // Per branch: the index of its anchor (counted from the junction end) and the anchor on the surface.
    std::vector<int> anchor(es.size());
    std::vector<Eigen::Vector3d> a(es.size());
    for (size_t b = 0; b < es.size(); ++b) {
      const auto& P = es[b].curve->points;
      const int m = static_cast<int>(P.size());
      auto at = [&](int k) { return es[b].atStart ? P[k] : P[m - 1 - k]; };
      int k = 1;
      while (k < m - 1 && (at(k) - x0).norm() < radius) ++k;
      anchor[b] = k;
      a[b] = surfacePoint(at(k));
    }
    std::vector<int> verts;
    for (size_t i = 0; i < bandVertices.size(); ++i)
      if ((V.row(bandVertices[i]).transpose() - x0).norm() < radius) verts.push_back(static_cast<int>(i));
    if (verts.size() < 4 * es.size()) continue;
    // Sum of squared residuals at x (and the Gauss-Newton system in the tangent plane when H, grad are given).
    auto evaluate = [&](const Eigen::Vector3d& x, Eigen::Matrix2d* H, Eigen::Vector2d* grad) {
      double cost = 0.0;
      if (H) H->setZero();
      if (grad) grad->setZero();
      for (int vi : verts) {
        const Eigen::Vector3d v = V.row(bandVertices[vi]).transpose();
        double best = std::numeric_limits<double>::infinity(), bestS = 0.0;
        Eigen::Vector3d bestQ = v;
        for (const Eigen::Vector3d& ab : a) {
          const Eigen::Vector3d d = ab - x;
          const double l2 = d.squaredNorm();
          const double s = l2 > 0.0 ? std::clamp((v - x).dot(d) / l2, 0.0, 1.0) : 0.0;
          const Eigen::Vector3d q = x + s * d;
          const double dq = (v - q).norm();
          if (dq < best) {
            best = dq;
            bestS = s;
            bestQ = q;
          }
        }
        const double r = best - bandDistance[vi];
        cost += r * r;
        if (H && best > 1e-9) {
          // d(distance)/dx = (1 - s) (q - v) / |q - v| for the nearest segment.
          const Eigen::Vector3d u = (1.0 - bestS) * (bestQ - v) / best;
          const Eigen::Vector2d j(u.dot(e1), u.dot(e2));
          *H += j * j.transpose();
          *grad += j * r;
        }
      }
      return cost;
    };
    const double cost0 = evaluate(x0, nullptr, nullptr);
    Eigen::Vector2d t = Eigen::Vector2d::Zero();
    double cost = cost0;
    for (int iter = 0; iter < 12; ++iter) {
      Eigen::Matrix2d H;
      Eigen::Vector2d grad;
      evaluate(x0 + t[0] * e1 + t[1] * e2, &H, &grad);
      H.diagonal().array() += 1e-3 * (1.0 + H.diagonal().maxCoeff());
      Eigen::Vector2d step = H.ldlt().solve(-grad);
      if (!step.allFinite()) break;
      if (step.norm() > 0.5) step *= 0.5 / step.norm();
      double c = evaluate(x0 + (t + step)[0] * e1 + (t + step)[1] * e2, nullptr, nullptr);
      while (c > cost && step.norm() > 1e-4) {
        step *= 0.5;
        c = evaluate(x0 + (t + step)[0] * e1 + (t + step)[1] * e2, nullptr, nullptr);
      }
      if (c > cost) break;
      const bool converged = cost - c < 1e-9 * (1.0 + cost);
      t += step;
      cost = c;
      if (converged) break;
    }
    if (!(cost < cost0) || t.norm() > maxMove || std::sqrt(cost / static_cast<double>(verts.size())) > maxRms) continue;
    ++fitted;
    const Eigen::Vector3d x = x0 + t[0] * e1 + t[1] * e2;
    for (size_t b = 0; b < es.size(); ++b) {
      auto& pts = es[b].curve->points;
      auto& ex = es[b].curve->exact;
      if (!es[b].atStart) {
        std::reverse(pts.begin(), pts.end());
        std::reverse(ex.begin(), ex.end());
      }
      pts.erase(pts.begin() + 1, pts.begin() + anchor[b]);
      ex.erase(ex.begin() + 1, ex.begin() + anchor[b]);
      pts.front() = x;
      ex.front() = std::nullopt;
      if (!es[b].atStart) {
        std::reverse(pts.begin(), pts.end());
        std::reverse(ex.begin(), ex.end());
      }
    }
  }
  return fitted;
}

// Fits every node marked in fitNode (the junctions, after fitJunctionsToDistance; or the corners of cutAtCorners,
// with `corners`) and its branches' first points to the band's distances, after smoothing, resampling and
// fitCurveToDistance (which leaves the points within its end guard where the axis put them). A curve between two
// nodes marked in ownsHalf (junctions and corners) lends each its nearer half. `moved` (when not null) says by node
// how far an applied fit moved it (cm; kRefusedForRms where a fit was refused for its root mean square alone, -1 where
// none was applied otherwise); `inFull` applies every fit not refused for its moves in full, whatever its root mean
// square. The parameters: the junction x in its tangent plane and, per branch, the
// offset across the branch of each point within `length` cm of arc from x; the points beyond (to length + 3 cm) are
// held, so the model runs into the fitted curve. The model: per branch a Catmull-Rom curve through x, its points and
// the held ones; the data: the band vertices within length + 2 cm of x whose nearest model point (on a segment whose
// normal agrees with theirs, as in correctNearCurves) lies at most 1.5 cm past the last free point, each with its
// distance g to the curves the field was made from. Gauss-Newton on the squared differences (Huber weights past 0.1 cm:
// the vertices pulled into the band where a curve crosses a long edge hold 0.9 deltaD, not their distance; vertices
// beyond the far end of a short branch are left out), with a small penalty on each branch's second differences across
// it, then refitted from there with a penalty on the second differences of the offsets' change (see the two solves in
// the body). Unlike the star of fitJunctionsToDistance (whose straight chords miss the branches' bend around a limb or
// through the armpit's fold by 0.2-0.3 cm) and unlike line fits to the axis (which runs down the middle of the overlap
// where two acute bands meet, 3-6 cm), every branch point in the overlap is placed where the distances put it: the
// band vertices between two branches are nearer one of them by exactly their distance to it.
// The model's samples are projected onto the surface (its tangent planes, refreshed every iteration) and its points
// start on it: through the armpit's fold the axis, smoothed in space, and the chords between its points run up to a
// few mm off the surface, and fitted there the armpit X stopped 0.5-1 cm out along the underarm seam (root mean square
// 0.1-0.2 cm). Applied where x moves at most maxMove and no point more than maxMove / 2: in full where the root mean
// square difference is at most maxRms, fading out to none at 2 maxRms.
// Measured with the refit and the fade (default body, 100 round trips, max cm, before -> after): raglan 0.858 -> 0.619,
// set_in_sleeves 0.952 -> 0.925, diagonal_wrap 0.916 -> 0.651, princess_lines 0.468 -> 0.400, spiral_legs 0.543 ->
// 0.671, the other five the same; 50 designs the operators made (scripts/operator-roundtrips.sh) meeting issue 11's
// goal 33 -> 38 (the start build's 50; 42 of the 50 this build makes, with the neckline cut). The fit alone (without
// the refit and the fade), default body, 100 round trips from the design files, mean / max cm, before -> after: raglan
// 0.080 / 1.301 -> 0.062 / 0.874, set_in_sleeves 0.096 / 1.510 -> 0.064 / 0.936, princess_lines 0.054 / 0.751 ->
// 0.041 / 0.468, spiral_legs 0.133 -> 0.106 mean; the other six the same or better. Applied to every junction (also
// those the star fits), the penalty's pull on the branches' bends moved back_yoke's and diagonal_wrap's T and acute
// junctions by ~0.008 cm a trip (max 0.43 -> 0.56 and 0.92 -> 1.02 cm); with the penalty at 0.05 instead of 0.2
// chest_yoke's branches drifted (0.38 -> 1.15 cm), and without it the acute junctions jumped. With the penalty across
// the branches only, every junction fitted so (junctionFitMaxRms 0) put back_yoke at 0.28 and spiral_legs at 0.26 cm,
// but of 100 fixed operator designs 74 met issue 11's goal against 77 with the star fits first. Since the fits settle
// (fitBranches in FieldToCurves::convert) every junction is fitted so, from the star fit where it was accepted: the
// star's straight chords bias it where branches bend (princess_lines mutation-14's Y at the lower back slid 0.015 cm a
// trip, 1.6 cm in 100). Measured against the star fits alone (100 round trips, default body, max cm): back_yoke 0.428
// -> 0.286, diagonal_wrap 0.657 -> 0.601, raglan 0.721 -> 0.440, spiral_legs 0.670 -> 0.238 (mean 0.075 -> 0.045), the
// other six the same or better; the 100 operator designs of scripts/operator-roundtrips.sh (seeds 0 and 1000) meeting
// issue 11's goal 82 -> 86. From the axis instead (no star fits, junctionFitMaxRms 0): 83, and spiral_legs 0.283.
// fitJunctionBranches' `moved` where a fit was refused for its root mean square alone (-1: no fit applied otherwise).
constexpr double kRefusedForRms = -2.0;
struct BranchFitStats {
  int fitted = 0, refused = 0;
};
// The closest surface point to q and its face; `within` bounds its distance (infinity: none), a bound that only
// speeds the query when it is no less than the distance (FaceBvh::closestPoint).
using SurfaceAt = std::function<std::pair<Eigen::Vector3d, int>(const Eigen::Vector3d& q, double within)>;
constexpr double kAnywhere = std::numeric_limits<double>::infinity();
void fitJunctionBranches(std::vector<AxisCurve>& curves, const std::vector<bool>& fitNode,
                         const std::vector<bool>& ownsHalf, bool corners, const Body& body,
                         const std::vector<int>& bandVertices, const std::vector<double>& bandDistance, double length,
                         double smoothness, double maxMove, double maxRms, const SurfaceAt& surfaceAt,
                         BranchFitStats& stats, std::vector<double>* moved = nullptr, bool inFull = false) {
  const auto ends = nodeEnds(curves, fitNode.size(), [&](int node) { return fitNode[node]; });
  if (moved) moved->assign(fitNode.size(), -1.0);
  const auto& V = body.positions();
  constexpr int kSub = 4;                  // samples per span of the Catmull-Rom model
  constexpr double kNormalAgreement = 0.5; // as in correctNearCurves
  constexpr double kHuber = 0.1;           // cm
  const double held = 3.0;                 // cm of held points beyond the free ones
  constexpr int kIterations = 10;          // Gauss-Newton steps
  constexpr int kPlaneRefreshes = 3;       // of them, those that first project the samples onto the surface anew
  constexpr double kCandidateSlack = 1.0;  // cm: segments farther than the nearest + this at the start are not tried
  constexpr double kUnmodelled = 0.5;      // cm: see the data below (corners only)
  for (size_t node = 0; node < ends.size(); ++node) {
    const auto& es = ends[node];
    if (es.size() < 2) continue;
    const size_t nb = es.size();
    const auto [x0, face0] =
        surfaceAt(es[0].atStart ? es[0].curve->points.front() : es[0].curve->points.back(), kAnywhere);
    const Eigen::Vector3d n0 = body.faceNormals().row(face0).transpose();
    const Eigen::Vector3d e1 = n0.unitOrthogonal(), e2 = n0.cross(e1);
    // Per branch, from the junction outwards: the control points (0 = x), how many are free (1..nFree) and their
    // directions across the branch (in the tangent plane).
    struct Branch {
      std::vector<Eigen::Vector3d> c, across;
      std::vector<int> face; // of each control (on the surface)
      int nFree = 0;
    };
    std::vector<Branch> br(nb);
    int np = 2;
    std::vector<std::vector<int>> param(nb); // parameter index of each control's offset (-1: held; control 0: x)
    bool ok = true;
    for (size_t b = 0; b < nb && ok; ++b) {
      const auto& P = es[b].curve->points;
      const auto& X = es[b].curve->exact;
      const int m = static_cast<int>(P.size());
      auto at = [&](int k) { return es[b].atStart ? k : m - 1 - k; };
      double total = 0.0;
      for (int k = 1; k < m; ++k) total += (P[k] - P[k - 1]).norm();
      const bool shared = ownsHalf[es[b].curve->startNode] && ownsHalf[es[b].curve->endNode];
      const double freeLength = shared ? std::min(length, 0.5 * total - 0.5) : length;
      Branch& B = br[b];
      B.c.push_back(x0);
      B.face.push_back(face0);
      param[b].push_back(-1);
      double s = 0.0;
      bool freeSoFar = true;
      for (int k = 1; k < m; ++k) {
        s += (P[at(k)] - P[at(k - 1)]).norm();
        if (s > length + held) break;
        // Free: within freeLength, before any held point (a boundary snap, the curve's far end).
        freeSoFar = freeSoFar && s <= freeLength && k < m - 1 && !X[at(k)];
        // On the surface: smoothed in space, the axis cuts across folds (the armpit) by up to a few mm.
        const auto [onSurface, face] = surfaceAt(P[at(k)], kAnywhere);
        B.c.push_back(onSurface);
        B.face.push_back(face);
        param[b].push_back(freeSoFar ? np++ : -1);
        if (freeSoFar) ++B.nFree;
      }
      if (B.c.size() < 3) ok = false;
      for (size_t k = 0; k < B.c.size(); ++k) {
        const Eigen::Vector3d nk = body.faceNormals().row(B.face[k]).transpose();
        const Eigen::Vector3d t = B.c[std::min(k + 1, B.c.size() - 1)] - B.c[k > 0 ? k - 1 : 0];
        Eigen::Vector3d a = nk.cross(t);
        a = a.norm() > 0.0 ? Eigen::Vector3d(a.normalized()) : Eigen::Vector3d::Zero();
        B.across.push_back(a);
      }
    }
    if (!ok) continue;
    // Dense samples: per branch, per sample, the weights on its controls (Catmull-Rom, ends mirrored).
    struct Sample {
      std::array<int, 4> k;
      std::array<double, 4> w;
      int span;
    };
    std::vector<std::vector<Sample>> samples(nb);
    for (size_t b = 0; b < nb; ++b) {
      const int K = static_cast<int>(br[b].c.size()) - 1;
      for (int i = 0; i < K; ++i)
        for (int j = 0; j <= kSub; ++j) {
          if (j == kSub && i + 1 < K) continue;
          const double u = static_cast<double>(j) / kSub, u2 = u * u, u3 = u2 * u;
          const double w[4] = {0.5 * (-u + 2.0 * u2 - u3), 0.5 * (2.0 - 5.0 * u2 + 3.0 * u3),
                               0.5 * (u + 4.0 * u2 - 3.0 * u3), 0.5 * (-u2 + u3)};
          Sample sm;
          sm.span = i;
          // Mirrored phantoms: c[-1] = 2 c[0] - c[1], c[K+1] = 2 c[K] - c[K-1].
          std::array<double, 4> ww = {0.0, 0.0, 0.0, 0.0};
          std::array<int, 4> kk = {i - 1, i, i + 1, i + 2};
          for (int q = 0; q < 4; ++q) {
            const int c = kk[q];
            if (c < 0) {
              ww[1] += 2.0 * w[q]; // c[0] is kk[1] when i == 0
              ww[2] -= w[q];
            } else if (c > K) {
              ww[2] += 2.0 * w[q]; // c[K] is kk[2] when i + 1 == K
              ww[1] -= w[q];
            } else {
              ww[q] += w[q];
            }
          }
          for (int q = 0; q < 4; ++q) kk[q] = std::clamp(kk[q], 0, K);
          sm.k = kk;
          sm.w = ww;
          samples[b].push_back(sm);
        }
    }
    auto controls = [&](const Eigen::VectorXd& p) {
      std::vector<std::vector<Eigen::Vector3d>> c(nb);
      const Eigen::Vector3d x = x0 + p[0] * e1 + p[1] * e2;
      for (size_t b = 0; b < nb; ++b) {
        c[b] = br[b].c;
        c[b][0] = x;
        for (size_t k = 1; k < c[b].size(); ++k)
          if (param[b][k] >= 0) c[b][k] += p[param[b][k]] * br[b].across[k];
      }
      return c;
    };
    // Every sample is projected onto the tangent plane of the surface at its place (refreshed every iteration): the
    // curves run on the surface, and through the armpit's fold the model's chords pass up to a few mm above it.
    struct Plane {
      Eigen::Vector3d o, n;
      int face;
    };
    std::vector<std::vector<Plane>> planes(nb);
    auto rawDense = [&](const std::vector<std::vector<Eigen::Vector3d>>& c) {
      std::vector<std::vector<Eigen::Vector3d>> d(nb);
      for (size_t b = 0; b < nb; ++b)
        for (const Sample& sm : samples[b]) {
          Eigen::Vector3d q = Eigen::Vector3d::Zero();
          for (int q4 = 0; q4 < 4; ++q4) q += sm.w[q4] * c[b][sm.k[q4]];
          d[b].push_back(q);
        }
      return d;
    };
    // A sample's last closest point is a surface point, so its closest point now is no farther than that: the bound
    // prunes the query and the same face wins (the slack covers rounding).
    auto refreshPlanes = [&](const std::vector<std::vector<Eigen::Vector3d>>& c) {
      const auto d = rawDense(c);
      for (size_t b = 0; b < nb; ++b) {
        const bool before = planes[b].size() == d[b].size();
        planes[b].resize(d[b].size());
        for (size_t i = 0; i < d[b].size(); ++i) {
          const double within = before ? (d[b][i] - planes[b][i].o).norm() * (1.0 + 1e-9) + 1e-12 : kAnywhere;
          const auto [o, face] = surfaceAt(d[b][i], within);
          planes[b][i] = {o, body.faceNormals().row(face).transpose(), face};
        }
      }
    };
    // The planes of the model at parameters p (not refreshed again where they were refreshed last).
    Eigen::VectorXd planesAt;
    auto refreshPlanesAt = [&](const Eigen::VectorXd& p) {
      if (planesAt.size() == p.size() && planesAt == p) return;
      refreshPlanes(controls(p));
      planesAt = p;
    };
    auto dense = [&](const std::vector<std::vector<Eigen::Vector3d>>& c) {
      auto d = rawDense(c);
      for (size_t b = 0; b < nb; ++b)
        for (size_t i = 0; i < d[b].size(); ++i) {
          const Plane& pl = planes[b][i];
          d[b][i] -= pl.n * pl.n.dot(d[b][i] - pl.o);
        }
      return d;
    };
    // The derivative of control k of branch b by parameter j (3-vector), accumulated into a row.
    auto addControlDerivative = [&](size_t b, int k, double weight, const Eigen::Vector3d& u, Eigen::VectorXd& row) {
      if (k == 0) {
        row[0] += weight * u.dot(e1);
        row[1] += weight * u.dot(e2);
      } else if (param[b][k] >= 0) {
        row[param[b][k]] += weight * u.dot(br[b].across[k]);
      }
    };
    struct Nearest {
      double dist = std::numeric_limits<double>::infinity();
      size_t branch = 0;
      int seg = 0;
      double u = 0.0;
      Eigen::Vector3d q;
    };
    const auto& F = body.faces();
    auto corner = [&](int face, int v) { return F(face, 0) == v || F(face, 1) == v || F(face, 2) == v; };
    // The nearest model segment to v among `candidates` (branch, segment; all when null).
    auto nearest = [&](const std::vector<std::vector<Eigen::Vector3d>>& d, const Eigen::Vector3d& v,
                       const Eigen::Vector3d& vn, int vid, const std::vector<std::pair<int, int>>* candidates) {
      Nearest side, any;
      auto visit = [&](size_t b, size_t i) {
        const Eigen::Vector3d ab = d[b][i + 1] - d[b][i];
        const double l2 = ab.squaredNorm();
        const double u = l2 > 0.0 ? std::clamp((v - d[b][i]).dot(ab) / l2, 0.0, 1.0) : 0.0;
        const Eigen::Vector3d q = d[b][i] + u * ab;
        const double dq = (v - q).norm();
        if (dq >= any.dist && dq >= side.dist) return;
        const Nearest cand{dq, b, static_cast<int>(i), u, q};
        if (dq < any.dist) any = cand;
        // As correctNearCurves: segments whose normal agrees with the vertex's, and those through its own faces.
        const Eigen::Vector3d sn = planes[b][i].n + planes[b][i + 1].n;
        if (dq < side.dist && (sn.dot(vn) >= kNormalAgreement * sn.norm() || corner(planes[b][i].face, vid) ||
                               corner(planes[b][i + 1].face, vid)))
          side = cand;
      };
      if (candidates)
        for (const auto& [b, i] : *candidates) visit(static_cast<size_t>(b), static_cast<size_t>(i));
      else
        for (size_t b = 0; b < nb; ++b)
          for (size_t i = 0; i + 1 < d[b].size(); ++i) visit(b, i);
      return std::isfinite(side.dist) ? side : any;
    };
    // The data.
    double reach = 0.0;
    for (const Branch& B : br) {
      double s = 0.0;
      for (int k = 1; k <= B.nFree + 1 && k < static_cast<int>(B.c.size()); ++k) s += (B.c[k] - B.c[k - 1]).norm();
      reach = std::max(reach, s + 1.5);
    }
    struct Datum {
      Eigen::Vector3d v, n;
      double g;
      int id;
      std::vector<std::pair<int, int>> candidates; // the model segments it may be nearest to
    };
    std::vector<Datum> data;
    {
      refreshPlanesAt(Eigen::VectorXd::Zero(np));
      const auto d0 = dense(controls(Eigen::VectorXd::Zero(np)));
      for (size_t i = 0; i < bandVertices.size(); ++i) {
        const Eigen::Vector3d v = V.row(bandVertices[i]).transpose();
        if ((v - x0).norm() >= reach) continue;
        const Eigen::Vector3d vn = body.vertexNormals().row(bandVertices[i]).transpose();
        const Nearest nv = nearest(d0, v, vn, bandVertices[i], nullptr);
        if (!std::isfinite(nv.dist)) continue;
        // At most 1.5 cm past the last free control (its span index <= nFree, plus part of the next).
        const int span = samples[nv.branch][nv.seg].span;
        if (span > br[nv.branch].nFree) continue;
        // Beyond the far end of a short branch (one that ends at the domain boundary or a node within length + held):
        // the curves go on there but the model does not, so its distance is wrong (by 0.2-0.5 cm at a T's branch
        // to a grid's edge, which faded a fit that was right to 32 %).
        if (nv.seg + 2 == static_cast<int>(d0[nv.branch].size()) && nv.u >= 1.0) continue;
        // A corner's model is its curve alone: a vertex nearer another curve (the distance disagreeing by more than
        // kUnmodelled at the start) is left out, or every vertex around a junction or another corner within reach
        // counts against it (root mean square 1-2.5 cm on a mutation's jogs at the crotch).
        if (corners && std::abs(nv.dist - bandDistance[i]) > kUnmodelled) continue;
        Datum dt{v, vn, bandDistance[i], bandVertices[i], {}};
        for (size_t b = 0; b < nb; ++b)
          for (size_t k = 0; k + 1 < d0[b].size(); ++k) {
            const Eigen::Vector3d ab = d0[b][k + 1] - d0[b][k];
            const double l2 = ab.squaredNorm();
            const double u = l2 > 0.0 ? std::clamp((v - d0[b][k]).dot(ab) / l2, 0.0, 1.0) : 0.0;
            if ((v - d0[b][k] - u * ab).norm() <= nv.dist + kCandidateSlack)
              dt.candidates.push_back({static_cast<int>(b), static_cast<int>(k)});
          }
        data.push_back(std::move(dt));
      }
    }
    if (data.size() < 4 * nb || np <= 2) continue;
    const double lambda = smoothness;
    // The second differences of the offsets across the branches (the junction's move counted across each branch's
    // first chord), as linear functions of the parameters: the refit's penalty.
    std::vector<Eigen::VectorXd> offsetCurvature;
    for (size_t b = 0; b < nb; ++b) {
      auto offsetRow = [&](int k) {
        Eigen::VectorXd row = Eigen::VectorXd::Zero(np);
        if (k == 0) {
          row[0] = br[b].across[0].dot(e1);
          row[1] = br[b].across[0].dot(e2);
        } else if (param[b][k] >= 0) {
          row[param[b][k]] = 1.0;
        }
        return row;
      };
      for (int k = 1; k <= br[b].nFree + 1 && k + 1 < static_cast<int>(br[b].c.size()); ++k)
        offsetCurvature.push_back(offsetRow(k - 1) - 2.0 * offsetRow(k) + offsetRow(k + 1));
    }
    std::vector<int> nonzero; // evaluate's addOuter: the nonzero entries of a row
    nonzero.reserve(np);
    // Cost (and the Gauss-Newton system): Huber-weighted squared differences plus a penalty: the second differences
    // of the branches' points, or with `reference` those of the offsets' change from it (see the two solves below).
    auto evaluate = [&](const Eigen::VectorXd& p, const Eigen::VectorXd* reference, Eigen::MatrixXd* H,
                        Eigen::VectorXd* grad, double* dataCost) {
      const auto c = controls(p);
      const auto d = dense(c);
      double cost = 0.0, dc = 0.0;
      if (H) H->setZero(np, np);
      // H += weight row row^T over row's nonzero entries alone: a datum's row has at most 10 of np (the same sums).
      auto addOuter = [&](double weight, const Eigen::VectorXd& r) {
        nonzero.clear();
        for (int i = 0; i < np; ++i)
          if (r[i] != 0.0) nonzero.push_back(i);
        for (const int j : nonzero)
          for (const int i : nonzero) (*H)(i, j) += (weight * r[i]) * r[j];
      };
      if (grad) grad->setZero(np);
      Eigen::VectorXd row(np);
      for (const Datum& dt : data) {
        const Nearest nv = nearest(d, dt.v, dt.n, dt.id, &dt.candidates);
        const double r = nv.dist - dt.g;
        const double a = std::abs(r);
        const double w = a <= kHuber ? 1.0 : kHuber / a;
        cost += a <= kHuber ? r * r : kHuber * (2.0 * a - kHuber);
        dc += r * r;
        if (H && nv.dist > 1e-9) {
          const Eigen::Vector3d u = (nv.q - dt.v) / nv.dist;
          row.setZero();
          const Sample& s0 = samples[nv.branch][nv.seg];
          const Sample& s1 = samples[nv.branch][nv.seg + 1];
          const Eigen::Vector3d& pn0 = planes[nv.branch][nv.seg].n;
          const Eigen::Vector3d& pn1 = planes[nv.branch][nv.seg + 1].n;
          const Eigen::Vector3d u0 = u - pn0 * pn0.dot(u), u1 = u - pn1 * pn1.dot(u);
          for (int q4 = 0; q4 < 4; ++q4) {
            addControlDerivative(nv.branch, s0.k[q4], (1.0 - nv.u) * s0.w[q4], u0, row);
            addControlDerivative(nv.branch, s1.k[q4], nv.u * s1.w[q4], u1, row);
          }
          addOuter(w, row);
          *grad += w * row * r;
        }
      }
      if (lambda > 0.0 && reference) {
        const Eigen::VectorXd change = p - *reference;
        for (const Eigen::VectorXd& dd : offsetCurvature) {
          const double x = dd.dot(change);
          cost += lambda * x * x;
          if (H) {
            addOuter(lambda, dd);
            *grad += lambda * dd * x;
          }
        }
      }
      // The first solve's penalty: each branch's second differences across it (the component along the branch would
      // cost the uneven spacing a moved node makes with its branches' first points and pull the node back to where
      // the axis put it: an L's corner 0.12 cm off after two round trips, and 0.17 after 20, against 0.01).
      if (lambda > 0.0 && !reference)
        for (size_t b = 0; b < nb; ++b)
          for (int k = 1; k <= br[b].nFree + 1 && k + 1 < static_cast<int>(c[b].size()); ++k) {
            const Eigen::Vector3d& a = br[b].across[k];
            const double dd = a.dot(c[b][k - 1] - 2.0 * c[b][k] + c[b][k + 1]);
            cost += lambda * dd * dd;
            if (H) {
              row.setZero();
              addControlDerivative(b, k - 1, 1.0, a, row);
              addControlDerivative(b, k, -2.0, a, row);
              addControlDerivative(b, k + 1, 1.0, a, row);
              addOuter(lambda, row);
              *grad += lambda * row * dd;
            }
          }
      if (dataCost) *dataCost = dc;
      return cost;
    };
    // Gauss-Newton from p, the penalty as evaluate's `reference` says. Where the next step keeps the planes, the line
    // search's trials build the system too, and the accepted one's is the next step's (the same cost and system as
    // evaluating there again).
    auto solve = [&](Eigen::VectorXd p, const Eigen::VectorXd* reference) {
      double cost = std::numeric_limits<double>::infinity();
      Eigen::MatrixXd H, nextH;
      Eigen::VectorXd grad, nextGrad;
      bool haveNext = false;
      for (int iter = 0; iter < kIterations; ++iter) {
        if (iter < kPlaneRefreshes) refreshPlanesAt(p);
        if (haveNext) {
          H.swap(nextH);
          grad.swap(nextGrad);
        } else {
          cost = evaluate(p, reference, &H, &grad, nullptr);
        }
        H.diagonal().array() += 1e-4 * (1.0 + H.diagonal().maxCoeff());
        Eigen::VectorXd step = H.ldlt().solve(-grad);
        if (!step.allFinite()) break;
        if (step.norm() > 0.5) step *= 0.5 / step.norm();
        const bool keep = iter + 1 >= kPlaneRefreshes && iter + 1 < kIterations;
        auto trial = [&](const Eigen::VectorXd& at) {
          return keep ? evaluate(at, reference, &nextH, &nextGrad, nullptr)
                      : evaluate(at, reference, nullptr, nullptr, nullptr);
        };
        double c = trial(p + step);
        while (c > cost && step.norm() > 1e-4) {
          step *= 0.5;
          c = trial(p + step);
        }
        haveNext = keep;
        if (c > cost) break;
        const bool converged = cost - c < 1e-10 * (1.0 + cost);
        p += step;
        cost = c;
        if (converged) break;
      }
      return p;
    };
    // Two solves. The first costs the branches' second differences: without a penalty the points the distances
    // hardly determine (where acute bands overlap, in the armpit's fold) jump from trip to trip. But that penalty
    // pulls every bent branch straighter, and the junction with it, by a little on every trip: 0.04 cm a trip at a
    // mutated design's crotch junction, whose branches bend by 90 degrees within 2 cm (2.1 cm in 100 trips). The
    // refit starts from the first solution and costs instead the second differences of the offsets' change from
    // it: where the distances determine the branches they alone place them, where they do not the branches stay as
    // the first solve left them. (Second differences of the offsets from the axis' points instead kept the axis'
    // own offset in the armpit: raglan 0.86 -> 1.18 cm, set_in_sleeves 0.95 -> 1.88 cm after 100 trips.)
    const Eigen::VectorXd first = solve(Eigen::VectorXd::Zero(np), nullptr);
    const Eigen::VectorXd p = solve(first, &first);
    double dataCost = 0.0;
    evaluate(p, &first, nullptr, nullptr, &dataCost);
    const double rms = std::sqrt(dataCost / static_cast<double>(data.size()));
    const double move = p.head<2>().norm();
    const double maxOffset = p.tail(np - 2).cwiseAbs().maxCoeff();
    // Applied in full up to maxRms, and fading out to none at 2 maxRms: a fit refused outright at a little over
    // maxRms left the junction where the axis put it, 0.5-1.7 cm from the fit's place (set_in_sleeves' armpits,
    // fits of 0.053-0.057 cm RMS), and the junction jumped there and back between trips.
    const double weight = inFull ? 1.0 : std::clamp(2.0 - rms / maxRms, 0.0, 1.0);
    if (!(weight > 0.0) || move > maxMove || maxOffset > 0.5 * maxMove) {
      ++stats.refused;
      if (moved && move <= maxMove && maxOffset <= 0.5 * maxMove) (*moved)[node] = kRefusedForRms;
      continue;
    }
    ++stats.fitted;
    if (moved) (*moved)[node] = weight * move;
    const auto c = controls(p);
    for (size_t b = 0; b < nb; ++b) {
      auto& pts = es[b].curve->points;
      const int m = static_cast<int>(pts.size());
      for (int k = 0; k <= br[b].nFree; ++k) {
        Eigen::Vector3d& q = pts[es[b].atStart ? k : m - 1 - k];
        q = weight >= 1.0 ? c[b][k] : Eigen::Vector3d(q + weight * (c[b][k] - q));
      }
    }
  }
}

// Corners (FieldToCurvesOptions::cornerFitAngle). Smoothed and then fitted as parabolas (fitCurveToDistance, whose
// fit fails within ~2 cm of a corner and leaves the smoothed points there), a curve's corner is cut a little more on
// every round trip: a right angle across a flat grid by 0.46 cm on the first trip and 1.3 cm in 20; mutations leave
// jogs of two right angles 2-3 cm apart at the crotch, which 100 round trips smoothed away (1.1-1.9 cm). A corner is
// a point where the curve turns by more than minTurn degrees between the chords to the points two before and two
// after it (3 cm at the resampling's 1.5 cm; a circle of radius r turns by 172 / r degrees, so only bends tighter
// than ~3.4 cm radius qualify at 50 degrees) and most there, at least endGuard from the curve's ends (the junction,
// boundary and free-end fits own those) and clear of points already on the surface. The curves are cut there, each
// corner a node of two curve ends, fitted to the band's distances as a junction of two branches is
// (fitJunctionBranches: the point and both branches' points within its length; the penalty on the branches'
// second differences does not cost the angle at the corner), and joined again, the corner kept on the surface where
// the fit put it (chord compensation, which assumes a smooth bend, would move it outwards).
struct CornerCut {
  std::vector<AxisCurve> pieces; // every curve, cut at its corners (the pieces of a curve consecutive, in order)
  std::vector<int> source;       // per piece: the index of its curve
  int firstCorner = 0;           // the corners are nodes firstCorner (the curves' node count) onwards
  int corners = 0;
};

CornerCut cutAtCorners(const std::vector<AxisCurve>& curves, int numNodes, double minTurn, double endGuard,
                       const SurfaceAt& surfaceAt, const Body& body) {
  CornerCut cut;
  cut.firstCorner = numNodes;
  for (size_t ci = 0; ci < curves.size(); ++ci) {
    const AxisCurve& c = curves[ci];
    const int n = static_cast<int>(c.points.size());
    std::vector<int> at; // the corners' point indices
    if (!c.closed() && n >= 7) {
      std::vector<double> s(n, 0.0);
      for (int i = 1; i < n; ++i) s[i] = s[i - 1] + (c.points[i] - c.points[i - 1]).norm();
      std::vector<double> turn(n, 0.0);
      for (int i = 2; i + 2 < n; ++i) {
        const Eigen::Vector3d nr = body.faceNormals().row(surfaceAt(c.points[i], kAnywhere).second).transpose();
        Eigen::Vector3d a = c.points[i] - c.points[i - 2], b = c.points[i + 2] - c.points[i];
        a -= nr * nr.dot(a);
        b -= nr * nr.dot(b);
        if (a.norm() > 1e-9 && b.norm() > 1e-9)
          turn[i] = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
      }
      for (int i = 2; i + 2 < n; ++i) {
        if (turn[i] < minTurn || turn[i] < turn[i - 1] || turn[i] < turn[i + 1]) continue;
        if (s[i] < endGuard || s[n - 1] - s[i] < endGuard) continue;
        bool onSurface = false;
        for (int k = i - 2; k <= i + 2; ++k) onSurface = onSurface || c.exact[k].has_value();
        if (onSurface) continue;
        at.push_back(i);
      }
    }
    int start = 0, startNode = c.startNode;
    for (int i : at) {
      AxisCurve piece;
      piece.points.assign(c.points.begin() + start, c.points.begin() + i + 1);
      piece.exact.assign(c.exact.begin() + start, c.exact.begin() + i + 1);
      piece.startNode = startNode;
      piece.endNode = startNode = cut.firstCorner + cut.corners;
      start = i;
      cut.pieces.push_back(std::move(piece));
      cut.source.push_back(static_cast<int>(ci));
      ++cut.corners;
    }
    AxisCurve rest = c;
    if (start > 0) {
      rest.points.erase(rest.points.begin(), rest.points.begin() + start);
      rest.exact.erase(rest.exact.begin(), rest.exact.begin() + start);
      rest.startNode = startNode;
    }
    cut.pieces.push_back(std::move(rest));
    cut.source.push_back(static_cast<int>(ci));
  }
  return cut;
}

// Joins the pieces of cutAtCorners into their curves again (a curve without corners is one piece, left as it was);
// a corner whose fit was applied (`applied`, by node) is kept where it is on the surface.
void joinAtCorners(std::vector<AxisCurve>& curves, const CornerCut& cut, const std::vector<bool>& applied,
                   const std::function<SurfacePoint(const Eigen::Vector3d&)>& closestPoint) {
  for (size_t k = 0; k < cut.pieces.size();) {
    if (k + 1 == cut.pieces.size() || cut.source[k + 1] != cut.source[k]) {
      ++k;
      continue;
    }
    AxisCurve& c = curves[cut.source[k]];
    c.points = cut.pieces[k].points;
    c.exact = cut.pieces[k].exact;
    size_t j = k + 1;
    for (; j < cut.pieces.size() && cut.source[j] == cut.source[k]; ++j) {
      const AxisCurve& next = cut.pieces[j];
      if (applied[next.startNode]) c.exact.back() = closestPoint(c.points.back());
      c.points.insert(c.points.end(), next.points.begin() + 1, next.points.end());
      c.exact.insert(c.exact.end(), next.exact.begin() + 1, next.exact.end());
    }
    k = j;
  }
}

double axisLength(const AxisCurve& c) {
  double len = 0.0;
  for (size_t i = 1; i < c.points.size(); ++i) len += (c.points[i] - c.points[i - 1]).norm();
  return len;
}

// Unit direction from a curve's end (its start, or its end) to its point about `dist` cm of arc length away (or its
// far end).
Eigen::Vector3d branchDirection(const AxisCurve& c, bool atStart, double dist) {
  const auto& p = c.points;
  const Eigen::Vector3d& from = atStart ? p.front() : p.back();
  Eigen::Vector3d to = atStart ? p.back() : p.front();
  double s = 0.0;
  for (size_t k = 1; k < p.size(); ++k) {
    const size_t i = atStart ? k : p.size() - 1 - k, prev = atStart ? k - 1 : p.size() - k;
    s += (p[i] - p[prev]).norm();
    if (s >= dist) {
      to = p[i];
      break;
    }
  }
  const Eigen::Vector3d d = to - from;
  return d.norm() > 0.0 ? Eigen::Vector3d(d / d.norm()) : Eigen::Vector3d::Zero();
}

// Two junctions joined by an axis curve shorter than maxLength are one X junction whose band triangles spread
// apart (two bands crossing at a shallow angle overlap over up to 2 deltaD / sin(angle / 2)): the link goes, the
// other curves end at its middle (relocateJunctions then moves them to where their branches meet). Shortest
// links first. Returns the number of merges.
// A longer link between two T junctions is a split X too when the two other branches at each end open away from it
// in a V of angle theta < 110 degrees (the shape of two crossing lines, >-<): up to the lesser of
// splitXLength / sin(theta / 2) (theta the mean of the two Vs) and splitXMaxLength. On spiral_legs (lines crossing
// at 56-82 degrees along the legs) such links are 3.9-7.1 cm long, 2.5-3.0 / sin(theta / 2); left as two Ts they
// drift apart and a trip later one of the small panels between them is gone. A link between a T's through-curve
// (branches ~180 degrees apart) and another junction is never merged by this rule.
int mergeShortLinks(std::vector<AxisCurve>& curves, std::vector<int>& degree, double maxLength, double splitXLength,
                    double splitXMaxLength) {
  // The V angle of the two branches other than `link` at a degree-3 node, when both open away from the link; else -1.
  auto vAngle = [&](const AxisCurve& link, int node, const Eigen::Vector3d& along) {
    if (degree[node] != 3) return -1.0;
    std::vector<Eigen::Vector3d> dirs;
    for (const AxisCurve& c : curves) {
      if (&c == &link || c.closed()) continue;
      if (c.startNode == node) dirs.push_back(branchDirection(c, true, 3.0));
      if (c.endNode == node) dirs.push_back(branchDirection(c, false, 3.0));
    }
    if (dirs.size() != 2 || dirs[0].dot(along) > -0.3 || dirs[1].dot(along) > -0.3) return -1.0;
    const double theta = std::acos(std::clamp(dirs[0].dot(dirs[1]), -1.0, 1.0));
    return theta < 110.0 * M_PI / 180.0 ? theta : -1.0;
  };
  int merges = 0;
  while (true) {
    int best = -1;
    double bestLength = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(curves.size()); ++i) {
      const AxisCurve& c = curves[i];
      if (c.closed() || c.startNode == c.endNode || degree[c.startNode] < 3 || degree[c.endNode] < 3) continue;
      const double len = axisLength(c);
      if (len >= bestLength) continue;
      double limit = maxLength;
      if (len >= maxLength && splitXLength > 0.0) {
        const Eigen::Vector3d along = c.points.back() - c.points.front();
        const double a = vAngle(c, c.startNode, along), b = vAngle(c, c.endNode, -along);
        if (a > 0.0 && b > 0.0) limit = std::min(splitXMaxLength, splitXLength / std::sin(0.25 * (a + b)));
      }
      if (len < limit) {
        bestLength = len;
        best = i;
      }
    }
    if (best < 0) return merges;
    const int a = curves[best].startNode, b = curves[best].endNode;
    const AxisCurve& link = curves[best];
    // The link's middle (by arc length).
    Eigen::Vector3d mid = link.points.back();
    double s = 0.0;
    for (size_t i = 1; i < link.points.size(); ++i) {
      const double seg = (link.points[i] - link.points[i - 1]).norm();
      if (s + seg >= 0.5 * bestLength) {
        const double t = seg > 0.0 ? std::clamp((0.5 * bestLength - s) / seg, 0.0, 1.0) : 0.0;
        mid = link.points[i - 1] + t * (link.points[i] - link.points[i - 1]);
        break;
      }
      s += seg;
    }
    curves.erase(curves.begin() + best);
    degree[a] += degree[b] - 2;
    degree[b] = 0;
    for (AxisCurve& c : curves) {
      if (c.closed()) continue;
      if (c.startNode == b) c.startNode = a;
      if (c.endNode == b) c.endNode = a;
      if (c.startNode == a) {
        c.points.front() = mid;
        c.exact.front() = std::nullopt;
      }
      if (c.endNode == a) {
        c.points.back() = mid;
        c.exact.back() = std::nullopt;
      }
    }
    ++merges;
  }
}

void smooth(AxisCurve& c, int iterations, double w) {
  auto& p = c.points;
  const bool closed = c.closed() && p.size() > 3 && (p.front() - p.back()).norm() < 1e-9;
  const int n = static_cast<int>(p.size());
  if (n < 3) return;
  for (int it = 0; it < iterations; ++it) {
    std::vector<Eigen::Vector3d> q = p;
    if (closed) {
      const int m = n - 1; // last == first
      for (int i = 0; i < m; ++i) {
        const Eigen::Vector3d avg = 0.5 * (p[(i + m - 1) % m] + p[(i + 1) % m]);
        q[i] = p[i] + w * (avg - p[i]);
      }
      q[n - 1] = q[0];
    } else {
      for (int i = 1; i + 1 < n; ++i) {
        if (c.exact[i]) continue;
        q[i] = p[i] + w * (0.5 * (p[i - 1] + p[i + 1]) - p[i]);
      }
    }
    p = std::move(q);
  }
}

// Local quadratic regression by arc length (a Savitzky-Golay / LOESS filter): every free point becomes the value at
// its own arc length of the quadratic fitted, with tricube weights, to the points within halfWidth cm of it. A
// quadratic follows a curve's bend, so unlike Laplacian passes (which move every point towards its centre of
// curvature, ~1.5 h^2 kappa per trip for 6 passes at spacing h: a flow that never stops) it leaves a smooth curve in
// place and removes only the axis' zigzag. Fixed points (the ends, boundary snaps) keep their place and weigh as
// anchors in the fits around them, so the curve runs smoothly into them.
void smoothQuadratic(AxisCurve& c, double halfWidth) {
  auto& p = c.points;
  const int n = static_cast<int>(p.size());
  if (n < 4 || halfWidth <= 0.0) return;
  const bool closed = c.closed() && (p.front() - p.back()).norm() < 1e-9;
  const int m = closed ? n - 1 : n; // distinct points
  std::vector<double> s(m + 1, 0.0);
  for (int i = 1; i <= m; ++i) s[i] = s[i - 1] + (p[i % n] - p[i - 1]).norm();
  const double total = closed ? s[m] : s[m - 1];
  if (!(total > 0.0)) return;
  auto fixedPoint = [&](int i) { return !closed && (i == 0 || i == m - 1 || c.exact[i].has_value()); };
  std::vector<Eigen::Vector3d> q(p.begin(), p.begin() + m);
  for (int i = 0; i < m; ++i) {
    if (fixedPoint(i)) continue;
    // A = sum w b b^T, B = sum w b x^T with b = (1, u, u^2) and x the point as a row, accumulated in plain scalars
    // (entry (k, l) += (w b_k) b_l, the same operations as the Eigen expressions, without their stack round trips).
    double a[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    double b[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    auto add = [&](int j, double u) {
      const double r = std::abs(u) / halfWidth;
      if (r >= 1.0) return;
      double w = 1.0 - r * r * r;
      w = w * w * w;
      if (fixedPoint(j)) w *= 20.0;
      const double basis[3] = {1.0, u, u * u};
      const double x[3] = {p[j].x(), p[j].y(), p[j].z()};
      for (int k = 0; k < 3; ++k) {
        const double wb = w * basis[k];
        for (int l = 0; l < 3; ++l) {
          a[k][l] += wb * basis[l];
          b[k][l] += wb * x[l];
        }
      }
    };
    add(i, 0.0);
    for (int dir = -1; dir <= 1; dir += 2) {
      for (int k = 1; k < m; ++k) {
        int j = i + dir * k;
        double u;
        if (closed) {
          j = ((j % m) + m) % m;
          u = s[j] - s[i];
          if (dir > 0 && j < i) u += total;
          if (dir < 0 && j > i) u -= total;
          if (2.0 * std::abs(u) > total) break; // the window wraps onto itself
        } else {
          if (j < 0 || j >= m) break;
          u = s[j] - s[i];
        }
        if (std::abs(u) >= halfWidth) break;
        add(j, u);
      }
    }
    Eigen::Matrix3d A, B; // B's columns: sum w x, sum w x u, sum w x u^2
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) {
        A(k, l) = a[k][l];
        B(k, l) = b[k][l];
      }
    // Quadratic where the window holds enough spread, else linear, else the point stays.
    Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
    if (ldlt.info() == Eigen::Success && ldlt.isPositive() && std::abs(A.determinant()) > 1e-12 * A.trace()) {
      const Eigen::Matrix3d coef = ldlt.solve(B);
      if (coef.allFinite()) q[i] = coef.row(0).transpose();
    }
  }
  for (int i = 0; i < m; ++i) p[i] = q[i];
  if (closed) p[n - 1] = p[0];
}

void resample(AxisCurve& c, double spacing) {
  const auto& p = c.points;
  const int n = static_cast<int>(p.size());
  if (n < 2 || spacing <= 0.0) return;
  std::vector<double> s(n, 0.0);
  for (int i = 1; i < n; ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  const double total = s.back();
  const int k = std::max(1, static_cast<int>(std::round(total / spacing)));
  std::vector<Eigen::Vector3d> q;
  std::vector<std::optional<SurfacePoint>> ex;
  q.push_back(p.front());
  ex.push_back(c.exact.front());
  int j = 1;
  for (int i = 1; i < k; ++i) {
    const double t = total * i / k;
    while (j < n - 1 && s[j] < t) ++j;
    const double segLen = s[j] - s[j - 1];
    const double u = segLen > 0.0 ? (t - s[j - 1]) / segLen : 0.0;
    q.push_back(p[j - 1] + u * (p[j] - p[j - 1]));
    ex.push_back(std::nullopt);
  }
  q.push_back(p.back());
  ex.push_back(c.exact.back());
  c.points = std::move(q);
  c.exact = std::move(ex);
}

// The points are joined by surface paths, chords of the curve between them that lie inside its bend by 2/3 of their
// sagitta r^2 kappa / 8 on average: moved outwards by r^2 kappa / 12 (kappa from the points' second difference), the
// chords run on the curve on average, so the next round trip finds the curve where it was rather than cut inwards (a
// flow that never stops). The ends (and the closing point of a closed curve) stay.
void compensateChords(AxisCurve& c) {
  auto& q = c.points;
  if (q.size() < 3) return;
  const bool closed = c.closed() && (q.front() - q.back()).norm() < 1e-9;
  const int m = static_cast<int>(q.size());
  std::vector<Eigen::Vector3d> r = q;
  for (int i = closed ? 0 : 1; i < m - 1; ++i) {
    const Eigen::Vector3d& prev = q[i > 0 ? i - 1 : m - 2];
    const Eigen::Vector3d& next = q[i + 1];
    r[i] = q[i] - (prev + next - 2.0 * q[i]) / 12.0;
  }
  if (closed) r[m - 1] = r[0];
  q = std::move(r);
}

// Band vertices (their positions and the distance g to the curves the field was made from, read back from d), in a
// hash grid of cells `cell` cm wide, for the radius queries of fitCurveToDistance. The vertices of the panels too
// small to keep (where `filled`, when not empty, differs from the field) are stored with g = NaN: the band distances
// around such a panel are to curves that field -> curves replaces by one, and a fit near them would put those curves
// back (measured: a mutation's 6.7 cm^2 sliver between two seams came back on every round trip).
class BandDistance {
public:
  BandDistance(const Body& body, const DesignField& field, const DesignField& filled, const DesignFieldOptions& o,
               double cell)
      : cell_(cell) {
    const bool anyFilled = filled.size() == field.size();
    for (int v = 0; v < static_cast<int>(field.size()); ++v) {
      const bool wasFilled = anyFilled && filled[v] != field[v] && !(field[v] < 0.0);
      if (!(field[v] < 0.0) && !wasFilled) continue;
      const Eigen::Vector3d p = body.positions().row(v).transpose();
      const int i = static_cast<int>(pos_.size());
      pos_.push_back(p);
      dist_.push_back(wasFilled ? std::numeric_limits<double>::quiet_NaN() : o.deltaD * (1.0 + field[v] / o.dMin));
      cells_[key(p)].push_back(i);
    }
  }
  // Calls f(position, distance) for every band vertex within r (<= cell) of q (distance NaN: a filled panel's).
  template <class F>
  void within(const Eigen::Vector3d& q, double r, F&& f) const {
    const Eigen::Vector3i c = index(q);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(pack(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (int i : it->second)
            if ((pos_[i] - q).squaredNorm() < r * r) f(pos_[i], dist_[i]);
        }
  }

private:
  Eigen::Vector3i index(const Eigen::Vector3d& p) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                           static_cast<int>(std::floor(p.z() / cell_)));
  }
  static std::int64_t pack(const Eigen::Vector3i& c) {
    return ((static_cast<std::int64_t>(c.x()) & 0x1fffff) << 42) |
           ((static_cast<std::int64_t>(c.y()) & 0x1fffff) << 21) | (static_cast<std::int64_t>(c.z()) & 0x1fffff);
  }
  std::int64_t key(const Eigen::Vector3d& p) const { return pack(index(p)); }
  double cell_;
  std::vector<Eigen::Vector3d> pos_;
  std::vector<double> dist_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

// Moves every point of a curve (at least endGuard cm of arc length from its ends: junctions, boundary and free ends
// have their own fits) across the curve to where the distances the band holds put the curve the field was made from.
// In the band g is the exact distance to those curves (curves_to_field.h), so each band vertex v within `radius` of
// the point, g_v from the curve, has its foot on the curve g_v away from v across it: a parabola fitted (least
// squares, tricube weights along the curve) to the feet of the vertices on both sides gives the curve's place at the
// point. The quadratic smoothing before it (3 cm half-width, wide enough to remove the chordal axis' zigzag) is
// biased where a curve is not a parabola over 6 cm (~h^4 times its fourth derivative a trip: contrast_sides' side
// curves, with bends a few cm long, rose by 1 cm in 100 trips); the fit of the exact distances has no zigzag to
// remove and works over a smaller window. A point is left where it is when its window holds fewer than minSide
// feet on either side, the feet scatter about the parabola by more than maxRms (a field not made from curves, a
// second curve within radius), the move is larger than maxMove, or a filled panel's vertex is within radius (see
// BandDistance). The move fades in over `ramp` cm past endGuard.
struct CurveFitStats {
  int fitted = 0, skipped = 0;
};
void fitCurveToDistance(AxisCurve& c, const BandDistance& band, double radius, double endGuard, double ramp,
                        double maxRms, double maxMove, int minSide,
                        const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& normalAt, CurveFitStats& st) {
  auto& p = c.points;
  const int n = static_cast<int>(p.size());
  if (n < 3) return;
  const bool closed = c.closed() && (p.front() - p.back()).norm() < 1e-9;
  std::vector<double> s(n, 0.0);
  for (int i = 1; i < n; ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  const double total = s.back();
  std::vector<Eigen::Vector3d> q = p;
  struct Sample {
    double x, y, g, w;
  };
  std::vector<Sample> samples;             // the band vertices around a point, reused from point to point
  std::vector<std::array<double, 3>> feet; // their feet on the curve: x, y, w
  for (int i = closed ? 0 : 1; i < n - 1; ++i) {
    if (c.exact[i]) continue;
    double fade = 1.0;
    if (!closed) {
      const double fromEnd = std::min(s[i], total - s[i]);
      if (fromEnd <= endGuard) continue;
      fade = ramp > 0.0 ? std::min(1.0, (fromEnd - endGuard) / ramp) : 1.0;
    }
    const Eigen::Vector3d& x0 = p[i];
    const Eigen::Vector3d nrm = normalAt(x0);
    const Eigen::Vector3d& prev = p[i > 0 ? i - 1 : n - 2];
    const Eigen::Vector3d& next = p[i + 1];
    Eigen::Vector3d t = next - prev;
    t -= t.dot(nrm) * nrm;
    if (!(t.norm() > 1e-9)) continue;
    t.normalize();
    const Eigen::Vector3d m = nrm.cross(t).normalized();
    samples.clear();
    bool nearFilled = false;
    band.within(x0, radius, [&](const Eigen::Vector3d& v, double g) {
      if (std::isnan(g)) {
        nearFilled = true;
        return;
      }
      const Eigen::Vector3d d = v - x0;
      const double x = t.dot(d), y = m.dot(d);
      const double r = std::abs(x) / radius;
      if (r >= 1.0) return;
      double w = 1.0 - r * r * r;
      samples.push_back({x, y, g, w * w * w});
    });
    if (nearFilled) {
      ++st.skipped;
      continue;
    }
    double coef[3] = {0.0, 0.0, 0.0}; // f(x) = coef[0] + coef[1] x + coef[2] x^2
    bool ok = false;
    double rms = 0.0;
    for (int iter = 0; iter < 4; ++iter) {
      double a[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}}, b[3] = {0.0, 0.0, 0.0};
      int side[2] = {0, 0};
      feet.clear();
      for (const Sample& sm : samples) {
        const double e = sm.y - (coef[0] + coef[1] * sm.x + coef[2] * sm.x * sm.x);
        // The side of the curve a vertex is on is ambiguous close to it (the first estimate is the smoothed axis);
        // once fitted, vertices whose distance disagrees with the parabola's (another curve nearby) are left out.
        if (iter == 0 && std::abs(e) < 0.15) continue;
        const double sg = e >= 0.0 ? 1.0 : -1.0;
        const double slope = coef[1] + 2.0 * coef[2] * sm.x;
        const double len = std::sqrt(1.0 + slope * slope);
        const double fx = sm.x + sg * sm.g * slope / len, fy = sm.y - sg * sm.g / len;
        if (iter >= 2 && std::abs(fy - (coef[0] + coef[1] * fx + coef[2] * fx * fx)) > 4.0 * maxRms) continue;
        ++side[e >= 0.0];
        feet.push_back({fx, fy, sm.w});
      }
      if (side[0] < minSide || side[1] < minSide) {
        ok = false;
        break;
      }
      for (const auto& [fx, fy, w] : feet) {
        const double basis[3] = {1.0, fx, fx * fx};
        for (int k = 0; k < 3; ++k) {
          for (int l = 0; l < 3; ++l) a[k][l] += w * basis[k] * basis[l];
          b[k] += w * basis[k] * fy;
        }
      }
      Eigen::Matrix3d A;
      Eigen::Vector3d B;
      for (int k = 0; k < 3; ++k) {
        B[k] = b[k];
        for (int l = 0; l < 3; ++l) A(k, l) = a[k][l];
      }
      Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
      if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || !(std::abs(A.determinant()) > 1e-12 * A.trace())) {
        ok = false;
        break;
      }
      const Eigen::Vector3d sol = ldlt.solve(B);
      if (!sol.allFinite()) {
        ok = false;
        break;
      }
      for (int k = 0; k < 3; ++k) coef[k] = sol[k];
      double sw = 0.0, se = 0.0;
      for (const auto& [fx, fy, w] : feet) {
        const double e = fy - (coef[0] + coef[1] * fx + coef[2] * fx * fx);
        sw += w;
        se += w * e * e;
      }
      rms = sw > 0.0 ? std::sqrt(se / sw) : 0.0;
      ok = true;
    }
    if (!ok || rms > maxRms || std::abs(coef[0]) > maxMove) {
      ++st.skipped;
      continue;
    }
    q[i] = x0 + fade * coef[0] * m;
    ++st.fitted;
  }
  if (closed) q[n - 1] = q[0];
  p = std::move(q);
}
} // namespace

FieldToCurves::FieldToCurves(const Body& body, FieldToCurvesOptions options)
    : body_(body), options_(std::move(options)), bvh_(std::make_unique<FaceBvh>(body)),
      tracer_(std::make_unique<SurfacePathTracer>(body)) {
  const auto& adj = body.faceAdjacency();
  for (int f = 0; f < body.numFaces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (adj(f, k) < 0) boundaryEdges_.push_back({f, k});
}

FieldToCurves::~FieldToCurves() = default;

FieldToCurvesResult FieldToCurves::convert(const DesignField& field) const {
  if (field.size() != body_.numVertices())
    throw Error("field to curves: " + std::to_string(field.size()) + " values for a body with " +
                std::to_string(body_.numVertices()) + " vertices");
  if (!field.allFinite()) throw Error("field to curves: the design field contains NaN or infinity");
  FieldToCurvesResult result;
  auto& st = result.stats;
  CpuLap lap;

  // Panels too small to keep are filled into the band (see minPanelArea).
  DesignField filled;
  if (options_.minPanelArea > 0.0) {
    filled = field;
    st.removedPanels = removeSmallPanels(body_, filled, options_.minPanelArea);
    if (st.removedPanels == 0) filled.resize(0);
  }
  const DesignField& input = filled.size() > 0 ? filled : field;
  BandMesh band = buildBandMesh(body_, input);
  st.seconds.band = lap.lap();
  st.bandVertices = static_cast<int>(band.mesh.n_vertices());
  st.bandFaces = static_cast<int>(band.mesh.n_faces());
  if (st.bandFaces == 0) return result;
  st.decimation = decimateBand(band.mesh, options_.maxNormalDeviationDeg, /*collectGarbage=*/false);
  st.seconds.decimation = lap.lap();
  // The band's vertices on the domain boundary (body vertices there), where a panel was filled: where the band runs
  // along the boundary over a filled panel its axis is no curve (ChordalAxisOptions::minOpenLength).
  std::vector<DomainEdge> domainEdge;
  if (filled.size() > 0) {
    domainEdge.assign(band.points.size(), DomainEdge::None);
    const auto& onBoundary = body_.boundaryVertices();
    for (size_t i = 0; i < band.points.size(); ++i) {
      const SurfacePoint& p = band.points[i];
      for (int k = 0; k < 3; ++k) {
        if (p.bary[k] != 1.0) continue; // a body vertex (a crossing's coordinates are clamped inside its edge)
        const int v = body_.faces()(p.face, k);
        if (onBoundary[v]) domainEdge[i] = filled[v] != field[v] ? DomainEdge::Filled : DomainEdge::Boundary;
      }
    }
  }
  const ChordalAxis axis = chordalAxis(band.mesh, options_.axis, domainEdge);
  st.openRuns = axis.openRuns;
  st.terminalTriangles = axis.terminalTriangles;
  st.sleeveTriangles = axis.sleeveTriangles;
  st.junctionTriangles = axis.junctionTriangles;
  st.prunedBranches = axis.prunedBranches;
  st.mergedJunctions = axis.mergedJunctions;

  std::vector<AxisCurve> curves = joinChains(axis);
  std::vector<int> degree(axis.nodePositions.size(), 0);
  for (const auto& c : curves)
    if (!c.closed()) {
      ++degree[c.startNode];
      ++degree[c.endNode];
    }
  st.seconds.axis = lap.lap();

  // Terminals near the domain boundary run onto it.
  auto closestBoundary = [&](const Eigen::Vector3d& q, double& dist) {
    SurfacePoint best;
    dist = std::numeric_limits<double>::infinity();
    for (const auto& [f, k] : boundaryEdges_) {
      const Eigen::Vector3d a = body_.corner(f, k), b = body_.corner(f, (k + 1) % 3);
      const Eigen::Vector3d ab = b - a;
      const double t = std::clamp(ab.squaredNorm() > 0 ? (q - a).dot(ab) / ab.squaredNorm() : 0.0, 0.0, 1.0);
      const double d = (a + t * ab - q).norm();
      if (d < dist) {
        dist = d;
        Eigen::Vector3d bary = Eigen::Vector3d::Zero();
        bary[k] = 1.0 - t;
        bary[(k + 1) % 3] = t;
        best = SurfacePoint(f, bary);
      }
    }
    return best;
  };
  // Flat ends: the boundary intervals where d < 0 (a band running into the domain boundary), found on the
  // boundary loops. A terminal snapping into such an interval goes to its middle (along the loop), not to the
  // boundary point nearest it: the chordal axis of a flat end stops near one of its corners, and snapping to the
  // nearest point slides the seam's end along the cuff on every round trip. Only the terminal closest to an
  // interval gets its middle, so two terminals never meet there (no new junction).
  const auto& F = body_.faces();
  const int nbe = static_cast<int>(boundaryEdges_.size());
  std::vector<int> edgeInterval(nbe, -1);
  std::vector<SurfacePoint> intervalMiddle;
  // Each flat end's boundary loop (its edges and their arc lengths) and where along it the flat end starts and ends.
  struct FlatEnd {
    std::vector<int> edges;
    std::vector<double> s; // arc length at each edge's first vertex, and the loop's length last
    double start = 0.0, end = 0.0;
    // The arc length of its first and last negative vertex and their distance to the curves (g, read back from d).
    double firstS = 0.0, firstG = 0.0, lastS = 0.0, lastG = 0.0;
  };
  std::vector<FlatEnd> flatEnds;
  {
    std::unordered_map<int, int> edgeFrom; // boundary edge by its first vertex
    for (int e = 0; e < nbe; ++e) edgeFrom[F(boundaryEdges_[e][0], boundaryEdges_[e][1])] = e;
    auto edgeV = [&](int e, int i) {
      const auto& [f, k] = boundaryEdges_[e];
      return F(f, (k + i) % 3);
    };
    std::vector<bool> seen(nbe, false);
    for (int e0 = 0; e0 < nbe; ++e0) {
      if (seen[e0]) continue;
      std::vector<int> loop;
      bool ok = true;
      for (int e = e0; !seen[e];) {
        seen[e] = true;
        loop.push_back(e);
        const auto it = edgeFrom.find(edgeV(e, 1));
        if (it == edgeFrom.end()) {
          ok = false;
          break;
        }
        e = it->second;
      }
      if (!ok || loop.size() < 3 || edgeFrom[edgeV(loop.back(), 1)] != loop.front()) continue;
      const int n = static_cast<int>(loop.size());
      std::vector<double> len(n), s(n + 1, 0.0);
      for (int i = 0; i < n; ++i) {
        const auto& [f, k] = boundaryEdges_[loop[i]];
        len[i] = (body_.corner(f, (k + 1) % 3) - body_.corner(f, k)).norm();
        s[i + 1] = s[i] + len[i];
      }
      const double total = s[n];
      auto val = [&](int i) { return input[edgeV(loop[((i % n) + n) % n], 0)]; };
      int first = -1; // a vertex with d >= 0 to start the scan from
      for (int i = 0; i < n && first < 0; ++i)
        if (val(i) >= 0.0) first = i;
      if (first < 0 || total <= 0.0) continue; // the whole loop inside a band: no flat end
      for (int off = 1; off <= n; ++off) {
        const int i0 = first + off; // vertex index (unwrapped)
        if (val(i0) >= 0.0 || val(i0 - 1) < 0.0) continue;
        // run of negative vertices i0..i1
        int i1 = i0;
        while (val(i1 + 1) < 0.0) ++i1;
        auto at = [&](int i) { return s[((i % n) + n) % n] + total * std::floor(static_cast<double>(i) / n); };
        // The crossings of the band's edge with the boundary, where the band mesh puts them: each value divided by the
        // slope of its side (band_mesh.h; the raw values put them next to the positive vertex, up to an edge off).
        auto crossingAt = [&](int i) {
          double a = val(i), b = val(i + 1);
          const int va = edgeV(loop[((i % n) + n) % n], 0), vb = edgeV(loop[(((i + 1) % n) + n) % n], 0);
          if (band.sideScale[va] > 0.0 && band.sideScale[vb] > 0.0) {
            a /= band.sideScale[va];
            b /= band.sideScale[vb];
          }
          return at(i) + len[((i % n) + n) % n] * a / (a - b);
        };
        const double sStart = crossingAt(i0 - 1), sEnd = crossingAt(i1);
        const int id = static_cast<int>(intervalMiddle.size());
        for (int i = i0 - 1; i <= i1; ++i) edgeInterval[loop[((i % n) + n) % n]] = id;
        double sm = std::fmod(0.5 * (sStart + sEnd), total);
        if (sm < 0.0) sm += total;
        int i = static_cast<int>(std::upper_bound(s.begin(), s.end(), sm) - s.begin()) - 1;
        i = std::clamp(i, 0, n - 1);
        const double t = len[i] > 0.0 ? std::clamp((sm - s[i]) / len[i], 0.0, 1.0) : 0.0;
        const auto& [f, k] = boundaryEdges_[loop[i]];
        Eigen::Vector3d bary = Eigen::Vector3d::Zero();
        bary[k] = 1.0 - t;
        bary[(k + 1) % 3] = t;
        intervalMiddle.push_back(SurfacePoint(f, bary));
        auto distanceAt = [&](int vi) { return options_.field.deltaD * (1.0 + val(vi) / options_.field.dMin); };
        flatEnds.push_back({loop, s, sStart, sEnd, at(i0), distanceAt(i0), at(i1), distanceAt(i1)});
        off = i1 - first; // continue after the run
      }
    }
  }
  // The point at arc length sArc (unwrapped) of flat end id's loop.
  auto flatEndPoint = [&](int id, double sArc) {
    const FlatEnd& fe = flatEnds[id];
    const int n = static_cast<int>(fe.edges.size());
    const double total = fe.s[n];
    double sm = std::fmod(sArc, total);
    if (sm < 0.0) sm += total;
    const int i =
        std::clamp(static_cast<int>(std::upper_bound(fe.s.begin(), fe.s.end(), sm) - fe.s.begin()) - 1, 0, n - 1);
    const double len = fe.s[i + 1] - fe.s[i];
    const double t = len > 0.0 ? std::clamp((sm - fe.s[i]) / len, 0.0, 1.0) : 0.0;
    const auto& [f, k] = boundaryEdges_[fe.edges[i]];
    Eigen::Vector3d bary = Eigen::Vector3d::Zero();
    bary[k] = 1.0 - t;
    bary[(k + 1) % 3] = t;
    return SurfacePoint(f, bary);
  };
  // Where on flat end id a curve arriving along `arrival` (unit, towards the boundary) ends. Its band reaches deltaD
  // beyond its end on the side it runs towards (there the nearest point of the curve is its end) and deltaD /
  // sin(theta) back on the other (theta the angle between curve and boundary; more where the curve bends), so the
  // middle is where it ends only when it meets the boundary square on. On the forward side every band vertex of the
  // boundary is as far from the end as its distance g says: the end is g back from the flat end's last vertex there.
  auto flatEndTarget = [&](int id, const Eigen::Vector3d& arrival) {
    const FlatEnd& fe = flatEnds[id];
    if (!options_.flatEndForward || !arrival.allFinite()) return intervalMiddle[id];
    const Eigen::Vector3d along = body_.position(flatEndPoint(id, fe.end)) - body_.position(flatEndPoint(id, fe.start));
    const double sEnd = arrival.dot(along) >= 0.0 ? fe.lastS - fe.lastG : fe.firstS + fe.firstG;
    if (!(sEnd > fe.start && sEnd < fe.end)) return intervalMiddle[id];
    return flatEndPoint(id, sEnd);
  };
  // Whether the straight way from q to the boundary point p runs inside the band (the filled panel is band now):
  // sampled every 0.5 cm, each sample on the surface.
  auto throughBand = [&](const Eigen::Vector3d& q, const SurfacePoint& p) {
    const Eigen::Vector3d end = body_.position(p);
    const int samples = static_cast<int>(std::ceil((end - q).norm() / 0.5));
    for (int i = 1; i < samples; ++i) {
      const Eigen::Vector3d x = q + (end - q) * (static_cast<double>(i) / samples);
      if (!(interpolate(body_, input, bvh_->closestPoint(x).point) < 0.0)) return false;
    }
    return true;
  };
  // The domain boundary ahead of q along `direction` (in the tangent plane at q) within openEndReach, reached through
  // the band; failing that, the nearest boundary point so reached.
  auto boundaryAhead = [&](const Eigen::Vector3d& q, const Eigen::Vector3d& direction) -> std::optional<SurfacePoint> {
    const Eigen::Vector3d n = body_.faceNormals().row(bvh_->closestPoint(q).point.face).transpose();
    Eigen::Vector3d t = direction - direction.dot(n) * n;
    if (!(t.norm() > 1e-9)) return std::nullopt;
    t.normalize();
    const Eigen::Vector3d across = n.cross(t);
    double best = options_.openEndReach;
    std::optional<SurfacePoint> hit;
    for (const auto& [f, k] : boundaryEdges_) {
      const Eigen::Vector3d a = body_.corner(f, k) - q, b = body_.corner(f, (k + 1) % 3) - q;
      const double va = a.dot(across), vb = b.dot(across);
      if ((va > 0.0 && vb > 0.0) || (va < 0.0 && vb < 0.0) || va == vb) continue;
      const double u = va / (va - vb); // along the edge, where it crosses the line through q along t
      const Eigen::Vector3d x = a + u * (b - a);
      const double ahead = x.dot(t);
      // Ahead of q, nearer than the best so far, and no farther from the tangent plane than ahead (not the boundary
      // of another part of the body seen through it).
      if (!(ahead > 0.0 && ahead < best && std::abs(x.dot(n)) <= ahead)) continue;
      best = ahead;
      Eigen::Vector3d bary = Eigen::Vector3d::Zero();
      bary[k] = 1.0 - u;
      bary[(k + 1) % 3] = u;
      hit = SurfacePoint(f, bary);
    }
    if (hit && throughBand(q, *hit)) return hit;
    double dist = 0.0;
    const SurfacePoint nearest = closestBoundary(q, dist);
    if (!boundaryEdges_.empty() && dist <= options_.openEndReach && throughBand(q, nearest)) return nearest;
    return std::nullopt;
  };
  auto boundaryEdgeOf = [&](const SurfacePoint& p) {
    for (int k = 0; k < 3; ++k) {
      if (p.bary[(k + 2) % 3] != 0.0) continue;
      const auto it = std::find(boundaryEdges_.begin(), boundaryEdges_.end(), std::array<int, 2>{p.face, k});
      if (it != boundaryEdges_.end()) return static_cast<int>(it - boundaryEdges_.begin());
    }
    return -1;
  };
  struct Snap {
    AxisCurve* curve;
    int end;
    SurfacePoint point;
    double dist;
    int interval;
  };
  std::vector<Snap> snaps;
  struct FreeEnd {
    AxisCurve* curve;
    int end;
  };
  std::vector<FreeEnd> freeEnds;
  for (auto& c : curves) {
    if (c.closed()) continue;
    for (int end = 0; end < 2; ++end) {
      const int node = end == 0 ? c.startNode : c.endNode;
      if (degree[node] != 1) continue;
      const Eigen::Vector3d q = end == 0 ? c.points.front() : c.points.back();
      if (axis.openEnd[node]) {
        // The run along the boundary this curve met went: the curve runs on onto the boundary, no flat end there.
        // Its last points (within openEndTrim) go first: the band's concave corners where it met the filled band pull
        // them to one side (0.1 cm on a grid), and the direction is taken over the 3 cm before the points kept.
        if (end == 0) {
          std::reverse(c.points.begin(), c.points.end());
          std::reverse(c.exact.begin(), c.exact.end());
        }
        size_t keep = c.points.size(); // the points kept
        double arc = 0.0;
        while (keep > 2 && !c.exact[keep - 1] && !c.exact[keep - 2]) {
          const double step = (c.points[keep - 1] - c.points[keep - 2]).norm();
          if (arc + step > options_.openEndTrim) break;
          arc += step;
          --keep;
        }
        const Eigen::Vector3d last = c.points[keep - 1];
        Eigen::Vector3d from = c.points.front();
        arc = 0.0;
        for (size_t k = keep - 1; k > 0; --k) {
          arc += (c.points[k] - c.points[k - 1]).norm();
          if (arc >= 3.0) {
            from = c.points[k - 1];
            break;
          }
        }
        const auto hit = boundaryAhead(last, last - from);
        if (hit) {
          c.points.resize(keep);
          c.exact.resize(keep);
        }
        if (end == 0) {
          std::reverse(c.points.begin(), c.points.end());
          std::reverse(c.exact.begin(), c.exact.end());
        }
        if (hit) {
          snaps.push_back({&c, end, *hit, 0.0, -1});
          ++st.openEnds;
          continue;
        }
      }
      double dist = 0.0;
      const SurfacePoint bp = closestBoundary(q, dist);
      if (boundaryEdges_.empty() || dist > options_.boundarySnapDistance) {
        freeEnds.push_back({&c, end});
        continue;
      }
      const int e = boundaryEdgeOf(bp);
      int interval = e >= 0 ? edgeInterval[e] : -1;
      if (interval >= 0 && (body_.position(intervalMiddle[interval]) - q).norm() > 2.0 * options_.boundarySnapDistance)
        interval = -1; // a long contact (a band along the boundary), not a flat end
      snaps.push_back({&c, end, bp, dist, interval});
    }
  }
  std::vector<int> closestSnap(intervalMiddle.size(), -1), snapCount(intervalMiddle.size(), 0);
  for (int i = 0; i < static_cast<int>(snaps.size()); ++i) {
    const int id = snaps[i].interval;
    if (id >= 0) ++snapCount[id];
    if (id >= 0 && (closestSnap[id] < 0 || snaps[i].dist < snaps[closestSnap[id]].dist)) closestSnap[id] = i;
  }
  for (size_t id = 0; id < snapCount.size(); ++id)
    if (snapCount[id] > 1) closestSnap[id] = -1;
  for (int i = 0; i < static_cast<int>(snaps.size()); ++i) {
    AxisCurve& c = *snaps[i].curve;
    const int end = snaps[i].end;
    const int id = snaps[i].interval;
    SurfacePoint bp = id >= 0 && closestSnap[id] == i ? intervalMiddle[id] : snaps[i].point;
    {
      ++st.boundarySnaps;
      Eigen::Vector3d pos = body_.position(bp);
      if (id >= 0 && closestSnap[id] == i) {
        // The axis bends towards the corner of the flat end where it stops: its last points (within 2.5 times
        // the terminal's distance from the middle) go, so the curve runs straight into the middle. Left in, the
        // kink skews the next band's flat end towards that corner and the middle creeps along the cuff.
        const double tm = (pos - (end == 0 ? c.points.front() : c.points.back())).norm();
        const double trimRadius = std::max(options_.flatEndTrim * tm, options_.flatEndTrimMin);
        if (end == 0) {
          std::reverse(c.points.begin(), c.points.end());
          std::reverse(c.exact.begin(), c.exact.end());
        }
        while (c.points.size() > 2 && !c.exact.back() && (c.points.back() - pos).norm() < trimRadius) {
          c.points.pop_back();
          c.exact.pop_back();
        }
        // The direction the curve arrives from: its axis over the 3 cm before the points kept.
        const Eigen::Vector3d last = c.points.back();
        Eigen::Vector3d from = c.points.front();
        double arc = 0.0;
        for (size_t k = c.points.size() - 1; k > 0; --k) {
          arc += (c.points[k] - c.points[k - 1]).norm();
          if (arc >= 3.0) {
            from = c.points[k - 1];
            break;
          }
        }
        bp = flatEndTarget(id, (last - from).normalized());
        pos = body_.position(bp);
        if (end == 0) {
          std::reverse(c.points.begin(), c.points.end());
          std::reverse(c.exact.begin(), c.exact.end());
        }
      }
      if (end == 0) {
        c.points.insert(c.points.begin(), pos);
        c.exact.insert(c.exact.begin(), bp);
      } else {
        c.points.push_back(pos);
        c.exact.push_back(bp);
      }
    }
  }

  // Free ends go to the centres of their caps: the axis points at or beyond the centre (along the curve's
  // direction) are replaced by it.
  st.freeEnds = static_cast<int>(freeEnds.size());
  if (options_.fitFreeEnds && !freeEnds.empty()) {
    const BandCaps caps(band.mesh);
    for (const FreeEnd& fe : freeEnds) {
      AxisCurve& c = *fe.curve;
      if (fe.end == 0) {
        std::reverse(c.points.begin(), c.points.end());
        std::reverse(c.exact.begin(), c.exact.end());
      }
      const Eigen::Vector3d q = c.points.back();
      const Eigen::Vector3d n = body_.faceNormals().row(bvh_->closestPoint(q).point.face).transpose();
      if (const auto cap = caps.fit(c.points, n, options_.freeEndCaps)) {
        while (c.points.size() > 2 && !c.exact.back() && (c.points.back() - cap->centre).dot(cap->direction) >= 0.0) {
          c.points.pop_back();
          c.exact.pop_back();
        }
        c.points.push_back(cap->centre);
        c.exact.push_back(std::nullopt);
        ++st.fittedFreeEnds;
      }
      if (fe.end == 0) {
        std::reverse(c.points.begin(), c.points.end());
        std::reverse(c.exact.begin(), c.exact.end());
      }
    }
  }
  // Two free ends closer than freeEndGap face each other across a narrow place of one band (patch erosion pinches
  // its new band there): their bands overlap, so the field is not cut there and the curves should not be either.
  // The closest pairs are joined, the curve made of both (or, the two ends of one curve, closed).
  if (options_.freeEndGap > 0.0 && freeEnds.size() >= 2) {
    auto endPoint = [](const FreeEnd& fe) -> const Eigen::Vector3d& {
      return fe.end == 0 ? fe.curve->points.front() : fe.curve->points.back();
    };
    std::vector<bool> used(freeEnds.size(), false);
    while (true) {
      double best = options_.freeEndGap;
      int bi = -1, bj = -1;
      for (size_t i = 0; i < freeEnds.size(); ++i)
        for (size_t j = i + 1; j < freeEnds.size(); ++j) {
          if (used[i] || used[j]) continue;
          const double dist = (endPoint(freeEnds[i]) - endPoint(freeEnds[j])).norm();
          if (dist < best) {
            best = dist;
            bi = static_cast<int>(i);
            bj = static_cast<int>(j);
          }
        }
      if (bi < 0) break;
      used[bi] = used[bj] = true;
      FreeEnd a = freeEnds[bi], b = freeEnds[bj];
      if (a.curve == b.curve) { // both ends of one curve: a loop
        AxisCurve& c = *a.curve;
        c.points.push_back(c.points.front());
        c.exact.push_back(c.exact.front());
        degree[c.startNode] = degree[c.endNode] = 0;
        c.startNode = c.endNode = -1;
        ++st.joinedFreeEnds;
        continue;
      }
      // a's curve runs into its free end, then b's curve away from its own.
      AxisCurve& ca = *a.curve;
      AxisCurve& cb = *b.curve;
      auto reverse = [&](AxisCurve& c) {
        std::reverse(c.points.begin(), c.points.end());
        std::reverse(c.exact.begin(), c.exact.end());
        std::swap(c.startNode, c.endNode);
        for (size_t k = 0; k < freeEnds.size(); ++k)
          if (freeEnds[k].curve == &c) freeEnds[k].end = 1 - freeEnds[k].end;
      };
      if (a.end == 0) reverse(ca);
      if (b.end == 1) reverse(cb);
      ca.points.insert(ca.points.end(), cb.points.begin(), cb.points.end());
      ca.exact.insert(ca.exact.end(), cb.exact.begin(), cb.exact.end());
      degree[ca.endNode] = 0;
      degree[cb.startNode] = 0;
      ca.endNode = cb.endNode;
      cb.points.clear();
      cb.exact.clear();
      // A free end still waiting at cb's far end is now ca's end.
      for (size_t k = 0; k < freeEnds.size(); ++k)
        if (freeEnds[k].curve == &cb) freeEnds[k] = {&ca, freeEnds[k].end};
      ++st.joinedFreeEnds;
    }
    curves.erase(std::remove_if(curves.begin(), curves.end(), [](const AxisCurve& c) { return c.points.empty(); }),
                 curves.end());
  }

  if (options_.xJunctionLength > 0.0)
    st.mergedLinks =
        mergeShortLinks(curves, degree, options_.xJunctionLength, options_.splitXLength, options_.splitXMaxLength);
  if (options_.junctionReach > options_.junctionTrim)
    relocateJunctions(curves, degree, options_.junctionTrim, options_.junctionReach, [&](const Eigen::Vector3d& q) {
      return Eigen::Vector3d(body_.faceNormals().row(bvh_->closestPoint(q).point.face).transpose());
    });
  // Band vertices and their distance to the curves the field was made from, for the junction fits.
  std::vector<int> junctionBandVertices;
  std::vector<double> junctionBandDistance;
  if (options_.junctionFitRadius > 0.0)
    for (int v = 0; v < static_cast<int>(field.size()); ++v)
      if (field[v] < 0.0) {
        junctionBandVertices.push_back(v);
        junctionBandDistance.push_back(options_.field.deltaD * (1.0 + field[v] / options_.field.dMin));
      }
  if (options_.junctionFitRadius > 0.0) {
    st.starFits = fitJunctionsToDistance(
        curves, degree, body_, junctionBandVertices, junctionBandDistance, options_.junctionFitRadius,
        options_.junctionFitMaxMove, options_.junctionFitMaxRms,
        [&](const Eigen::Vector3d& q) { return body_.position(bvh_->closestPoint(q).point); },
        [&](const Eigen::Vector3d& q) {
          return Eigen::Vector3d(body_.faceNormals().row(bvh_->closestPoint(q).point.face).transpose());
        });
  }
  st.seconds.snaps = lap.lap();

  std::vector<SurfacePolyline> polylines;
  std::optional<BandDistance> bandDistance;
  if (options_.curveFitRadius > 0.0)
    bandDistance.emplace(body_, field, filled, options_.field, options_.curveFitRadius);
  CurveFitStats fitStats;
  for (auto& c : curves) {
    smooth(c, options_.smoothingIterations, options_.smoothingWeight);
    smoothQuadratic(c, options_.smoothingHalfWidth);
    resample(c, options_.resampleSpacing);
    if (bandDistance)
      fitCurveToDistance(
          c, *bandDistance, options_.curveFitRadius, options_.curveFitEndGuard, options_.curveFitRamp,
          options_.curveFitMaxRms, options_.curveFitMaxMove, options_.curveFitMinSide,
          [&](const Eigen::Vector3d& q) {
            return Eigen::Vector3d(body_.faceNormals().row(bvh_->closestPoint(q).point.face).transpose());
          },
          fitStats);
  }
  auto surfaceAt = [&](const Eigen::Vector3d& q, double within) {
    const SurfacePoint sp = bvh_->closestPoint(q, within).point;
    return std::make_pair(body_.position(sp), sp.face);
  };
  // The branch fits (fitJunctionBranches) of the nodes marked in fitNode, each fitted again from its own fit, up to
  // `passes` fits in all, while its last fit moved it by more than kSettled. The model is seeded from the axis (or the
  // star fit), whose junction sits up to 1.5 cm from the fit's (in a T's stem, at the armpit), and it moves the
  // branches' points only across the axis' directions there; seeded from its own fit it is not held to the axis' shape.
  // raglan's armpit X junctions moved 1.38 and 1.24 cm in the 20 round trips after the first with one fit a trip, 0.17
  // and 0.16 cm with these (round_trip_stability_slow_test); the fits' root mean square at mutation-6-raglan's armpit T
  // went 0.0135 -> 0.0077 -> 0.0056 cm over three passes, its moves 1.37, 0.070, 0.016 cm. A node whose first fit is
  // refused is fitted once more from that fit applied in full, and kept so if this fit is accepted (else it is left as
  // the axis put it): a refused fit had put a junction back at the axis' place, 1.5 cm away, and it stayed there.
  // Returns by node whether a fit was applied. The stats count the first fits (and the retries accepted).
  auto fitBranches = [&](std::vector<AxisCurve>& pieces, std::vector<bool> fitNode, const std::vector<bool>& ownsHalf,
                         bool corners, int passes, BranchFitStats& stats) {
    constexpr double kSettled = 0.02; // cm
    std::vector<double> moved;
    auto fit = [&](const std::vector<bool>& nodes, BranchFitStats& passStats, bool inFull) {
      fitJunctionBranches(pieces, nodes, ownsHalf, corners, body_, junctionBandVertices, junctionBandDistance,
                          options_.junctionBranchFitLength, options_.junctionBranchFitSmoothness,
                          options_.junctionFitMaxMove, options_.junctionBranchFitMaxRms, surfaceAt, passStats, &moved,
                          inFull);
    };
    fit(fitNode, stats, false);
    std::vector<double> firstMove = moved;
    if (passes > 1)
      for (size_t k = 0; k < fitNode.size(); ++k) {
        // Only fits refused for their root mean square: the others (too few data, moves too large) would be refused
        // again.
        if (!fitNode[k] || firstMove[k] != kRefusedForRms) continue;
        const std::vector<AxisCurve> before = pieces;
        std::vector<bool> one(fitNode.size(), false);
        one[k] = true;
        BranchFitStats retryStats;
        fit(one, retryStats, /*inFull=*/true);
        if (moved[k] >= 0.0) fit(one, retryStats, false);
        if (moved[k] < 0.0) {
          pieces = before;
          continue;
        }
        firstMove[k] = moved[k];
        ++stats.fitted;
        --stats.refused;
      }
    moved = std::move(firstMove);
    std::vector<bool> applied(fitNode.size(), false);
    for (int pass = 1;; ++pass) {
      bool again = false;
      for (size_t k = 0; k < fitNode.size(); ++k) {
        applied[k] = applied[k] || moved[k] >= 0.0;
        fitNode[k] = fitNode[k] && moved[k] > kSettled;
        again = again || fitNode[k];
      }
      if (!again || pass >= passes) break;
      BranchFitStats passStats;
      fit(fitNode, passStats, false);
    }
    return applied;
  };
  if (options_.cornerFitAngle > 0.0 && options_.junctionBranchFitLength > 0.0 && options_.junctionFitRadius > 0.0) {
    CornerCut cut = cutAtCorners(curves, static_cast<int>(degree.size()), options_.cornerFitAngle,
                                 options_.curveFitEndGuard, surfaceAt, body_);
    if (cut.corners > 0) {
      // The corners are fitted; junctions and corners own half of a curve between two of them.
      const size_t nodes = degree.size() + static_cast<size_t>(cut.corners);
      std::vector<bool> fitNode(nodes, false), ownsHalf(nodes, false);
      for (size_t k = 0; k < nodes; ++k) {
        fitNode[k] = k >= degree.size();
        ownsHalf[k] = fitNode[k] || degree[k] >= 3;
      }
      BranchFitStats cornerStats;
      const std::vector<bool> applied =
          fitBranches(cut.pieces, fitNode, ownsHalf, /*corners=*/true, options_.junctionBranchFitPasses, cornerStats);
      st.corners = cut.corners;
      st.cornerFits = cornerStats.fitted;
      joinAtCorners(curves, cut, applied, [&](const Eigen::Vector3d& q) { return bvh_->closestPoint(q).point; });
    }
  }
  if (options_.junctionBranchFitLength > 0.0 && options_.junctionFitRadius > 0.0) {
    BranchFitStats branchStats;
    std::vector<bool> junction(degree.size(), false);
    for (size_t k = 0; k < degree.size(); ++k) junction[k] = degree[k] >= 3;
    fitBranches(curves, junction, junction, /*corners=*/false, options_.junctionBranchFitPasses, branchStats);
    st.branchFits = branchStats.fitted;
    st.refusedBranchFits = branchStats.refused;
  }
  st.seconds.projection += lap.lap();
  for (auto& c : curves) {
    CpuLap curveLap;
    if (options_.compensateChords && options_.resampleSpacing > 0.0) compensateChords(c);
    std::vector<SurfacePoint> sp(c.points.size());
    for (size_t i = 0; i < c.points.size(); ++i) {
      if (c.exact[i]) {
        sp[i] = *c.exact[i];
      } else {
        sp[i] = bvh_->closestPoint(c.points[i]).point;
      }
    }
    if (c.closed() && sp.size() > 1) sp.back() = sp.front();
    st.seconds.projection += curveLap.lap();
    // Join consecutive points by surface paths. A path much longer than its chord is a detour (a point
    // projected across a fold, e.g. the armpit): the point is skipped and the next one tried instead.
    SurfacePolyline line;
    size_t i = 0;
    while (i + 1 < sp.size()) {
      size_t j = i + 1;
      bool joined = false;
      for (; j < sp.size() && j <= i + 6; ++j) {
        const SurfacePoint& a = sp[i];
        const SurfacePoint& b = sp[j];
        if (!a.valid() || !b.valid()) continue;
        const double chord = (body_.position(a) - body_.position(b)).norm();
        if (chord < 1e-9) {
          joined = true;
          break;
        }
        if (a.face == b.face) {
          line.push_back(FaceSegment{a.face, a.bary, b.bary});
          joined = true;
          break;
        }
        try {
          SurfacePolyline piece = tracer_->path(a, b);
          const bool last = j + 1 == sp.size() || j == i + 6;
          if (!last && polylineLength(body_, piece) > std::max(3.0 * chord, chord + 2.0)) {
            ++st.skippedPoints;
            continue;
          }
          line.insert(line.end(), piece.begin(), piece.end());
          joined = true;
          break;
        } catch (const Error&) {
          ++st.failedPaths;
        }
      }
      if (!joined) { // split the curve here rather than leave the surface
        if (!line.empty()) polylines.push_back(std::move(line));
        line.clear();
        j = i + 1;
      }
      i = std::min(j, sp.size() - 1);
      if (j >= sp.size()) break;
    }
    if (!line.empty()) polylines.push_back(std::move(line));
    st.seconds.paths += curveLap.lap();
  }
  lap.lap();

  st.fittedPoints = fitStats.fitted;
  st.unfittedPoints = fitStats.skipped;
  CurveNetwork net = CurveNetwork::fromPolylines(body_, polylines, options_.graph);
  // Spurs left on the projected network (a terminal curve shorter than spurLength hanging off a junction,
  // e.g. at the corner of a band's flat end at a cuff or in the fold of an armpit) are removed, repeatedly;
  // a junction left with two curves joins them.
  for (int iter = 0; iter < 100; ++iter) {
    std::vector<SurfacePolyline> kept;
    bool removed = false;
    // Bubbles: two curves joining the same two junctions, both shorter than spurLength (a positive island
    // inside a wide stretch of band, e.g. in the fold of an armpit): the longer one goes. A loop from a
    // junction back to itself shorter than spurLength goes too.
    std::vector<bool> bubble(net.curves.size(), false);
    // Forks at a band's flat end: where a band runs into a cuff, the axis of its flat end splits into short
    // branches to the two corners of the end, both on the domain boundary. Every junction with two or more such
    // branches (shorter than spurLength, ending on the boundary) loses them, and the curve through it runs on to
    // the boundary point closest to the middle of their ends, i.e. the middle of the band's flat end (where the
    // seam ran into the cuff). Left alone the fork's junction creeps up the limb by about a band width per
    // round trip.
    std::vector<SurfacePolyline> forkPaths;
    std::vector<std::vector<int>> boundaryBranches(net.nodes.size());
    for (int i = 0; i < net.numCurves(); ++i) {
      const Curve& a = net.curves[i];
      if (a.closed() || a.startNode == a.endNode) continue;
      const auto ks = net.nodes[a.startNode].kind, ke = net.nodes[a.endNode].kind;
      const int j = ks == CurveNodeKind::Junction && ke == CurveNodeKind::Boundary   ? a.startNode
                    : ke == CurveNodeKind::Junction && ks == CurveNodeKind::Boundary ? a.endNode
                                                                                     : -1;
      if (j >= 0 && polylineLength(body_, a.segments) < options_.spurLength) boundaryBranches[j].push_back(i);
    }
    for (size_t j = 0; j < net.nodes.size(); ++j) {
      if (boundaryBranches[j].size() < 2 || boundaryEdges_.empty()) continue;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int i : boundaryBranches[j]) {
        const Curve& a = net.curves[i];
        mean += net.nodes[a.startNode == static_cast<int>(j) ? a.endNode : a.startNode].position;
      }
      mean /= static_cast<double>(boundaryBranches[j].size());
      double dist = 0.0;
      SurfacePoint end = closestBoundary(mean, dist);
      if (const int e = boundaryEdgeOf(end); e >= 0 && edgeInterval[e] >= 0) {
        const SurfacePoint& mid = intervalMiddle[edgeInterval[e]];
        if ((body_.position(mid) - mean).norm() <= 2.0 * options_.boundarySnapDistance) end = mid;
      }
      SurfacePolyline path;
      try {
        path = tracer_->path(net.nodes[j].point, end);
      } catch (const Error&) {
        ++st.failedPaths;
        continue;
      }
      for (int i : boundaryBranches[j]) bubble[i] = true;
      if (!path.empty()) forkPaths.push_back(std::move(path));
      ++st.boundarySnaps;
    }
    kept = forkPaths;
    for (int i = 0; i < net.numCurves(); ++i) {
      const Curve& a = net.curves[i];
      if (a.closed()) continue;
      const double la = polylineLength(body_, a.segments);
      if (la >= options_.spurLength) continue;
      if (a.startNode == a.endNode && net.nodes[a.startNode].kind == CurveNodeKind::Junction) {
        bubble[i] = true;
        continue;
      }
      for (int j = i + 1; j < net.numCurves(); ++j) {
        const Curve& b = net.curves[j];
        if (b.closed()) continue;
        const bool same = (a.startNode == b.startNode && a.endNode == b.endNode) ||
                          (a.startNode == b.endNode && a.endNode == b.startNode);
        if (!same || net.nodes[a.startNode].kind != CurveNodeKind::Junction ||
            net.nodes[a.endNode].kind != CurveNodeKind::Junction)
          continue;
        const double lb = polylineLength(body_, b.segments);
        if (lb >= options_.spurLength) continue;
        bubble[la > lb ? i : j] = true;
      }
    }
    for (int ci = 0; ci < net.numCurves(); ++ci) {
      const Curve& c = net.curves[ci];
      if (bubble[ci]) {
        removed = true;
        ++st.prunedBranches;
        continue;
      }
      if (!c.closed()) {
        const auto ks = net.nodes[c.startNode].kind, ke = net.nodes[c.endNode].kind;
        const bool spur = (ks == CurveNodeKind::Terminal && ke == CurveNodeKind::Junction) ||
                          (ke == CurveNodeKind::Terminal && ks == CurveNodeKind::Junction);
        if (spur && polylineLength(body_, c.segments) < options_.spurLength) {
          removed = true;
          ++st.prunedBranches;
          continue;
        }
      }
      kept.push_back(c.segments);
    }
    if (!removed) break;
    net = CurveNetwork::fromPolylines(body_, kept, options_.graph);
  }
  // Drop free fragments (no junction at either end) shorter than minFragmentLength.
  std::vector<SurfacePolyline> kept;
  bool dropped = false;
  for (const auto& c : net.curves) {
    const bool attached = (!c.closed() && (net.nodes[c.startNode].kind == CurveNodeKind::Junction ||
                                           net.nodes[c.endNode].kind == CurveNodeKind::Junction));
    if (!attached && polylineLength(body_, c.segments) < options_.minFragmentLength) {
      ++st.droppedFragments;
      dropped = true;
      continue;
    }
    kept.push_back(c.segments);
  }
  result.curves = dropped ? CurveNetwork::fromPolylines(body_, kept, options_.graph) : std::move(net);
  st.seconds.cleanup = lap.lap();
  return result;
}

} // namespace stylevo
