#include "render/body_geometry.h"

#include <algorithm>
#include <cmath>

namespace stylevo::render {

Eigen::Vector3d MeshPose::position(const SurfacePoint& p) const {
  return p.bary(0) * corner(p.face, 0) + p.bary(1) * corner(p.face, 1) + p.bary(2) * corner(p.face, 2);
}

MeshPose meshPose(const Body& body) {
  MeshPose pose;
  pose.positions = body.positions();
  pose.faces = body.faces();
  pose.faceNormals = body.faceNormals();
  pose.meanEdgeLength = body.meanEdgeLength();
  return pose;
}

MeshPose meshPose(Eigen::MatrixX3d positions, const Eigen::MatrixX3i& faces) {
  MeshPose pose;
  pose.positions = std::move(positions);
  pose.faces = faces;
  pose.faceNormals.resize(faces.rows(), 3);
  double edges = 0.0;
  for (int f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector3d a = pose.corner(f, 0), b = pose.corner(f, 1), c = pose.corner(f, 2);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    pose.faceNormals.row(f) = len > 0 ? Eigen::RowVector3d(n.transpose() / len) : Eigen::RowVector3d::Zero();
    edges += (b - a).norm() + (c - b).norm() + (a - c).norm();
  }
  pose.meanEdgeLength = faces.rows() > 0 ? edges / (3.0 * double(faces.rows())) : 0.0;
  return pose;
}

std::vector<glm::vec3> vertexNormals(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F) {
  std::vector<Eigen::Vector3d> sum(static_cast<size_t>(P.rows()), Eigen::Vector3d::Zero());
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = P.row(F(f, 0)).transpose();
    // Area-weighted: the unnormalised cross product has length twice the area.
    const Eigen::Vector3d n = (P.row(F(f, 1)).transpose() - a).cross(P.row(F(f, 2)).transpose() - a);
    for (int k = 0; k < 3; ++k) sum[F(f, k)] += n;
  }
  std::vector<glm::vec3> out(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) {
    const double len = sum[i].norm();
    const Eigen::Vector3d n = len > 0 ? Eigen::Vector3d(sum[i] / len) : Eigen::Vector3d::UnitY();
    out[i] = glm::vec3(n.x(), n.y(), n.z());
  }
  return out;
}

std::vector<glm::vec3> toGlm(const Eigen::MatrixX3d& P) {
  std::vector<glm::vec3> out(static_cast<size_t>(P.rows()));
  for (int i = 0; i < P.rows(); ++i) out[i] = glm::vec3(P(i, 0), P(i, 1), P(i, 2));
  return out;
}

SurfaceGeometry surfaceGeometry(const Body& body) {
  SurfaceGeometry g;
  const auto& F = body.faces();
  g.positions = toGlm(body.positions());
  g.normals = vertexNormals(body.positions(), F);
  g.triangles.resize(static_cast<size_t>(F.rows()));
  for (int f = 0; f < F.rows(); ++f) g.triangles[f] = glm::uvec3(F(f, 0), F(f, 1), F(f, 2));
  return g;
}

std::vector<Polyline> polylinesOnSurface(const MeshPose& pose, const SurfacePolyline& segments, const glm::vec4& color,
                                         float width, float lift) {
  std::vector<Polyline> out;
  const double joinTolerance = 1e-3 * std::max(pose.meanEdgeLength, 1e-9);
  auto point = [](const Eigen::Vector3d& x) { return glm::vec3(float(x.x()), float(x.y()), float(x.z())); };
  Eigen::Vector3d lastEnd(0, 0, 0);
  for (const FaceSegment& s : segments) {
    if (s.face < 0 || s.face >= pose.numFaces()) continue;
    const Eigen::Vector3d n = pose.faceNormals.row(s.face).transpose() * lift;
    const Eigen::Vector3d a = pose.position(s.start());
    const Eigen::Vector3d b = pose.position(s.end());
    if (out.empty() || (a - lastEnd).norm() > joinTolerance) {
      out.push_back(Polyline{{}, color, width});
      out.back().points.push_back(point(a + n));
    } else {
      // Shared point between two faces: average the two lifts so the line does not break at the crease.
      glm::vec3& p = out.back().points.back();
      p = 0.5f * (p + point(a + n));
    }
    out.back().points.push_back(point(b + n));
    lastEnd = b;
  }
  return out;
}

namespace {

glm::vec3 hsv(float h, float s, float v) {
  h = h - std::floor(h);
  const float i = std::floor(h * 6.0f);
  const float f = h * 6.0f - i;
  const float p = v * (1 - s), q = v * (1 - f * s), t = v * (1 - (1 - f) * s);
  switch (static_cast<int>(i) % 6) {
  case 0:
    return {v, t, p};
  case 1:
    return {q, v, p};
  case 2:
    return {p, v, t};
  case 3:
    return {p, q, v};
  case 4:
    return {t, p, v};
  default:
    return {v, p, q};
  }
}

} // namespace

glm::vec4 panelColor(int index) {
  // Soft fabric tones that stay clear of the overlay colours (orange strokes, crimson curves); past the list, a
  // golden-ratio hue walk.
  static const glm::vec3 kPalette[] = {{0.55f, 0.72f, 0.88f}, {0.62f, 0.82f, 0.70f}, {0.78f, 0.70f, 0.90f},
                                       {0.90f, 0.86f, 0.58f}, {0.55f, 0.80f, 0.82f}, {0.80f, 0.80f, 0.84f},
                                       {0.66f, 0.62f, 0.86f}, {0.74f, 0.86f, 0.56f}, {0.88f, 0.72f, 0.84f},
                                       {0.52f, 0.64f, 0.78f}, {0.70f, 0.88f, 0.86f}, {0.86f, 0.80f, 0.68f}};
  constexpr int kCount = static_cast<int>(sizeof(kPalette) / sizeof(kPalette[0]));
  if (index >= 0 && index < kCount) return glm::vec4(kPalette[index], 1.0f);
  const float golden = 0.61803398875f;
  const float h = 0.57f + golden * static_cast<float>(index);
  const float sat = (index % 3 == 0) ? 0.38f : (index % 3 == 1 ? 0.50f : 0.30f);
  const float v = (index % 2 == 0) ? 0.88f : 0.78f;
  return glm::vec4(hsv(h, sat, v), 1.0f);
}

glm::vec4 divergingColor(float t) {
  t = std::clamp(t, -1.0f, 1.0f);
  const glm::vec3 neg(0.19f, 0.42f, 0.72f), mid(0.94f, 0.93f, 0.91f), pos(0.84f, 0.35f, 0.16f);
  const glm::vec3 c = t < 0 ? glm::mix(mid, neg, -t) : glm::mix(mid, pos, t);
  return glm::vec4(c, 1.0f);
}

std::vector<glm::vec4> cornerColorsFromFaces(const Body& body, const std::vector<glm::vec4>& faceColors) {
  std::vector<glm::vec4> out;
  if (static_cast<int>(faceColors.size()) != body.numFaces()) return out;
  out.reserve(faceColors.size() * 3);
  for (const glm::vec4& c : faceColors) out.insert(out.end(), {c, c, c});
  return out;
}

std::vector<glm::vec4> cornerColorsFromVertices(const Body& body, const std::vector<glm::vec4>& vertexColors) {
  std::vector<glm::vec4> out;
  if (static_cast<int>(vertexColors.size()) != body.numVertices()) return out;
  out.reserve(static_cast<size_t>(body.numFaces()) * 3);
  const auto& F = body.faces();
  for (int f = 0; f < body.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) out.push_back(vertexColors[F(f, k)]);
  return out;
}

} // namespace stylevo::render
