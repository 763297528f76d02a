#pragma once
// Body: a triangle mesh of a human body (or any test surface) in centimetres, with the discrete operators
// the rest of stylevo needs. Geometry and connectivity are fixed at construction; every derived quantity is
// computed once there, so a const Body can be shared freely between threads.
//
// Conventions
// - positions: #V by 3, centimetres. faces: #F by 3, counter-clockwise seen from outside.
// - Edge k of face f runs from faces(f,k) to faces(f,(k+1)%3); it is opposite corner (k+2)%3.
// - Vertex i is OpenMesh vertex handle i, face f is OpenMesh face handle f.
#include "core/mesh/surface_point.h"
#include "core/mesh/trimesh.h"

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cstdint>
#include <string>

namespace stylevo {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Identifies a body mesh in design and streamline files: counts plus a hash of connectivity and positions.
struct BodyFingerprint {
  int vertices = 0;
  int faces = 0;
  std::uint64_t connectivityHash = 0; // FNV-1a over the face indices
  std::uint64_t geometryHash = 0;     // FNV-1a over positions rounded to 0.1 mm
  bool sameConnectivity(const BodyFingerprint& o) const {
    return vertices == o.vertices && faces == o.faces && connectivityHash == o.connectivityHash;
  }
  std::string hex() const; // connectivity hash as 16 hex digits
};

class Body {
public:
  // Throws InputError(name, ...) when the arrays are empty, have NaN/inf, out-of-range indices, repeated
  // corners in a face, or a face OpenMesh cannot add (non-manifold).
  Body(Eigen::MatrixX3d positions, Eigen::MatrixX3i faces, std::string name = "body");
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;
  Body(Body&&) = default;
  Body& operator=(Body&&) = default;
  Body copy() const { return Body(positions_, faces_, name_); }
  // The same mesh with other vertex positions (#V x 3, same faces): shares nothing with this body but reuses its
  // connectivity (half-edge mesh, adjacency, the operators' sparsity) and recomputes only the geometry, several
  // times faster than constructing. Throws InputError(name, ...) for a wrong row count or NaN/inf.
  Body withPositions(Eigen::MatrixX3d positions, std::string name) const;

  const std::string& name() const { return name_; }
  int numVertices() const { return static_cast<int>(positions_.rows()); }
  int numFaces() const { return static_cast<int>(faces_.rows()); }
  const Eigen::MatrixX3d& positions() const { return positions_; }
  const Eigen::MatrixX3i& faces() const { return faces_; }
  const TriMesh& mesh() const { return mesh_; }
  const BodyFingerprint& fingerprint() const { return fingerprint_; }

  // #F by 3 unit normals; #F areas (cm^2); #V barycentric vertex areas (a third of each incident face).
  const Eigen::MatrixX3d& faceNormals() const { return faceNormals_; }
  const Eigen::VectorXd& faceAreas() const { return faceAreas_; }
  const Eigen::VectorXd& vertexAreas() const { return vertexAreas_; }
  // #V by 3 unit vertex normals: the area-weighted sum of the incident faces' normals.
  const Eigen::MatrixX3d& vertexNormals() const { return vertexNormals_; }
  double totalArea() const { return faceAreas_.sum(); }
  double meanEdgeLength() const { return meanEdgeLength_; }
  Eigen::Vector3d bboxMin() const { return positions_.colwise().minCoeff(); }
  Eigen::Vector3d bboxMax() const { return positions_.colwise().maxCoeff(); }

  // #F by 3: the face across edge k of face f, or -1 on the boundary; faceAdjacencyEdge gives which edge of
  // that neighbour it is.
  const Eigen::MatrixX3i& faceAdjacency() const { return faceAdjacency_; }
  const Eigen::MatrixX3i& faceAdjacencyEdge() const { return faceAdjacencyEdge_; }
  // #V flags: vertex lies on a boundary loop.
  const std::vector<bool>& boundaryVertices() const { return boundaryVertex_; }
  bool hasBoundary() const { return hasBoundary_; }

  // #V by #V cotan Laplacian, positive semi-definite: x^T L x = sum_e w_e (x_i - x_j)^2 = integral |grad x|^2.
  const SparseMatrix& cotanLaplacian() const { return laplacian_; }
  // #V by #V diagonal lumped mass matrix (vertexAreas on the diagonal).
  const SparseMatrix& lumpedMass() const { return mass_; }
  // 3#F by #V: rows 3f..3f+2 give the (constant) gradient in face f of a piecewise-linear vertex function.
  const SparseMatrix& gradient() const { return gradient_; }
  // #V by 3#F integrated divergence of a per-face vector field: (D X)_i = -sum_f A_f X_f . grad(phi_i).
  // D * gradient() == -cotanLaplacian().
  const SparseMatrix& divergence() const { return divergence_; }

  // World position of a surface point, and the barycentric-interpolated normal-free face data.
  Eigen::Vector3d position(const SurfacePoint& p) const;
  Eigen::Vector3d corner(int face, int k) const { return positions_.row(faces_(face, k)).transpose(); }
  // Surface point at a vertex (one of its incident faces).
  SurfacePoint vertexPoint(int vertex) const;
  // One incident face per vertex (-1 for an isolated vertex, which Body never has).
  const Eigen::VectorXi& vertexFace() const { return vertexFace_; }

private:
  Body() = default;
  void build();
  // Fingerprint geometry hash, normals, areas, edge length and the operators; with `reuse` the operators already
  // have this connectivity's sparsity (from a body with the same faces) and only their values are recomputed.
  void buildGeometry(bool reuse);

  std::string name_;
  Eigen::MatrixX3d positions_;
  Eigen::MatrixX3i faces_;
  TriMesh mesh_;
  BodyFingerprint fingerprint_;
  Eigen::MatrixX3d faceNormals_;
  Eigen::VectorXd faceAreas_;
  Eigen::VectorXd vertexAreas_;
  Eigen::MatrixX3d vertexNormals_;
  double meanEdgeLength_ = 0.0;
  Eigen::MatrixX3i faceAdjacency_;
  Eigen::MatrixX3i faceAdjacencyEdge_;
  Eigen::VectorXi vertexFace_;
  std::vector<bool> boundaryVertex_;
  bool hasBoundary_ = false;
  SparseMatrix laplacian_;
  SparseMatrix mass_;
  SparseMatrix gradient_;
  SparseMatrix divergence_;
};

// Number of boundary loops (closed chains of boundary half-edges): 0 for a closed surface.
int countBoundaryLoops(const Body& body);

} // namespace stylevo
