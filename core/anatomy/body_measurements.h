#pragma once
// Body measurements in centimetres, the presets, and how each one is measured on a body.
//
// Definitions (measureBody uses them on generated and loaded bodies alike; the generator hits them):
// - height: top of the head to the floor (extent along the up axis).
// - chest: tape girth (convex hull of the torso cross-section) of the horizontal slice at the fullest part of
//   the chest/bust, searched between 12 cm and 3 cm below the armpits.
// - waist: smallest torso tape girth between the hips and the chest (natural waist).
// - hip: largest torso tape girth between 2 cm above the crotch and the waist (seat, over the buttocks).
// - thigh: tape girth of the left leg 4 cm below the crotch.
// - neck: tape girth of the horizontal neck slice 2 cm above the neck base (front neck point).
// - shoulderWidth: straight distance between the two shoulder points (acromion), D_s of the paper.
// - armLength: straight distance from the shoulder point to the wrist landmark (arm straight in the A-pose).
// - inseam: crotch height above the floor.
#include <string>

namespace stylevo {

enum class BodyPreset { Female, Male };

struct BodyMeasurements {
  BodyPreset preset = BodyPreset::Male; // shape style: female (bust, waist, hips) or male proportions
  double height = 175.0;                // cm
  double chest = 98.0;                  // chest (male) or bust (female) girth, cm
  double waist = 84.0;
  double hip = 98.0;
  double thigh = 55.0;
  double neck = 38.0;
  double shoulderWidth = 38.0;
  double armLength = 56.0;
  double inseam = 80.0;
};

// Realistic averages: Male 175 cm (close to the GarmentCode mean male), Female 165 cm.
BodyMeasurements presetMeasurements(BodyPreset preset);
// "female" / "male"; parsePreset throws Error naming the text for anything else.
std::string presetName(BodyPreset preset);
BodyPreset parsePreset(const std::string& text);

// Throws Error naming the measurement when a value is out of the range the generator supports
// (e.g. waist larger than 1.15 x chest, height outside 130..215 cm; several ranges depend on other values).
void validateMeasurements(const BodyMeasurements& m);

// The values `field` can take with every other measurement of m kept (validateMeasurements passes for all of
// them): for slider limits. Every constraint is linear in each measurement, so this is one interval. When m
// itself is invalid in another measurement the interval is empty (lo > hi).
struct MeasurementRange {
  double lo = 0, hi = 0;
};
MeasurementRange supportedRange(const BodyMeasurements& m, double BodyMeasurements::*field);

} // namespace stylevo
