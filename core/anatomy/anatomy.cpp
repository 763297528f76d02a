#include "core/anatomy/anatomy.h"

#include "core/util/atomic_file.h"

#include "core/anatomy/anatomy_internal.h"
#include "core/mesh/bvh.h"
#include "core/util/error.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <map>

namespace stylevo {

namespace {

struct RegionInfo {
  Region r;
  RegionGroup g;
  Region mirror;
  const char* name;
};

const std::array<RegionInfo, kRegionCount>& regionTable() {
  static const std::array<RegionInfo, kRegionCount> t = {{
      {Region::Head, RegionGroup::Head, Region::Head, "head"},
      {Region::Neck, RegionGroup::Head, Region::Neck, "neck"},
      {Region::Chest, RegionGroup::UpperBody, Region::Chest, "chest"},
      {Region::Abdomen, RegionGroup::UpperBody, Region::Abdomen, "abdomen"},
      {Region::UpperBack, RegionGroup::UpperBody, Region::UpperBack, "upper_back"},
      {Region::LowerBack, RegionGroup::UpperBody, Region::LowerBack, "lower_back"},
      {Region::LeftShoulderCap, RegionGroup::UpperBody, Region::RightShoulderCap, "left_shoulder_cap"},
      {Region::RightShoulderCap, RegionGroup::UpperBody, Region::LeftShoulderCap, "right_shoulder_cap"},
      {Region::LeftUpperArm, RegionGroup::LeftArm, Region::RightUpperArm, "left_upper_arm"},
      {Region::LeftForearm, RegionGroup::LeftArm, Region::RightForearm, "left_forearm"},
      {Region::LeftHand, RegionGroup::Hands, Region::RightHand, "left_hand"},
      {Region::RightUpperArm, RegionGroup::RightArm, Region::LeftUpperArm, "right_upper_arm"},
      {Region::RightForearm, RegionGroup::RightArm, Region::LeftForearm, "right_forearm"},
      {Region::RightHand, RegionGroup::Hands, Region::LeftHand, "right_hand"},
      {Region::LeftThigh, RegionGroup::LeftLeg, Region::RightThigh, "left_thigh"},
      {Region::LeftLowerLeg, RegionGroup::LeftLeg, Region::RightLowerLeg, "left_lower_leg"},
      {Region::LeftFoot, RegionGroup::Feet, Region::RightFoot, "left_foot"},
      {Region::RightThigh, RegionGroup::RightLeg, Region::LeftThigh, "right_thigh"},
      {Region::RightLowerLeg, RegionGroup::RightLeg, Region::LeftLowerLeg, "right_lower_leg"},
      {Region::RightFoot, RegionGroup::Feet, Region::LeftFoot, "right_foot"},
  }};
  return t;
}

const RegionInfo& info(Region r) {
  return regionTable()[static_cast<size_t>(r)];
}

} // namespace

RegionGroup level2(Region r) {
  return info(r).g;
}
Region mirrorRegion(Region r) {
  return info(r).mirror;
}
bool outsideGarment(Region r) {
  RegionGroup g = level2(r);
  return g == RegionGroup::Head || g == RegionGroup::Hands || g == RegionGroup::Feet;
}
std::string regionName(Region r) {
  return info(r).name;
}
Region regionFromName(const std::string& name) {
  for (const auto& i : regionTable())
    if (name == i.name) return i.r;
  throw Error("region name '" + name + "' is unknown");
}
std::string regionGroupName(RegionGroup g) {
  static const char* names[] = {"upper_body", "left_arm", "right_arm", "left_leg",
                                "right_leg",  "head",     "hands",     "feet"};
  return names[static_cast<int>(g)];
}

const std::vector<std::string>& landmarkNames() {
  static const std::vector<std::string> n = {"crotch",      "left_armpit",   "right_armpit",   "neck_base",
                                             "neck_back",   "left_shoulder", "right_shoulder", "left_wrist",
                                             "right_wrist", "left_ankle",    "right_ankle"};
  return n;
}

namespace {
template <class L, class R>
R& byName(L& l, const std::string& name) {
  if (name == "crotch") return l.crotch;
  if (name == "left_armpit") return l.leftArmpit;
  if (name == "right_armpit") return l.rightArmpit;
  if (name == "neck_base") return l.neckBase;
  if (name == "neck_back") return l.neckBack;
  if (name == "left_shoulder") return l.leftShoulder;
  if (name == "right_shoulder") return l.rightShoulder;
  if (name == "left_wrist") return l.leftWrist;
  if (name == "right_wrist") return l.rightWrist;
  if (name == "left_ankle") return l.leftAnkle;
  if (name == "right_ankle") return l.rightAnkle;
  throw Error("landmark name '" + name + "' is unknown");
}
} // namespace

Landmark& landmarkByName(Landmarks& l, const std::string& name) {
  return byName<Landmarks, Landmark>(l, name);
}
const Landmark& landmarkByName(const Landmarks& l, const std::string& name) {
  return byName<const Landmarks, const Landmark>(l, name);
}

std::string cutName(CutName c) {
  static const char* names[] = {"neck",
                                "left_wrist",
                                "right_wrist",
                                "left_ankle",
                                "right_ankle",
                                "left_short_sleeve",
                                "right_short_sleeve",
                                "left_short_leg",
                                "right_short_leg",
                                "waist",
                                "hip_bottom"};
  return names[static_cast<int>(c)];
}

int landmarkIndex(const std::string& name) {
  const auto& n = landmarkNames();
  const auto it = std::find(n.begin(), n.end(), name);
  if (it == n.end()) throw Error("landmark name '" + name + "' is unknown");
  return static_cast<int>(it - n.begin());
}

PartialLandmarks PartialLandmarks::of(const Landmarks& l) {
  PartialLandmarks p;
  for (const auto& n : landmarkNames()) p[n] = landmarkByName(l, n);
  return p;
}

int PartialLandmarks::count() const {
  return static_cast<int>(std::count_if(at.begin(), at.end(), [](const auto& x) { return x.has_value(); }));
}

Landmarks PartialLandmarks::full() const {
  Landmarks l;
  std::string missing;
  for (const auto& n : landmarkNames()) {
    if (const auto& x = (*this)[n])
      landmarkByName(l, n) = *x;
    else
      missing += (missing.empty() ? "" : ", ") + n;
  }
  if (!missing.empty()) throw Error("landmarks missing: " + missing);
  return l;
}

void PartialLandmarks::update(const PartialLandmarks& other) {
  for (size_t i = 0; i < at.size(); ++i)
    if (other.at[i]) at[i] = other.at[i];
}

std::string landmarkSourceName(LandmarkSource s) {
  switch (s) {
  case LandmarkSource::Given:
    return "given";
  case LandmarkSource::Detected:
    return "detected";
  case LandmarkSource::Missing:
    return "missing";
  case LandmarkSource::Implausible:
    return "implausible";
  }
  return "missing";
}

const CutLoop& Anatomy::cut(CutName c) const {
  for (const auto& x : cuts)
    if (x.name == c) return x;
  throw Error("anatomy: no cut '" + cutName(c) + "'");
}

nlohmann::json landmarksToJson(const Landmarks& l) {
  nlohmann::json j;
  j["units"] = "cm";
  nlohmann::json lm = nlohmann::json::object();
  for (const auto& n : landmarkNames()) {
    const Eigen::Vector3d& p = landmarkByName(l, n).position;
    lm[n] = {p.x(), p.y(), p.z()};
  }
  j["landmarks"] = lm;
  return j;
}

namespace {

// One landmark's point of a landmarks JSON.
Eigen::Vector3d landmarkPointFromJson(const nlohmann::json& v, const std::string& n, const std::string& source) {
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    throw InputError(source, "landmark '" + n + "' must be an array of three numbers (cm)");
  Eigen::Vector3d p(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  if (!p.allFinite()) throw InputError(source, "landmark '" + n + "' is not finite");
  return p;
}

const nlohmann::json& landmarksObject(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("landmarks") || !j["landmarks"].is_object())
    throw InputError(source, "expected an object with a \"landmarks\" object");
  return j["landmarks"];
}

nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path, "cannot open landmarks file");
  nlohmann::json j;
  try {
    f >> j;
  } catch (const std::exception& e) {
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
  return j;
}

} // namespace

Landmarks landmarksFromJson(const nlohmann::json& j, const Body& body, const std::string& source) {
  const auto& lm = landmarksObject(j, source);
  for (const auto& n : landmarkNames())
    if (!lm.contains(n)) throw InputError(source, "landmark '" + n + "' is missing");
  return partialLandmarksFromJson(j, body, source).full();
}

std::map<std::string, Eigen::Vector3d> landmarkPositionsFromJson(const nlohmann::json& j, const std::string& source) {
  const auto& lm = landmarksObject(j, source);
  const auto& names = landmarkNames();
  std::map<std::string, Eigen::Vector3d> out;
  for (auto it = lm.begin(); it != lm.end(); ++it) {
    if (std::find(names.begin(), names.end(), it.key()) == names.end())
      throw InputError(source, "landmark '" + it.key() + "' is unknown");
    out[it.key()] = landmarkPointFromJson(it.value(), it.key(), source);
  }
  return out;
}

std::map<std::string, Eigen::Vector3d> readLandmarkPositions(const std::string& path) {
  return landmarkPositionsFromJson(readJsonFile(path), path);
}

PartialLandmarks projectLandmarks(const std::map<std::string, Eigen::Vector3d>& positions, const Body& body,
                                  const std::string& source) {
  FaceBvh bvh(body);
  PartialLandmarks out;
  for (const auto& [n, p] : positions) {
    landmarkIndex(n); // throws for an unknown name
    ClosestPoint c = bvh.closestPoint(p);
    if (!c.point.valid()) throw InputError(source, "landmark '" + n + "' cannot be projected onto the body");
    Landmark l;
    l.point = c.point;
    l.position = c.position;
    out[n] = l;
  }
  return out;
}

PartialLandmarks partialLandmarksFromJson(const nlohmann::json& j, const Body& body, const std::string& source) {
  return projectLandmarks(landmarkPositionsFromJson(j, source), body, source);
}

nlohmann::json landmarksToJson(const PartialLandmarks& l) {
  nlohmann::json j;
  j["units"] = "cm";
  nlohmann::json lm = nlohmann::json::object();
  for (const auto& n : landmarkNames())
    if (const auto& x = l[n]) lm[n] = {x->position.x(), x->position.y(), x->position.z()};
  j["landmarks"] = lm;
  return j;
}

void writeLandmarksJson(const std::string& path, const PartialLandmarks& l) {
  writeFileAtomically(path, landmarksToJson(l).dump(2) + "\n");
}

PartialLandmarks readPartialLandmarksJson(const std::string& path, const Body& body) {
  return partialLandmarksFromJson(readJsonFile(path), body, path);
}

void writeLandmarksJson(const std::string& path, const Landmarks& l) {
  writeFileAtomically(path, landmarksToJson(l).dump(2) + "\n");
}

Landmarks readLandmarksJson(const std::string& path, const Body& body) {
  return landmarksFromJson(readJsonFile(path), body, path);
}

} // namespace stylevo
