#pragma once
// A size chart: named sizes (S, M, L, XL, ...) with the body measurements of each, for a size run of a design (the
// design on the generated body at every size). The default chart grades the preset's own measurements (size M) by
// one step per size: height 4, chest 5, waist 5, hip 4, thigh 2, neck 1.5, shoulder width 1.2, arm length 1.5,
// inseam 1.5 cm — the order of the steps of the wetsuit makers' published charts (chest and waist about 5 cm a size,
// height 3–5 cm). A designer's own chart is a JSON file:
//   {"format": "stylevo-size-chart", "version": 1, "preset": "male",
//    "sizes": [{"name": "S", "height": 171, "chest": 95, "waist": 81, "hip": 96, "thigh": 54, "neck": 37.5,
//               "shoulder_width": 37.3, "arm_length": 54.5, "inseam": 78.5}, ...]}
// Every size is validated (validateMeasurements) on reading; a bad file is an InputError naming the file and fault.
#include "core/anatomy/body_measurements.h"

#include <string>
#include <vector>

namespace stylevo {

struct SizeChart {
  BodyPreset preset = BodyPreset::Male;
  struct Size {
    std::string name;
    BodyMeasurements measurements;
  };
  std::vector<Size> sizes;
};

// S, M, L, XL graded from presetMeasurements(preset) (M is the preset itself).
SizeChart defaultSizeChart(BodyPreset preset);
SizeChart readSizeChart(const std::string& path);
void writeSizeChart(const std::string& path, const SizeChart& chart); // atomically; throws Error naming the path
SizeChart sizeChartFromJson(const std::string& json, const std::string& source);
std::string sizeChartToJson(const SizeChart& chart);

// The measurements by their snake_case names, in a fixed order (height, chest, waist, hip, thigh, neck,
// shoulder_width, arm_length, inseam): for files, command lines and tables.
struct MeasurementName {
  const char* name;
  double BodyMeasurements::*member;
};
const std::vector<MeasurementName>& measurementNames();

} // namespace stylevo
