// Anatomy of a loaded body: orientation, skeleton estimate by horizontal slicing, landmarks, regions, cuts,
// midlines, sagittal plane (refined by reflect / closest point / refit), left<->right map.
#include "core/anatomy/anatomy.h"
#include "core/anatomy/anatomy_internal.h"
#include "core/anatomy/landmark_check.h"
#include "core/mesh/bvh.h"
#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace stylevo {

using namespace anatomy_detail;

namespace {

const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();

struct LoopInfo {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double perimeter = 0, minX = 0, maxX = 0;
  const SliceLoop* loop = nullptr;
};

LoopInfo info(const SliceLoop& l) {
  LoopInfo r;
  r.loop = &l;
  r.minX = std::numeric_limits<double>::infinity();
  r.maxX = -r.minX;
  double len = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  const size_t n = l.points.size();
  for (size_t i = 0; i < n; ++i) {
    const auto& a = l.points[i];
    const auto& b = l.points[(i + 1) % n];
    double e = (b - a).norm();
    len += e;
    c += e * 0.5 * (a + b);
    r.minX = std::min(r.minX, a.x());
    r.maxX = std::max(r.maxX, a.x());
  }
  r.perimeter = len;
  r.centroid = len > 0 ? Eigen::Vector3d(c / len) : l.points.front();
  return r;
}

struct Slab {
  double y = 0;
  std::vector<SliceLoop> loops;
  std::vector<LoopInfo> info;
};

Slab slab(const MeshArrays& m, double y) {
  Slab s;
  s.y = y;
  s.loops = slice(m, kY, y);
  for (const auto& l : s.loops) s.info.push_back(info(l));
  return s;
}

int componentsAt(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F, const Eigen::MatrixX3i& A,
                 const Eigen::Vector3d& up, double c) {
  MeshArrays m{&P, &F, &A};
  return static_cast<int>(slice(m, up, c).size());
}

Eigen::Vector3d snapAxis(Eigen::Vector3d v) {
  v.normalize();
  int i;
  v.cwiseAbs().maxCoeff(&i);
  if (std::abs(v[i]) > std::cos(10.0 * M_PI / 180.0)) {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    a[i] = v[i] > 0 ? 1.0 : -1.0;
    return a;
  }
  return v;
}

// Up, front, left of the body in its own coordinates.
void detectFrame(const Body& body, const AnatomyOptions& opt, Anatomy& a) {
  const auto& P = body.positions();
  const auto& F = body.faces();
  const auto& A = body.faceAdjacency();
  Eigen::Vector3d mean = P.colwise().mean().transpose();
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (int i = 0; i < P.rows(); ++i) {
    Eigen::Vector3d d = P.row(i).transpose() - mean;
    C += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  Eigen::Vector3d up;
  if (opt.up) {
    up = opt.up->normalized();
  } else {
    // The longest bounding-box axis: a standing body is taller than its arm span in an A-pose, but a T-pose span
    // is about the height, often longer. Among the axes within 20 % of the longest the up axis is the one whose
    // ends differ: slices at 6 to 30 % of the extent from either end cut two legs at the bottom but the head,
    // neck or trunk at the top, while along a T-pose span they cut an arm at either end. Ears, fingers or a
    // raised arm change a count at one level or two; distinct ends differ at half the levels or more. The
    // longest axis unless its ends are not distinct and another's are.
    const Eigen::Vector3d pmin = P.colwise().minCoeff().transpose(), pmax = P.colwise().maxCoeff().transpose();
    const Eigen::Vector3d ext = pmax - pmin;
    auto levelsDiffering = [&](int k) {
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      u[k] = 1.0;
      int n = 0;
      for (double f : {0.06, 0.10, 0.14, 0.20, 0.25, 0.30})
        n += componentsAt(P, F, A, u, pmin[k] + f * ext[k]) != componentsAt(P, F, A, u, pmax[k] - f * ext[k]);
      return n;
    };
    int ax;
    ext.maxCoeff(&ax);
    std::string rivals;
    for (int k = 0; k < 3; ++k)
      if (k != ax && ext[k] >= 0.8 * ext[ax]) rivals += "XYZ"[k];
    if (!rivals.empty() && levelsDiffering(ax) < 3) {
      int pick = -1, best = 2;
      for (char c : rivals) {
        const int k = c - 'X', n = levelsDiffering(k);
        if (n > best) {
          best = n;
          pick = k;
        }
      }
      if (pick < 0)
        throw Error(std::string("orientation: the body's ") + "XYZ"[ax] + " and " + rivals +
                    " extents are within 20 % and none has distinct ends (two legs at one, the head at the other; " +
                    "pass AnatomyOptions::up)");
      ax = pick;
    }
    // The end with two components (the legs) is the bottom: the end with more levels cut into exactly two
    // pieces (6 to 30 % in: shins, knees, thighs; the top has the head, neck, trunk, and arms apart from it);
    // on a tie, the end with fewer pieces at 6, 10 and 14 %.
    int bottom = 0, top = 0, bottomTwo = 0, topTwo = 0;
    {
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      u[ax] = 1.0;
      for (double f : {0.06, 0.10, 0.14, 0.20, 0.25, 0.30}) {
        const int b = componentsAt(P, F, A, u, pmin[ax] + f * ext[ax]);
        const int t = componentsAt(P, F, A, u, pmax[ax] - f * ext[ax]);
        bottomTwo += b == 2;
        topTwo += t == 2;
        if (f < 0.15) {
          bottom += b;
          top += t;
        }
      }
    }
    up = Eigen::Vector3d::Zero();
    up[ax] = 1.0;
    if (topTwo > bottomTwo || (topTwo == bottomTwo && top > bottom)) up = -up;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int i = 0; i < P.rows(); ++i) {
    double h = P.row(i).dot(up);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  const double H = hi - lo;
  Eigen::Vector3d front;
  if (opt.front) {
    front = (*opt.front - opt.front->dot(up) * up).normalized();
  } else {
    // lateral: the horizontal direction of largest spread (arms, legs apart); front: perpendicular to it, the way
    // the feet point (the lowest slab's centroid lies ahead of the shins')
    Eigen::Matrix3d Ch = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - up * up.transpose();
    for (int i = 0; i < P.rows(); ++i) {
      Eigen::Vector3d d = proj * (P.row(i).transpose() - mean);
      Ch += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eh(Ch);
    Eigen::Vector3d lateral = snapAxis(eh.eigenvectors().col(2));
    Eigen::Vector3d depth = snapAxis(up.cross(lateral));
    Eigen::Vector3d cFoot = Eigen::Vector3d::Zero(), cShin = Eigen::Vector3d::Zero();
    double nFoot = 0, nShin = 0;
    for (int i = 0; i < P.rows(); ++i) {
      double h = P.row(i).dot(up) - lo;
      if (h < 0.03 * H) {
        cFoot += P.row(i).transpose();
        nFoot += 1;
      } else if (h > 0.08 * H && h < 0.16 * H) {
        cShin += P.row(i).transpose();
        nShin += 1;
      }
    }
    if (nFoot == 0 || nShin == 0) throw Error("orientation: no feet at the bottom of the body");
    double off = (cFoot / nFoot - cShin / nShin).dot(depth);
    if (std::abs(off) < 0.005 * H)
      throw Error("orientation: the feet do not tell the front (pass AnatomyOptions::front)");
    front = off > 0 ? depth : Eigen::Vector3d(-depth);
  }
  a.up = up;
  a.front = front;
  a.left = up.cross(front).normalized();
  a.floor = lo;
}

// A section of an arm perpendicular to its local axis, `s` cm from the hand tip.
struct ArmSection {
  double s = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::Zero();
  double girth = 0; // tape girth (convex hull length) of the section, fingers together
};

// Sections of the arm from its tip towards the shoulder every 0.5 cm over 30 % of the height, each perpendicular
// to the axis through the centres of the last 3 cm (starting along `dir`, pointing to the tip). A section is the
// loop around the predicted centre and the loops whose centres lie within 4 cm of it (fingers apart); the walk
// ends where no loop is near the predicted centre.
std::vector<ArmSection> followArm(const MeshArrays& m, const Eigen::Vector3d& tip, const Eigen::Vector3d& dir,
                                  double H) {
  std::vector<ArmSection> track;
  Eigen::Vector3d axis = dir.normalized(), centre = tip;
  const double step = 0.5;
  for (double s = 1.0; s < 0.30 * H; s += step) {
    const Eigen::Vector3d at = centre - (track.empty() ? s : step) * axis;
    std::vector<SliceLoop> loops = slice(m, axis, axis.dot(at));
    const int i = loopAround(loops, axis, at);
    if (i < 0) break;
    std::vector<Eigen::Vector3d> pts;
    Eigen::Vector3d c0 = Eigen::Vector3d::Zero();
    for (auto& p : loops[static_cast<size_t>(i)].points) c0 += p;
    c0 /= static_cast<double>(loops[static_cast<size_t>(i)].points.size());
    if ((c0 - at).norm() > 0.06 * H) break;
    for (size_t k = 0; k < loops.size(); ++k) {
      Eigen::Vector3d ck = Eigen::Vector3d::Zero();
      for (auto& p : loops[k].points) ck += p;
      ck /= static_cast<double>(loops[k].points.size());
      if (static_cast<int>(k) == i || (ck - c0).norm() < 4.0)
        pts.insert(pts.end(), loops[k].points.begin(), loops[k].points.end());
    }
    ArmSection sec;
    sec.s = s;
    for (auto& p : pts) sec.centre += p;
    sec.centre /= static_cast<double>(pts.size());
    sec.girth = hullPerimeter(pts, axis);
    sec.axis = axis;
    track.push_back(sec);
    centre = sec.centre;
    if (track.size() > 6) {
      const Eigen::Vector3d a = track[track.size() - 7].centre - centre;
      if (a.norm() > 1e-6) axis = (0.5 * axis + 0.5 * a.normalized()).normalized();
    }
  }
  return track;
}

// The wrist among the sections from the tip: where the hand begins. The palm is the widest section within 9 % of
// the height from the tip; past it the arm narrows to the wrist and widens again along the forearm. The forearm
// tapers slowly into the wrist and the hand begins a little past its narrowest section (up to 22 % of the height
// from the tip): the wrist is the last section towards the hand still within 5 % of the narrowest girth. -1 when
// the arm does not narrow.
int wristSection(const std::vector<ArmSection>& track, double H) {
  int palm = -1;
  for (size_t i = 0; i < track.size() && track[i].s < 0.09 * H; ++i)
    if (palm < 0 || track[i].girth > track[static_cast<size_t>(palm)].girth) palm = static_cast<int>(i);
  if (palm < 0) return -1;
  int narrow = -1;
  for (size_t i = static_cast<size_t>(palm); i < track.size() && track[i].s < 0.22 * H; ++i)
    if (narrow < 0 || track[i].girth < track[static_cast<size_t>(narrow)].girth) narrow = static_cast<int>(i);
  if (narrow < 0 || narrow == palm) return -1;
  int w = narrow;
  while (w - 1 > palm && track[static_cast<size_t>(w - 1)].girth <= 1.05 * track[static_cast<size_t>(narrow)].girth)
    --w;
  return w;
}

// Skeleton estimate in the canonical frame from horizontal slices and the arm vertices. Given landmarks (canonical)
// stand in for what would be searched: the crotch height, the armpit heights, the wrist section of the arm. An arm
// that does not narrow before the hand leaves its wrist's fault set and the joint guessed 0.1 H up from the hand tip;
// other failures throw.
Skeleton estimateSkeleton(const MeshArrays& m, const PartialLandmarks& given, LandmarkFaults& faults) {
  const auto& Q = *m.positions;
  const double H = Q.col(1).maxCoeff();
  Skeleton k;
  // torso centre from the section at 0.62 H: the longest loop
  Slab mid = slab(m, 0.62 * H);
  if (mid.info.empty()) throw Error("crotch: no body section at 62 % of the height");
  const LoopInfo* torso = &mid.info[0];
  for (const auto& i : mid.info)
    if (i.perimeter > torso->perimeter) torso = &i;
  const double x0 = torso->centroid.x();
  // legs at 35 % of the height: the two longest loops either side of x0
  Slab legs = slab(m, 0.35 * H);
  const LoopInfo *legL = nullptr, *legR = nullptr;
  for (const auto& i : legs.info) {
    if (std::abs(i.centroid.x() - x0) > 0.15 * H) continue;
    if (i.centroid.x() > x0 && (!legL || i.perimeter > legL->perimeter)) legL = &i;
    if (i.centroid.x() < x0 && (!legR || i.perimeter > legR->perimeter)) legR = &i;
  }
  if (!legL || !legR) throw Error("crotch: the body does not split into two legs at 35 % of its height");
  const double zLegs = 0.5 * (legL->centroid.z() + legR->centroid.z());
  double yCrotch = given["crotch"] ? given["crotch"]->position.y() : -1;
  for (double y = 0.35 * H; yCrotch < 0 && y < 0.65 * H; y += 0.5) {
    Slab s = slab(m, y);
    for (const auto& l : s.loops)
      if (loopEncloses(l, kY, Eigen::Vector3d(x0, y, zLegs))) {
        yCrotch = y;
        break;
      }
    if (yCrotch > 0) break;
  }
  if (yCrotch < 0) throw Error("crotch: the legs never join below 65 % of the height");
  // follow each leg downward from 5 cm under the crotch; the ankle is the narrowest section above the foot
  auto followLeg = [&](double side, Eigen::Vector3d& hip, Eigen::Vector3d& knee, Eigen::Vector3d& ankle,
                       Eigen::Vector3d& toe) {
    Eigen::Vector3d prev = side > 0 ? legL->centroid : legR->centroid;
    std::vector<std::pair<double, LoopInfo>> track;
    for (double y = yCrotch - 5.0; y > 0.02 * H; y -= 0.5) {
      Slab s = slab(m, y);
      const LoopInfo* best = nullptr;
      double bd = std::numeric_limits<double>::infinity();
      for (const auto& i : s.info) {
        if ((i.centroid.x() - x0) * side <= 0) continue;
        double d = (Eigen::Vector2d(i.centroid.x(), i.centroid.z()) - Eigen::Vector2d(prev.x(), prev.z())).norm();
        if (d < bd) {
          bd = d;
          best = &i;
        }
      }
      if (!best) break;
      LoopInfo copy = *best;
      copy.loop = nullptr;
      track.emplace_back(y, copy);
      prev = best->centroid;
    }
    if (track.size() < 10)
      throw Error(std::string(side > 0 ? "left_ankle" : "right_ankle") + ": cannot follow the leg down");
    hip = track.front().second.centroid;
    hip.y() = yCrotch + 0.045 * H;
    const std::pair<double, LoopInfo>* an = nullptr;
    for (const auto& t : track)
      if (t.first > 0.03 * H && t.first < 0.12 * H && (!an || t.second.perimeter < an->second.perimeter)) an = &t;
    if (!an) throw Error(std::string(side > 0 ? "left_ankle" : "right_ankle") + ": no leg section near the floor");
    ankle = an->second.centroid;
    const double yKnee = ankle.y() + 0.57 * (yCrotch - ankle.y());
    knee = ankle;
    for (const auto& t : track)
      if (std::abs(t.first - yKnee) < 0.3) knee = t.second.centroid;
    toe = ankle;
    double bz = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < Q.rows(); ++i)
      if (Q(i, 1) < 0.05 * H && (Q(i, 0) - x0) * side > 0 && Q(i, 2) > bz) {
        bz = Q(i, 2);
        toe = Q.row(i).transpose();
      }
  };
  followLeg(1.0, k.leftHip, k.leftKnee, k.leftAnkle, k.leftToe);
  followLeg(-1.0, k.rightHip, k.rightKnee, k.rightAnkle, k.rightToe);
  // the torso section above the crotch; armpits where its lateral extent jumps (an arm joins)
  const double z0 = torso->centroid.z();
  auto torsoAt = [&](double y, Slab& s) -> const LoopInfo* {
    s = slab(m, y);
    for (const auto& i : s.info)
      if (loopEncloses(*i.loop, kY, Eigen::Vector3d(x0, y, z0))) return &i;
    return nullptr;
  };
  double yArm[2] = {given["left_armpit"] ? given["left_armpit"]->position.y() : -1,
                    given["right_armpit"] ? given["right_armpit"]->position.y() : -1};
  if (yArm[0] < 0 || yArm[1] < 0) {
    Slab s;
    double prevExt[2] = {-1, -1};
    for (double y = yCrotch + 0.2 * (H - yCrotch); y < 0.9 * H; y += 0.5) {
      const LoopInfo* t = torsoAt(y, s);
      if (!t) continue;
      double ext[2] = {t->maxX - x0, x0 - t->minX};
      for (int side = 0; side < 2; ++side) {
        if (yArm[side] < 0 && prevExt[side] > 0 && ext[side] > prevExt[side] + 0.025 * H) yArm[side] = y;
        prevExt[side] = ext[side];
      }
      if (yArm[0] > 0 && yArm[1] > 0) break;
    }
  }
  for (int side = 0; side < 2; ++side)
    if (yArm[side] < 0)
      throw Error(std::string(side == 0 ? "left_armpit" : "right_armpit") +
                  ": the arm never joins the torso (arms must be apart from the body, A- or T-pose)");
  // arms: vertices beyond the torso side, principal axis, hand tip and the narrowest section (wrist)
  for (int side = 0; side < 2; ++side) {
    const double sx = side == 0 ? 1.0 : -1.0;
    Slab s;
    const LoopInfo* t = torsoAt(yArm[side] - 3.0, s);
    if (!t) throw Error(std::string(side == 0 ? "left_wrist" : "right_wrist") + ": no torso section under the armpit");
    const double half = side == 0 ? t->maxX - x0 : x0 - t->minX;
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < Q.rows(); ++i)
      if ((Q(i, 0) - x0) * sx > half + 3.0 && Q(i, 1) > yCrotch - 0.12 * H) pts.push_back(Q.row(i).transpose());
    const char* wname = side == 0 ? "left_wrist" : "right_wrist";
    if (pts.size() < 50) throw Error(std::string(wname) + ": no arm vertices beside the torso");
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (auto& p : pts) c += p;
    c /= static_cast<double>(pts.size());
    Eigen::Matrix3d Ca = Eigen::Matrix3d::Zero();
    for (auto& p : pts) Ca += (p - c) * (p - c).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ea(Ca);
    Eigen::Vector3d d = ea.eigenvectors().col(2).normalized();
    if (d.x() * sx < 0) d = -d;
    double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
    for (auto& p : pts) {
      double tt = (p - c).dot(d);
      t0 = std::min(t0, tt);
      t1 = std::max(t1, tt);
    }
    const double L = t1 - t0;
    // the hand tip: the arm vertex furthest from the arm's root at the armpit
    const Eigen::Vector3d root(x0 + sx * half, yArm[side], t->centroid.z());
    Eigen::Vector3d tip = pts.front();
    for (auto& p : pts)
      if ((p - root).squaredNorm() > (tip - root).squaredNorm()) tip = p;
    const std::vector<ArmSection> track = followArm(m, tip, d, H);
    Eigen::Vector3d wrist = tip;
    if (const auto& gw = given[wname]) {
      // the arm's section nearest the given wrist
      wrist = gw->position;
      double bd = std::numeric_limits<double>::infinity();
      for (const auto& sec : track)
        if ((sec.centre - gw->position).norm() < bd) bd = (sec.centre - gw->position).norm(), wrist = sec.centre;
    } else if (const int wb = wristSection(track, H); wb >= 0) {
      wrist = track[static_cast<size_t>(wb)].centre;
    } else {
      faults[static_cast<size_t>(landmarkIndex(wname))] =
          std::string(wname) + ": no narrowing of the arm before the hand";
      for (const auto& sec : track)
        if (sec.s <= 0.10 * H) wrist = sec.centre;
    }
    // shoulder joint: on the arm axis (through the wrist) 7 % of the height above the armpit
    const double yJs = yArm[side] + 0.05 * H;
    Eigen::Vector3d js = wrist + (yJs - wrist.y()) / std::min(d.y(), -0.05) * d;
    // T-pose: the axis is horizontal; the joint along it from the wrist
    if (d.y() > -0.05) js = wrist - (L * 0.75) * d;
    // the joint in depth from the arm's root (the hand reaches forward, so the whole arm's centroid lies ahead)
    double zr = 0;
    int nr = 0;
    for (auto& p : pts)
      if ((p - c).dot(d) - t0 < 0.25 * L) {
        zr += p.z();
        ++nr;
      }
    js.z() = nr > 0 ? zr / nr : c.z();
    Eigen::Vector3d el = js + 0.55 * (wrist - js);
    if (side == 0) {
      k.leftShoulder = js;
      k.leftElbow = el;
      k.leftWrist = wrist;
      k.leftHandTip = tip;
    } else {
      k.rightShoulder = js;
      k.rightElbow = el;
      k.rightWrist = wrist;
      k.rightHandTip = tip;
    }
  }
  const double yA = std::min(yArm[0], yArm[1]);
  Slab s;
  const LoopInfo* tc = torsoAt(yA - 0.03 * H, s);
  k.chest = Eigen::Vector3d(x0, yA - 0.03 * H, tc ? tc->centroid.z() : z0);
  k.pelvis = Eigen::Vector3d(x0, yCrotch + 0.045 * H, z0);
  Slab sn = slab(m, 0.845 * H);
  const LoopInfo* nk = nullptr;
  for (const auto& i : sn.info)
    if (!nk || std::abs(i.centroid.x() - x0) < std::abs(nk->centroid.x() - x0)) nk = &i;
  k.neck = nk ? nk->centroid : Eigen::Vector3d(x0, 0.845 * H, z0);
  Slab sh = slab(m, 0.93 * H);
  const LoopInfo* hd = nullptr;
  for (const auto& i : sh.info)
    if (!hd || i.perimeter > hd->perimeter) hd = &i;
  k.head = hd ? hd->centroid : Eigen::Vector3d(x0, 0.93 * H, z0);
  return k;
}

// Whether an arm is raised well above an A-pose (a T-pose): its upper arm more than 65 degrees from hanging down.
bool armRaised(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& elbow) {
  Eigen::Vector3d d = elbow - shoulder;
  d.z() = 0;
  return d.norm() > 0 && d.normalized().y() > -std::cos(65.0 * M_PI / 180.0);
}

// The armpit apex of a raised arm. The arm-torso gap in the coronal plane through the shoulder joint is then a
// corner opening down and out, its top side (the arm's underside) nearly level, so its highest point slides out
// along the arm; the apex is the corner: the gap contour point furthest along the bisector of the torso side
// (up) and the arm's underside (towards the torso). Same contour and gap as findLandmarks.
Landmark raisedArmpit(const MeshArrays& m, const Skeleton& sk, int side) {
  const double sagX = 0.5 * (sk.leftHip.x() + sk.rightHip.x());
  const Eigen::Vector3d js = side == 0 ? sk.leftShoulder : sk.rightShoulder;
  const Eigen::Vector3d el = side == 0 ? sk.leftElbow : sk.rightElbow;
  const double sx = side == 0 ? 1.0 : -1.0;
  const char* name = side == 0 ? "left_armpit" : "right_armpit";
  const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();
  std::vector<SliceLoop> cor = slice(m, kZ, js.z());
  const int ci = loopAround(cor, kZ, Eigen::Vector3d(sagX, sk.chest.y(), js.z()));
  if (ci < 0) throw Error(std::string(name) + ": the coronal plane through the shoulders does not cut the body");
  const SliceLoop& C = cor[static_cast<size_t>(ci)];
  const double jx = sx * (js.x() - sagX);
  Eigen::Vector3d ad = el - js;
  ad.z() = 0;
  ad.normalize();
  Eigen::Vector3d medial(sx * ad.y(), -sx * ad.x(), 0); // the arm axis turned towards the torso and down
  if (medial.y() > 0) medial = -medial;
  // in (outward, up) coordinates: up, plus the arm's underside running in towards the torso
  const Eigen::Vector2d bis = (Eigen::Vector2d(0, 1) + Eigen::Vector2d(-sx * ad.x(), -ad.y())).normalized();
  size_t best = 0;
  double bv = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < C.points.size(); ++i) {
    const auto& p = C.points[i];
    const double x = sx * (p.x() - sagX);
    if (x < 0.3 * jx || p.y() < sk.chest.y() - 15.0 || p.y() > js.y() - 2.0) continue;
    if ((p - js).dot(medial) < 0.5) continue; // the outer arm contour
    const double v = bis.dot(Eigen::Vector2d(x, p.y()));
    if (v > bv) {
      bv = v;
      best = i;
    }
  }
  if (!std::isfinite(bv))
    throw Error(std::string(name) + ": no arm-torso gap under the raised arm (arms not apart from the torso?)");
  Landmark l;
  l.position = C.points[best];
  l.point = C.where[best];
  return l;
}

// The shoulder point (acromion) of a raised arm. The top contour then runs from the neck out along the arm
// without the A-pose's turn down at the shoulder, so the point is taken on the top contour of the same coronal
// section straight above the armpit apex (the highest crossing of the vertical through it, below the neck base).
Landmark raisedShoulder(const MeshArrays& m, const Skeleton& sk, const Landmark& armpit, double neckBaseY, int side) {
  const double sagX = 0.5 * (sk.leftHip.x() + sk.rightHip.x());
  const Eigen::Vector3d js = side == 0 ? sk.leftShoulder : sk.rightShoulder;
  const char* name = side == 0 ? "left_shoulder" : "right_shoulder";
  const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();
  std::vector<SliceLoop> cor = slice(m, kZ, js.z());
  const int ci = loopAround(cor, kZ, Eigen::Vector3d(sagX, sk.chest.y(), js.z()));
  if (ci < 0) throw Error(std::string(name) + ": the coronal plane through the shoulders does not cut the body");
  const SliceLoop& C = cor[static_cast<size_t>(ci)];
  const double x = armpit.position.x();
  Landmark l;
  double bestY = -std::numeric_limits<double>::infinity();
  const size_t n = C.points.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& a0 = C.points[i];
    const Eigen::Vector3d& a1 = C.points[(i + 1) % n];
    if ((a0.x() - x) * (a1.x() - x) > 0 || a0.x() == a1.x()) continue;
    const Eigen::Vector3d p = a0 + (x - a0.x()) / (a1.x() - a0.x()) * (a1 - a0);
    if (p.y() < armpit.position.y() + 2.0 || p.y() > neckBaseY + 1.0 || p.y() <= bestY) continue;
    bestY = p.y();
    l.position = p;
    l.point = SurfacePoint(C.faces[i], baryOf(*m.positions, *m.faces, C.faces[i], p));
  }
  if (!std::isfinite(bestY))
    throw Error(std::string(name) + ": no top contour above the armpit (height " + std::to_string(armpit.position.y()) +
                ") below the neck base (height " + std::to_string(neckBaseY) + ")");
  return l;
}

} // namespace

void completeAnatomy(const Body& body, Anatomy& a, int icpIterations) {
  const Frame f = frameOf(a);
  Eigen::MatrixX3d Q = canonicalPositions(body.positions(), f);
  MeshArrays m{&Q, &body.faces(), &body.faceAdjacency()};
  auto to = [&](const Eigen::Vector3d& p) { return f.toCanonical(p); };
  auto back = [&](const Eigen::Vector3d& q) { return f.toBody(q); };
  Landmarks L = transformLandmarks(a.landmarks, to);
  Skeleton sk = transformSkeleton(a.skeleton, to);
  const double H = Q.col(1).maxCoeff();
  VertexGraph g = vertexGraph(body.numVertices(), body.faces());
  a.vertexRegion = labelRegions(m, g, L, sk, H);
  std::vector<CutLoop> cuts = makeCutPlanes(L, sk, H);
  for (auto& c : cuts) {
    Eigen::Vector3d nb = f.dirToBody(c.plane.head<3>());
    Eigen::Vector3d anchor = back(c.anchor);
    c.plane.head<3>() = nb;
    c.plane[3] = -nb.dot(anchor);
    c.anchor = anchor;
    c.edgeLoop.clear();
  }
  a.cuts = cuts;
  a.shoulderWidth = (L.leftShoulder.position - L.rightShoulder.position).norm();
  // sagittal plane: start at the hips' mid-plane, refine by reflect / closest point / bisect
  FaceBvh bvh(body);
  Eigen::Vector3d n = a.left;
  double d = -n.dot(back(Eigen::Vector3d(0.5 * (sk.leftHip.x() + sk.rightHip.x()), 0, 0)));
  const int nv = body.numVertices();
  const int stride = std::max(1, nv / 4000);
  for (int it = 0; it < icpIterations; ++it) {
    Eigen::Vector3d nsum = Eigen::Vector3d::Zero();
    double dsum = 0;
    int cnt = 0;
    for (int v = 0; v < nv; v += stride) {
      Eigen::Vector3d p = body.positions().row(v).transpose();
      Eigen::Vector3d r = p - 2.0 * (n.dot(p) + d) * n;
      ClosestPoint c = bvh.closestPoint(r);
      if (!c.point.valid()) continue;
      Eigen::Vector3d q = c.position;
      Eigen::Vector3d pq = p - q;
      if (pq.dot(n) < 0) pq = -pq;
      if (pq.norm() > 2.0) nsum += pq;
      dsum += n.dot(0.5 * (p + q));
      ++cnt;
    }
    if (cnt == 0 || nsum.norm() < 1e-9) break;
    Eigen::Vector3d nn = nsum.normalized();
    // keep the plane vertical (containing the up axis)
    nn -= nn.dot(a.up) * a.up;
    n = nn.normalized();
    d = -dsum / cnt;
  }
  a.sagittalPlane = Eigen::Vector4d(n.x(), n.y(), n.z(), d);
  a.mirror.resize(static_cast<size_t>(nv));
  a.mirrorVertex.clear();
  for (int v = 0; v < nv; ++v) {
    Eigen::Vector3d p = body.positions().row(v).transpose();
    a.mirror[static_cast<size_t>(v)] = bvh.closestPoint(p - 2.0 * (n.dot(p) + d) * n).point;
  }
  // midlines on the fitted plane (in canonical coordinates the plane is x = const after removing tilt)
  const double sagX = to(-d * n).x();
  findMidlines(m, L, sk, sagX, a.frontMidline, a.backMidline);
}

PartialLandmarks LandmarkSearch::usable() const {
  PartialLandmarks p;
  for (size_t i = 0; i < status.size() && i < p.at.size(); ++i)
    if (status[i].source == LandmarkSource::Given || status[i].source == LandmarkSource::Detected)
      p.at[i] = status[i].landmark;
  return p;
}

std::string LandmarkSearch::faults() const {
  std::string missing, implausible;
  for (const auto& st : status) {
    if (st.source == LandmarkSource::Missing)
      missing += (missing.empty() ? "" : "; ") + (st.fault.empty() ? st.name + ": not found" : st.fault);
    if (st.source == LandmarkSource::Implausible)
      implausible += (implausible.empty() ? "" : "; ") + st.name + ": " + st.fault;
  }
  std::string out = missing;
  if (!implausible.empty())
    out += (out.empty() ? "" : "; ") + std::string("implausible landmarks, not used: ") + implausible;
  if (!out.empty()) out += " (place them by hand: a landmarks JSON, or the app's Anatomy panel)";
  return out;
}

LandmarkSearch searchLandmarks(const Body& body, const AnatomyOptions& options) {
  LandmarkSearch out;
  const PartialLandmarks& given = options.landmarks;
  LandmarkFaults faults;
  PartialLandmarks found; // canonical
  try {
    detectFrame(body, options, out.frame);
    const Frame f = frameOf(out.frame);
    Eigen::MatrixX3d Q = canonicalPositions(body.positions(), f);
    MeshArrays m{&Q, &body.faces(), &body.faceAdjacency()};
    found = transformLandmarks(given, [&](const Eigen::Vector3d& p) { return f.toCanonical(p); });
    Skeleton sk = estimateSkeleton(m, found, faults);
    out.skeleton = transformSkeleton(sk, [&](const Eigen::Vector3d& q) { return f.toBody(q); });
    if (!found.complete()) {
      findLandmarks(m, sk, found, faults);
      // a raised arm (T-pose): the highest point of the gap is out along the arm's underside; take the corner,
      // and the shoulder point above it (the top contour does not turn down at the shoulder)
      const double neckBaseY = found["neck_base"] ? found["neck_base"]->position.y() : sk.neck.y();
      for (int side = 0; side < 2; ++side) {
        if (!armRaised(side == 0 ? sk.leftShoulder : sk.rightShoulder, side == 0 ? sk.leftElbow : sk.rightElbow))
          continue;
        const char* ap = side == 0 ? "left_armpit" : "right_armpit";
        const char* sp = side == 0 ? "left_shoulder" : "right_shoulder";
        auto retry = [&](const char* n, const std::function<Landmark()>& find) {
          if (given[n]) return;
          const size_t i = static_cast<size_t>(landmarkIndex(n));
          try {
            found[n] = find();
            faults[i].clear();
          } catch (const Error& e) {
            found[n].reset();
            faults[i] = e.what();
          }
        };
        retry(ap, [&] { return raisedArmpit(m, sk, side); });
        retry(sp, [&] {
          if (!found[ap]) throw Error(std::string(sp) + ": found from the " + ap + ", which is missing");
          return raisedShoulder(m, sk, *found[ap], neckBaseY, side);
        });
      }
    }
    found = transformLandmarks(found, [&](const Eigen::Vector3d& q) { return f.toBody(q); });
  } catch (const Error& e) {
    out.error = e.what();
    found = given;
  }
  out.status.resize(static_cast<size_t>(kLandmarkCount));
  for (int i = 0; i < kLandmarkCount; ++i) {
    LandmarkStatus& st = out.status[static_cast<size_t>(i)];
    st.name = landmarkNames()[static_cast<size_t>(i)];
    st.given = given.at[static_cast<size_t>(i)].has_value();
    st.landmark = found.at[static_cast<size_t>(i)];
    st.source = st.given ? LandmarkSource::Given : st.landmark ? LandmarkSource::Detected : LandmarkSource::Missing;
    if (st.source == LandmarkSource::Missing)
      st.fault = faults[static_cast<size_t>(i)].empty() ? out.error : faults[static_cast<size_t>(i)];
  }
  if (out.error.empty() && found.count() > 0) {
    const std::vector<LandmarkCheck> checks = checkLandmarks(body, out.frame, found);
    PartialLandmarks plausible = found;
    for (size_t i = 0; i < checks.size(); ++i) {
      LandmarkStatus& st = out.status[i];
      if (!st.landmark) continue;
      st.confidence = checks[i].confidence;
      if (!checks[i].plausible) {
        st.fault = checks[i].fault;
        if (options.checkPlausibility) st.source = LandmarkSource::Implausible;
        plausible.at[i].reset();
      }
    }
    // the confidence of the plausible ones without the implausible ones (a wrist found at the elbow is no reason to
    // doubt the other wrist's symmetry)
    if (options.checkPlausibility && plausible.count() < found.count() && plausible.count() > 0) {
      const std::vector<LandmarkCheck> again = checkLandmarks(body, out.frame, plausible);
      for (size_t i = 0; i < again.size(); ++i)
        if (plausible.at[i]) out.status[i].confidence = again[i].confidence;
    }
  }
  out.frame.landmarks = Landmarks();
  return out;
}

Anatomy completeSearch(const Body& body, const LandmarkSearch& search, int icpIterations) {
  const PartialLandmarks usable = search.usable();
  if (!search.error.empty() && !usable.complete()) throw Error(search.error);
  if (!usable.complete()) throw Error(search.faults());
  if (!search.skeleton)
    throw Error("skeleton: " + search.error +
                " (the landmarks are all given, but the body's limbs cannot be followed)");
  Anatomy a = search.frame;
  a.landmarks = usable.full();
  a.skeleton = *search.skeleton;
  completeAnatomy(body, a, icpIterations);
  return a;
}

Anatomy detectAnatomy(const Body& body, const AnatomyOptions& options) {
  return completeSearch(body, searchLandmarks(body, options), options.icpIterations);
}

} // namespace stylevo
