#pragma once
// Plausibility of a body's landmarks against its height, and a confidence per landmark. A landmark outside its
// range is a failure: detectAnatomy throws an Error naming it rather than building regions, cuts and D_s on it.
//
// Ranges (fractions of the height H, in the body's frame: up from the floor, left of the sagittal midline):
// - shoulder width D_s 0.18-0.27 H; shoulder points 0.70-0.92 H up, each on its own side;
// - crotch 0.40-0.52 H up; neck base and neck back 0.76-0.92 H up;
// - armpits below the shoulder point of their side and above the chest line (0.68 H: the bust point lies at
//   0.72 +- 0.02 H in adults, the armpit apex above it), each on its own side;
// - wrists at the ends of the arms: 0.22-0.40 H from the shoulder point (upper arm and forearm), with no more
//   than 0.15 H of the body beyond them along the arm (a hand at most), each on its own side;
// - ankles at the ends of the legs: at most 0.12 H up (the ankle cut lies a few cm above the narrowest section of
//   the shin, itself above the malleoli at 0.04 H), each on its own side.
// Confidence in [0, 1] per landmark: the smallest of its checks' margins (1 when the value lies in the central
// half of its range or at least 0.02 H past an ordering bound, falling linearly to 0 at the bound) and of its
// symmetry (paired landmarks: the distance between one and the mirror image of the other across the midline, 1
// at 0, 0 at 0.05 H; midline landmarks: their distance from the midline, 0 at 0.03 H).
#include "core/anatomy/anatomy.h"
#include "core/mesh/body.h"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace stylevo {

struct LandmarkRanges {
  double shoulderWidthMin = 0.18, shoulderWidthMax = 0.27; // D_s / H
  double shoulderMin = 0.70, shoulderMax = 0.92;           // shoulder point height / H
  double crotchMin = 0.40, crotchMax = 0.52;               // crotch height / H
  double neckMin = 0.76, neckMax = 0.92;                   // neck base and back height / H
  double chestLine = 0.68;                                 // armpits above this height / H
  double armMin = 0.22, armMax = 0.40;                     // shoulder point -> wrist / H
  double beyondWristMax = 0.15;                            // body beyond the wrist along the arm / H
  double ankleMax = 0.12;                                  // ankle height / H
};

struct LandmarkCheck {
  std::string name;        // a landmarkNames() entry
  bool plausible = true;   // every range check of the landmark holds
  double confidence = 1.0; // [0, 1], see above; 0 when not plausible
  std::string fault;       // why not plausible, e.g. "shoulder width 25.6 cm is 0.145 x the height (0.18-0.27)"
};

// One check per landmark, in landmarkNames() order. `frame` gives up/front/left/floor (the landmarks themselves are
// `landmarks`, in body coordinates); H is the body's extent along up.
std::vector<LandmarkCheck> checkLandmarks(const Body& body, const Anatomy& frame, const Landmarks& landmarks,
                                          const LandmarkRanges& ranges = {});
// The same for a partial set: the checks that need an unknown landmark are left out (an unknown landmark's check is
// plausible with confidence 0); the midline is the crotch and neck points' when known, else the middle of the pairs.
std::vector<LandmarkCheck> checkLandmarks(const Body& body, const Anatomy& frame, const PartialLandmarks& landmarks,
                                          const LandmarkRanges& ranges = {});
// The same for an anatomy's own landmarks.
std::vector<LandmarkCheck> checkLandmarks(const Body& body, const Anatomy& anatomy);

// Throws Error naming every implausible landmark and why ("implausible landmarks, not used: left_shoulder: shoulder
// width 25.6 cm is 0.145 x the height 177.0 cm (expected 0.18-0.27); right_shoulder: ...").
void requirePlausible(const std::vector<LandmarkCheck>& checks);

// {"crotch":{"confidence":0.97,"plausible":true},"left_shoulder":{...,"fault":"..."},...}
nlohmann::json landmarkChecksJson(const std::vector<LandmarkCheck>& checks);

} // namespace stylevo
