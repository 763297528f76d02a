#pragma once
// Generated test bodies: the default body and presets at several sizes, each with its anatomy and full-suit
// garment domain, built once per test process (cached, thread-safe). Header-only; links core_anatomy.
#include "core/anatomy/body_generator.h"

#include <map>
#include <memory>
#include <mutex>
#include <set>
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

// Rotation taking the generator's frame (left +X, up +Y, front +Z) to another axis convention: the columns are where
// left, up and front go.
inline Eigen::Matrix3d axisConvention(const Eigen::Vector3d& left, const Eigen::Vector3d& up,
                                      const Eigen::Vector3d& front) {
  Eigen::Matrix3d R;
  R.col(0) = left;
  R.col(1) = up;
  R.col(2) = front;
  return R;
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

// Vertices of each region of `regions` (per vertex of `body`), and for each the size of the piece connected to
// its first vertex through edges inside the region (equal to the region's size when it is connected).
inline std::map<Region, std::pair<size_t, size_t>> regionConnectivity(const Body& body,
                                                                      const std::vector<Region>& regions) {
  std::vector<std::vector<int>> nb(static_cast<size_t>(body.numVertices()));
  for (int f = 0; f < body.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) nb[static_cast<size_t>(body.faces()(f, k))].push_back(body.faces()(f, (k + 1) % 3));
  std::map<Region, std::vector<int>> members;
  for (int v = 0; v < body.numVertices(); ++v) members[regions[static_cast<size_t>(v)]].push_back(v);
  std::map<Region, std::pair<size_t, size_t>> out; // region -> (vertices, connected to the first)
  for (auto& [r, vs] : members) {
    std::set<int> in(vs.begin(), vs.end()), seen{vs.front()};
    std::vector<int> q{vs.front()};
    for (size_t h = 0; h < q.size(); ++h)
      for (int w : nb[static_cast<size_t>(q[h])])
        if (in.count(w) && !seen.count(w)) {
          seen.insert(w);
          q.push_back(w);
        }
    out[r] = {vs.size(), seen.size()};
  }
  return out;
}

} // namespace stylevo::test
