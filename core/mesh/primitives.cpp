#include "core/mesh/primitives.h"

#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace stylevo {

Body makeIcosphere(double radius, int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const int idx = static_cast<int>(v.size()) - 1;
      mid.emplace(key, idx);
      return idx;
    };
    std::vector<Eigen::Vector3i> nf;
    nf.reserve(f.size() * 4);
    for (const auto& tri : f) {
      const int a = midpoint(tri(0), tri(1)), b = midpoint(tri(1), tri(2)), c = midpoint(tri(2), tri(0));
      nf.emplace_back(tri(0), a, c);
      nf.emplace_back(tri(1), b, a);
      nf.emplace_back(tri(2), c, b);
      nf.emplace_back(a, b, c);
    }
    f.swap(nf);
  }
  Eigen::MatrixX3d V(v.size(), 3);
  Eigen::MatrixX3i F(f.size(), 3);
  for (size_t i = 0; i < v.size(); ++i) V.row(i) = radius * v[i].transpose();
  for (size_t i = 0; i < f.size(); ++i) F.row(i) = f[i].transpose();
  return Body(std::move(V), std::move(F), "icosphere");
}

Body makeSphere(double radius, double targetEdge) {
  // Icosahedron edge on the unit sphere is ~1.0515; each subdivision halves it.
  int s = 0;
  double edge = 1.0515 * radius;
  while (edge > targetEdge && s < 10) {
    edge *= 0.5;
    ++s;
  }
  return makeIcosphere(radius, s);
}

Body makeCylinder(double radius, double height, double targetEdge) {
  const int nu = std::max(6, static_cast<int>(std::ceil(2.0 * M_PI * radius / targetEdge)));
  const double du = 2.0 * M_PI * radius / nu;
  // Equilateral-ish rows: row spacing du * sqrt(3)/2, alternate rows shifted by half a cell.
  const int nh = std::max(1, static_cast<int>(std::round(height / (du * std::sqrt(3.0) / 2.0))));
  Eigen::MatrixX3d V((nh + 1) * nu, 3);
  for (int j = 0; j <= nh; ++j) {
    for (int i = 0; i < nu; ++i) {
      const double a = 2.0 * M_PI * (i + 0.5 * (j % 2)) / nu;
      V.row(j * nu + i) << radius * std::cos(a), height * j / nh, -radius * std::sin(a);
    }
  }
  Eigen::MatrixX3i F(2 * nh * nu, 3);
  int k = 0;
  for (int j = 0; j < nh; ++j) {
    for (int i = 0; i < nu; ++i) {
      const int a = j * nu + i, b = j * nu + (i + 1) % nu;
      const int c = (j + 1) * nu + i, d = (j + 1) * nu + (i + 1) % nu;
      // Outward orientation: angle increases counter-clockwise seen from +Y with -sin on z.
      if (j % 2 == 0) {
        F.row(k++) << a, b, c;
        F.row(k++) << b, d, c;
      } else {
        F.row(k++) << a, d, c;
        F.row(k++) << a, b, d;
      }
    }
  }
  return Body(std::move(V), std::move(F), "cylinder");
}

Body makeGrid(int nx, int nz, double cell) {
  Eigen::MatrixX3d V((nx + 1) * (nz + 1), 3);
  for (int j = 0; j <= nz; ++j)
    for (int i = 0; i <= nx; ++i) V.row(j * (nx + 1) + i) << i * cell, 0.0, j * cell;
  Eigen::MatrixX3i F(2 * nx * nz, 3);
  int k = 0;
  for (int j = 0; j < nz; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
      F.row(k++) << a, c, b; // normal +Y: (c - a) x (b - a) = z x x = +y
      F.row(k++) << b, c, d;
    }
  }
  return Body(std::move(V), std::move(F), "grid");
}

} // namespace stylevo
