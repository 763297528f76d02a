// Heat-method geodesic distance: Crane, Weischedel, Wardetzky, "Geodesics in Heat", ACM TOG 2013, Algorithm 1,
// with the boundary treatment of section 3.4 and sources along curve segments (ALGORITHMS.md).
//   1. (M + tL) u = u0              heat flow for time t (one backward-Euler step)
//   2. X = -grad u / |grad u|       per face
//   3. L phi = -div X               (Body: div * grad == -L, so the Laplacian of the paper is -L)
//   4. shift phi to 0 on the sources, clamp at 0.
#include "core/geodesic/heat_geodesics.h"

#include "core/util/error.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <numeric>
#include <string>
#include <thread>

namespace stylevo {

struct HeatGeodesicSolver::Factors {
  using Ldlt = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>;
  Ldlt heat;                  // M + tL, all vertices (Neumann)
  Ldlt heatDirichlet;         // (M + tL) restricted to interior vertices (only when averaging boundary conditions)
  Ldlt poisson;               // L with one vertex per connected component removed (pinned to 0)
  std::vector<int> interior;  // interior vertex ids (Dirichlet unknowns)
  std::vector<int> free;      // non-pinned vertex ids (Poisson unknowns)
  std::vector<int> component; // #V connected component of each vertex
  std::vector<double> componentArea;
  int numComponents = 0;
  std::vector<int> vertexFaceStart, vertexFaces; // faces around each vertex (CSR)
};

namespace {

// Rows/columns `keep` of a square sparse matrix.
SparseMatrix restrict(const SparseMatrix& a, const std::vector<int>& keep) {
  std::vector<int> index(a.rows(), -1);
  for (size_t i = 0; i < keep.size(); ++i) index[keep[i]] = static_cast<int>(i);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(a.nonZeros());
  for (int c = 0; c < a.outerSize(); ++c) {
    if (index[c] < 0) continue;
    for (SparseMatrix::InnerIterator it(a, c); it; ++it)
      if (index[it.row()] >= 0) t.emplace_back(index[it.row()], index[c], it.value());
  }
  SparseMatrix r(static_cast<int>(keep.size()), static_cast<int>(keep.size()));
  r.setFromTriplets(t.begin(), t.end());
  return r;
}

// The cotan Laplacian with its negative edge weights (positive off-diagonal entries: edges whose opposite angles sum
// to more than pi) set to 0 and the diagonal rebalanced. Then M + tL is a Stieltjes matrix: its inverse is
// non-negative (the heat stays positive: no spurious sign flips of grad u on meshes with obtuse triangles) and its
// Cholesky factor has non-positive off-diagonals, so back-substitution keeps the relative accuracy of the far
// field's tiny heat values instead of drowning them in rounding noise.
SparseMatrix nonNegativeWeights(const SparseMatrix& l) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(l.nonZeros());
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(l.rows());
  for (int c = 0; c < l.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(l, c); it; ++it) {
      if (it.row() == it.col() || it.value() >= 0.0) continue;
      t.emplace_back(it.row(), it.col(), it.value());
      diag(it.row()) -= it.value();
    }
  }
  for (int i = 0; i < l.rows(); ++i) t.emplace_back(i, i, diag(i));
  SparseMatrix r(l.rows(), l.cols());
  r.setFromTriplets(t.begin(), t.end());
  return r;
}

// Area of a triangle from its side lengths (Heron, in the cancellation-free ordering); 0 for a violated triangle
// inequality.
double heronArea(double a, double b, double c) {
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  const double q = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return q > 0.0 ? 0.25 * std::sqrt(q) : 0.0;
}

// Half the cotangent of the angle opposite side a in a triangle with sides a, b, c.
double halfCot(double a, double b, double c) {
  const double area = heronArea(a, b, c);
  return area > 0.0 ? (b * b + c * c - a * a) / (8.0 * area) : 0.0;
}

// Cotan Laplacian (PSD, #V x #V) of the intrinsic Delaunay triangulation of the body (Bobenko & Springborn 2007):
// edges whose cotan weight is negative are flipped intrinsically (lengths from the unfolded pair of triangles) until
// none is left, so every weight is >= 0 and M + tL obeys the maximum principle, on the same vertices and the same
// metric as the mesh. Flips OpenMesh cannot represent (the flipped edge already exists) are skipped; the few weights
// they leave negative are set to 0.
SparseMatrix intrinsicDelaunayLaplacian(const Body& body, int* flips) {
  TriMesh mesh = body.mesh();
  OpenMesh::EPropHandleT<double> length;
  mesh.add_property(length);
  for (auto eh : mesh.edges()) mesh.property(length, eh) = mesh.calc_edge_length(eh);
  auto len = [&](TriMesh::HalfedgeHandle h) { return mesh.property(length, mesh.edge_handle(h)); };
  // Cotan weight of an edge: half-cotangents of the angles opposite it in its one or two faces.
  auto weight = [&](TriMesh::EdgeHandle eh) {
    double w = 0.0;
    for (int side = 0; side < 2; ++side) {
      const auto h = mesh.halfedge_handle(eh, side);
      if (mesh.is_boundary(h)) continue;
      const auto n = mesh.next_halfedge_handle(h);
      w += halfCot(len(h), len(n), len(mesh.next_halfedge_handle(n)));
    }
    return w;
  };
  std::vector<TriMesh::EdgeHandle> queue(mesh.edges_begin(), mesh.edges_end());
  std::vector<char> queued(mesh.n_edges(), 1);
  int count = 0;
  const size_t maxFlips = 20 * mesh.n_edges();
  while (!queue.empty() && static_cast<size_t>(count) < maxFlips) {
    const auto eh = queue.back();
    queue.pop_back();
    queued[eh.idx()] = 0;
    if (mesh.is_boundary(eh) || weight(eh) >= -1e-12 || !mesh.is_flip_ok(eh)) continue;
    // Unfold the two triangles i-j-k and j-i-l into the plane; the new edge runs k-l.
    const auto h0 = mesh.halfedge_handle(eh, 0), h1 = mesh.halfedge_handle(eh, 1);
    const double lij = len(h0);
    const double ljk = len(mesh.next_halfedge_handle(h0)), lki = len(mesh.prev_halfedge_handle(h0));
    const double lil = len(mesh.next_halfedge_handle(h1)), llj = len(mesh.prev_halfedge_handle(h1));
    const double xk = (lki * lki - ljk * ljk + lij * lij) / (2.0 * lij);
    const double yk = std::sqrt(std::max(0.0, lki * lki - xk * xk));
    const double xl = (lil * lil - llj * llj + lij * lij) / (2.0 * lij);
    const double yl = -std::sqrt(std::max(0.0, lil * lil - xl * xl));
    const double lkl = std::hypot(xk - xl, yk - yl);
    const std::array<TriMesh::HalfedgeHandle, 4> outer = {mesh.next_halfedge_handle(h0), mesh.prev_halfedge_handle(h0),
                                                          mesh.next_halfedge_handle(h1), mesh.prev_halfedge_handle(h1)};
    mesh.flip(eh);
    mesh.property(length, eh) = lkl;
    ++count;
    for (const auto h : outer) {
      const auto e = mesh.edge_handle(h);
      if (!queued[e.idx()]) {
        queued[e.idx()] = 1;
        queue.push_back(e);
      }
    }
  }
  if (flips) *flips = count;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(4 * mesh.n_edges() + body.numVertices());
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(body.numVertices());
  for (auto eh : mesh.edges()) {
    const double w = std::max(0.0, weight(eh));
    if (w == 0.0) continue;
    const auto h = mesh.halfedge_handle(eh, 0);
    const int i = mesh.from_vertex_handle(h).idx(), j = mesh.to_vertex_handle(h).idx();
    t.emplace_back(i, j, -w);
    t.emplace_back(j, i, -w);
    diag(i) += w;
    diag(j) += w;
  }
  for (int i = 0; i < body.numVertices(); ++i) t.emplace_back(i, i, diag(i));
  SparseMatrix l(body.numVertices(), body.numVertices());
  l.setFromTriplets(t.begin(), t.end());
  return l;
}

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

struct SourceElement {
  Eigen::Vector3d a, b; // a segment; a point when a == b
};

Eigen::Vector3d closestOnSegment(const Eigen::Vector3d& x, const SourceElement& e) {
  const Eigen::Vector3d ab = e.b - e.a;
  const double l2 = ab.squaredNorm();
  if (l2 <= 0.0) return e.a;
  return e.a + std::clamp((x - e.a).dot(ab) / l2, 0.0, 1.0) * ab;
}

// Mean over face f of the unit vector pointing away from the nearest of its source elements (the gradient of the
// distance to them), by the centroid rule on an n x n subdivision of the face.
Eigen::Vector3d meanDirectionAway(const Body& body, int f, const SourceElement* elements, int numElements, int n) {
  const Eigen::Vector3d c0 = body.corner(f, 0), c1 = body.corner(f, 1), c2 = body.corner(f, 2);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  auto sample = [&](double i, double j) { // sub-triangle centroid at lattice coordinates (i, j) / n
    const Eigen::Vector3d x = c0 + (i / n) * (c1 - c0) + (j / n) * (c2 - c0);
    Eigen::Vector3d best = Eigen::Vector3d::Zero();
    double bestDist = std::numeric_limits<double>::infinity();
    for (int e = 0; e < numElements; ++e) {
      const Eigen::Vector3d d = x - closestOnSegment(x, elements[e]);
      const double l = d.norm();
      if (l < bestDist) {
        bestDist = l;
        best = l > 0.0 ? Eigen::Vector3d(d / l) : Eigen::Vector3d::Zero();
      }
    }
    sum += best;
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; i + j < n; ++j) {
      sample(i + 1.0 / 3.0, j + 1.0 / 3.0);                    // upward sub-triangle
      if (i + j < n - 1) sample(i + 2.0 / 3.0, j + 2.0 / 3.0); // downward sub-triangle
    }
  }
  return sum / (n * n);
}

void checkPoint(const Body& body, const SurfacePoint& p, const std::string& what) {
  if (p.face < 0 || p.face >= body.numFaces())
    throw Error(body.name() + ": geodesic source " + what + " has face " + std::to_string(p.face) +
                " out of range [0, " + std::to_string(body.numFaces()) + ")");
  if (!p.bary.allFinite())
    throw Error(body.name() + ": geodesic source " + what + " has non-finite barycentric coordinates");
}

} // namespace

HeatGeodesicSolver::HeatGeodesicSolver(const Body& body, HeatGeodesicOptions options)
    : body_(body), options_(options), factors_(std::make_unique<Factors>()) {
  const double h = body.meanEdgeLength();
  if (!(h > 0.0)) throw Error(body.name() + ": heat geodesics need a mesh with edges of positive length");
  if (!(options.timeScale > 0.0) || !std::isfinite(options.timeScale))
    throw Error(body.name() + ": heat geodesic time scale must be positive, got " + std::to_string(options.timeScale));
  time_ = options.timeScale * h * h;
  const int nv = body.numVertices();
  Factors& fac = *factors_;

  // Connected components over faces of positive area (those that contribute to L).
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  for (int f = 0; f < body.numFaces(); ++f) {
    if (!(body.faceAreas()(f) > 0.0)) continue;
    const int r0 = findRoot(parent, body.faces()(f, 0));
    for (int k = 1; k < 3; ++k) {
      const int rk = findRoot(parent, body.faces()(f, k));
      if (rk != r0) parent[rk] = r0;
    }
  }
  fac.component.assign(nv, -1);
  std::vector<int> rootComponent(nv, -1);
  for (int i = 0; i < nv; ++i) {
    const int r = findRoot(parent, i);
    if (rootComponent[r] < 0) {
      rootComponent[r] = fac.numComponents++;
      fac.componentArea.push_back(0.0);
    } else {
      fac.free.push_back(i); // the first vertex of each component is pinned
    }
    fac.component[i] = rootComponent[r];
    fac.componentArea[fac.component[i]] += body.vertexAreas()(i);
  }

  fac.vertexFaceStart.assign(nv + 1, 0);
  for (int f = 0; f < body.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) ++fac.vertexFaceStart[body.faces()(f, k) + 1];
  for (int i = 0; i < nv; ++i) fac.vertexFaceStart[i + 1] += fac.vertexFaceStart[i];
  fac.vertexFaces.resize(fac.vertexFaceStart[nv]);
  {
    std::vector<int> fill(fac.vertexFaceStart.begin(), fac.vertexFaceStart.end() - 1);
    for (int f = 0; f < body.numFaces(); ++f)
      for (int k = 0; k < 3; ++k) fac.vertexFaces[fill[body.faces()(f, k)]++] = f;
  }

  const SparseMatrix heatLaplacian = options.intrinsicDelaunay ? intrinsicDelaunayLaplacian(body, &intrinsicFlips_)
                                                               : nonNegativeWeights(body.cotanLaplacian());
  const SparseMatrix heatMatrix = SparseMatrix(body.lumpedMass() + time_ * heatLaplacian);
  for (int i = 0; i < nv; ++i)
    if (!body.boundaryVertices()[i]) fac.interior.push_back(i);
  averageBoundaries_ = options.averageBoundaryConditions && body.hasBoundary() && !fac.interior.empty();

  // The factorisations are independent: the heat one on a second thread when allowed.
  auto factorHeat = [&] {
    fac.heat.compute(heatMatrix);
    if (fac.heat.info() != Eigen::Success)
      throw Error(body.name() + ": factorisation of the heat operator M + tL failed (degenerate faces?)");
  };
  auto factorRest = [&] {
    if (!fac.free.empty()) {
      fac.poisson.compute(restrict(body.cotanLaplacian(), fac.free));
      if (fac.poisson.info() != Eigen::Success)
        throw Error(body.name() + ": factorisation of the cotan Laplacian failed (degenerate faces?)");
    }
    if (averageBoundaries_) {
      fac.heatDirichlet.compute(restrict(heatMatrix, fac.interior));
      if (fac.heatDirichlet.info() != Eigen::Success)
        throw Error(body.name() + ": factorisation of the Dirichlet heat operator failed");
    }
  };
  if (options.parallelFactorisation) {
    std::exception_ptr heatError, restError;
    std::thread worker([&] {
      try {
        factorHeat();
      } catch (...) {
        heatError = std::current_exception();
      }
    });
    try {
      factorRest();
    } catch (...) {
      restError = std::current_exception();
    }
    worker.join();
    if (heatError) std::rethrow_exception(heatError);
    if (restError) std::rethrow_exception(restError);
  } else {
    factorHeat();
    factorRest();
  }
}

HeatGeodesicSolver::~HeatGeodesicSolver() = default;

double HeatGeodesicSolver::pointWeight() const {
  // A backward-Euler heat step from a unit point source decays like (2 pi t)^-1 sqrt(pi sqrt(t) / (2 d)) e^(-d/sqrt t),
  // from a unit-density line like (2 sqrt t)^-1 e^(-d/sqrt t): equal at distance d for a point mass
  // sqrt(2 pi d sqrt t). Matched at d = 20 sqrt(t); elsewhere the mismatch moves the equidistant set of a point and a
  // curve by about sqrt(t) ln(d / 20 sqrt t) / 4.
  return std::sqrt(40.0 * M_PI * time_);
}

Eigen::VectorXd HeatGeodesicSolver::solveHeat(const Eigen::VectorXd& rhs) const {
  if (rhs.size() != body_.numVertices()) throw Error(body_.name() + ": heat right-hand side has the wrong size");
  return factors_->heat.solve(rhs);
}

Eigen::VectorXd HeatGeodesicSolver::solveHeatDirichlet(const Eigen::VectorXd& rhs) const {
  if (!averageBoundaries_) return solveHeat(rhs);
  if (rhs.size() != body_.numVertices()) throw Error(body_.name() + ": heat right-hand side has the wrong size");
  const Factors& fac = *factors_;
  Eigen::VectorXd r(fac.interior.size());
  for (size_t i = 0; i < fac.interior.size(); ++i) r(i) = rhs(fac.interior[i]);
  const Eigen::VectorXd x = fac.heatDirichlet.solve(r);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(body_.numVertices());
  for (size_t i = 0; i < fac.interior.size(); ++i) u(fac.interior[i]) = x(i);
  return u;
}

Eigen::VectorXd HeatGeodesicSolver::solvePoisson(const Eigen::VectorXd& rhs) const {
  if (rhs.size() != body_.numVertices()) throw Error(body_.name() + ": Poisson right-hand side has the wrong size");
  const Factors& fac = *factors_;
  const int nv = body_.numVertices();
  // Make the right-hand side compatible (zero sum per component) by removing its area-weighted mean.
  std::vector<double> sum(fac.numComponents, 0.0);
  for (int i = 0; i < nv; ++i) sum[fac.component[i]] += rhs(i);
  Eigen::VectorXd r(fac.free.size());
  for (size_t i = 0; i < fac.free.size(); ++i) {
    const int v = fac.free[i];
    const int c = fac.component[v];
    r(i) = rhs(v) - (fac.componentArea[c] > 0 ? sum[c] * body_.vertexAreas()(v) / fac.componentArea[c] : 0.0);
  }
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(nv);
  if (!fac.free.empty()) {
    const Eigen::VectorXd x = fac.poisson.solve(r);
    for (size_t i = 0; i < fac.free.size(); ++i) phi(fac.free[i]) = x(i);
  }
  return phi;
}

Eigen::VectorXd HeatGeodesicSolver::distance(const std::vector<SurfacePoint>& points,
                                             const SurfacePolyline& segments) const {
  const Body& body = body_;
  const Factors& fac = *factors_;
  const int nv = body.numVertices();
  const int nf = body.numFaces();
  if (points.empty() && segments.empty())
    throw Error(body.name() + ": geodesic distance query without any source point or segment");

  // Source elements (a point is a segment with a == b) with the faces they lie in, and the heat they deposit: a
  // point's mass is pointWeight(), a segment's its length. Flat arrays sorted by face (no per-face containers), so
  // the per-source work is a few arithmetic operations and the query stays at its back-substitutions.
  std::vector<std::pair<int, SourceElement>> elements;
  elements.reserve(points.size() + segments.size());
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(nv);
  const double w = pointWeight();
  const double tinyLength = 1e-9 * body.meanEdgeLength();
  auto addPoint = [&](const SurfacePoint& p) {
    for (int k = 0; k < 3; ++k) u0(body.faces()(p.face, k)) += w * p.bary(k);
    const Eigen::Vector3d x = body.position(p);
    elements.push_back({p.face, {x, x}});
    // A point on a vertex or an edge also lies in the faces around it.
    int zeros = 0, nonzero = -1;
    for (int k = 0; k < 3; ++k) {
      if (p.bary(k) < 1e-9)
        ++zeros;
      else
        nonzero = k;
    }
    if (zeros == 2) {
      const int v = body.faces()(p.face, nonzero);
      for (int i = fac.vertexFaceStart[v]; i < fac.vertexFaceStart[v + 1]; ++i)
        if (fac.vertexFaces[i] != p.face) elements.push_back({fac.vertexFaces[i], {x, x}});
    } else if (zeros == 1) {
      for (int k = 0; k < 3; ++k) {
        // Edge k (corners k, k+1) holds the point when the opposite corner's coordinate is ~0.
        if (p.bary((k + 2) % 3) < 1e-9 && body.faceAdjacency()(p.face, k) >= 0)
          elements.push_back({body.faceAdjacency()(p.face, k), {x, x}});
      }
    }
  };
  for (size_t i = 0; i < points.size(); ++i) {
    checkPoint(body, points[i], "point " + std::to_string(i));
    addPoint(points[i]);
  }
  for (size_t i = 0; i < segments.size(); ++i) {
    const FaceSegment& s = segments[i];
    checkPoint(body, s.start(), "segment " + std::to_string(i));
    checkPoint(body, s.end(), "segment " + std::to_string(i));
    const Eigen::Vector3d pa = body.position(s.start()), pb = body.position(s.end());
    const double len = (pa - pb).norm();
    if (len < tinyLength) {
      addPoint(s.start());
      continue;
    }
    for (int k = 0; k < 3; ++k) u0(body.faces()(s.face, k)) += len * 0.5 * (s.a(k) + s.b(k));
    elements.push_back({s.face, {pa, pb}});
  }
  if (!(u0.cwiseAbs().sum() > 0.0))
    throw Error(body.name() + ": geodesic sources deposit no heat (barycentric coordinates all zero?)");
  std::stable_sort(elements.begin(), elements.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<SourceElement> sorted(elements.size());
  std::vector<int> sourceFaces, sourceStart; // faces holding sources; their elements sorted[start[i], start[i+1])
  std::vector<int> faceSource(nf, -1);       // index into sourceFaces, or -1
  for (size_t i = 0; i < elements.size(); ++i) {
    sorted[i] = elements[i].second;
    if (i == 0 || elements[i].first != elements[i - 1].first) {
      faceSource[elements[i].first] = static_cast<int>(sourceFaces.size());
      sourceFaces.push_back(elements[i].first);
      sourceStart.push_back(static_cast<int>(i));
    }
  }
  sourceStart.push_back(static_cast<int>(elements.size()));

  // 1. Heat.
  Eigen::VectorXd u = fac.heat.solve(u0);
  if (averageBoundaries_) u = 0.5 * (u + solveHeatDirichlet(u0));

  // 2. Normalised negative gradient per face. In faces holding a source the heat gradient cannot resolve the
  // distance's kink, which would snap the zero set to the nearest vertices; there X is the exact direction away
  // from the face's sources, averaged over the face (the divergence only needs its integral).
  Eigen::VectorXd x = body.gradient() * u;
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d g = x.segment<3>(3 * f);
    const double n = g.norm();
    if (n > 1e-300 && std::isfinite(n))
      x.segment<3>(3 * f) = -g / n;
    else
      x.segment<3>(3 * f).setZero();
  }
  for (size_t i = 0; i < sourceFaces.size(); ++i)
    x.segment<3>(3 * sourceFaces[i]) =
        meanDirectionAway(body, sourceFaces[i], sorted.data() + sourceStart[i], sourceStart[i + 1] - sourceStart[i], 8);

  // 3. Poisson.
  const Eigen::VectorXd div = body.divergence() * x;
  Eigen::VectorXd phi = solvePoisson(-div);

  // 4. Shift per component. The corners of the source faces and of the ring of faces around them (sharing a vertex
  // with one) have a known distance, to the sources of the source faces they touch (a geodesic that short is
  // straight): the constant is the mean of phi minus that distance over them. Every (source face, ring face) pair
  // is visited through the vertices they share, possibly more than once: the minimum does not mind.
  std::vector<double> known(nv, std::numeric_limits<double>::infinity());
  std::vector<int> touched;
  auto addCorners = [&](int f, int source) {
    for (int k = 0; k < 3; ++k) {
      const int v = body.faces()(f, k);
      const Eigen::Vector3d c = body.positions().row(v).transpose();
      double best = known[v];
      if (best == std::numeric_limits<double>::infinity()) touched.push_back(v);
      for (int e = sourceStart[source]; e < sourceStart[source + 1]; ++e)
        best = std::min(best, (c - closestOnSegment(c, sorted[e])).norm());
      known[v] = best;
    }
  };
  for (size_t i = 0; i < sourceFaces.size(); ++i) {
    const int f = sourceFaces[i];
    addCorners(f, static_cast<int>(i));
    for (int k = 0; k < 3; ++k) {
      const int v = body.faces()(f, k);
      for (int j = fac.vertexFaceStart[v]; j < fac.vertexFaceStart[v + 1]; ++j) {
        const int g = fac.vertexFaces[j];
        if (faceSource[g] < 0) addCorners(g, static_cast<int>(i));
      }
    }
  }
  std::vector<double> offset(fac.numComponents, 0.0);
  std::vector<int> count(fac.numComponents, 0);
  for (int v : touched) {
    offset[fac.component[v]] += phi(v) - known[v];
    ++count[fac.component[v]];
  }
  for (int i = 0; i < nv; ++i) {
    const int c = fac.component[i];
    if (count[c] > 0)
      phi(i) = std::max(0.0, phi(i) - offset[c] / count[c]);
    else
      phi(i) = std::numeric_limits<double>::infinity();
  }
  return phi;
}

double interpolate(const Body& body, const Eigen::VectorXd& vertexValues, const SurfacePoint& p) {
  if (p.face < 0 || p.face >= body.numFaces())
    throw Error(body.name() + ": interpolation at face " + std::to_string(p.face) + " out of range");
  if (vertexValues.size() != body.numVertices())
    throw Error(body.name() + ": interpolation of a field with " + std::to_string(vertexValues.size()) +
                " values on a body with " + std::to_string(body.numVertices()) + " vertices");
  return p.bary(0) * vertexValues(body.faces()(p.face, 0)) + p.bary(1) * vertexValues(body.faces()(p.face, 1)) +
         p.bary(2) * vertexValues(body.faces()(p.face, 2));
}

} // namespace stylevo
