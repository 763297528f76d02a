// Anatomy of a loaded body: orientation, skeleton estimate by horizontal slicing, landmarks, regions, cuts,
// midlines, sagittal plane (refined by reflect / closest point / refit), left<->right map.
#include "core/anatomy/anatomy.h"
#include "core/anatomy/anatomy_internal.h"
#include "core/anatomy/body_openings.h"
#include "core/anatomy/landmark_check.h"
#include "core/mesh/bvh.h"
#include "core/mesh/normalize.h"
#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <optional>
#include <string>

namespace stylevo {

using namespace anatomy_detail;

namespace {

const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
// Adult proportions for a body that comes without its head or feet (fractions of the stature above the floor): the
// top of a neck opening (cervicale, 0.85-0.87 H), and the bottom of a leg cut at the ankles (the generator's ankle
// cut, a little above the malleoli at 0.04 H).
constexpr double kNeckTop = 0.85, kAnkleCut = 0.055;
// How far below a headless body's top a flat cap over its neck may reach (the neck's end tilts by up to ~30 degrees
// over a 12-14 cm deep neck), cm.
constexpr double kNeckCapDepth = 10.0;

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

// The up axis the given landmarks tell (placed by hand, a landmarks JSON): from the crotch to a neck point.
std::optional<Eigen::Vector3d> givenUp(const PartialLandmarks& L) {
  for (const char* n : {"neck_base", "neck_back"})
    if (L["crotch"] && L[n] && (L[n]->position - L["crotch"]->position).norm() > 10.0)
      return snapAxis(L[n]->position - L["crotch"]->position);
  return std::nullopt;
}

// The front the given landmarks tell: from the neck back to the neck base, or from a right landmark to its left one
// turned a quarter about up (left = up x front), horizontal.
std::optional<Eigen::Vector3d> givenFront(const PartialLandmarks& L, const Eigen::Vector3d& up) {
  auto horizontal = [&](Eigen::Vector3d d) { return Eigen::Vector3d(d - d.dot(up) * up); };
  if (L["neck_base"] && L["neck_back"]) {
    const Eigen::Vector3d d = horizontal(L["neck_base"]->position - L["neck_back"]->position);
    if (d.norm() > 3.0) return snapAxis(d);
  }
  for (const char* kind : {"shoulder", "armpit", "wrist", "ankle"}) {
    const auto &l = L[std::string("left_") + kind], &r = L[std::string("right_") + kind];
    if (!l || !r) continue;
    const Eigen::Vector3d d = horizontal(l->position - r->position);
    if (d.norm() > 5.0) return snapAxis(d.normalized().cross(up));
  }
  return std::nullopt;
}

// Up, front, left of the body in its own coordinates. Given landmarks decide what they tell (givenUp, givenFront)
// before the body's shape is asked.
void detectFrame(const Body& body, const AnatomyOptions& opt, Anatomy& a) {
  const auto& P = body.positions();
  const auto& F = body.faces();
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
  } else if (const auto g = givenUp(opt.landmarks)) {
    up = *g;
  } else {
    // The loader's rule (normalize.h, chooseUpAxis): the longest bounding-box axis, unless another is within 40 %
    // of it (a T-pose span) and only that one has distinct ends (two legs at one, the head or trunk at the other).
    const UpAxisChoice choice = chooseUpAxis(P, F);
    if (choice.ambiguous)
      throw Error(std::string("orientation: the body's ") + "XYZ"[choice.axis] + " and " + choice.rivals +
                  " extents are within 40 % and none has distinct ends (two legs at one, the head at the other; " +
                  "pass AnatomyOptions::up)");
    const int ax = choice.axis;
    // The end with two pieces (the legs) is the bottom: the end with more levels cut into exactly two pieces (6 to
    // 30 % in: shins, knees, thighs; the top has the head, neck, trunk, and arms apart from it); on a tie, the end
    // with fewer pieces at 6, 10 and 14 %.
    const bool flip =
        choice.highTwo > choice.lowTwo || (choice.highTwo == choice.lowTwo && choice.highPieces > choice.lowPieces);
    up = Eigen::Vector3d::Zero();
    up[ax] = flip ? -1.0 : 1.0;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int i = 0; i < P.rows(); ++i) {
    double h = P.row(i).dot(up);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  const double E = hi - lo;
  // lateral: the horizontal direction of largest spread (arms, legs apart); depth perpendicular to it
  Eigen::Matrix3d Ch = Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - up * up.transpose();
  for (int i = 0; i < P.rows(); ++i) {
    Eigen::Vector3d d = proj * (P.row(i).transpose() - mean);
    Ch += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eh(Ch);
  const Eigen::Vector3d lateral = snapAxis(eh.eigenvectors().col(2));
  const Eigen::Vector3d depth = snapAxis(up.cross(lateral));
  const double x0 = mean.dot(lateral);
  // What the body comes without. A head: the top 8 % of the extent is a head (narrower than 0.14 of the extent)
  // unless the body ends at the neck, where the shoulders (A-pose) or arms (T-pose) reach that high. Feet: the
  // lowest 2.5 % reaches forward and back over more than 0.09 of the extent (a foot is about 0.15 H long), a stump
  // cut at the ankles over about 0.05.
  double topLo = std::numeric_limits<double>::infinity(), topHi = -topLo;
  double footLo = topLo, footHi = -topLo;
  for (int i = 0; i < P.rows(); ++i) {
    const Eigen::Vector3d p = P.row(i).transpose();
    const double h = p.dot(up) - lo;
    if (h > 0.92 * E) topLo = std::min(topLo, p.dot(lateral)), topHi = std::max(topHi, p.dot(lateral));
    if (h < 0.025 * E) footLo = std::min(footLo, p.dot(depth)), footHi = std::max(footHi, p.dot(depth));
  }
  const bool head = topHi - topLo < 0.14 * E;
  const bool feet = footHi - footLo > 0.09 * E;
  // the stature from the extent: the top of a neck opening lies at about 0.85 H (cervicale), the bottom of a leg
  // cut at the ankles at about kAnkleCut H
  const double topFrac = head ? 1.0 : kNeckTop, bottomFrac = feet ? 0.0 : kAnkleCut;
  const double H = E / (topFrac - bottomFrac);
  a.stature = head && feet ? 0.0 : H;
  a.floor = lo - bottomFrac * H;
  Eigen::Vector3d front;
  if (opt.front) {
    front = (*opt.front - opt.front->dot(up) * up).normalized();
  } else if (const auto g = givenFront(opt.landmarks, up)) {
    front = (*g - g->dot(up) * up).normalized();
  } else {
    // mean depth of the vertices near the midline in a band of heights (fractions of the stature above the floor)
    auto band = [&](double from, double to, double halfWidth) {
      double z = 0;
      int n = 0;
      for (int i = 0; i < P.rows(); ++i) {
        const Eigen::Vector3d p = P.row(i).transpose();
        const double h = (p.dot(up) - a.floor) / H;
        if (h < from || h > to || std::abs(p.dot(lateral) - x0) > halfWidth * H) continue;
        z += p.dot(depth);
        ++n;
      }
      return n > 0 ? std::optional<double>(z / n) : std::nullopt;
    };
    // the way the feet point: the lowest slab lies ahead of the shins
    std::optional<double> off;
    if (feet) {
      const auto foot = band(0.0, 0.03, 0.5), shin = band(0.08, 0.16, 0.5);
      if (foot && shin && std::abs(*foot - *shin) >= 0.005 * H) off = *foot - *shin;
    }
    if (!off) {
      // without feet (or when they do not tell): the calves bulge behind the thighs' line (the lower leg's mass lies
      // behind the thigh's at 0.14-0.22 H against 0.32-0.40 H), and the head's (the face, the chin) ahead of the
      // neck's
      double score = 0;
      const auto calf = band(0.14, 0.22, 0.15), thigh = band(0.32, 0.40, 0.15);
      if (calf && thigh) score += *thigh - *calf;
      if (head) {
        const auto face = band(0.90, 0.97, 0.06), neck = band(0.83, 0.87, 0.06);
        if (face && neck) score += *face - *neck;
      }
      if (std::abs(score) >= 0.004 * H) off = score;
    }
    if (!off)
      throw Error(std::string("orientation: ") + (feet ? "the feet" : "the body has no feet, and") +
                  " neither the feet, the calves nor the head tell the front (pass AnatomyOptions::front)");
    front = *off > 0 ? depth : Eigen::Vector3d(-depth);
  }
  a.up = up;
  a.front = front;
  a.left = up.cross(front).normalized();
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
  if (track.empty()) return -1;
  // a stump (a body exported without hands, the arm capped at the wrist): the first section, 1 cm in, is already
  // nearly as wide as the forearm's narrowest (fingers, together or a mitten, are about half of it), and the arm
  // only widens from 3 cm in over 0.13 of the height (a hand narrows from the palm to the wrist, 0.11 H from its tip)
  double narrowest = std::numeric_limits<double>::infinity(), widest = 0;
  bool narrows = false;
  for (const auto& sec : track) {
    if (sec.s < 0.22 * H) narrowest = std::min(narrowest, sec.girth);
    if (sec.s < 3.0 || sec.s >= 0.13 * H) continue; // (the first cm may round off the cut end)
    narrows = narrows || sec.girth < 0.95 * widest;
    widest = std::max(widest, sec.girth);
  }
  if (track.front().girth >= 0.7 * narrowest && !narrows) return 0;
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
Skeleton estimateSkeleton(const MeshArrays& m, double H, const std::vector<Eigen::Vector3d>& openings,
                          const PartialLandmarks& given, LandmarkFaults& faults) {
  const auto& Q = *m.positions;
  // a body cut off at the ankles (its floor lies below it): each leg ends in a stump, open or capped
  const bool feetless = Q.col(1).minCoeff() > 0.02 * H;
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
    if (feetless) {
      // the leg ends where the foot was cut off (the ankle cut): the stump's end, or the opening there when it is
      // open; the joint 2 cm below it, so that the ankle cut (3 cm above the joint) runs 1 cm inside the end
      Eigen::Vector3d end = track.back().second.centroid;
      const Eigen::Vector3d above = track[track.size() * 2 / 3].second.centroid;
      const Eigen::Vector3d down = (end - above).normalized();
      if (const int o = openingNear(openings, end, 10.0); o >= 0) end = openings[static_cast<size_t>(o)];
      ankle = end + 2.0 * down;
    }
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
  // an arm held against the torso (no gap to see it join): its armpit is missing, and the other's height stands in
  // for it to follow the arm
  for (int side = 0; side < 2; ++side)
    if (yArm[side] < 0) {
      const std::string why = std::string(side == 0 ? "left_armpit" : "right_armpit") +
                              ": the arm never joins the torso (arms must be apart from the body, A- or T-pose)";
      if (yArm[1 - side] < 0) throw Error(why);
      faults[static_cast<size_t>(landmarkIndex(side == 0 ? "left_armpit" : "right_armpit"))] = why;
      yArm[side] = yArm[1 - side];
    }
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
    const int opening = openingNear(openings, tip, 0.06 * H);
    if (const auto& gw = given[wname]) {
      // the arm's section nearest the given wrist
      wrist = gw->position;
      double bd = std::numeric_limits<double>::infinity();
      for (const auto& sec : track)
        if ((sec.centre - gw->position).norm() < bd) bd = (sec.centre - gw->position).norm(), wrist = sec.centre;
    } else if (opening >= 0) {
      // the arm ends open at the wrist (a body exported without hands): the wrist 1 cm inside the opening
      wrist = openings[static_cast<size_t>(opening)] - 1.0 * (track.empty() ? d : track.front().axis);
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

// The neck points of a body that ends at the neck (exported without its head, open or capped there): the front and
// back ends of the sagittal section's top (its highest points ahead of and behind the neck's centre, on the
// neck's wall: not on a cap detection added, nor on a cap the body came with), each taken 1 cm lower down the
// section, inside the neck's end, so that the neck cut through them runs round the body.
// A cap the body came with is flat and tilted like the neck's end (the back higher than the front): its highest
// point ahead of the centre lies mid-cap, not at the front rim, so its faces (facing up within 37 degrees, within
// kNeckCapDepth of the top) are not the wall's.
void headlessNeck(const MeshArrays& m, const Skeleton& sk, int originalFaces, PartialLandmarks& L) {
  const double sagX = 0.5 * (sk.leftHip.x() + sk.rightHip.x());
  const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
  std::vector<SliceLoop> sag = slice(m, kX, sagX);
  const int si = loopAround(sag, kX, Eigen::Vector3d(sagX, sk.chest.y(), sk.chest.z()));
  if (si < 0) throw Error("neck_base: the sagittal plane does not cut the body");
  const SliceLoop& S = sag[static_cast<size_t>(si)];
  const Eigen::MatrixX3d& P = *m.positions;
  const Eigen::MatrixX3i& F = *m.faces;
  const double yTop = P.col(1).maxCoeff();
  auto capFace = [&](int f) {
    const Eigen::Vector3d a = P.row(F(f, 0)), b = P.row(F(f, 1)), c = P.row(F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    return std::min({a.y(), b.y(), c.y()}) > yTop - kNeckCapDepth && n.y() > 0.6 * n.norm();
  };
  auto own = [&](size_t i) { return S.where[i].face < originalFaces && !capFace(S.where[i].face); };
  for (int back = 0; back < 2; ++back) {
    const double sz = back ? -1.0 : 1.0;
    const char* name = back ? "neck_back" : "neck_base";
    if (L[name]) continue;
    double top = -std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < S.points.size(); ++i)
      if (own(i) && sz * (S.points[i].z() - sk.neck.z()) > 0 && S.points[i].y() > sk.chest.y())
        top = std::max(top, S.points[i].y());
    if (!std::isfinite(top)) throw Error(std::string(name) + ": the sagittal section has no top at the neck");
    size_t best = 0;
    double bd = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < S.points.size(); ++i)
      if (own(i) && sz * (S.points[i].z() - sk.neck.z()) > 0 && std::abs(S.points[i].y() - (top - 1.0)) < bd) {
        bd = std::abs(S.points[i].y() - (top - 1.0));
        best = i;
      }
    if (bd > 1.5) throw Error(std::string(name) + ": the sagittal section does not pass 1 cm under the neck's end");
    Landmark l;
    l.position = S.points[best];
    l.point = S.where[best];
    L[name] = l;
  }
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
  const double H = a.stature > 0 ? a.stature : Q.col(1).maxCoeff();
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
  // A cut at an opening (a neck point placed on the rim of a body open at the neck): moved towards the garment until
  // the whole rim lies 1 cm beyond it, so that its section runs round the body
  if (body.hasBoundary()) {
    const CappedBody capped = capOpenings(body);
    for (auto& c : cuts)
      for (const Opening& o : capped.openings) {
        if ((o.centroid - c.anchor).norm() > 0.12 * H) continue;
        double beyond = -std::numeric_limits<double>::infinity();
        for (int v : o.loop)
          beyond = std::max(beyond, c.plane.head<3>().dot(body.positions().row(v).transpose()) + c.plane[3]);
        if (beyond <= -1.0) continue;
        c.plane[3] -= beyond + 1.0;
        c.anchor += (beyond + 1.0) * c.plane.head<3>();
      }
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
    // the slices run on the body with its openings capped (a slice breaks at a hole)
    const CappedBody capped = capOpenings(body);
    const Body& work = capped.body(body);
    detectFrame(work, options, out.frame);
    const Frame f = frameOf(out.frame);
    Eigen::MatrixX3d Q = canonicalPositions(work.positions(), f);
    MeshArrays m{&Q, &work.faces(), &work.faceAdjacency()};
    const double H = out.frame.stature > 0 ? out.frame.stature : Q.col(1).maxCoeff();
    std::vector<Eigen::Vector3d> openings;
    for (const Opening& o : capped.openings) openings.push_back(f.toCanonical(o.centroid));
    found = transformLandmarks(given, [&](const Eigen::Vector3d& p) { return f.toCanonical(p); });
    Skeleton sk = estimateSkeleton(m, H, openings, found, faults);
    out.skeleton = transformSkeleton(sk, [&](const Eigen::Vector3d& q) { return f.toBody(q); });
    if (!found.complete()) {
      // a body that ends at the neck: its neck points at the end (the neck's narrowest section is its end there)
      if (Q.col(1).maxCoeff() < 0.95 * H) {
        try {
          headlessNeck(m, sk, capped.originalFaces, found);
        } catch (const Error& e) {
          for (const char* n : {"neck_base", "neck_back"})
            if (!found[n]) faults[static_cast<size_t>(landmarkIndex(n))] = e.what();
        }
      }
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
    // a landmark found on a cap goes to the nearest point of the body itself
    if (capped.capped) {
      std::optional<FaceBvh> bvh;
      for (auto& l : found.at) {
        if (!l || l->point.face < capped.originalFaces) continue;
        if (!bvh) bvh.emplace(body);
        const ClosestPoint c = bvh->closestPoint(l->position);
        l->point = c.point;
        l->position = c.position;
      }
    }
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
