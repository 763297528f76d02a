#pragma once
// Body knowledge the paper's operators need: landmarks, the region hierarchy (crossover, §4.1), the sagittal
// plane, the central vertical trunk line and shoulder width D_s (patch erosion, Eq. 3), the left<->right map
// (symmetrisation, §4.3), and the cut loops the garment domains are cut along.
//
// Frame: a generated body is Y up, facing +Z, its left at +X, feet at y = 0, centimetres. A loaded body may be
// in any orientation: Anatomy::up/front/left give its frame in body coordinates (left = up x front).
#include "core/mesh/body.h"
#include "core/mesh/face_segment.h"
#include "core/mesh/surface_point.h"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace stylevo {

// Level 3 regions (one per vertex). Level 2 groups them (level2()); level 1 is the whole body.
enum class Region {
  Head,
  Neck, // above the neck base; outside every garment
  Chest,
  Abdomen,
  UpperBack,
  LowerBack,
  LeftShoulderCap,
  RightShoulderCap,
  LeftUpperArm,
  LeftForearm,
  LeftHand,
  RightUpperArm,
  RightForearm,
  RightHand,
  LeftThigh,
  LeftLowerLeg,
  LeftFoot,
  RightThigh,
  RightLowerLeg,
  RightFoot,
};
constexpr int kRegionCount = 20;

enum class RegionGroup { UpperBody, LeftArm, RightArm, LeftLeg, RightLeg, Head, Hands, Feet };
constexpr int kRegionGroupCount = 8;

RegionGroup level2(Region r);
// The region's left<->right image (Chest -> Chest, LeftThigh -> RightThigh, ...).
Region mirrorRegion(Region r);
// Head, neck, hands and feet are outside every garment.
bool outsideGarment(Region r);
// "chest", "left_upper_arm", ...; regionFromName throws Error for an unknown name.
std::string regionName(Region r);
Region regionFromName(const std::string& name);
std::string regionGroupName(RegionGroup g);

struct Landmark {
  Eigen::Vector3d position = Eigen::Vector3d::Zero(); // on the surface (position of `point`)
  SurfacePoint point;                                 // face + barycentric coordinates on the body
};

struct Landmarks {
  Landmark crotch;                      // lowest point of the torso between the legs, on the midline
  Landmark leftArmpit, rightArmpit;     // apex of the armpit (highest point of the arm-torso gap)
  Landmark neckBase;                    // front neck point (jugular notch), on the front midline
  Landmark neckBack;                    // back neck point (cervicale), on the back midline
  Landmark leftShoulder, rightShoulder; // shoulder points (acromion): top-outer point of the shoulder
  Landmark leftWrist, rightWrist;       // back of the wrist, on the wrist cut loop
  Landmark leftAnkle, rightAnkle;       // outer ankle, on the ankle cut loop
};

// Names in the JSON/report order: "crotch", "left_armpit", ..., "right_ankle".
const std::vector<std::string>& landmarkNames();
Landmark& landmarkByName(Landmarks& l, const std::string& name);             // throws Error for unknown names
const Landmark& landmarkByName(const Landmarks& l, const std::string& name); // throws Error for unknown names

// Internal joint centres (inside the body), from which limb axes and cut planes are built.
struct Skeleton {
  Eigen::Vector3d pelvis = Eigen::Vector3d::Zero(), chest = Eigen::Vector3d::Zero(), neck = Eigen::Vector3d::Zero(),
                  head = Eigen::Vector3d::Zero();
  Eigen::Vector3d leftShoulder = Eigen::Vector3d::Zero(), leftElbow = Eigen::Vector3d::Zero(),
                  leftWrist = Eigen::Vector3d::Zero(), leftHandTip = Eigen::Vector3d::Zero();
  Eigen::Vector3d rightShoulder = Eigen::Vector3d::Zero(), rightElbow = Eigen::Vector3d::Zero(),
                  rightWrist = Eigen::Vector3d::Zero(), rightHandTip = Eigen::Vector3d::Zero();
  Eigen::Vector3d leftHip = Eigen::Vector3d::Zero(), leftKnee = Eigen::Vector3d::Zero(),
                  leftAnkle = Eigen::Vector3d::Zero(), leftToe = Eigen::Vector3d::Zero();
  Eigen::Vector3d rightHip = Eigen::Vector3d::Zero(), rightKnee = Eigen::Vector3d::Zero(),
                  rightAnkle = Eigen::Vector3d::Zero(), rightToe = Eigen::Vector3d::Zero();
};

// The loops garment domains are cut along.
enum class CutName {
  Neck,
  LeftWrist,
  RightWrist,
  LeftAnkle,
  RightAnkle,
  LeftShortSleeve, // mid upper arm (shorty)
  RightShortSleeve,
  LeftShortLeg, // mid thigh (shorty)
  RightShortLeg,
  Waist,     // top of the leggings
  HipBottom, // bottom of the rash-guard
};
constexpr int kCutCount = 11;
std::string cutName(CutName c);

struct CutLoop {
  CutName name = CutName::Neck;
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  // n.x + d = 0, n unit, pointing to the garment side
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero(); // a point inside the limb/torso the loop goes round
  // Body vertices forming the loop in order when it runs along mesh edges (generated bodies: the template is
  // built with these loops as edge loops, so they survive any measurements). Empty for loaded bodies: the
  // domain is then cut along plane (restricted to the loop around anchor), splitting faces.
  std::vector<int> edgeLoop;
};

struct Anatomy {
  Eigen::Vector3d up = Eigen::Vector3d::UnitY(), front = Eigen::Vector3d::UnitZ(), left = Eigen::Vector3d::UnitX();
  double floor = 0.0; // min of up . x over the body
  Landmarks landmarks;
  Skeleton skeleton;
  std::vector<Region> vertexRegion; // #V level 3 labels
  // n.x + d = 0, n unit pointing to the body's left. Generated bodies: x = 0.
  Eigen::Vector4d sagittalPlane = Eigen::Vector4d(1, 0, 0, 0);
  // Central vertical trunk line on the surface: neck base -> crotch down the front, neck back -> crotch down
  // the back (sagittal plane section of the torso).
  SurfacePolyline frontMidline, backMidline;
  double shoulderWidth = 0.0; // D_s, cm: distance between the shoulder points
  // Per vertex: the surface point that mirrors it (left<->right). Generated bodies: exact (mirrorVertex).
  std::vector<SurfacePoint> mirror;
  std::vector<int> mirrorVertex; // #V exact mirror vertex, or empty when the map is not vertex-exact
  std::vector<CutLoop> cuts;     // all kCutCount cuts, in CutName order
  const CutLoop& cut(CutName c) const;
};

struct AnatomyOptions {
  // Up axis in body coordinates; unset = detect: the longest bounding-box axis, unless another extent is within
  // 20 % of it (a T-pose span), then the axis whose two ends slice differently (two legs against one head/trunk);
  // the bottom is the end cut into two pieces. Throws Error naming "orientation" when nothing decides.
  std::optional<Eigen::Vector3d> up;
  // Facing direction; unset = detect (the feet point forward).
  std::optional<Eigen::Vector3d> front;
  // Use these landmarks instead of detecting them (from readLandmarksJson; manual override in the app).
  std::optional<Landmarks> landmarks;
  int icpIterations = 5; // sagittal plane refinement steps (reflect, closest point, refit)
  // Check every landmark (detected or given) against the body's height (landmark_check.h) and throw an Error naming
  // the implausible ones instead of using them. false: use them as they are (a caller that reports the checks).
  bool checkPlausibility = true;
};

// Anatomy of a loaded body in a standing A- or T-pose: orientation, landmarks by slicing, regions, trunk line,
// D_s, the left<->right map (reflect across the fitted sagittal plane, closest point). Throws Error naming the
// landmark and why when detection fails (e.g. "crotch: no height where the legs split into two components") or
// when a landmark is implausible for the body's height (checkLandmarks, unless options.checkPlausibility is off).
Anatomy detectAnatomy(const Body& body, const AnatomyOptions& options = {});

// Everything but the landmarks: regions, cuts, midlines, D_s, mirror, from given landmarks and frame (used by
// detectAnatomy after landmark detection, and for manual landmarks). `anatomy` holds up/front/left/floor and
// landmarks on entry.
void completeAnatomy(const Body& body, Anatomy& anatomy, int icpIterations = 5);

// Landmarks JSON: {"units":"cm","landmarks":{"crotch":[x,y,z],...}}; reading projects each point onto the body
// (closest point). Throws InputError(path or "landmarks json", fault) naming the missing/bad landmark.
nlohmann::json landmarksToJson(const Landmarks& l);
Landmarks landmarksFromJson(const nlohmann::json& j, const Body& body, const std::string& source = "landmarks json");
void writeLandmarksJson(const std::string& path, const Landmarks& l);
Landmarks readLandmarksJson(const std::string& path, const Body& body);

} // namespace stylevo
