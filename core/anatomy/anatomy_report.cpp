#include "core/anatomy/anatomy_report.h"

#include "core/anatomy/anatomy_internal.h"
#include "core/anatomy/landmark_check.h"
#include "core/mesh/surface_path.h"
#include "core/util/error.h"

#include <iomanip>
#include <map>

namespace stylevo {

using namespace anatomy_detail;

namespace {} // namespace

BodyMeasurements measureBody(const Body& body, const Anatomy& anatomy) {
  Frame f = frameOf(anatomy);
  Eigen::MatrixX3d Q = canonicalPositions(body.positions(), f);
  auto to = [&](const Eigen::Vector3d& p) { return f.toCanonical(p); };
  Landmarks l = transformLandmarks(anatomy.landmarks, to);
  Skeleton s = transformSkeleton(anatomy.skeleton, to);
  MeshArrays m{&Q, &body.faces(), &body.faceAdjacency()};
  BodyMeasurements out = measureCanonical(m, l, s);
  // a body without head or feet: its standing height is the stature estimated for it, not its extent
  if (anatomy.stature > 0) out.height = anatomy.stature;
  return out;
}

double tapeGirth(const Body& body, const Eigen::Vector3d& up, const Eigen::Vector3d& point) {
  MeshArrays m{&body.positions(), &body.faces(), &body.faceAdjacency()};
  Eigen::Vector3d n = up.normalized();
  std::vector<SliceLoop> loops = slice(m, n, n.dot(point));
  int i = loopAround(loops, n, point);
  return i < 0 ? 0.0 : hullPerimeter(loops[static_cast<size_t>(i)].points, n);
}

nlohmann::json anatomyReportJson(const Body& body, const Anatomy& anatomy) {
  nlohmann::json j;
  BodyMeasurements m = measureBody(body, anatomy);
  j["measurements"] = {{"height", m.height},
                       {"chest", m.chest},
                       {"waist", m.waist},
                       {"hip", m.hip},
                       {"thigh", m.thigh},
                       {"neck", m.neck},
                       {"shoulder_width", m.shoulderWidth},
                       {"arm_length", m.armLength},
                       {"inseam", m.inseam}};
  j["landmarks"] = landmarksToJson(anatomy.landmarks)["landmarks"];
  j["landmark_checks"] = landmarkChecksJson(checkLandmarks(body, anatomy));
  std::map<std::string, double> areas;
  if (anatomy.vertexRegion.size() == static_cast<size_t>(body.numVertices()))
    for (int v = 0; v < body.numVertices(); ++v)
      areas[regionName(anatomy.vertexRegion[static_cast<size_t>(v)])] += body.vertexAreas()[v];
  j["region_areas_cm2"] = areas;
  j["shoulder_width_cm"] = anatomy.shoulderWidth;
  // the height estimated (a body without head or feet: Anatomy::stature) rather than measured
  j["height_estimated"] = anatomy.stature > 0;
  const auto& sp = anatomy.sagittalPlane;
  j["sagittal_plane"] = {sp[0], sp[1], sp[2], sp[3]};
  auto len = [&](const SurfacePolyline& l) {
    double s = 0;
    for (const auto& seg : l) s += (body.position(seg.end()) - body.position(seg.start())).norm();
    return s;
  };
  j["midline_length_cm"] = {{"front", len(anatomy.frontMidline)}, {"back", len(anatomy.backMidline)}};
  j["frame"] = {{"up", {anatomy.up.x(), anatomy.up.y(), anatomy.up.z()}},
                {"front", {anatomy.front.x(), anatomy.front.y(), anatomy.front.z()}},
                {"left", {anatomy.left.x(), anatomy.left.y(), anatomy.left.z()}}};
  return j;
}

void printAnatomyReport(std::ostream& out, const Body& body, const Anatomy& anatomy) {
  nlohmann::json j = anatomyReportJson(body, anatomy);
  out << std::fixed << std::setprecision(1);
  out << "measurements (cm):\n";
  for (const char* k : {"height", "chest", "waist", "hip", "thigh", "neck", "shoulder_width", "arm_length", "inseam"})
    out << "  " << std::left << std::setw(16) << k << std::right << std::setw(8) << j["measurements"][k].get<double>()
        << "\n";
  out << "landmarks (cm, confidence):\n";
  for (const auto& n : landmarkNames()) {
    const auto& p = j["landmarks"][n];
    const auto& c = j["landmark_checks"][n];
    out << "  " << std::left << std::setw(16) << n << std::right << std::setw(8) << p[0].get<double>() << std::setw(8)
        << p[1].get<double>() << std::setw(8) << p[2].get<double>() << std::setprecision(2) << std::setw(7)
        << c["confidence"].get<double>() << std::setprecision(1);
    if (!c["plausible"].get<bool>()) out << "  implausible: " << c["fault"].get<std::string>();
    out << "\n";
  }
  out << "region areas (cm^2):\n";
  for (auto& [k, v] : j["region_areas_cm2"].items())
    out << "  " << std::left << std::setw(20) << k << std::right << std::setw(9) << v.get<double>() << "\n";
  out << "shoulder width D_s: " << anatomy.shoulderWidth << " cm\n";
  out << "midlines: front " << j["midline_length_cm"]["front"].get<double>() << " cm, back "
      << j["midline_length_cm"]["back"].get<double>() << " cm\n";
}

} // namespace stylevo
