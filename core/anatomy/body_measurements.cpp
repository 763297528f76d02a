#include "core/anatomy/body_measurements.h"

#include "core/util/error.h"

#include <cmath>
#include <sstream>

namespace stylevo {

BodyMeasurements presetMeasurements(BodyPreset preset) {
  BodyMeasurements m;
  m.preset = preset;
  if (preset == BodyPreset::Male) {
    m.height = 175.0;
    m.chest = 100.0;
    m.waist = 86.0;
    m.hip = 100.0;
    m.thigh = 56.0;
    m.neck = 39.0;
    m.shoulderWidth = 38.5;
    m.armLength = 56.0;
    m.inseam = 80.0;
  } else {
    m.height = 165.0;
    m.chest = 92.0;
    m.waist = 72.0;
    m.hip = 98.0;
    m.thigh = 56.0;
    m.neck = 33.0;
    m.shoulderWidth = 35.5;
    m.armLength = 52.5;
    m.inseam = 75.0;
  }
  return m;
}

std::string presetName(BodyPreset preset) {
  return preset == BodyPreset::Male ? "male" : "female";
}

BodyPreset parsePreset(const std::string& text) {
  if (text == "male" || text == "Male" || text == "m") return BodyPreset::Male;
  if (text == "female" || text == "Female" || text == "f") return BodyPreset::Female;
  throw Error("body preset '" + text + "': expected 'female' or 'male'");
}

namespace {

// The first measurement outside its range, as the message validateMeasurements throws; empty when all are in.
std::string firstViolation(const BodyMeasurements& m) {
  std::string fault;
  auto check = [&fault](const char* name, double v, double lo, double hi) {
    if (!fault.empty() || (std::isfinite(v) && v >= lo && v <= hi)) return;
    std::ostringstream s;
    s << "body measurements: " << name << " = " << v << " cm is outside the supported range [" << lo << ", " << hi
      << "]";
    fault = s.str();
  };
  check("height", m.height, 130.0, 215.0);
  const double h = m.height;
  check("chest", m.chest, 0.40 * h, 0.85 * h);
  check("waist", m.waist, 0.70 * m.chest * (m.preset == BodyPreset::Female ? 0.85 : 1.0), 1.15 * m.chest);
  check("hip", m.hip, 0.85 * m.chest * (m.preset == BodyPreset::Female ? 0.95 : 1.0), 1.35 * m.chest);
  check("thigh", m.thigh, 0.40 * m.hip, 0.72 * m.hip);
  check("neck", m.neck, 0.16 * h, 0.27 * h);
  check("shoulder width", m.shoulderWidth, 0.18 * h, 0.27 * h);
  check("arm length", m.armLength, 0.27 * h, 0.37 * h);
  check("inseam", m.inseam, 0.40 * h, 0.50 * h);
  return fault;
}

} // namespace

void validateMeasurements(const BodyMeasurements& m) {
  const std::string fault = firstViolation(m);
  if (!fault.empty()) throw Error(fault);
}

MeasurementRange supportedRange(const BodyMeasurements& m, double BodyMeasurements::*field) {
  auto valid = [&](double v) { // called ~40 times a slider a frame: no exceptions
    BodyMeasurements t = m;
    t.*field = v;
    return firstViolation(t).empty();
  };
  // Every bound is within [0, 2 * 215] cm; find a valid value by scanning, then each end by bisection.
  constexpr double kMax = 430.0, kTol = 1e-3;
  double inside = m.*field;
  if (!valid(inside)) {
    inside = -1;
    for (double v = 0.5; v <= kMax; v += 0.5)
      if (valid(v)) {
        inside = v;
        break;
      }
    if (inside < 0) return MeasurementRange{1.0, 0.0};
  }
  auto edge = [&](double in, double out) {
    while (std::abs(out - in) > kTol) {
      const double mid = 0.5 * (in + out);
      (valid(mid) ? in : out) = mid;
    }
    return in;
  };
  return MeasurementRange{edge(inside, 0.0), edge(inside, kMax)};
}

} // namespace stylevo
