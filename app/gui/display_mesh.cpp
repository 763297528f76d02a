#include "app/gui/display_mesh.h"

#include "core/util/error.h"
#include "render/body_geometry.h"

namespace stylevo::gui {

DisplayMesh buildDisplayMesh(const Workspace& ws) {
  DisplayMesh m;
  const Body& body = ws.body();
  render::SurfaceGeometry g = render::surfaceGeometry(body);
  const GarmentDomain* domain = ws.domain();
  if (!domain) {
    m.geometry = std::move(g);
    m.occlusion = ws.bodyOcclusion();
    m.skinTriangles = 0;
    m.domainVertexOffset = 0;
    m.surfaceVertices = body.numVertices();
    return m;
  }
  std::vector<bool> covered(static_cast<size_t>(body.numFaces()), false);
  for (int f : domain->faceToBody)
    if (f >= 0 && f < body.numFaces()) covered[f] = true;
  render::SurfaceGeometry d = render::surfaceGeometry(domain->surface);
  // Use the body's normals on domain vertices that are body vertices: no shading seam along the cut.
  for (size_t i = 0; i < d.normals.size() && i < domain->vertexToBody.size(); ++i)
    if (domain->vertexToBody[i] >= 0) d.normals[i] = g.normals[domain->vertexToBody[i]];

  m.geometry.positions = g.positions;
  m.geometry.normals = g.normals;
  for (int f = 0; f < body.numFaces(); ++f)
    if (!covered[f]) m.geometry.triangles.push_back(g.triangles[f]);
  m.skinTriangles = static_cast<int>(m.geometry.triangles.size());
  m.domainVertexOffset = static_cast<int>(g.positions.size());
  m.domainVertices = static_cast<int>(d.positions.size());
  m.surfaceVertices = m.domainVertices;
  m.geometry.positions.insert(m.geometry.positions.end(), d.positions.begin(), d.positions.end());
  m.geometry.normals.insert(m.geometry.normals.end(), d.normals.begin(), d.normals.end());
  const unsigned off = static_cast<unsigned>(m.domainVertexOffset);
  for (const glm::uvec3& t : d.triangles) m.geometry.triangles.push_back(t + glm::uvec3(off));

  const std::vector<float>& ao = ws.bodyOcclusion();
  if (!ao.empty()) {
    m.occlusion = ao;
    m.occlusion.resize(m.geometry.positions.size(), 1.0f);
    for (int i = 0; i < m.domainVertices; ++i) {
      const int bv = i < static_cast<int>(domain->vertexToBody.size()) ? domain->vertexToBody[i] : -1;
      if (bv >= 0) {
        m.occlusion[off + i] = ao[bv];
      } else if (i < static_cast<int>(domain->vertexToBodyPoint.size()) && domain->vertexToBodyPoint[i].valid()) {
        const SurfacePoint& p = domain->vertexToBodyPoint[i];
        float v = 0.0f;
        for (int k = 0; k < 3; ++k) v += float(p.bary[k]) * ao[body.faces()(p.face, k)];
        m.occlusion[off + i] = v;
      }
    }
  }
  return m;
}

DisplayPose poseDisplayMesh(const Workspace& ws, const Eigen::MatrixX3d& bodyPositions) {
  const Body& body = ws.body();
  if (bodyPositions.rows() != body.numVertices())
    throw Error("body preview: " + std::to_string(bodyPositions.rows()) + " positions for a body of " +
                std::to_string(body.numVertices()) + " vertices");
  DisplayPose pose;
  pose.positions = render::toGlm(bodyPositions);
  pose.normals = render::vertexNormals(bodyPositions, body.faces());
  const GarmentDomain* domain = ws.domain();
  if (!domain) {
    pose.surface = render::meshPose(bodyPositions, body.faces());
    return pose;
  }
  // Same layout as buildDisplayMesh: body vertices, then the domain surface's vertices.
  const int n = domain->surface.numVertices();
  Eigen::MatrixX3d surfacePositions(n, 3);
  const size_t bodyCount = pose.positions.size();
  pose.positions.resize(bodyCount + static_cast<size_t>(n));
  pose.normals.resize(bodyCount + static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int bv = i < static_cast<int>(domain->vertexToBody.size()) ? domain->vertexToBody[i] : -1;
    Eigen::Vector3d x = domain->surface.positions().row(i).transpose();
    glm::vec3 nrm(0.0f, 1.0f, 0.0f);
    if (bv >= 0) {
      x = bodyPositions.row(bv).transpose();
      nrm = pose.normals[bv];
    } else if (i < static_cast<int>(domain->vertexToBodyPoint.size()) && domain->vertexToBodyPoint[i].valid()) {
      const SurfacePoint& p = domain->vertexToBodyPoint[i];
      x.setZero();
      glm::vec3 sum(0.0f);
      for (int k = 0; k < 3; ++k) {
        const int c = body.faces()(p.face, k);
        x += p.bary[k] * bodyPositions.row(c).transpose();
        sum += float(p.bary[k]) * pose.normals[c];
      }
      if (glm::length(sum) > 0.0f) nrm = glm::normalize(sum);
    }
    surfacePositions.row(i) = x.transpose();
    pose.positions[bodyCount + i] = glm::vec3(float(x.x()), float(x.y()), float(x.z()));
    pose.normals[bodyCount + i] = nrm;
  }
  pose.surface = render::meshPose(std::move(surfacePositions), domain->surface.faces());
  return pose;
}

std::vector<glm::vec4> displayCornerColors(const DisplayMesh& mesh, const std::vector<glm::vec4>& surfaceVertexColors) {
  std::vector<glm::vec4> out;
  out.reserve(mesh.geometry.triangles.size() * 3);
  const bool perVertex = static_cast<int>(surfaceVertexColors.size()) == mesh.surfaceVertices;
  for (size_t t = 0; t < mesh.geometry.triangles.size(); ++t) {
    const bool skin = static_cast<int>(t) < mesh.skinTriangles;
    for (int k = 0; k < 3; ++k) {
      if (skin) {
        out.push_back(kSkinColor);
      } else if (perVertex) {
        out.push_back(surfaceVertexColors[mesh.geometry.triangles[t][k] - mesh.domainVertexOffset]);
      } else {
        out.push_back(mesh.domainVertices > 0 ? kFabricColor : kSkinColor);
      }
    }
  }
  return out;
}

std::vector<float> displayScalars(const DisplayMesh& mesh, const Eigen::VectorXd& surfaceValues, float outside) {
  std::vector<float> out(mesh.geometry.positions.size(), outside);
  if (surfaceValues.size() != mesh.surfaceVertices) return {};
  for (int i = 0; i < mesh.surfaceVertices; ++i) out[mesh.domainVertexOffset + i] = float(surfaceValues(i));
  return out;
}

} // namespace stylevo::gui
