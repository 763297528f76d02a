#pragma once
// Generated test bodies: the default body and presets at several sizes, each with its anatomy and full-suit
// garment domain, built once per test process (cached, thread-safe). Header-only; links core_anatomy.
#include "core/anatomy/body_generator.h"

#include <map>
#include <memory>
#include <mutex>
#include <utility>

namespace stylevo::test {

enum class BodySize { Small, Medium, Large };

// The preset scaled to a size: Small ~ -8 % height and -10 % girths, Large ~ +7 % height and +15 % girths.
inline BodyMeasurements testMeasurements(BodyPreset preset, BodySize size) {
  BodyMeasurements m = presetMeasurements(preset);
  double h = 1.0, g = 1.0;
  if (size == BodySize::Small) {
    h = 0.92;
    g = 0.90;
  } else if (size == BodySize::Large) {
    h = 1.07;
    g = 1.15;
  }
  m.height *= h;
  m.armLength *= h;
  m.inseam *= h;
  m.shoulderWidth *= 0.5 * (h + g);
  m.chest *= g;
  m.waist *= g * (size == BodySize::Large ? 1.05 : 1.0);
  m.hip *= g;
  m.thigh *= g;
  m.neck *= 0.5 * (1.0 + g);
  return m;
}

// The default body (makeDefaultBody()), shared by the process.
inline const DefaultBody& defaultBody() {
  static const DefaultBody body = makeDefaultBody();
  return body;
}

// A generated body (with anatomy and full-suit domain) per preset and size, shared by the process.
inline const DefaultBody& testBody(BodyPreset preset = BodyPreset::Male, BodySize size = BodySize::Medium) {
  static std::mutex mutex;
  static std::map<std::pair<int, int>, std::unique_ptr<DefaultBody>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[{static_cast<int>(preset), static_cast<int>(size)}];
  if (!slot) slot = std::make_unique<DefaultBody>(makeBody(testMeasurements(preset, size)));
  return *slot;
}

} // namespace stylevo::test
