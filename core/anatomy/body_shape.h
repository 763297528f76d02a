#pragma once
// Internal to core/anatomy: the implicit body the generator polygonises. A skeleton of segments, each with a
// smooth elliptical (superelliptical) cross-section profile along it and ellipsoidal end caps; the body is the
// smooth-min blend of them. Canonical frame: Y up, front +Z, left +X, feet at y = 0, cm. Mirror-symmetric:
// only the left limbs are stored; the right ones are the left ones evaluated at the mirrored point.
#include "core/anatomy/anatomy.h"
#include "core/anatomy/body_measurements.h"

#include <Eigen/Dense>
#include <array>
#include <vector>

namespace stylevo::anatomy_detail {

// A profile key along a segment: t in [0,1], half-width a (along e1), depths bPos/bNeg (along +e2 / -e2),
// e2 offset of the section centre, superellipse exponent.
struct ProfileKey {
  double t = 0, a = 1, bPos = 1, bNeg = 1, off = 0, p = 2;
};

struct Segment {
  Eigen::Vector3d A = Eigen::Vector3d::Zero(), B = Eigen::Vector3d::UnitY();
  Eigen::Vector3d e2hint = Eigen::Vector3d::UnitZ(); // e2 = hint orthogonalised against the axis
  std::vector<ProfileKey> keys;                      // sorted by t; smoothstep interpolation between keys
  double capA = 1, capB = 1;                         // ellipsoidal cap lengths beyond A and B
  // derived (finish())
  Eigen::Vector3d axis, e1, e2;
  double length = 1;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(); // bounding sphere
  double bound = 1;
  void finish();
  ProfileKey profile(double t) const;
};

// Local coordinates of a point relative to a segment (reproducible on a reshaped segment).
struct SegmentCoords {
  double t = 0;  // unclamped axial parameter
  double su = 0; // u / a
  double sv = 0; // (v - off) / b (b = bPos or bNeg by sign)
  double sw = 0; // axial overshoot / cap length
};

// Primitive ids. Limb ids are the left ones; a "far" (right) use is flagged separately.
enum Prim : int {
  PTorso,
  PNeck,
  PHead,
  PGirdle,
  PBust,
  PDeltoid,
  PUpperArm,
  PForearm,
  PHand,
  PThigh,
  PShin,
  PFoot,
  PCount
};

struct ShapeParams {
  std::array<Segment, PCount> seg;
  std::array<double, 7> torsoTargets{}; // requested tape girth at each torso key (before correction)
  Skeleton skeleton;                    // joint centres (canonical frame)
  double height = 175;
};

// Initial shape for the measurements (before girth correction); `corr` scales the torso key girths
// (crotchBase, hip, waist, underbust, chest, armpit, top), the thigh and neck radii and lengths.
struct ShapeCorrection {
  std::array<double, 7> torso{{1, 1, 1, 1, 1, 1, 1}};
  double thigh = 1, neck = 1;
  double shoulderX = 0;   // cm added to the shoulder joint x
  double armScale = 1;    // arm segment lengths
  double crotchShift = 0; // cm added to the crotch/hip height
};
ShapeParams makeShape(const BodyMeasurements& m, const ShapeCorrection& c);

// Torso key heights (same order as ShapeCorrection::torso).
std::array<double, 7> torsoKeyHeights(const ShapeParams& s);

// Signed distance-like function (negative inside) of the whole body; exactly mirror-symmetric in x.
// `parts` (kTrunk | kArms | kLegs) leaves parts out: the girth fit measures the torso's, neck's and legs' own
// sections, which must not jump (or run away) when an arm, leg or the shoulder girdle starts touching them. kLegs
// alone is both legs; kTorsoOnly is the torso with the bust; any other combination includes the trunk (torso,
// bust, shoulder girdle, neck, head).
enum BodyParts : int { kTrunk = 1, kArms = 2, kLegs = 4, kAllParts = 7, kTorsoOnly = 8 };
double bodyField(const ShapeParams& s, const Eigen::Vector3d& p, int parts = kAllParts);
// Field of one primitive (left version) at p.
double primField(const ShapeParams& s, int prim, const Eigen::Vector3d& p);
Eigen::Vector3d fieldGradient(const ShapeParams& s, const Eigen::Vector3d& p, double h = 0.02);
// Newton steps onto the zero set.
Eigen::Vector3d projectToSurface(const ShapeParams& s, Eigen::Vector3d p, int iterations = 3);
// The same with forward differences (4 field evaluations a step instead of 7), stopping once |field| < tolerance:
// for moving an already-close point (generate()); the template build keeps projectToSurface.
Eigen::Vector3d projectToSurfaceFast(const ShapeParams& s, Eigen::Vector3d p, double tolerance, int iterations = 4);

SegmentCoords segmentCoords(const Segment& g, const Eigen::Vector3d& p);
Eigen::Vector3d segmentPoint(const Segment& g, const SegmentCoords& c);

// Tape girth of the implicit body's horizontal section at height y around centre (x, z) (first exit along rays).
double implicitGirth(const ShapeParams& s, const Eigen::Vector3d& centre, int rays = 180, int parts = kAllParts);

} // namespace stylevo::anatomy_detail
