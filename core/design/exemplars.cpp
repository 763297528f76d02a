#include "core/design/exemplars.h"

#include "core/design/level_set_curves.h"
#include "core/mesh/surface_path.h"
#include "core/util/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

namespace stylevo {
namespace {

using Pieces = std::vector<SurfacePolyline>;
using Vec3 = Eigen::Vector3d;

// A vertex field h at a point of a face given by its barycentric coordinates (linear in the face).
double fieldAt(const Body& b, const Eigen::VectorXd& h, int face, const Eigen::Vector3d& bary) {
  const auto& F = b.faces();
  return bary[0] * h[F(face, 0)] + bary[1] * h[F(face, 1)] + bary[2] * h[F(face, 2)];
}

double pieceLength(const Body& b, const SurfacePolyline& p) {
  double l = 0.0;
  for (const auto& s : p) l += (b.position(s.end()) - b.position(s.start())).norm();
  return l;
}

double distanceTo(const Body& b, const SurfacePolyline& p, const Vec3& q) {
  double best = 1e300;
  for (const auto& s : p) best = std::min(best, (b.position(s.start()) - q).norm());
  if (!p.empty()) best = std::min(best, (b.position(p.back().end()) - q).norm());
  return best;
}

Vec3 centroid(const Body& b, const SurfacePolyline& p) {
  Vec3 c = Vec3::Zero();
  for (const auto& s : p) c += b.position(s.start());
  return p.empty() ? c : Vec3(c / static_cast<double>(p.size()));
}

bool isClosed(const Body& b, const SurfacePolyline& p) {
  return !p.empty() && (b.position(p.front().start()) - b.position(p.back().end())).norm() < 1e-6;
}

// Everything a recipe needs: the surface, the frame and the landmark positions.
struct Recipe {
  const Body& s;
  const Anatomy& a;
  Vec3 up, front, left, mid; // mid: a point on the sagittal plane
  Vec3 armpitL, armpitR, shoulderL, shoulderR, neckFront, neckBack, crotch;
  Vec3 coronalPoint;

  explicit Recipe(const GarmentDomain& d) : s(d.surface), a(d.anatomy) {
    up = a.up.normalized();
    front = a.front.normalized();
    left = a.left.normalized();
    const auto& L = a.landmarks;
    armpitL = L.leftArmpit.position;
    armpitR = L.rightArmpit.position;
    shoulderL = L.leftShoulder.position;
    shoulderR = L.rightShoulder.position;
    neckFront = L.neckBase.position;
    neckBack = L.neckBack.position;
    crotch = L.crotch.position;
    const Vec3 n = a.sagittalPlane.head<3>();
    mid = -a.sagittalPlane[3] * n / n.squaredNorm();
    coronalPoint = 0.5 * (armpitL + armpitR);
  }
  double height(const Vec3& p) const { return up.dot(p); }
  // Mirror image across the sagittal plane.
  Vec3 mirror(const Vec3& p) const {
    const Vec3 n = a.sagittalPlane.head<3>().normalized();
    const double d = (a.sagittalPlane.head<3>().dot(p) + a.sagittalPlane[3]) / a.sagittalPlane.head<3>().norm();
    return p - 2.0 * d * n;
  }
  Eigen::VectorXd plane(const Vec3& point, const Vec3& normal) const { return planeThrough(s, point, normal); }
  Pieces section(const Eigen::VectorXd& f, double minLength = 3.0) const {
    Pieces out;
    for (auto& p : levelSetCurves(s, f))
      if (pieceLength(s, p) >= minLength) out.push_back(std::move(p));
    return out;
  }
  Pieces clip(const Pieces& in, const Eigen::VectorXd& h) const { return clipPolylines(s, in, h, 1.0); }
  // Front half (toward +front of the coronal plane through the armpits) or back half.
  // (Split by the side seams' own function, so pieces clipped to a half end exactly on a side seam.)
  Eigen::VectorXd frontHalf() const { return coronalField(); }
  Eigen::VectorXd backHalf() const { return -coronalField(); }
  Eigen::VectorXd leftHalf() const { return plane(mid, left); }
  Eigen::VectorXd rightHalf() const { return plane(mid, -left); }
  Eigen::VectorXd above(double h) const { return plane(up * h, up); }
  Eigen::VectorXd below(double h) const { return plane(up * h, -up); }
  // The piece whose centroid is closest to anchor (loops around a limb or the torso).
  Pieces around(const Pieces& in, const Vec3& anchor) const {
    int best = -1;
    double bd = 1e300;
    for (int i = 0; i < static_cast<int>(in.size()); ++i) {
      const double d = (centroid(s, in[i]) - anchor).norm();
      if (d < bd) {
        bd = d;
        best = i;
      }
    }
    return best < 0 ? Pieces{} : Pieces{in[best]};
  }
  Pieces near(const Pieces& in, const Vec3& q, double r) const {
    Pieces out;
    for (const auto& p : in)
      if (distanceTo(s, p, q) <= r) out.push_back(p);
    return out;
  }
  // Horizontal loop around the torso at height h (anchor: the trunk at that height).
  Pieces torsoLoop(double h) const {
    const Vec3 anchor = mid + up * (h - height(mid)) + front * front.dot(coronalPoint - mid);
    return around(section(plane(up * h, up)), anchor);
  }
  // The side seams: the coronal plane through the armpits on the trunk, bent on each limb onto the coronal plane
  // through the limb's axis (shoulder-elbow-wrist, hip-knee-ankle), so the front and back seams reach each cuff
  // on opposite sides of it. (The flat plane cut the wrists 2.7 cm apart: closer than two bands, their bands
  // merged into a Y junction that migrated up the arm over round trips.) The bend fades in along the limb's
  // first segment and out between 10 and 14 cm from its axis, so the function is continuous.
  Eigen::VectorXd coronalField() const {
    const auto& sk = a.skeleton;
    const std::array<std::array<Vec3, 3>, 4> limbs = {{{sk.leftShoulder, sk.leftElbow, sk.leftWrist},
                                                       {sk.rightShoulder, sk.rightElbow, sk.rightWrist},
                                                       {sk.leftHip, sk.leftKnee, sk.leftAnkle},
                                                       {sk.rightHip, sk.rightKnee, sk.rightAnkle}}};
    auto smoothstep = [](double x) {
      x = std::clamp(x, 0.0, 1.0);
      return x * x * (3.0 - 2.0 * x);
    };
    Eigen::VectorXd f(s.numVertices());
    for (int v = 0; v < s.numVertices(); ++v) {
      const Vec3 p = s.positions().row(v).transpose();
      double offset = 0.0;
      for (const auto& limb : limbs) {
        // Closest point on the limb's two segments and the arc parameter along the limb.
        const double l0 = (limb[1] - limb[0]).norm();
        double best = 1e300, along = 0.0;
        Vec3 axisPoint = limb[0];
        for (int k = 0; k < 2; ++k) {
          const Vec3 ab = limb[k + 1] - limb[k];
          const double t = std::clamp((p - limb[k]).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
          const Vec3 q = limb[k] + t * ab;
          if ((p - q).norm() < best) {
            best = (p - q).norm();
            axisPoint = q;
            along = k == 0 ? t * l0 : l0 + t * ab.norm();
          }
        }
        const double w = smoothstep(along / std::max(1e-9, 0.6 * l0)) * (1.0 - smoothstep((best - 10.0) / 4.0));
        offset += w * front.dot(axisPoint - coronalPoint);
      }
      f[v] = front.dot(p - coronalPoint) - offset;
    }
    return f;
  }
  Pieces coronal() const { return section(coronalField()); }
  Pieces crossOnce(const Pieces& in, const Eigen::VectorXd& h) const { return stylevo::crossOnce(s, in, h); }
  // Height above h (a plane's function, as above(h)), but on an arm raised more than maxRaise from hanging, the height
  // its points would have with the arm lowered to maxRaise: turned about the shoulder joint, in the plane of up and
  // left, by the excess. The turn fades in along the arm's first `ramp` cm from the joint and out between 10 and 14 cm
  // from its axis (as coronalField's bend), so the function is continuous. A horizontal plane crosses a hanging or
  // A-posed arm round its girth, but runs along a horizontal one: its section then follows the arm to the cuff or
  // leaves it 20 cm out. With both arms within maxRaise the function is above(h) exactly.
  Eigen::VectorXd heightWithArmsLowered(double h, double maxRaise, double ramp = 12.0) const {
    Eigen::VectorXd f = above(h);
    const auto& sk = a.skeleton;
    auto smoothstep = [](double x) {
      x = std::clamp(x, 0.0, 1.0);
      return x * x * (3.0 - 2.0 * x);
    };
    for (int side = 0; side < 2; ++side) {
      const double sgn = side == 0 ? 1.0 : -1.0;
      const std::array<Vec3, 3> limb = side == 0 ? std::array<Vec3, 3>{sk.leftShoulder, sk.leftElbow, sk.leftWrist}
                                                 : std::array<Vec3, 3>{sk.rightShoulder, sk.rightElbow, sk.rightWrist};
      const Vec3 d = (limb[1] - limb[0]).normalized();
      const double raise = std::atan2(sgn * left.dot(d), -up.dot(d));
      const double excess = raise - maxRaise;
      if (!(excess > 0.0)) continue;
      const double l0 = (limb[1] - limb[0]).norm();
      for (int v = 0; v < s.numVertices(); ++v) {
        const Vec3 p = s.positions().row(v).transpose();
        double best = 1e300, along = 0.0;
        for (int k = 0; k < 2; ++k) {
          const Vec3 ab = limb[k + 1] - limb[k];
          const double t = std::clamp((p - limb[k]).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
          const double dist = (p - (limb[k] + t * ab)).norm();
          if (dist < best) {
            best = dist;
            along = k == 0 ? t * l0 : l0 + t * ab.norm();
          }
        }
        const double w = smoothstep(along / ramp) * (1.0 - smoothstep((best - 10.0) / 4.0));
        if (w <= 0.0) continue;
        const double turn = w * excess;
        const Vec3 q = p - limb[0];
        const double x = sgn * left.dot(q), y = -up.dot(q);
        const double lowered = up.dot(limb[0]) - (y * std::cos(turn) + x * std::sin(turn));
        f[v] += lowered - up.dot(p);
      }
    }
    return f;
  }
};

Pieces operator+(Pieces a, const Pieces& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Pieces sideSeams(const Recipe& r) {
  return r.coronal();
}

Pieces princessLines(const Recipe& r) {
  // (+0.37 mm keeps the planes off the vertex columns of the mirror-symmetric template.)
  const double a = 0.5 * std::abs(r.left.dot(r.armpitL - r.mid)) + 0.037;
  Pieces out = r.coronal();
  for (double sgn : {1.0, -1.0}) {
    const Pieces cut = r.section(r.plane(r.mid + sgn * a * r.left, r.left));
    out = out + r.clip(cut, r.frontHalf()) + r.clip(cut, r.backHalf());
  }
  return out;
}

Pieces chestYoke(const Recipe& r) {
  const double hArm = 0.5 * (r.height(r.armpitL) + r.height(r.armpitR));
  const double hCrotch = r.height(r.crotch);
  return r.coronal() + r.torsoLoop(hArm - 5.0) + r.torsoLoop(0.5 * (hArm + hCrotch));
}

Pieces backYoke(const Recipe& r) {
  const double hArm = 0.5 * (r.height(r.armpitL) + r.height(r.armpitR));
  const double hShoulder = 0.5 * (r.height(r.shoulderL) + r.height(r.shoulderR));
  const double hYoke = hArm + 0.45 * (hShoulder - hArm);
  // Across the arms as on an arm raised at most 60 degrees (the A-poses' range; the default body's are at 40): on a
  // T-pose the plane ran along the arms 1-2 cm under their axis, to the cuffs (real T-pose) or off the underarm 20 cm
  // out (generated T-poses), not over the arm's root to the top-arm seam as on the default body.
  const double maxRaise = 60.0 * M_PI / 180.0;
  const Pieces yoke = r.clip(r.section(r.heightWithArmsLowered(hYoke, maxRaise)), r.backHalf());
  return r.coronal() + yoke + r.torsoLoop(r.height(r.crotch) + 10.0);
}

Pieces raglan(const Recipe& r) {
  const Eigen::VectorXd seams = r.coronalField();
  Pieces out = r.section(seams);
  const double hArm = 0.5 * (r.height(r.armpitL) + r.height(r.armpitR));
  for (int side = 0; side < 2; ++side) {
    const Vec3 A = side == 0 ? r.armpitL : r.armpitR;
    const double sgn = side == 0 ? 1.0 : -1.0;
    // B on the shoulder 4-5 cm outside the neckline: the line meets the side seam on the shoulder in a
    // junction. (Aimed 5 cm off the centre line it reached the neckline 1.3 and 3.5 cm from the side seam's
    // end; the three bands merged there into islands that grew over round trips.)
    const Vec3 B = r.neckFront + r.up * 3.0 + sgn * 11.0 * r.left;
    const Vec3 n = (B - A).cross(r.front).normalized();
    Pieces cut = r.section(r.plane(A, n));
    // The loop around the shoulder is kept down to 6 cm under the armpits, where other pieces of the section (a
    // cut into the torso) would start. (Clipped 1.5 cm under them, the loop lost its bottom on the real A-pose,
    // whose loop runs 2.8 cm under its left armpit, and the back raglan line with its free ends: 5 panels, not 6.)
    cut = r.clip(cut, r.above(hArm - 6.0));
    cut = r.clip(cut, side == 0 ? r.leftHalf() : r.rightHalf());
    // The loop runs along the armpit's crease, which the side seam crosses: on the real bodies its section zig-zagged
    // across the seam there (3 crossings within 2.3 cm, or a crossing and a 0.1-1 mm touch: 15-19 curves, not 13).
    out = out + r.near(r.crossOnce(cut, seams), A, 4.0);
  }
  return out;
}

Pieces setInSleeves(const Recipe& r) {
  const Eigen::VectorXd seams = r.coronalField();
  Pieces out = r.section(seams);
  const auto& sk = r.a.skeleton;
  for (int side = 0; side < 2; ++side) {
    const Vec3 S = side == 0 ? r.shoulderL : r.shoulderR;
    const Vec3 A = side == 0 ? r.armpitL : r.armpitR;
    const Vec3 joint = side == 0 ? sk.leftShoulder : sk.rightShoulder;
    const Vec3 elbow = side == 0 ? sk.leftElbow : sk.rightElbow;
    const Vec3 wrist = side == 0 ? sk.leftWrist : sk.rightWrist;
    // The armhole's plane passes through the armpit and over the shoulder: toward the shoulder point, but leaning
    // out from the armpit by at most `lean` (lateral cm per cm of rise), so that below the armpit it runs down the gap
    // between arm and torso and does not cut the torso. (The real A-pose's shoulder points lie 2.3-3.2 cm outside its
    // armpits 10-11 cm above them: the plane through both cut the torso from the armpit to the crotch and split its
    // front and back. On the default body the lean is 0.3 cm over 17.4.)
    const double sgn = side == 0 ? 1.0 : -1.0;
    const double lean = 0.02;
    const double lateral = sgn * r.left.dot(S - A), rise = r.up.dot(S - A);
    const Vec3 top = lateral > lean * rise ? Vec3(S - sgn * (lateral - lean * rise) * r.left) : S;
    Vec3 axis = (elbow - joint).normalized();
    const Vec3 sa = (top - A).normalized();
    axis = (axis - axis.dot(sa) * sa).normalized();
    const Vec3 p = 0.5 * (top + A);
    // On a T-pose the shoulder point sits over the armpit, and the plane, nearly vertical, grazes the torso's side wall
    // under the armpit: the armhole crossed the underarm seam twice, 2.3 cm apart, on the real T-pose (24 curves, not
    // 21). One crossing there: the armhole's two true crossings (underarm, shoulder) are half its length apart.
    CrossOnceOptions once;
    once.span = 4.0;
    out = out + stylevo::crossOnce(r.s, r.around(r.near(r.section(r.plane(p, axis)), top, 3.0), p), seams, once);
    const Vec3 forearm = (wrist - elbow).normalized();
    out = out + r.around(r.section(r.plane(elbow, forearm)), elbow);
  }
  return out;
}

Pieces diagonalWrap(const Recipe& r) {
  Pieces out = r.coronal();
  const double hCrotch = r.height(r.crotch);
  const double hip = std::abs(r.left.dot(r.armpitL - r.mid));
  for (int k = 0; k < 2; ++k) {
    // Front: left shoulder to right hip; back: right shoulder to left hip.
    const Vec3 P1 = k == 0 ? r.shoulderL : r.shoulderR;
    const Vec3 P2 = r.mid + r.up * (hCrotch + 12.0 - r.height(r.mid)) + (k == 0 ? -1.0 : 1.0) * hip * r.left;
    const Vec3 n = (P2 - P1).cross(r.front).normalized();
    Pieces cut = r.section(r.plane(P1, n));
    cut = r.clip(cut, k == 0 ? r.frontHalf() : r.backHalf());
    cut = r.clip(cut, r.above(hCrotch + 5.0));
    Pieces keep;
    for (const auto& p : cut) {
      bool l = false, rr = false;
      for (const auto& s : p) {
        const double x = r.left.dot(r.s.position(s.start()) - r.mid);
        l = l || x > 2.0;
        rr = rr || x < -2.0;
      }
      if (l && rr) keep.push_back(p);
    }
    out = out + keep;
  }
  return out;
}

Pieces spiralLegs(const Recipe& r) {
  const Eigen::VectorXd seams = r.coronalField();
  Pieces out = r.section(seams);
  const auto& sk = r.a.skeleton;
  const double hLoop = r.height(r.crotch) - 5.0;
  const std::vector<bool>& rim = r.s.boundaryVertices();
  for (int side = 0; side < 2; ++side) {
    const Vec3 hipJ = side == 0 ? sk.leftHip : sk.rightHip;
    const Vec3 ankle = side == 0 ? sk.leftAnkle : sk.rightAnkle;
    const double legLength = (ankle - hipJ).norm();
    const Vec3 axis = (ankle - hipJ) / std::max(1e-9, legLength);
    const double sgn = side == 0 ? 1.0 : -1.0;
    auto onThisSide = [&](const Vec3& p) { return sgn * r.left.dot(p - r.mid) > 0.0; };
    const double tLoop = (r.height(hipJ) - hLoop) / std::max(1e-9, -r.up.dot(axis));
    const Pieces loop = r.around(r.section(r.plane(r.up * hLoop, r.up)), hipJ + axis * tLoop);
    out = out + loop;
    // The leg's frame: t along the axis from the hip joint, theta round it from the front.
    Vec3 e1 = r.front - r.front.dot(axis) * axis;
    e1.normalize();
    const Vec3 e2 = sgn * axis.cross(e1);
    auto angle = [&](const Vec3& p) {
      const Vec3 q = p - hipJ;
      const Vec3 radial = q - q.dot(axis) * axis;
      return std::atan2(radial.dot(e2), radial.dot(e1));
    };
    // Where a ring round the leg crosses the side seams: their angles and mean t (none if not exactly two).
    auto seamCrossings = [&](const Pieces& ring, std::vector<double>& angles, double& t) {
      angles.clear();
      t = 0.0;
      for (const SurfacePolyline& piece : ring)
        for (const FaceSegment& seg : piece) {
          const double va = fieldAt(r.s, seams, seg.face, seg.a), vb = fieldAt(r.s, seams, seg.face, seg.b);
          if ((va >= 0.0) == (vb >= 0.0)) continue;
          const Vec3 pa = r.s.position(seg.start()), pb = r.s.position(seg.end());
          const Vec3 x = pa + (va / (va - vb)) * (pb - pa);
          angles.push_back(angle(x));
          t += axis.dot(x - hipJ);
        }
      if (angles.size() != 2) angles.clear();
      if (!angles.empty()) t /= 2.0;
    };
    // The leg's cuff or hem: its place along the leg is the mean over its rim (the domain's boundary vertices on this
    // leg under the loop, within 15 cm of the leg's axis). A leg shorter than 40 cm from the loop to it (a shorty's
    // hem at mid-thigh) has no room for the helices' 1.5 turns between their two ends: it keeps the loop only. (Run
    // from the loop as if to the ankle, the helices left the shorty's hem 2-3 cm from its seams: 10 cm^2 panels.)
    double tCuff = 0.0;
    int rimCount = 0;
    for (int v = 0; v < r.s.numVertices(); ++v) {
      const Vec3 p = r.s.positions().row(v).transpose();
      const double t = axis.dot(p - hipJ);
      if (!rim[v] || !onThisSide(p) || t < tLoop + 2.0 || (p - hipJ - t * axis).norm() > 15.0) continue;
      tCuff += t;
      ++rimCount;
    }
    tCuff = rimCount > 0 ? tCuff / rimCount : legLength;
    if (tCuff - tLoop < 40.0) continue;
    // Double helix: the zero set of sin(theta - phi(t)) on this leg's side of the sagittal plane, phi linear in t. The
    // helices run from the side seams an eighth of the loop-to-cuff length under the hip loop, 1.5 turns, to the seams
    // an eighth above the cuff: a T on a seam at each end. They are clipped halfway between those ends and the loop or
    // the cuff; the stubs past their first and last crossings have free ends and go with the network's closing. The
    // seams' angles are measured on rings round the leg at both ends (on the thigh the seams follow the torso's
    // coronal plane, not the leg's, until 60% down it). (With a fixed 40 cm pitch from the hip joint to the cuff the
    // helices crossed the inner seam wherever the leg's length put them: on the default body 8.5 cm above the cuff,
    // reaching it 4.4 cm from the seam. The wedge between them was 5 cm^2 outside the bands, under the converter's 40
    // cm^2 minimum panel, and the first round trip filled it. A helix meeting the loop or the cuff between the seams
    // leaves a corner a quarter of the girth wide and a quarter turn high at 30 degrees: 11-22 cm^2 outside the
    // bands on the loop, a few cm^2 at the cuff.)
    auto ringAt = [&](double t) { return r.around(r.section(r.plane(hipJ + axis * t, axis)), hipJ + axis * t); };
    std::vector<double> startSeams, endSeams;
    double unused = 0.0;
    const double tStart = tLoop + 0.125 * (tCuff - tLoop), tEnd = tCuff - 0.125 * (tCuff - tLoop);
    seamCrossings(ringAt(tStart), startSeams, unused);
    seamCrossings(ringAt(tEnd), endSeams, unused);
    if (startSeams.empty()) startSeams = {0.5 * M_PI, -0.5 * M_PI};
    if (endSeams.empty()) endSeams = {0.5 * M_PI, -0.5 * M_PI};
    // The start on the inner or outer seam and the turn to a seam at the end that is closest to 1.5 turns.
    const double target = 3.0 * M_PI;
    double thetaStart = startSeams[0], turn = 0.0;
    bool found = false;
    for (double a0 : startSeams)
      for (double b : endSeams) {
        double d = b - a0;
        d += 2.0 * M_PI * std::round((target - d) / (2.0 * M_PI));
        if (!found || std::abs(d - target) < std::abs(turn - target)) {
          turn = d;
          thetaStart = a0;
        }
        found = true;
      }
    const double rate = turn / std::max(1.0, tEnd - tStart); // radians per cm of leg
    Eigen::VectorXd f(r.s.numVertices());
    for (int v = 0; v < r.s.numVertices(); ++v) {
      const Vec3 p = r.s.positions().row(v).transpose();
      const double t = axis.dot(p - hipJ);
      const bool onLeg = onThisSide(p) && r.height(p) < hLoop + 3.0;
      f[v] = onLeg ? std::sin(angle(p) - thetaStart - rate * (t - tStart)) : 1.0;
    }
    Pieces helix = r.section(f);
    helix = r.clip(helix, r.plane(hipJ + axis * (0.5 * (tLoop + tStart)), axis));
    helix = r.clip(helix, r.plane(hipJ + axis * (0.5 * (tEnd + tCuff)), -axis));
    out = out + helix;
  }
  return out;
}

Pieces zipLine(const Recipe& r) {
  const double hArm = 0.5 * (r.height(r.armpitL) + r.height(r.armpitR));
  const double hCrotch = r.height(r.crotch);
  const Pieces zip = r.clip(r.section(r.plane(r.mid, r.left)), r.backHalf());
  return r.coronal() + r.clip(zip, r.above(hCrotch + 2.0)) + r.torsoLoop(0.5 * (hArm + hCrotch));
}

Pieces contrastSides(const Recipe& r) {
  Pieces out = r.coronal();
  const double hArm = 0.5 * (r.height(r.armpitL) + r.height(r.armpitR));
  const double hCrotch = r.height(r.crotch);
  const double hWaist = 0.5 * (hArm + hCrotch);
  for (int side = 0; side < 2; ++side) {
    const Vec3 A = side == 0 ? r.armpitL : r.armpitR;
    const Vec3 P = A + r.up * (hWaist - r.height(A)) + r.front * r.front.dot(r.coronalPoint - A);
    // The oval scales with the torso's length, but keeps clear of the front and back centre lines: at most 0.85 of
    // the armpits' half-distance. (The real A-pose's armpits sit 55 cm above its crotch, against 46 cm on the
    // default body, at the same half-distance, 19 cm: 0.35 of the length alone made ovals of 19.4 cm whose back
    // halves came within 2.7 cm of the spine, and the back panel pinched in two between them.)
    const double halfWidth = 0.5 * std::abs(r.left.dot(r.armpitL - r.armpitR));
    const double radius = std::min(0.35 * (hArm - hCrotch), 0.85 * halfWidth);
    Eigen::VectorXd f(r.s.numVertices());
    for (int v = 0; v < r.s.numVertices(); ++v) {
      const Vec3 p = r.s.positions().row(v).transpose();
      const Region reg = r.a.vertexRegion.empty() ? Region::Chest : r.a.vertexRegion[v];
      const bool torso = reg == Region::Chest || reg == Region::Abdomen || reg == Region::UpperBack ||
                         reg == Region::LowerBack || r.a.vertexRegion.empty();
      f[v] = torso ? (p - P).norm() - radius : 1.0;
    }
    Pieces oval;
    for (auto& p : r.section(f))
      if (isClosed(r.s, p) && distanceTo(r.s, p, P) <= radius + 3.0) oval.push_back(p);
    out = out + oval;
  }
  return out;
}

using RecipeFn = std::function<Pieces(const Recipe&)>;

const std::vector<std::pair<ExemplarInfo, RecipeFn>>& recipes() {
  static const std::vector<std::pair<ExemplarInfo, RecipeFn>> list = {
      {{"side_seams", true}, sideSeams},
      {{"princess_lines", true}, princessLines},
      {{"chest_yoke", true}, chestYoke},
      {{"back_yoke", true}, backYoke},
      {{"raglan", true}, raglan},
      {{"set_in_sleeves", true}, setInSleeves},
      {{"diagonal_wrap", false}, diagonalWrap},
      {{"spiral_legs", true}, spiralLegs},
      {{"zip_line", true}, zipLine},
      {{"contrast_sides", true}, contrastSides},
  };
  return list;
}

} // namespace

std::vector<SurfacePolyline> splitAtJunctions(const Body& body, const std::vector<SurfacePolyline>& lines,
                                              double tolerance) {
  // Split parameters per (line, segment): values in [0, 1]; 0 / 1 split at a segment joint.
  std::vector<std::map<int, std::vector<double>>> splits(lines.size());
  std::map<int, std::vector<std::pair<int, int>>> byFace;
  for (int i = 0; i < static_cast<int>(lines.size()); ++i)
    for (int k = 0; k < static_cast<int>(lines[i].size()); ++k) byFace[lines[i][k].face].push_back({i, k});
  const double eps = 1e-7;
  for (const auto& [face, segs] : byFace) {
    for (size_t x = 0; x < segs.size(); ++x)
      for (size_t y = x + 1; y < segs.size(); ++y) {
        const auto [i, k] = segs[x];
        const auto [j, l] = segs[y];
        if (i == j) continue;
        const FaceSegment& s1 = lines[i][k];
        const FaceSegment& s2 = lines[j][l];
        // Intersect in the affine plane of barycentric coordinates (first two components).
        const Eigen::Vector2d p = s1.a.head<2>(), q = s2.a.head<2>();
        const Eigen::Vector2d r = (s1.b - s1.a).head<2>(), t = (s2.b - s2.a).head<2>();
        const double den = r.x() * t.y() - r.y() * t.x();
        double u, w;
        if (std::abs(den) < 1e-14) continue; // parallel: touching ends are welded by the junction graph
        const Eigen::Vector2d pq = q - p;
        u = (pq.x() * t.y() - pq.y() * t.x()) / den;
        w = (pq.x() * r.y() - pq.y() * r.x()) / den;
        const double l1 = std::max(1e-12, (body.position(s1.end()) - body.position(s1.start())).norm());
        const double l2 = std::max(1e-12, (body.position(s2.end()) - body.position(s2.start())).norm());
        const double tu = tolerance / l1, tw = tolerance / l2;
        if (u < -tu || u > 1 + tu || w < -tw || w > 1 + tw) continue;
        u = std::clamp(u, 0.0, 1.0);
        w = std::clamp(w, 0.0, 1.0);
        splits[i][k].push_back(u);
        splits[j][l].push_back(w);
      }
  }
  // Curve ends on another curve's interior in a neighbouring face (the end lies on a shared edge): 3D test. Each
  // passage of the other curve within tolerance is split once, at its point nearest the end: an end within
  // tolerance of several consecutive segments (near a joint) split each of them, at the interior foot and at the
  // joint, and left pieces under 1 mm between the splits whose nodes did not weld into one junction (diagonal_wrap
  // lost a shoulder seam and a panel on the default body that way).
  struct Foot {
    int k;
    double t, dist;
    Vec3 q;
  };
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    if (lines[i].empty()) continue;
    for (int e = 0; e < 2; ++e) {
      const Vec3 p = body.position(e == 0 ? lines[i].front().start() : lines[i].back().end());
      for (int j = 0; j < static_cast<int>(lines.size()); ++j) {
        if (j == i) continue;
        std::vector<Foot> feet;
        for (int k = 0; k < static_cast<int>(lines[j].size()); ++k) {
          const Vec3 a = body.position(lines[j][k].start()), b = body.position(lines[j][k].end());
          const Vec3 ab = b - a;
          const double l2 = ab.squaredNorm();
          if (l2 <= 0.0) continue;
          const double t = std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
          const Vec3 q = a + t * ab;
          if ((q - p).norm() <= tolerance) feet.push_back({k, t, (q - p).norm(), q});
        }
        std::sort(feet.begin(), feet.end(), [](const Foot& x, const Foot& y) { return x.dist < y.dist; });
        std::vector<Vec3> taken;
        for (const Foot& f : feet) {
          bool near = false;
          for (const Vec3& q : taken) near = near || (q - f.q).norm() <= 2.0 * tolerance;
          if (near) continue;
          taken.push_back(f.q);
          splits[j][f.k].push_back(f.t);
        }
      }
    }
  }
  std::vector<SurfacePolyline> out;
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    SurfacePolyline cur;
    const int n = static_cast<int>(lines[i].size());
    auto flush = [&]() {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    };
    for (int k = 0; k < n; ++k) {
      const FaceSegment& s = lines[i][k];
      const auto it = splits[i].find(k);
      std::vector<double> ts = it != splits[i].end() ? it->second : std::vector<double>();
      std::sort(ts.begin(), ts.end());
      double prev = 0.0;
      for (double t : ts) {
        if (t <= eps) {
          if (prev <= eps) flush(); // split at the joint before this segment
          continue;
        }
        if (t >= 1.0 - eps) continue; // handled after the segment
        if (t - prev < eps) continue;
        cur.push_back(FaceSegment{s.face, s.a + prev * (s.b - s.a), s.a + t * (s.b - s.a)});
        flush();
        prev = t;
      }
      cur.push_back(FaceSegment{s.face, s.a + prev * (s.b - s.a), s.b});
      if (!ts.empty() && ts.back() >= 1.0 - eps) flush();
    }
    flush();
  }
  return out;
}

std::vector<SurfacePolyline> crossOnce(const Body& s, const std::vector<SurfacePolyline>& in, const Eigen::VectorXd& h,
                                       const CrossOnceOptions& options) {
  const double span = options.span, pad = options.pad, touch = options.touch;
  auto value = [&](const Eigen::Vector3d& bary, int face) { return fieldAt(s, h, face, bary); };
  std::optional<SurfacePathTracer> tracer;
  Pieces out;
  for (const SurfacePolyline& piece : in) {
    SurfacePolyline p = piece;
    const int n = static_cast<int>(p.size());
    std::vector<double> len(static_cast<size_t>(n)), start(static_cast<size_t>(n) + 1, 0.0);
    // Contacts with the zero set, as arc positions: each crossing, and each touch (a point of the piece within
    // `touch` of it that is a local minimum of |h| and no end of a crossing segment: the piece turns back before
    // or after crossing; splitAtJunctions makes a junction there too). |h| is about a distance, in cm. A clean
    // crossing is one contact. Contacts closer than 1 mm along the piece are one (their junctions weld).
    std::vector<double> contacts;
    auto measure = [&] {
      contacts.clear();
      std::vector<double> hv(static_cast<size_t>(n) + 1);
      for (int k = 0; k < n; ++k) {
        len[k] = (s.position(p[k].end()) - s.position(p[k].start())).norm();
        start[k + 1] = start[k] + len[k];
        hv[k] = value(p[k].a, p[k].face);
      }
      hv[n] = value(p[n - 1].b, p[n - 1].face);
      auto crosses = [&](int k) { return k >= 0 && k < n && (hv[k] >= 0.0) != (hv[k + 1] >= 0.0); };
      auto add = [&](double x) {
        if (contacts.empty() || x - contacts.back() > 0.1) contacts.push_back(x);
      };
      for (int j = 0; j <= n; ++j) {
        const double m = std::abs(hv[j]);
        if (m < touch && !crosses(j - 1) && !crosses(j) && (j == 0 || m <= std::abs(hv[j - 1])) &&
            (j == n || m <= std::abs(hv[j + 1])))
          add(start[j]);
        if (crosses(j)) add(start[j] + len[j] * hv[j] / (hv[j] - hv[j + 1]));
      }
    };
    measure();
    const bool closed = isClosed(s, p);
    bool cluster = false; // two contacts closer than span (round the start too, on a closed piece)
    for (size_t i = 0; i + 1 < contacts.size(); ++i) cluster = cluster || contacts[i + 1] - contacts[i] < span;
    if (closed && contacts.size() > 1) cluster = cluster || contacts.front() + start[n] - contacts.back() < span;
    if (!cluster) {
      out.push_back(std::move(p));
      continue;
    }
    if (closed) {
      // Start a closed piece in the middle of the longest stretch without a contact, so no cluster straddles it.
      size_t gap = contacts.size() - 1; // the stretch from the last contact round to the first
      double widest = contacts.front() + start[n] - contacts.back();
      for (size_t i = 0; i + 1 < contacts.size(); ++i)
        if (contacts[i + 1] - contacts[i] > widest) {
          widest = contacts[i + 1] - contacts[i];
          gap = i;
        }
      const double mid = std::fmod(contacts[gap] + 0.5 * widest, start[n]);
      const int k0 =
          std::clamp(static_cast<int>(std::upper_bound(start.begin(), start.end(), mid) - start.begin()) - 1, 0, n - 1);
      std::rotate(p.begin(), p.begin() + k0, p.end());
      measure();
    }
    // Stretches to re-trace, as [from, to] arc positions inside the piece (overlapping ones joined).
    std::vector<std::pair<double, double>> stretches;
    for (size_t i = 0; i < contacts.size();) {
      size_t j = i;
      while (j + 1 < contacts.size() && contacts[j + 1] - contacts[j] < span) ++j;
      const double a = contacts[i] - pad, b = contacts[j] + pad;
      if (j > i && a > 0.0 && b < start[n]) {
        if (!stretches.empty() && a <= stretches.back().second)
          stretches.back().second = b;
        else
          stretches.push_back({a, b});
      }
      i = j + 1;
    }
    if (stretches.empty()) {
      out.push_back(std::move(p));
      continue;
    }
    if (!tracer) tracer.emplace(s);
    auto pointAt = [&](double arc, int& k) {
      k = std::clamp(static_cast<int>(std::upper_bound(start.begin(), start.end(), arc) - start.begin()) - 1, 0, n - 1);
      const double t = len[k] > 0.0 ? std::clamp((arc - start[k]) / len[k], 0.0, 1.0) : 0.0;
      return Vec3(p[k].a + t * (p[k].b - p[k].a));
    };
    SurfacePolyline q;
    int k = 0;          // the next segment to copy
    Vec3 from = p[0].a; // where it starts (after a stretch: inside it)
    for (const auto& [a, b] : stretches) {
      int ka = 0, kb = 0;
      const Vec3 pa = pointAt(a, ka), pb = pointAt(b, kb);
      for (; k < ka; ++k) {
        q.push_back(FaceSegment{p[k].face, from, p[k].b});
        from = p[k + 1].a;
      }
      q.push_back(FaceSegment{p[ka].face, from, pa});
      for (const FaceSegment& seg : tracer->path(SurfacePoint(p[ka].face, pa), SurfacePoint(p[kb].face, pb)))
        q.push_back(seg);
      k = kb;
      from = pb;
    }
    for (; k < n; ++k) {
      q.push_back(FaceSegment{p[k].face, from, p[k].b});
      if (k + 1 < n) from = p[k + 1].a;
    }
    SurfacePolyline clean;
    for (const FaceSegment& seg : q)
      if ((s.position(seg.end()) - s.position(seg.start())).norm() > 1e-9) clean.push_back(seg);
    out.push_back(std::move(clean));
  }
  return out;
}

CurveNetwork closeNetwork(const Body& body, CurveNetwork network, const JunctionGraphOptions& graph) {
  for (int iter = 0; iter < 1000; ++iter) {
    std::vector<SurfacePolyline> keep;
    bool removed = false;
    for (const auto& c : network.curves) {
      const bool free = !c.closed() && (network.nodes[c.startNode].kind == CurveNodeKind::Terminal ||
                                        network.nodes[c.endNode].kind == CurveNodeKind::Terminal);
      if (free) {
        removed = true;
        continue;
      }
      keep.push_back(c.segments);
    }
    if (!removed) break;
    network = CurveNetwork::fromPolylines(body, keep, graph);
  }
  return network;
}

CurveDistance mirrorDistance(const Body& body, const Eigen::Vector4d& plane, const CurveNetwork& network,
                             double spacing) {
  CurveDistance d;
  const auto pts = samplePoints(body, network, spacing);
  if (pts.empty()) return d;
  // Reflect the network's segments, then measure from the original points to the reflection.
  const Vec3 n = plane.head<3>();
  const double nn = n.squaredNorm();
  auto reflect = [&](const Vec3& p) { return Vec3(p - 2.0 * (n.dot(p) + plane[3]) / nn * n); };
  const auto segs = segments3d(body, network);
  double sum = 0.0;
  for (const auto& p : pts) {
    const Vec3 q = reflect(p);
    double best = 1e300;
    for (const auto& [a, b] : segs) {
      const Vec3 ab = b - a;
      const double t = std::clamp(ab.squaredNorm() > 0 ? (q - a).dot(ab) / ab.squaredNorm() : 0.0, 0.0, 1.0);
      best = std::min(best, (a + t * ab - q).norm());
    }
    sum += best;
    d.max = std::max(d.max, best);
  }
  d.mean = sum / static_cast<double>(pts.size());
  return d;
}

const std::vector<ExemplarInfo>& exemplarCatalogue() {
  static const std::vector<ExemplarInfo> list = [] {
    std::vector<ExemplarInfo> l;
    for (const auto& [info, fn] : recipes()) l.push_back(info);
    return l;
  }();
  return list;
}

std::vector<SurfacePolyline> exemplarPieces(const GarmentDomain& domain, const std::string& name) {
  for (const auto& [info, fn] : recipes())
    if (info.name == name) return fn(Recipe(domain));
  throw Error("exemplar " + name + ": no such recipe");
}

Design makeExemplar(const GarmentDomain& domain, const std::string& name) {
  for (const auto& [info, fn] : recipes()) {
    if (info.name != name) continue;
    const Recipe r(domain);
    // Plane sections meet within rounding; 1 mm welds them (the surface's edges are ~1 cm).
    const double weld = 0.1;
    Pieces pieces;
    for (auto& p : splitAtJunctions(domain.surface, fn(r), weld))
      if (pieceLength(domain.surface, p) > weld) pieces.push_back(std::move(p));
    JunctionGraphOptions graph;
    graph.weldDistance = weld;
    Design d;
    d.name = name;
    d.curves = closeNetwork(domain.surface, CurveNetwork::fromPolylines(domain.surface, pieces, graph), graph);
    if (d.curves.empty())
      throw Error("exemplar " + name + ": the recipe gave no closed network on " + domain.surface.name());
    d.lineage.operators = {"exemplar:" + name};
    return d;
  }
  throw Error("exemplar " + name + ": no such recipe");
}

std::vector<Design> makeExemplars(const GarmentDomain& domain) {
  std::vector<Design> out;
  for (const auto& info : exemplarCatalogue()) out.push_back(makeExemplar(domain, info.name));
  return out;
}

} // namespace stylevo
