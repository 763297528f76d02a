#include "core/design/level_set_curves.h"

#include <algorithm>
#include <map>

namespace stylevo {

Eigen::VectorXd planeFunction(const Body& body, const Eigen::Vector3d& normal, double offset) {
  return (body.positions() * normal).array() + offset;
}

Eigen::VectorXd planeThrough(const Body& body, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  return planeFunction(body, normal, -normal.dot(point));
}

std::vector<SurfacePolyline> levelSetCurves(const Body& body, const Eigen::VectorXd& f) {
  const auto& F = body.faces();
  const auto& adj = body.faceAdjacency();
  const int nf = body.numFaces();
  auto pos = [&](int v) { return f[v] >= 0.0; };
  auto crossed = [&](int face, int k) { return pos(F(face, k)) != pos(F(face, (k + 1) % 3)); };
  // Barycentric point where edge k of face crosses zero.
  auto crossing = [&](int face, int k) {
    const int a = F(face, k), b = F(face, (k + 1) % 3);
    const double t = f[a] / (f[a] - f[b]);
    Eigen::Vector3d bary = Eigen::Vector3d::Zero();
    bary[k] = 1.0 - t;
    bary[(k + 1) % 3] = t;
    return bary;
  };
  // In each crossed face exactly two edges are crossed. Orient every segment so the positive side is on the
  // left (consistent along a chain): go from the edge whose start vertex is positive... any fixed rule works
  // as long as neighbours agree; we use: exit edge = the crossed edge whose start corner is negative.
  std::vector<int> entry(nf, -1), exitE(nf, -1);
  for (int face = 0; face < nf; ++face) {
    for (int k = 0; k < 3; ++k) {
      if (!crossed(face, k)) continue;
      if (pos(F(face, k)))
        entry[face] = k; // positive -> negative along the edge
      else
        exitE[face] = k;
    }
  }
  std::vector<bool> used(nf, false);
  std::vector<SurfacePolyline> out;
  auto segmentOf = [&](int face) {
    return FaceSegment{face, crossing(face, entry[face]), crossing(face, exitE[face])};
  };
  // Open chains first: start in faces whose entry edge is on the boundary.
  auto trace = [&](int start) {
    SurfacePolyline line;
    int face = start;
    while (face >= 0 && !used[face]) {
      used[face] = true;
      line.push_back(segmentOf(face));
      face = adj(face, exitE[face]);
      if (face >= 0 && entry[face] < 0) break;
    }
    return line;
  };
  for (int face = 0; face < nf; ++face)
    if (entry[face] >= 0 && !used[face] && adj(face, entry[face]) < 0) out.push_back(trace(face));
  for (int face = 0; face < nf; ++face)
    if (entry[face] >= 0 && !used[face]) out.push_back(trace(face));
  return out;
}

std::vector<SurfacePolyline> clipPolyline(const Body& body, const SurfacePolyline& line, const Eigen::VectorXd& h,
                                          double minLength) {
  std::vector<SurfacePolyline> out;
  SurfacePolyline cur;
  const auto& F = body.faces();
  auto value = [&](int face, const Eigen::Vector3d& b) {
    return b[0] * h[F(face, 0)] + b[1] * h[F(face, 1)] + b[2] * h[F(face, 2)];
  };
  auto flush = [&]() {
    if (!cur.empty()) out.push_back(cur);
    cur.clear();
  };
  for (const FaceSegment& s : line) {
    const double ha = value(s.face, s.a), hb = value(s.face, s.b);
    if (ha >= 0.0 && hb >= 0.0) {
      cur.push_back(s);
    } else if (ha >= 0.0) {
      const double t = ha / (ha - hb);
      cur.push_back(FaceSegment{s.face, s.a, s.a + t * (s.b - s.a)});
      flush();
    } else if (hb >= 0.0) {
      flush();
      const double t = ha / (ha - hb);
      cur.push_back(FaceSegment{s.face, s.a + t * (s.b - s.a), s.b});
    } else {
      flush();
    }
  }
  flush();
  // A closed loop cut open: join the last piece onto the first when they meet.
  if (out.size() >= 2 && !line.empty()) {
    const bool closed = (body.position(line.front().start()) - body.position(line.back().end())).norm() < 1e-6;
    if (closed && (body.position(out.back().back().end()) - body.position(out.front().front().start())).norm() < 1e-6) {
      SurfacePolyline joined = out.back();
      joined.insert(joined.end(), out.front().begin(), out.front().end());
      out.front() = std::move(joined);
      out.pop_back();
    }
  }
  // Short pieces go only now, so a loop cut open just after its start still joins up.
  std::vector<SurfacePolyline> kept;
  for (auto& p : out) {
    double len = 0.0;
    for (const auto& s : p) len += (body.position(s.end()) - body.position(s.start())).norm();
    if (len >= minLength) kept.push_back(std::move(p));
  }
  return kept;
}

std::vector<SurfacePolyline> clipPolylines(const Body& body, const std::vector<SurfacePolyline>& lines,
                                           const Eigen::VectorXd& h, double minLength) {
  std::vector<SurfacePolyline> out;
  for (const auto& l : lines) {
    auto pieces = clipPolyline(body, l, h, minLength);
    out.insert(out.end(), pieces.begin(), pieces.end());
  }
  return out;
}

} // namespace stylevo
