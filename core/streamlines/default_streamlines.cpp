#include "core/streamlines/default_streamlines.h"

#include "core/mesh/bvh.h"
#include "core/mesh/surface_path.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/error.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <tuple>

namespace stylevo {
namespace {

constexpr double kTorsoReach = 40.0;   // cm
constexpr double kLimbReach = 12.0;    // cm: a limb's radius is well below this, the torso's width well above
constexpr double kInsideMargin = 0.05; // cm: a ray from this close to the surface is not trusted to start inside
constexpr double kMinDepth = 1.5;      // cm: a ray origin shallower than this is moved to the middle of the body

// A guide ray: from an inside point, in a direction; where it leaves the domain is a stroke point.
struct GuideRay {
  Eigen::Vector3d origin;
  Eigen::Vector3d dir;
};

struct LineSpec {
  std::string name;
  std::vector<GuideRay> rays;
  double side = 0.0;                // +1: hits must lie on the body's left, -1: right, 0: anywhere
  double maxDistance = kTorsoReach; // cm from the ray origin: a limb ray that leaves its limb hits nothing
};

Eigen::Vector3d slerpDir(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) {
  const Eigen::Vector3d na = a.normalized(), nb = b.normalized();
  const double ang = std::acos(std::clamp(na.dot(nb), -1.0, 1.0));
  if (ang < 1e-9) return na;
  return (std::sin((1 - t) * ang) * na + std::sin(t * ang) * nb) / std::sin(ang);
}

// Local frame of a bone a -> b: axis, `front` made perpendicular to it, and `lateral` (outwards) perpendicular
// to both.
struct BoneFrame {
  Eigen::Vector3d a, b, axis, front, lateral;
  BoneFrame(const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& bodyFront,
            const Eigen::Vector3d& outward)
      : a(a0), b(b0) {
    axis = (b - a).normalized();
    front = (bodyFront - bodyFront.dot(axis) * axis).normalized();
    lateral = outward - outward.dot(axis) * axis - outward.dot(front) * front;
    lateral.normalize();
  }
  Eigen::Vector3d at(double t) const { return a + t * (b - a); }
  // Direction around the bone: 0 = front, 90 = lateral (outer), 180 = back, 270 = inner.
  Eigen::Vector3d around(double degrees) const {
    const double r = degrees * M_PI / 180.0;
    return std::cos(r) * front + std::sin(r) * lateral;
  }
};

std::vector<GuideRay> alongBone(const BoneFrame& bone, double degrees, double t0, double t1, int samples) {
  std::vector<GuideRay> rays;
  for (int i = 0; i < samples; ++i) {
    const double t = t0 + (t1 - t0) * i / (samples - 1);
    rays.push_back({bone.at(t), bone.around(degrees)});
  }
  return rays;
}

// Rays from one origin sweeping from direction a to direction b.
std::vector<GuideRay> fan(const Eigen::Vector3d& origin, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          int samples) {
  std::vector<GuideRay> rays;
  for (int i = 0; i < samples; ++i) rays.push_back({origin, slerpDir(a, b, double(i) / (samples - 1))});
  return rays;
}

// Rays from origins moving from o0 to o1, directions from d0 to d1.
std::vector<GuideRay> sweep(const Eigen::Vector3d& o0, const Eigen::Vector3d& o1, const Eigen::Vector3d& d0,
                            const Eigen::Vector3d& d1, int samples) {
  std::vector<GuideRay> rays;
  for (int i = 0; i < samples; ++i) {
    const double t = double(i) / (samples - 1);
    rays.push_back({o0 + t * (o1 - o0), slerpDir(d0, d1, t)});
  }
  return rays;
}

std::vector<LineSpec> lineSpecs(const Anatomy& an) {
  const Eigen::Vector3d U = an.up.normalized(), F = an.front.normalized(), L = an.left.normalized();
  const Skeleton& sk = an.skeleton;
  std::vector<LineSpec> specs;
  for (int side = 0; side < 2; ++side) {
    const size_t firstOfSide = specs.size();
    const double s = side == 0 ? 1.0 : -1.0; // +1 = left (towards +left), -1 = right
    const std::string p = side == 0 ? "left_" : "right_";
    const Eigen::Vector3d& shoulder = side == 0 ? sk.leftShoulder : sk.rightShoulder;
    const Eigen::Vector3d& elbow = side == 0 ? sk.leftElbow : sk.rightElbow;
    const Eigen::Vector3d& wrist = side == 0 ? sk.leftWrist : sk.rightWrist;
    const Eigen::Vector3d& hip = side == 0 ? sk.leftHip : sk.rightHip;
    const Eigen::Vector3d& knee = side == 0 ? sk.leftKnee : sk.rightKnee;
    const Eigen::Vector3d& ankle = side == 0 ? sk.leftAnkle : sk.rightAnkle;
    const Eigen::Vector3d out = s * L;

    // Limbs lengthwise: front, outer, back, inner of upper arm + forearm and of thigh + lower leg.
    const BoneFrame upperArm(shoulder, elbow, F, out), forearm(elbow, wrist, F, out);
    const BoneFrame thigh(hip, knee, F, out), shin(knee, ankle, F, out);
    const struct {
      const char* name;
      double deg;
      double armStart, legStart;
    } sides[] = {
        {"front", 0, 0.3, 0.3}, {"outer", 90, 0.45, 0.25}, {"back", 180, 0.3, 0.45}, {"inner", 270, 0.35, 0.4}};
    for (const auto& a : sides) {
      LineSpec arm{p + "arm_" + a.name, alongBone(upperArm, a.deg, a.armStart, 0.95, 4)};
      const auto fore = alongBone(forearm, a.deg, 0.1, 0.9, 5);
      arm.rays.insert(arm.rays.end(), fore.begin(), fore.end());
      specs.push_back(arm);
      LineSpec leg{p + "leg_" + a.name, alongBone(thigh, a.deg, a.legStart, 0.95, 6)};
      const auto lower = alongBone(shin, a.deg, 0.1, 0.88, 6);
      leg.rays.insert(leg.rays.end(), lower.begin(), lower.end());
      specs.push_back(leg);
    }
    // Hamstrings: the back of the thigh either side of the back line (biceps femoris outside, semitendinosus in).
    specs.push_back({p + "hamstring_outer", alongBone(thigh, 180 - 40, 0.35, 0.9, 6)});
    specs.push_back({p + "hamstring_inner", alongBone(thigh, 180 + 40, 0.4, 0.9, 6)});

    // Deltoid lines: front, middle and back fibres from the acromion over the shoulder cap, running into the
    // upper arm's front-outer, outer and back-outer sides (they converge towards the insertion, so they stop
    // before they meet).
    for (const auto& [name, tilt, deg] : {std::tuple<const char*, double, double>{"deltoid_front", 0.9, 45.0},
                                          {"deltoid_middle", 0.0, 90.0},
                                          {"deltoid_back", -0.9, 135.0}}) {
      const Eigen::Vector3d start = (U * 1.0 + out * 0.35 + F * tilt).normalized();
      specs.push_back({p + name, sweep(shoulder, upperArm.at(0.4), start, upperArm.around(deg), 6)});
    }

    // Pectoral lines: from beside the sternum out to the front of the armpit (upper and lower fibres).
    const Eigen::Vector3d chest = sk.chest;
    specs.push_back({p + "pectoral_upper",
                     fan(chest, (F + 0.35 * out + 0.35 * U).normalized(), (F * 0.8 + out * 1.0 + U * 0.35), 6)});
    specs.push_back({p + "pectoral_lower",
                     fan(chest, (F + 0.35 * out - 0.2 * U).normalized(), (F * 0.8 + out * 1.0 + U * 0.05), 6)});

    // Abdominal V: from above the hip bone (front-side) down and in to just above the pubis.
    const Eigen::Vector3d pelvis = sk.pelvis, waist = sk.pelvis + 0.45 * (sk.chest - sk.pelvis);
    specs.push_back({p + "abdominal_v",
                     sweep(waist, pelvis + 0.1 * (sk.chest - sk.pelvis), (F * 0.7 + out * 1.0 - U * 0.1).normalized(),
                           (F * 1.0 + out * 0.55 - U * 0.25).normalized(), 6)});
    // Obliques: from the side of the lower ribs down and forwards to the front of the abdomen.
    const Eigen::Vector3d ribs = sk.pelvis + 0.8 * (sk.chest - sk.pelvis);
    specs.push_back({p + "oblique", sweep(ribs, waist, (out * 1.0 + F * 0.15).normalized(),
                                          (F * 1.0 + out * 0.45 - U * 0.15).normalized(), 6)});

    // Spine: erector lines beside the back midline, pelvis to the upper back.
    specs.push_back(
        {p + "erector", sweep(sk.pelvis + 0.45 * (sk.chest - sk.pelvis), sk.chest + 0.2 * (sk.neck - sk.chest),
                              (-F + 0.3 * out).normalized(), (-F + 0.3 * out).normalized(), 7)});

    // Gluteal lines: from the sacrum down and out to the side of the hip (upper and lower fibres).
    specs.push_back({p + "gluteal_upper", fan(pelvis + 0.2 * (sk.chest - sk.pelvis), (-F + 0.4 * out).normalized(),
                                              (-F * 0.3 + out * 1.0 - U * 0.2).normalized(), 6)});
    specs.push_back({p + "gluteal_lower", fan(pelvis, (-F + 0.45 * out - 0.25 * U).normalized(),
                                              (-F * 0.5 + out * 1.0 - U * 0.35).normalized(), 6)});
    for (size_t i = firstOfSide; i < specs.size(); ++i) {
      specs[i].side = s;
      const std::string& n = specs[i].name;
      if (n.find("_arm_") != std::string::npos || n.find("_leg_") != std::string::npos ||
          n.find("hamstring") != std::string::npos)
        specs[i].maxDistance = kLimbReach;
    }
  }
  return specs;
}

// The first hit of the ray within tMax when it leaves the surface there (the ray starts inside the body: the hit
// face's outward normal points along the ray); none when it misses or first enters the surface from outside.
std::optional<RayHit> exitHit(const Body& surface, const FaceBvh& bvh, const Eigen::Vector3d& origin,
                              const Eigen::Vector3d& dir, double tMax) {
  std::optional<RayHit> hit = bvh.intersect(origin, dir, tMax);
  if (!hit || surface.faceNormals().row(hit->point.face).dot(dir) <= 0.0) return std::nullopt;
  return hit;
}

// A point well inside the body near `origin`. Joints estimated on a loaded body can lie outside a limb or just
// under its skin (a ray from there leaves the body at once, or enters it from outside): then step in from the
// closest surface point to the middle of the chord through the body along the inward normal. An origin at least
// kMinDepth inside is kept.
std::optional<Eigen::Vector3d> insidePoint(const Body& surface, const FaceBvh& bvh, const Eigen::Vector3d& origin) {
  const ClosestPoint cp = bvh.closestPoint(origin);
  if (cp.point.face < 0) return std::nullopt;
  const Eigen::Vector3d n = surface.faceNormals().row(cp.point.face).transpose();
  const double offset = (origin - cp.position).dot(n);
  if (offset < 0.0 && cp.distance >= kMinDepth) return origin;
  const Eigen::Vector3d start = cp.position - kInsideMargin * n;
  std::optional<RayHit> across = exitHit(surface, bvh, start, -n, kTorsoReach);
  if (!across) return std::nullopt;
  return 0.5 * (cp.position + across->position);
}

// The guide point of a ray: where it leaves the surface, cast from its origin when that is well inside the body,
// else from a point stepped inside near it (approximate joints on a loaded body). None when it misses.
std::optional<SurfacePoint> guidePoint(const Body& surface, const FaceBvh& bvh, const GuideRay& ray,
                                       double maxDistance) {
  const std::optional<Eigen::Vector3d> inside = insidePoint(surface, bvh, ray.origin);
  if (!inside) return std::nullopt;
  if (std::optional<RayHit> hit = exitHit(surface, bvh, *inside, ray.dir.normalized(), maxDistance)) return hit->point;
  return std::nullopt;
}

} // namespace

std::vector<std::string> defaultStreamlineNames() {
  std::vector<std::string> names = {"front_midline", "back_midline"};
  for (const LineSpec& s : lineSpecs(Anatomy{})) names.push_back(s.name);
  return names;
}

StrokeSet defaultStreamlines(const GarmentDomain& domain) {
  const Body& surface = domain.surface;
  const Anatomy& an = domain.anatomy;
  const FaceBvh bvh(surface);
  const SurfacePathTracer tracer(surface);
  StrokeSet set;
  set.symmetry = FieldSymmetry::Four;
  // The trunk midlines come with the anatomy (sagittal section of the torso).
  // Both end at the crotch, where they meet at an angle: stop them crotchClearance short of it.
  const Eigen::Vector3d crotch = an.landmarks.crotch.position;
  const double crotchClearance = 5.0;
  for (const SurfacePolyline* mid : {&an.frontMidline, &an.backMidline}) {
    SurfacePolyline kept;
    for (const FaceSegment& seg : *mid)
      if ((surface.position(seg.start()) - crotch).norm() > crotchClearance &&
          (surface.position(seg.end()) - crotch).norm() > crotchClearance)
        kept.push_back(seg);
    if (kept.empty())
      throw Error(surface.name() + ": default streamline " + std::string(mid == &an.frontMidline ? "front" : "back") +
                  "_midline: the anatomy's midline is empty");
    set.strokes.push_back(AnchorStroke{kept, 1.0});
  }
  const Eigen::Vector4d plane = an.sagittalPlane;
  for (const LineSpec& spec : lineSpecs(an)) {
    std::vector<SurfacePoint> points;
    for (const GuideRay& ray : spec.rays) {
      std::optional<SurfacePoint> p = guidePoint(surface, bvh, ray, spec.maxDistance);
      if (!p) continue;
      if (spec.side != 0.0 && spec.side * (plane.head<3>().dot(surface.position(*p)) + plane(3)) <= 0.0) continue;
      points.push_back(*p);
    }
    if (points.size() < 2)
      throw Error(surface.name() + ": default streamline " + spec.name +
                  ": fewer than two guide rays leave the surface on its side of the body");
    set.strokes.push_back(strokeFromPoints(tracer, points));
  }
  return set;
}

std::string defaultStreamlinesPath() {
  return std::string(STYLEVO_ASSET_DIR) + "/streamlines/default.json";
}

StrokeSet loadDefaultStreamlines(const GarmentDomain& domain) {
  const std::string path = defaultStreamlinesPath();
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    try {
      return readStrokes(path, domain.surface);
    } catch (const InputError&) {
      // Another body (or an outdated file): rebuild from this body's anatomy.
    }
  }
  return defaultStreamlines(domain);
}

} // namespace stylevo
