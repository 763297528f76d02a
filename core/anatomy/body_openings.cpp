#include "core/anatomy/body_openings.h"

#include <map>
#include <utility>

namespace stylevo::anatomy_detail {

CappedBody capOpenings(const Body& body) {
  const auto& F = body.faces();
  const auto& P = body.positions();
  CappedBody out;
  out.originalFaces = static_cast<int>(F.rows());
  if (!body.hasBoundary()) return out;
  // boundary half-edges u -> v (no face has v -> u); each hole is one loop of them
  std::map<std::pair<int, int>, int> directed;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) directed[{F(f, k), F(f, (k + 1) % 3)}] = f;
  std::multimap<int, int> next;
  for (const auto& [e, f] : directed)
    if (!directed.count({e.second, e.first})) next.emplace(e.first, e.second);
  std::vector<Opening> openings;
  while (!next.empty()) {
    Opening o;
    int u = next.begin()->first;
    for (auto it = next.find(u); it != next.end(); it = next.find(u)) {
      o.loop.push_back(u);
      u = it->second;
      next.erase(it);
    }
    if (o.loop.size() < 3) continue;
    for (size_t k = 0; k < o.loop.size(); ++k) {
      o.centroid += P.row(o.loop[k]).transpose();
      o.perimeter += (P.row(o.loop[k]) - P.row(o.loop[(k + 1) % o.loop.size()])).norm();
    }
    o.centroid /= static_cast<double>(o.loop.size());
    openings.push_back(std::move(o));
  }
  if (openings.empty()) return out;
  size_t extraFaces = 0;
  for (const auto& o : openings) extraFaces += o.loop.size();
  Eigen::MatrixX3d Pc(P.rows() + static_cast<int>(openings.size()), 3);
  Pc.topRows(P.rows()) = P;
  Eigen::MatrixX3i Fc(F.rows() + static_cast<int>(extraFaces), 3);
  Fc.topRows(F.rows()) = F;
  int nf = static_cast<int>(F.rows());
  for (size_t i = 0; i < openings.size(); ++i) {
    const Opening& o = openings[i];
    const int c = static_cast<int>(P.rows() + static_cast<int>(i));
    Pc.row(c) = o.centroid.transpose();
    // the boundary runs u -> v in its face, so the cap's triangle runs v -> u
    for (size_t k = 0; k < o.loop.size(); ++k) Fc.row(nf++) << o.loop[(k + 1) % o.loop.size()], o.loop[k], c;
  }
  out.capped.emplace(std::move(Pc), std::move(Fc), body.name());
  out.openings = std::move(openings);
  return out;
}

int openingNear(const std::vector<Eigen::Vector3d>& centres, const Eigen::Vector3d& p, double within) {
  int best = -1;
  double bd = within;
  for (size_t i = 0; i < centres.size(); ++i) {
    const double d = (centres[i] - p).norm();
    if (d <= bd) {
      bd = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

} // namespace stylevo::anatomy_detail
