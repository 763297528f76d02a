#include "support/reposed_obj.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

namespace stylevo::test {

Eigen::Vector3d repose(const Eigen::Vector3d& p) {
  return Eigen::Vector3d(p.x(), -p.z(), p.y()) / 100.0;
}

std::vector<int> shuffled(int n, unsigned seed) {
  std::vector<int> perm(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) perm[static_cast<size_t>(i)] = i;
  std::mt19937 rng(seed);
  std::shuffle(perm.begin(), perm.end(), rng);
  return perm;
}

void writeReposedObj(const Body& b, const std::vector<int>& perm, const std::string& path) {
  std::vector<int> inv(perm.size());
  for (size_t i = 0; i < perm.size(); ++i) inv[static_cast<size_t>(perm[i])] = static_cast<int>(i);
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr) << path;
  for (int i : perm) {
    const Eigen::Vector3d p = repose(b.positions().row(i).transpose());
    std::fprintf(f, "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  }
  for (int t = 0; t < b.numFaces(); ++t)
    std::fprintf(f, "f %d %d %d\n", inv[static_cast<size_t>(b.faces()(t, 0))] + 1,
                 inv[static_cast<size_t>(b.faces()(t, 1))] + 1, inv[static_cast<size_t>(b.faces()(t, 2))] + 1);
  std::fclose(f);
}

} // namespace stylevo::test
