// Measurement validation and the supported range of one measurement with the others kept (slider limits).
#include "core/anatomy/body_measurements.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace stylevo {
namespace {

TEST(BodyMeasurements, PresetsAreValid) {
  for (BodyPreset p : {BodyPreset::Male, BodyPreset::Female})
    EXPECT_NO_THROW(validateMeasurements(presetMeasurements(p)));
}

TEST(BodyMeasurements, ChestRangeIsTheIntersectionOfItsConstraints) {
  const BodyMeasurements m = presetMeasurements(BodyPreset::Male); // 175 cm, waist 86, hip 100
  const MeasurementRange r = supportedRange(m, &BodyMeasurements::chest);
  // chest in [0.40 h, 0.85 h]; waist in [0.70 c, 1.15 c]; hip in [0.85 c, 1.35 c]
  const double lo = std::max({0.40 * m.height, m.waist / 1.15, m.hip / 1.35});
  const double hi = std::min({0.85 * m.height, m.waist / 0.70, m.hip / 0.85});
  EXPECT_NEAR(r.lo, lo, 2e-3);
  EXPECT_NEAR(r.hi, hi, 2e-3);
}

TEST(BodyMeasurements, HeightRangeHonoursEveryHeightRelativeLimit) {
  const BodyMeasurements m = presetMeasurements(BodyPreset::Male);
  const MeasurementRange r = supportedRange(m, &BodyMeasurements::height);
  // inseam 80 in [0.40 h, 0.50 h] is the tightest: h in [160, 200]
  EXPECT_NEAR(r.lo, 160.0, 2e-3);
  EXPECT_NEAR(r.hi, 200.0, 2e-3);
  // every value inside is accepted, just outside is not
  for (double h : {r.lo + 0.01, 0.5 * (r.lo + r.hi), r.hi - 0.01}) {
    BodyMeasurements t = m;
    t.height = h;
    EXPECT_NO_THROW(validateMeasurements(t)) << h;
  }
  BodyMeasurements t = m;
  t.height = r.hi + 0.01;
  EXPECT_THROW(validateMeasurements(t), Error);
}

TEST(BodyMeasurements, RangeOfAnInvalidValueIsFoundAndAnInvalidOtherGivesNone) {
  BodyMeasurements m = presetMeasurements(BodyPreset::Female);
  m.waist = 200; // invalid itself: its range is still reported
  const MeasurementRange r = supportedRange(m, &BodyMeasurements::waist);
  EXPECT_NEAR(r.lo, 0.70 * 0.85 * m.chest, 2e-3);
  EXPECT_NEAR(r.hi, 1.15 * m.chest, 2e-3);
  m.thigh = std::nan(""); // another measurement is invalid: no value of the waist helps
  const MeasurementRange none = supportedRange(m, &BodyMeasurements::waist);
  EXPECT_GT(none.lo, none.hi);
}

} // namespace
} // namespace stylevo
