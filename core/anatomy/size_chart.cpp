#include "core/anatomy/size_chart.h"

#include "core/util/atomic_file.h"
#include "core/util/error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iterator>

namespace stylevo {

namespace {

// One grading step per measurement (see the header), cm.
double gradeStep(double BodyMeasurements::*member) {
  if (member == &BodyMeasurements::height) return 4.0;
  if (member == &BodyMeasurements::chest || member == &BodyMeasurements::waist) return 5.0;
  if (member == &BodyMeasurements::hip) return 4.0;
  if (member == &BodyMeasurements::thigh) return 2.0;
  if (member == &BodyMeasurements::neck || member == &BodyMeasurements::armLength ||
      member == &BodyMeasurements::inseam)
    return 1.5;
  return 1.2; // shoulder width
}

} // namespace

const std::vector<MeasurementName>& measurementNames() {
  static const std::vector<MeasurementName> names = {
      {"height", &BodyMeasurements::height},
      {"chest", &BodyMeasurements::chest},
      {"waist", &BodyMeasurements::waist},
      {"hip", &BodyMeasurements::hip},
      {"thigh", &BodyMeasurements::thigh},
      {"neck", &BodyMeasurements::neck},
      {"shoulder_width", &BodyMeasurements::shoulderWidth},
      {"arm_length", &BodyMeasurements::armLength},
      {"inseam", &BodyMeasurements::inseam},
  };
  return names;
}

SizeChart defaultSizeChart(BodyPreset preset) {
  SizeChart chart;
  chart.preset = preset;
  const BodyMeasurements m = presetMeasurements(preset);
  const std::pair<const char*, int> sizes[] = {{"S", -1}, {"M", 0}, {"L", 1}, {"XL", 2}};
  for (const auto& [name, steps] : sizes) {
    BodyMeasurements s = m;
    for (const MeasurementName& n : measurementNames()) s.*n.member += steps * gradeStep(n.member);
    validateMeasurements(s);
    chart.sizes.push_back({name, s});
  }
  return chart;
}

std::string sizeChartToJson(const SizeChart& chart) {
  nlohmann::json j;
  j["format"] = "stylevo-size-chart";
  j["version"] = 1;
  j["preset"] = presetName(chart.preset);
  j["sizes"] = nlohmann::json::array();
  for (const SizeChart::Size& s : chart.sizes) {
    nlohmann::json e;
    e["name"] = s.name;
    for (const MeasurementName& n : measurementNames()) e[n.name] = s.measurements.*n.member;
    j["sizes"].push_back(e);
  }
  return j.dump(2) + "\n";
}

SizeChart sizeChartFromJson(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InputError(source, std::string("not JSON: ") + e.what());
  }
  SizeChart chart;
  try {
    if (!j.is_object() || j.value("format", "") != "stylevo-size-chart")
      throw InputError(source, "not a stylevo size chart (\"format\": \"stylevo-size-chart\" missing)");
    if (j.at("version").get<int>() != 1)
      throw InputError(source, "size chart version " + j.at("version").dump() + " is not supported (1 is)");
    chart.preset = parsePreset(j.at("preset").get<std::string>());
    const nlohmann::json& sizes = j.at("sizes");
    if (!sizes.is_array() || sizes.empty()) throw InputError(source, "\"sizes\" must be a non-empty array");
    for (size_t i = 0; i < sizes.size(); ++i) {
      const nlohmann::json& e = sizes[i];
      SizeChart::Size s;
      s.name = e.at("name").get<std::string>();
      if (s.name.empty()) throw InputError(source, "size " + std::to_string(i + 1) + " has an empty name");
      for (const SizeChart::Size& other : chart.sizes)
        if (other.name == s.name) throw InputError(source, "size " + s.name + " is given twice");
      s.measurements.preset = chart.preset;
      for (const MeasurementName& n : measurementNames()) {
        const double v = e.at(n.name).get<double>();
        if (!std::isfinite(v)) throw InputError(source, "size " + s.name + ": " + n.name + " is not a number");
        s.measurements.*n.member = v;
      }
      try {
        validateMeasurements(s.measurements);
      } catch (const Error& err) {
        throw InputError(source, "size " + s.name + ": " + err.what());
      }
      chart.sizes.push_back(std::move(s));
    }
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(source, e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, std::string("missing or mistyped key: ") + e.what());
  }
  return chart;
}

SizeChart readSizeChart(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot be opened");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return sizeChartFromJson(text, path);
}

void writeSizeChart(const std::string& path, const SizeChart& chart) {
  writeFileAtomically(path, sizeChartToJson(chart));
}

} // namespace stylevo
