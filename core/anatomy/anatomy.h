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
#include <array>
#include <map>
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
constexpr int kLandmarkCount = 11;
int landmarkIndex(const std::string& name); // position in landmarkNames(); throws Error for unknown names

// Landmarks of which some may be unknown: the ones placed by hand so far in the app, a partial landmarks JSON.
// Indexed in landmarkNames() order.
struct PartialLandmarks {
  std::array<std::optional<Landmark>, kLandmarkCount> at;

  PartialLandmarks() = default;
  static PartialLandmarks of(const Landmarks& l); // all known
  std::optional<Landmark>& operator[](const std::string& name) { return at[static_cast<size_t>(landmarkIndex(name))]; }
  const std::optional<Landmark>& operator[](const std::string& name) const {
    return at[static_cast<size_t>(landmarkIndex(name))];
  }
  int count() const; // how many are known
  bool complete() const { return count() == kLandmarkCount; }
  bool empty() const { return count() == 0; }
  // The full set; throws Error naming the unknown ones.
  Landmarks full() const;
  // The known ones of `other` replace these.
  void update(const PartialLandmarks& other);
};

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
  double floor = 0.0; // the floor the body stands on (up . x): the lowest point, or below it by the feet's height
                      // when the body comes without feet (cut off at the ankles)
  // The standing height, cm: the body's extent along up, plus what it comes without (a head cut off at the neck,
  // feet at the ankles) estimated from adult proportions. 0 = the extent (generated bodies).
  double stature = 0.0;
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
  // Up axis in body coordinates; unset = detect by the loader's rule (normalize.h, chooseUpAxis): the longest
  // bounding-box axis, unless another extent is within 40 % of it (a T-pose span), then the axis whose two ends are
  // cut differently (two legs against one head/trunk); the bottom is the end cut into two pieces. Throws Error naming
  // "orientation" when nothing decides.
  std::optional<Eigen::Vector3d> up;
  // Facing direction; unset = detect: the feet point forward; without feet (or when they do not tell), the calves
  // bulge behind the thighs and the head (face, chin) lies ahead of the neck.
  std::optional<Eigen::Vector3d> front;
  // Given landmarks (a landmarks JSON, placed by hand in the app's Anatomy panel): used instead of detecting them, and
  // guiding the detection of the others (the crotch and armpit heights, the wrist section of the arm); the rest are
  // detected. All given: nothing is detected. They also orient the body when up / front are unset: up from the crotch
  // to a neck point, the front from the neck back to the neck base or from a right landmark to its left one (a body
  // whose shape does not tell its orientation is completed by placing those).
  PartialLandmarks landmarks;
  int icpIterations = 5; // sagittal plane refinement steps (reflect, closest point, refit)
  // Check every landmark (detected or given) against the body's height (landmark_check.h) and throw an Error naming
  // the implausible ones instead of using them. false: use them as they are (a caller that reports the checks).
  bool checkPlausibility = true;
};

// Where each landmark of a body came from, or why there is none.
enum class LandmarkSource {
  Given,       // options.landmarks (a file, placed by hand)
  Detected,    // found on the body
  Missing,     // not given, and detection failed (fault says why)
  Implausible, // given or found, but outside its plausibility range (fault says why; not used)
};
std::string landmarkSourceName(LandmarkSource s); // "given", "detected", "missing", "implausible"

struct LandmarkStatus {
  std::string name; // a landmarkNames() entry
  LandmarkSource source = LandmarkSource::Missing;
  bool given = false;               // it came from options.landmarks (also when implausible)
  std::optional<Landmark> landmark; // given or found (also when implausible: where it is)
  std::string fault;                // Missing: why detection failed; Implausible: the check's fault
  double confidence = 0.0;          // the plausibility check's (landmark_check.h); 0 when missing or implausible
};

// The landmark stage of detectAnatomy on its own: the frame, the skeleton estimate and every landmark's status.
// Never throws for a body it cannot read: a failure of the frame or the skeleton leaves the landmarks that were not
// given Missing with that error.
struct LandmarkSearch {
  Anatomy frame;                      // up / front / left / floor (and the usable landmarks), when frameError is empty
  std::optional<Skeleton> skeleton;   // the skeleton estimate (body coordinates), when it could be made
  std::vector<LandmarkStatus> status; // landmarkNames() order
  std::string error;                  // the frame or skeleton failure, "" when none

  // Given or detected, and plausible (or not checked).
  PartialLandmarks usable() const;
  bool complete() const { return usable().complete(); }
  // "left_wrist: no narrowing of the arm before the hand; implausible landmarks, not used: ..." for the unusable ones.
  std::string faults() const;
};
LandmarkSearch searchLandmarks(const Body& body, const AnatomyOptions& options = {});

// Anatomy of a loaded body in a standing A- or T-pose: orientation, landmarks by slicing (those not given), regions,
// trunk line, D_s, the left<->right map (reflect across the fitted sagittal plane, closest point). The body may come
// open or capped where a part was left off: at the neck (no head), the wrists (no hands), the ankles (no feet). The
// slices then run on it with its holes capped, the stature and floor are estimated from adult proportions
// (Anatomy::stature), and the neck points, wrists and ankles are taken 1 cm inside those ends, so that the cuts run
// round the body. Throws Error naming the landmark and why when detection fails (e.g. "crotch: no height where the
// legs split into two components") or when a landmark is implausible for the body's height (checkLandmarks, unless
// options.checkPlausibility is off).
Anatomy detectAnatomy(const Body& body, const AnatomyOptions& options = {});
// The same from a search already made (searchLandmarks with the same body and options).
Anatomy completeSearch(const Body& body, const LandmarkSearch& search, int icpIterations = 5);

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
// The same with landmarks left out (the others are detected): only the known ones are written; reading accepts any
// subset of the names (an unknown name or a bad point is an InputError naming it).
nlohmann::json landmarksToJson(const PartialLandmarks& l);
PartialLandmarks partialLandmarksFromJson(const nlohmann::json& j, const Body& body,
                                          const std::string& source = "landmarks json");
void writeLandmarksJson(const std::string& path, const PartialLandmarks& l);
PartialLandmarks readPartialLandmarksJson(const std::string& path, const Body& body);
// The points of a landmarks JSON as written (cm, body coordinates, not projected); any subset of the names.
std::map<std::string, Eigen::Vector3d> landmarkPositionsFromJson(const nlohmann::json& j,
                                                                 const std::string& source = "landmarks json");
std::map<std::string, Eigen::Vector3d> readLandmarkPositions(const std::string& path);
// Points onto the body (closest point), e.g. landmarks placed by hand; InputError(source, ...) when one cannot be.
PartialLandmarks projectLandmarks(const std::map<std::string, Eigen::Vector3d>& positions, const Body& body,
                                  const std::string& source);

} // namespace stylevo
