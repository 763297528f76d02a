#include "core/mesh/body.h"

#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

namespace stylevo {
namespace {

std::uint64_t fnv1a(std::uint64_t h, std::uint64_t v) {
  for (int b = 0; b < 8; ++b) {
    h ^= (v >> (8 * b)) & 0xffu;
    h *= 1099511628211ull;
  }
  return h;
}

} // namespace

std::string BodyFingerprint::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(connectivityHash));
  return buf;
}

Body::Body(Eigen::MatrixX3d positions, Eigen::MatrixX3i faces, std::string name)
    : name_(std::move(name)), positions_(std::move(positions)), faces_(std::move(faces)) {
  if (positions_.rows() == 0) throw InputError(name_, "mesh has no vertices");
  if (faces_.rows() == 0) throw InputError(name_, "mesh has no faces");
  if (!positions_.allFinite()) throw InputError(name_, "vertex coordinates contain NaN or infinity");
  const int nv = numVertices();
  for (int f = 0; f < numFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (faces_(f, k) < 0 || faces_(f, k) >= nv)
        throw InputError(name_, "face " + std::to_string(f) + " has vertex index " + std::to_string(faces_(f, k)) +
                                    " out of range [0, " + std::to_string(nv) + ")");
    }
    if (faces_(f, 0) == faces_(f, 1) || faces_(f, 1) == faces_(f, 2) || faces_(f, 0) == faces_(f, 2))
      throw InputError(name_, "face " + std::to_string(f) + " repeats a vertex");
  }
  build();
}

void Body::build() {
  const int nv = numVertices();
  const int nf = numFaces();

  mesh_.clear();
  for (int i = 0; i < nv; ++i) mesh_.add_vertex(TriMesh::Point(positions_(i, 0), positions_(i, 1), positions_(i, 2)));
  for (int f = 0; f < nf; ++f) {
    auto fh = mesh_.add_face(TriMesh::VertexHandle(faces_(f, 0)), TriMesh::VertexHandle(faces_(f, 1)),
                             TriMesh::VertexHandle(faces_(f, 2)));
    if (!fh.is_valid() || fh.idx() != f)
      throw InputError(name_, "face " + std::to_string(f) + " makes the mesh non-manifold (or flips its orientation)");
  }
  for (int i = 0; i < nv; ++i) {
    if (mesh_.is_isolated(TriMesh::VertexHandle(i)))
      throw InputError(name_, "vertex " + std::to_string(i) + " belongs to no face");
  }

  // Fingerprint (connectivity; the geometry hash is made with the geometry).
  fingerprint_.vertices = nv;
  fingerprint_.faces = nf;
  std::uint64_t hc = 1469598103934665603ull;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) hc = fnv1a(hc, static_cast<std::uint64_t>(faces_(f, k)));
  fingerprint_.connectivityHash = hc;

  vertexFace_ = Eigen::VectorXi::Constant(nv, -1);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (vertexFace_(faces_(f, k)) < 0) vertexFace_(faces_(f, k)) = f;

  // Face adjacency across edges, and boundary flags.
  faceAdjacency_ = Eigen::MatrixX3i::Constant(nf, 3, -1);
  faceAdjacencyEdge_ = Eigen::MatrixX3i::Constant(nf, 3, -1);
  boundaryVertex_.assign(nv, false);
  hasBoundary_ = false;
  for (const auto& eh : mesh_.edges()) {
    const auto h0 = mesh_.halfedge_handle(eh, 0);
    const auto h1 = mesh_.halfedge_handle(eh, 1);
    const auto f0 = mesh_.face_handle(h0);
    const auto f1 = mesh_.face_handle(h1);
    auto edgeIndex = [&](TriMesh::FaceHandle fh, TriMesh::HalfedgeHandle h) {
      const int from = mesh_.from_vertex_handle(h).idx();
      for (int k = 0; k < 3; ++k)
        if (faces_(fh.idx(), k) == from) return k;
      return -1;
    };
    if (f0.is_valid() && f1.is_valid()) {
      const int k0 = edgeIndex(f0, h0), k1 = edgeIndex(f1, h1);
      faceAdjacency_(f0.idx(), k0) = f1.idx();
      faceAdjacencyEdge_(f0.idx(), k0) = k1;
      faceAdjacency_(f1.idx(), k1) = f0.idx();
      faceAdjacencyEdge_(f1.idx(), k1) = k0;
    } else {
      hasBoundary_ = true;
      boundaryVertex_[mesh_.from_vertex_handle(h0).idx()] = true;
      boundaryVertex_[mesh_.to_vertex_handle(h0).idx()] = true;
    }
  }
  buildGeometry(false);
}

void Body::buildGeometry(bool reuse) {
  const int nv = numVertices();
  const int nf = numFaces();
  std::uint64_t hg = 1469598103934665603ull;
  for (int i = 0; i < nv; ++i)
    for (int k = 0; k < 3; ++k)
      hg = fnv1a(hg, static_cast<std::uint64_t>(static_cast<std::int64_t>(std::llround(positions_(i, k) * 100.0))));
  fingerprint_.geometryHash = hg;

  // Per-face geometry.
  faceNormals_.resize(nf, 3);
  faceAreas_.resize(nf);
  vertexAreas_ = Eigen::VectorXd::Zero(nv);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d a = corner(f, 0), b = corner(f, 1), c = corner(f, 2);
    Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    faceAreas_(f) = 0.5 * len;
    faceNormals_.row(f) = (len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d(0, 0, 0)).transpose();
    for (int k = 0; k < 3; ++k) vertexAreas_(faces_(f, k)) += faceAreas_(f) / 3.0;
  }
  vertexNormals_ = Eigen::MatrixX3d::Zero(nv, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) vertexNormals_.row(faces_(f, k)) += faceAreas_(f) * faceNormals_.row(f);
  for (int i = 0; i < nv; ++i) {
    const double len = vertexNormals_.row(i).norm();
    if (len > 0) vertexNormals_.row(i) /= len;
  }
  double edgeSum = 0.0;
  int edgeCount = 0;
  for (const auto& eh : mesh_.edges()) {
    edgeSum += mesh_.calc_edge_length(eh);
    ++edgeCount;
  }
  meanEdgeLength_ = edgeCount > 0 ? edgeSum / edgeCount : 0.0;

  // Gradients of the hat functions, per face and corner: perpendicular to the opposite edge, pointing at the corner.
  std::vector<Eigen::Vector3d> grads(static_cast<size_t>(nf) * 3, Eigen::Vector3d::Zero());
  for (int f = 0; f < nf; ++f) {
    const double area = faceAreas_(f);
    if (area <= 0) continue;
    const Eigen::Vector3d n = faceNormals_.row(f).transpose();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = corner(f, (k + 2) % 3) - corner(f, (k + 1) % 3);
      grads[static_cast<size_t>(3 * f + k)] = n.cross(e) / (2.0 * area);
    }
  }
  auto cornerOf = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (faces_(f, k) == v) return k;
    return 0;
  };
  if (reuse) {
    // Same sparsity: recompute the values in place. Gradient (3#F x #V, by columns): entry (3f+c, v) is component
    // c of v's hat gradient in f; divergence (#V x 3#F): entry (v, 3f+c) is -A_f times the same.
    for (int v = 0; v < gradient_.outerSize(); ++v)
      for (SparseMatrix::InnerIterator it(gradient_, v); it; ++it) {
        const int f = static_cast<int>(it.row()) / 3, c = static_cast<int>(it.row()) % 3;
        it.valueRef() = grads[static_cast<size_t>(3 * f + cornerOf(f, v))](c);
      }
    for (int col = 0; col < divergence_.outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(divergence_, col); it; ++it) {
        const int f = col / 3, c = col % 3;
        it.valueRef() = -faceAreas_(f) * grads[static_cast<size_t>(3 * f + cornerOf(f, static_cast<int>(it.row())))](c);
      }
    // Laplacian: accumulate each face's 3x3 block at its entries (found by binary search in the column).
    double* values = laplacian_.valuePtr();
    const int* inner = laplacian_.innerIndexPtr();
    const int* outer = laplacian_.outerIndexPtr();
    std::fill(values, values + laplacian_.nonZeros(), 0.0);
    for (int f = 0; f < nf; ++f) {
      const double area = faceAreas_(f);
      if (area <= 0) continue;
      for (int j = 0; j < 3; ++j) {
        const int col = faces_(f, j);
        for (int k = 0; k < 3; ++k) {
          const int* at = std::lower_bound(inner + outer[col], inner + outer[col + 1], faces_(f, k));
          values[at - inner] += area * grads[static_cast<size_t>(3 * f + k)].dot(grads[static_cast<size_t>(3 * f + j)]);
        }
      }
    }
    for (int i = 0; i < nv; ++i) mass_.coeffRef(i, i) = vertexAreas_(i);
    return;
  }

  std::vector<Eigen::Triplet<double>> lt, gt, dt;
  lt.reserve(static_cast<size_t>(nf) * 9);
  gt.reserve(static_cast<size_t>(nf) * 9);
  dt.reserve(static_cast<size_t>(nf) * 9);
  for (int f = 0; f < nf; ++f) {
    const double area = faceAreas_(f); // a degenerate face gives explicit zeros: the sparsity is the connectivity's
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& gk = grads[static_cast<size_t>(3 * f + k)];
      for (int c = 0; c < 3; ++c) {
        gt.emplace_back(3 * f + c, faces_(f, k), gk(c));
        dt.emplace_back(faces_(f, k), 3 * f + c, -area * gk(c));
      }
      for (int j = 0; j < 3; ++j)
        lt.emplace_back(faces_(f, k), faces_(f, j), area * gk.dot(grads[static_cast<size_t>(3 * f + j)]));
    }
  }
  laplacian_.resize(nv, nv);
  laplacian_.setFromTriplets(lt.begin(), lt.end());
  gradient_.resize(3 * nf, nv);
  gradient_.setFromTriplets(gt.begin(), gt.end());
  divergence_.resize(nv, 3 * nf);
  divergence_.setFromTriplets(dt.begin(), dt.end());
  mass_.resize(nv, nv);
  std::vector<Eigen::Triplet<double>> mt;
  mt.reserve(nv);
  for (int i = 0; i < nv; ++i) mt.emplace_back(i, i, vertexAreas_(i));
  mass_.setFromTriplets(mt.begin(), mt.end());
}

Body Body::withPositions(Eigen::MatrixX3d positions, std::string name) const {
  if (positions.rows() != positions_.rows())
    throw InputError(name, std::to_string(positions.rows()) + " vertex positions for a mesh of " +
                               std::to_string(positions_.rows()) + " vertices");
  if (!positions.allFinite()) throw InputError(name, "vertex coordinates contain NaN or infinity");
  Body b;
  b.name_ = std::move(name);
  b.positions_ = std::move(positions);
  b.faces_ = faces_;
  b.mesh_ = mesh_;
  for (int i = 0; i < b.numVertices(); ++i)
    b.mesh_.set_point(TriMesh::VertexHandle(i),
                      TriMesh::Point(b.positions_(i, 0), b.positions_(i, 1), b.positions_(i, 2)));
  b.fingerprint_ = fingerprint_;
  b.faceAdjacency_ = faceAdjacency_;
  b.faceAdjacencyEdge_ = faceAdjacencyEdge_;
  b.vertexFace_ = vertexFace_;
  b.boundaryVertex_ = boundaryVertex_;
  b.hasBoundary_ = hasBoundary_;
  b.laplacian_ = laplacian_;
  b.gradient_ = gradient_;
  b.divergence_ = divergence_;
  b.mass_ = mass_;
  b.buildGeometry(true);
  return b;
}

Eigen::Vector3d Body::position(const SurfacePoint& p) const {
  return p.bary(0) * corner(p.face, 0) + p.bary(1) * corner(p.face, 1) + p.bary(2) * corner(p.face, 2);
}

SurfacePoint Body::vertexPoint(int vertex) const {
  const int f = vertexFace_(vertex);
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
    if (faces_(f, k) == vertex) b(k) = 1.0;
  return SurfacePoint(f, b);
}

int countBoundaryLoops(const Body& body) {
  const TriMesh& m = body.mesh();
  std::vector<bool> seen(m.n_halfedges(), false);
  int loops = 0;
  for (const auto& h : m.halfedges()) {
    if (!m.is_boundary(h) || seen[h.idx()]) continue;
    ++loops;
    auto c = h;
    size_t guard = 0;
    do {
      seen[c.idx()] = true;
      c = m.next_halfedge_handle(c);
    } while (c != h && ++guard <= m.n_halfedges());
  }
  return loops;
}

} // namespace stylevo
