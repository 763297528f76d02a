#pragma once
// Measurements measured on a body (generated or loaded), and the report `stylevo-cli body info` shows.
#include "core/anatomy/anatomy.h"
#include "core/anatomy/body_measurements.h"
#include "core/mesh/body.h"

#include <nlohmann/json.hpp>
#include <ostream>

namespace stylevo {

// Measure with the definitions in body_measurements.h (preset field left as the default); the height of a body without
// head or feet is its estimated stature (Anatomy::stature). Throws Error naming the measurement when its slice cannot
// be found.
BodyMeasurements measureBody(const Body& body, const Anatomy& anatomy);

// Tape girth: the convex-hull length of the slice loop of `body` by the plane through `point` perpendicular to
// `up` that passes closest to `point` (within the loop's plane projection), cm. 0 when there is no loop.
double tapeGirth(const Body& body, const Eigen::Vector3d& up, const Eigen::Vector3d& point);

// {"measurements":{...cm},"landmarks":{"crotch":[x,y,z],...},"landmark_checks":{"crotch":{"confidence":..,
//  "plausible":true},...} (landmark_check.h),"region_areas_cm2":{"chest":...},
//  "shoulder_width_cm":D_s,"sagittal_plane":[nx,ny,nz,d],"midline_length_cm":{"front":..,"back":..}}
nlohmann::json anatomyReportJson(const Body& body, const Anatomy& anatomy);
// Human-readable version of the same.
void printAnatomyReport(std::ostream& out, const Body& body, const Anatomy& anatomy);

} // namespace stylevo
