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
#include <cstdint>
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
  // Each face's ring (CSR): its corners and their neighbours, i.e. the corners of the faces sharing a vertex with it.
  std::vector<int> faceRingStart, faceRing;
  std::vector<double> packedPositions; // x, y, z of each vertex, together (one cache line, not three)
  std::vector<int> packedFaces;        // the three corners of each face, together
  std::vector<int> degenerateFaces;    // faces of zero area (no gradient), ascending
  // Where each vertex's entry sits in a factor's permuted order (-1: not an unknown of it): the query scatters into
  // and gathers from that order itself instead of Eigen's permutation passes.
  std::vector<int> heatSlot, dirichletSlot, poissonSlot;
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

// A source element prepared for squared-distance queries: x -> |x - a - clamp((x - a).ab / |ab|^2, 0, 1) ab|^2.
struct DistanceElement {
  Eigen::Vector3d a, ab;
  double invLength2; // 1 / |ab|^2, 0 for a point
};

double squaredDistanceTo(const Eigen::Vector3d& x, const DistanceElement* elements, int numElements) {
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < numElements; ++e) {
    const DistanceElement& el = elements[e];
    const Eigen::Vector3d r = x - el.a;
    const double t = std::clamp(r.dot(el.ab) * el.invLength2, 0.0, 1.0);
    best = std::min(best, (r - t * el.ab).squaredNorm());
  }
  return best;
}

// Mean over face f of the unit vector pointing away from the nearest of its source elements (the gradient of the
// distance to them), by the centroid rule on an n x n subdivision of the face. For faces holding several elements.
Eigen::Vector3d sampledDirectionAway(const Eigen::Vector3d* c, const SourceElement* elements, int numElements, int n) {
  const Eigen::Vector3d &c0 = c[0], &c1 = c[1], &c2 = c[2];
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

// Integral of sqrt(t^2 + h2) over t in [t1, t2] (h2 >= 0, t1 <= t2): (t r)/2 + h2 asinh(t / h)/2 between the bounds,
// the difference of the asinh terms as one logarithm of positive, cancellation-free ratios.
double hypotIntegral(double t1, double t2, double h2) {
  const double r1 = std::sqrt(t1 * t1 + h2), r2 = std::sqrt(t2 * t2 + h2);
  double v = t2 * r2 - t1 * r1;
  if (h2 > 1e-20 * (t1 * t1 + t2 * t2)) { // else the term is below rounding (an end on this edge's line)
    double ratio;
    if (t1 >= 0.0)
      ratio = (t2 + r2) / (t1 + r1);
    else if (t2 <= 0.0)
      ratio = (r1 - t1) / (r2 - t2);
    else
      ratio = (t2 + r2) * (r1 - t1) / h2;
    v += h2 * std::log(ratio);
  }
  return 0.5 * v;
}

// Integral over s in [s1, s2] of |p + s d - q| (d a unit vector).
double pointDistanceIntegral(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double s1, double s2,
                             const Eigen::Vector3d& q) {
  const Eigen::Vector3d r = q - p;
  const double s0 = r.dot(d);
  const double h2 = (r - s0 * d).squaredNorm();
  return hypotIntegral(s1 - s0, s2 - s0, h2);
}

// Integral along the edge p + s d, s in [0, len] (d a unit vector), of the distance to the element e, which lies in
// the edge's plane; m is the unit normal, in that plane, of a segment element's direction u (unused for a point).
// A segment's distance is to its start, to its end or to its line (|signed distance|, linear in s) on at most four
// pieces of the edge, each integrated in closed form.
double edgeDistanceIntegral(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double len, const SourceElement& e,
                            const Eigen::Vector3d& u, double segLen, const Eigen::Vector3d& m) {
  if (segLen <= 0.0) return pointDistanceIntegral(p, d, 0.0, len, e.a);
  const Eigen::Vector3d r = p - e.a;
  const double t0 = r.dot(u), t1 = d.dot(u); // position along the segment: t0 + t1 s
  const double g0 = r.dot(m), g1 = d.dot(m); // signed distance to its line: g0 + g1 s
  std::array<double, 5> cuts;
  int n = 0;
  cuts[n++] = 0.0;
  auto cut = [&](double s) {
    if (s > 0.0 && s < len) cuts[n++] = s;
  };
  if (t1 != 0.0) {
    cut(-t0 / t1);
    cut((segLen - t0) / t1);
  }
  if (g1 != 0.0) cut(-g0 / g1);
  std::sort(cuts.begin() + 1, cuts.begin() + n);
  cuts[n++] = len;
  double sum = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const double s1 = cuts[i], s2 = cuts[i + 1];
    if (!(s2 > s1)) continue;
    const double mid = 0.5 * (s1 + s2), t = t0 + t1 * mid;
    if (t < 0.0)
      sum += pointDistanceIntegral(p, d, s1, s2, e.a);
    else if (t > segLen)
      sum += pointDistanceIntegral(p, d, s1, s2, e.b);
    else
      sum += std::abs(g0 + g1 * mid) * (s2 - s1); // no sign change inside the piece
  }
  return sum;
}

// Exact mean over face f of the unit vector pointing away from one source element in it: the mean gradient of the
// distance phi to the element, (1/A) times the boundary integral of phi n (divergence theorem; phi is Lipschitz),
// each edge's integral in closed form. 0 for a face of zero area.
Eigen::Vector3d exactDirectionAway(const Eigen::Vector3d* c, const SourceElement& e) {
  const Eigen::Vector3d cross = (c[1] - c[0]).cross(c[2] - c[0]);
  const double twiceArea = cross.norm();
  if (!(twiceArea > 0.0)) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d normal = cross / twiceArea;
  const Eigen::Vector3d ab = e.b - e.a;
  const double segLen = ab.norm();
  const Eigen::Vector3d u = segLen > 0.0 ? Eigen::Vector3d(ab / segLen) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d m = normal.cross(u);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d edge = c[(k + 1) % 3] - c[k];
    const double len = edge.norm();
    if (!(len > 0.0)) continue;
    const Eigen::Vector3d d = edge / len;
    sum += d.cross(normal) * edgeDistanceIntegral(c[k], d, len, e, u, segLen, m); // outward normal times integral
  }
  return sum * (2.0 / twiceArea);
}

// Merges the elements of one face whose union is a single element (the same point twice, a point on a segment,
// collinear segments that touch or overlap), so that the distance to the union keeps its exact direction: cutting
// a segment into pieces leaves the field as it was. tol: a length (points closer count as equal). Returns the new
// count; the merged elements are moved to the front.
int mergeElements(SourceElement* e, int n, double tol) {
  auto onSegment = [&](const Eigen::Vector3d& x, const SourceElement& s) {
    return (x - closestOnSegment(x, s)).norm() <= tol;
  };
  auto offLine = [](const Eigen::Vector3d& x, const SourceElement& s) { // distance to the line through s
    const Eigen::Vector3d d = (s.b - s.a).normalized(), r = x - s.a;
    return (r - r.dot(d) * d).norm();
  };
  bool merged = true;
  while (merged && n > 1) {
    merged = false;
    for (int i = 0; i < n && !merged; ++i) {
      for (int j = i + 1; j < n && !merged; ++j) {
        SourceElement& a = e[i];
        const SourceElement& b = e[j];
        const bool aPoint = (a.b - a.a).norm() <= tol, bPoint = (b.b - b.a).norm() <= tol;
        if (bPoint && onSegment(b.a, a)) {
          merged = true;
        } else if (aPoint && onSegment(a.a, b)) {
          a = b;
          merged = true;
        } else if (!aPoint && !bPoint && offLine(b.a, a) <= tol && offLine(b.b, a) <= tol &&
                   (onSegment(b.a, a) || onSegment(b.b, a) || onSegment(a.a, b))) {
          // Collinear and overlapping or touching: the union is the segment between the extreme endpoints.
          const Eigen::Vector3d dir = a.b - a.a;
          const double tb0 = (b.a - a.a).dot(dir), tb1 = (b.b - a.a).dot(dir), ta1 = dir.dot(dir);
          const Eigen::Vector3d lo = std::min(tb0, tb1) < 0.0 ? (tb0 < tb1 ? b.a : b.b) : a.a;
          const Eigen::Vector3d hi = std::max(tb0, tb1) > ta1 ? (tb0 > tb1 ? b.a : b.b) : a.b;
          a = {lo, hi};
          merged = true;
        }
        if (merged) {
          e[j] = e[n - 1];
          --n;
        }
      }
    }
  }
  return n;
}

// Throws when p is not a point of the body; what() names the source (built only then).
template <class Name>
void checkPoint(const Body& body, const SurfacePoint& p, const Name& what) {
  if (p.face < 0 || p.face >= body.numFaces())
    throw Error(body.name() + ": geodesic source " + what() + " has face " + std::to_string(p.face) +
                " out of range [0, " + std::to_string(body.numFaces()) + ")");
  if (!p.bary.allFinite())
    throw Error(body.name() + ": geodesic source " + what() + " has non-finite barycentric coordinates");
}

// The back-substitutions of A = P^T L D L^T P (a SimplicialLDLT) on y given in the factor's permuted order (y[P(i)]
// holds entry i of the right-hand side, and then of the solution): Eigen's solve without its permutation passes.
template <class Ldlt>
void backSubstitutePermuted(const Ldlt& f, Eigen::VectorXd& y) {
  f.matrixL().solveInPlace(y);
  y = f.vectorD().asDiagonal().inverse() * y;
  f.matrixU().solveInPlace(y);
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
  for (int f = 0; f < body.numFaces(); ++f)
    if (!(body.faceAreas()(f) > 0.0)) fac.degenerateFaces.push_back(f);
  // Face rings as unions of vertex rings, deduplicated with a stamp per vertex (linear time, no sorting).
  std::vector<int> stamp(nv, -1), ringStart(nv + 1, 0), ring;
  ring.reserve(static_cast<size_t>(fac.vertexFaceStart[nv]) + nv);
  for (int v = 0; v < nv; ++v) {
    for (int i = fac.vertexFaceStart[v]; i < fac.vertexFaceStart[v + 1]; ++i)
      for (int c = 0; c < 3; ++c) {
        const int x = body.faces()(fac.vertexFaces[i], c);
        if (stamp[x] != v) {
          stamp[x] = v;
          ring.push_back(x);
        }
      }
    if (stamp[v] != v) ring.push_back(v); // an isolated vertex is its own ring
    ringStart[v + 1] = static_cast<int>(ring.size());
  }
  std::fill(stamp.begin(), stamp.end(), -1);
  fac.faceRingStart.assign(body.numFaces() + 1, 0);
  fac.faceRing.reserve(12 * static_cast<size_t>(body.numFaces()));
  for (int f = 0; f < body.numFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = body.faces()(f, k);
      for (int i = ringStart[v]; i < ringStart[v + 1]; ++i)
        if (stamp[ring[i]] != f) {
          stamp[ring[i]] = f;
          fac.faceRing.push_back(ring[i]);
        }
    }
    fac.faceRingStart[f + 1] = static_cast<int>(fac.faceRing.size());
  }
  fac.packedFaces.resize(3 * static_cast<size_t>(body.numFaces()));
  for (int f = 0; f < body.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) fac.packedFaces[3 * static_cast<size_t>(f) + k] = body.faces()(f, k);
  fac.packedPositions.resize(3 * static_cast<size_t>(nv));
  for (int i = 0; i < nv; ++i)
    for (int c = 0; c < 3; ++c) fac.packedPositions[3 * static_cast<size_t>(i) + c] = body.positions()(i, c);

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
  auto slots = [nv](const Factors::Ldlt& f, const std::vector<int>* unknowns) {
    std::vector<int> slot(nv, -1);
    const int n = unknowns ? static_cast<int>(unknowns->size()) : nv;
    for (int i = 0; i < n; ++i) {
      const int p = f.permutationP().size() > 0 ? f.permutationP().indices()(i) : i;
      slot[unknowns ? (*unknowns)[i] : i] = p;
    }
    return slot;
  };
  fac.heatSlot = slots(fac.heat, nullptr);
  if (averageBoundaries_) fac.dirichletSlot = slots(fac.heatDirichlet, &fac.interior);
  if (!fac.free.empty()) fac.poissonSlot = slots(fac.poisson, &fac.free);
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

  // Source elements (a point is a segment with a == b) with the faces they lie in, and the heat they deposit (each
  // scattered once into its face's corners): a point's mass is pointWeight(), a segment's its length.
  struct Placed {
    int face;
    SourceElement e;
  };
  std::vector<Placed> elements;
  elements.reserve(points.size() + segments.size());
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(nv);
  const double w = pointWeight();
  const double tinyLength = 1e-9 * body.meanEdgeLength();
  const int* tri = fac.packedFaces.data();
  const double* xyz = fac.packedPositions.data();
  auto vertex = [xyz](int v) { return Eigen::Vector3d(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]); };
  auto position = [&](int f, const Eigen::Vector3d& bary) {
    return Eigen::Vector3d(bary(0) * vertex(tri[3 * f]) + bary(1) * vertex(tri[3 * f + 1]) +
                           bary(2) * vertex(tri[3 * f + 2]));
  };
  std::vector<int> heated; // corners given heat (repeats allowed)
  heated.reserve(3 * (points.size() + segments.size()));
  auto heat = [&](int f, int k, double amount) {
    u0(tri[3 * f + k]) += amount;
    heated.push_back(tri[3 * f + k]);
  };
  auto addPoint = [&](const SurfacePoint& p) {
    for (int k = 0; k < 3; ++k) heat(p.face, k, w * p.bary(k));
    const Eigen::Vector3d x = position(p.face, p.bary);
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
      const int v = tri[3 * p.face + nonzero];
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
    // Prefetch ahead (random points miss the cache): the corners 16 points on, their positions and heat 8 on.
    if (i + 16 < points.size() && points[i + 16].face >= 0 && points[i + 16].face < nf)
      __builtin_prefetch(tri + 3 * points[i + 16].face);
    if (i + 8 < points.size() && points[i + 8].face >= 0 && points[i + 8].face < nf)
      for (int k = 0; k < 3; ++k) {
        __builtin_prefetch(xyz + 3 * tri[3 * points[i + 8].face + k]);
        __builtin_prefetch(u0.data() + tri[3 * points[i + 8].face + k], 1);
      }
    checkPoint(body, points[i], [&] { return "point " + std::to_string(i); });
    addPoint(points[i]);
  }
  for (size_t i = 0; i < segments.size(); ++i) {
    const FaceSegment& s = segments[i];
    const SurfacePoint start = s.start(), end = s.end();
    checkPoint(body, start, [&] { return "segment " + std::to_string(i); });
    checkPoint(body, end, [&] { return "segment " + std::to_string(i); });
    const Eigen::Vector3d pa = position(s.face, s.a), pb = position(s.face, s.b);
    const double len = (pa - pb).norm();
    if (len < tinyLength) {
      addPoint(start);
      continue;
    }
    for (int k = 0; k < 3; ++k) heat(s.face, k, len * 0.5 * (s.a(k) + s.b(k)));
    elements.push_back({s.face, {pa, pb}});
  }
  double deposited = 0.0;
  for (int v : heated) deposited += std::abs(u0(v));
  if (!(deposited > 0.0))
    throw Error(body.name() + ": geodesic sources deposit no heat (barycentric coordinates all zero?)");

  // Group the elements by face: sort (face, index) keys, stable by construction.
  std::vector<uint64_t> keys(elements.size());
  for (size_t i = 0; i < elements.size(); ++i)
    keys[i] = (static_cast<uint64_t>(elements[i].face) << 32) | static_cast<uint64_t>(i);
  std::sort(keys.begin(), keys.end());
  std::vector<SourceElement> sorted(elements.size());
  struct SourceFace {
    int face, begin, end; // elements sorted[begin, end)
    Eigen::Vector3d y;    // A X . grad(b_k) = e_k . y with X the mean direction away from them over the face
  };
  std::vector<SourceFace> sourceFaces;
  for (size_t i = 0; i < keys.size(); ++i) {
    const Placed& p = elements[keys[i] & 0xffffffffu];
    sorted[i] = p.e;
    if (sourceFaces.empty() || sourceFaces.back().face != p.face)
      sourceFaces.push_back({p.face, static_cast<int>(i), static_cast<int>(i), Eigen::Vector3d::Zero()});
    ++sourceFaces.back().end;
  }

  // In faces holding a source the heat gradient cannot resolve the distance's kink, which would snap the zero set
  // to the nearest vertices; there X is the exact direction away from the face's sources, averaged over the face
  // (the divergence only needs its integral): in closed form for one element (after merging those whose union is
  // one), sampled for several.
  // A X . grad(b_k) = X . (n x e_k) / 2 = e_k . (X x n) / 2 (unit normal n, see the face pass below).
  for (size_t i = 0; i < sourceFaces.size(); ++i) {
    if (i + 4 < sourceFaces.size()) // corners of a face ahead: random sources miss the cache
      for (int k = 0; k < 3; ++k) __builtin_prefetch(xyz + 3 * tri[3 * sourceFaces[i + 4].face + k]);
    SourceFace& sf = sourceFaces[i];
    const Eigen::Vector3d c[3] = {vertex(tri[3 * sf.face]), vertex(tri[3 * sf.face + 1]), vertex(tri[3 * sf.face + 2])};
    sf.end = sf.begin + mergeElements(sorted.data() + sf.begin, sf.end - sf.begin, tinyLength);
    const Eigen::Vector3d x = sf.end - sf.begin == 1
                                  ? exactDirectionAway(c, sorted[sf.begin])
                                  : sampledDirectionAway(c, sorted.data() + sf.begin, sf.end - sf.begin, 8);
    const Eigen::Vector3d cross = (c[1] - c[0]).cross(c[2] - c[0]);
    const double twiceArea = cross.norm();
    sf.y = twiceArea > 0.0 ? Eigen::Vector3d(0.5 * x.cross(cross / twiceArea)) : Eigen::Vector3d::Zero();
  }

  // 1. Heat, in the factors' permuted orders: u0 is nonzero only at the heated corners.
  Eigen::VectorXd u(nv);
  {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(nv), yd;
    for (int v : heated) y(fac.heatSlot[v]) = u0(v);
    backSubstitutePermuted(fac.heat, y);
    if (averageBoundaries_) {
      yd = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(fac.interior.size()));
      for (int v : heated)
        if (fac.dirichletSlot[v] >= 0) yd(fac.dirichletSlot[v]) = u0(v);
      backSubstitutePermuted(fac.heatDirichlet, yd);
      for (int i = 0; i < nv; ++i) {
        const int d = fac.dirichletSlot[i];
        u(i) = 0.5 * (y(fac.heatSlot[i]) + (d >= 0 ? yd(d) : 0.0));
      }
    } else {
      for (int i = 0; i < nv; ++i) u(i) = y(fac.heatSlot[i]);
    }
  }

  // 2.-3. X = -grad u / |grad u| per face and the Poisson right-hand side -div X = sum_f A_f X_f . grad(b_v), in one
  // pass over the faces without forming X. In face f with edges e_k = c_{k+2} - c_{k+1} (opposite corner k) and unit
  // normal n, grad(b_k) = n x e_k / (2 A), so grad u = n x g / (2 A) with g = sum_k u_k e_k (in the face's plane),
  // X = -n x g / |g| and A X . grad(b_k) = -e_k . g / (2 |g|). In source faces X is the exact direction:
  // A X . grad(b_k) = e_k . (X x n) / 2.
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nv);
  {
    // On the packed corners and positions; faces of zero area (listed once per body) and source faces are the
    // exceptions, met in order.
    const double* uu = u.data();
    double* r = rhs.data();
    size_t nextSource = 0, nextDegenerate = 0;
    int stop = std::min(sourceFaces.empty() ? nf : sourceFaces[0].face,
                        fac.degenerateFaces.empty() ? nf : fac.degenerateFaces[0]);
    for (int f = 0; f < nf; ++f) {
      const int i0 = tri[3 * f], i1 = tri[3 * f + 1], i2 = tri[3 * f + 2];
      const double *q0 = xyz + 3 * i0, *q1 = xyz + 3 * i1, *q2 = xyz + 3 * i2;
      const double e0x = q2[0] - q1[0], e0y = q2[1] - q1[1], e0z = q2[2] - q1[2];
      const double e1x = q0[0] - q2[0], e1y = q0[1] - q2[1], e1z = q0[2] - q2[2];
      double yx, yy, yz; // A X . grad(b_k) = e_k . y
      if (f != stop) {
        // g = sum_k u_k e_k = (u0 - u2) e0 + (u1 - u2) e1 (the edges sum to 0)
        const double a = uu[i0] - uu[i2], b = uu[i1] - uu[i2];
        const double gx = a * e0x + b * e1x, gy = a * e0y + b * e1y, gz = a * e0z + b * e1z;
        const double n = std::sqrt(gx * gx + gy * gy + gz * gz);
        if (!(n > 1e-300) || !(n < std::numeric_limits<double>::infinity())) continue;
        const double scale = -0.5 / n;
        yx = gx * scale;
        yy = gy * scale;
        yz = gz * scale;
      } else {
        const bool degenerate = nextDegenerate < fac.degenerateFaces.size() && fac.degenerateFaces[nextDegenerate] == f;
        const bool source = nextSource < sourceFaces.size() && sourceFaces[nextSource].face == f;
        nextDegenerate += degenerate;
        Eigen::Vector3d y = Eigen::Vector3d::Zero();
        if (source) y = sourceFaces[nextSource++].y;
        stop = std::min(nextSource < sourceFaces.size() ? sourceFaces[nextSource].face : nf,
                        nextDegenerate < fac.degenerateFaces.size() ? fac.degenerateFaces[nextDegenerate] : nf);
        if (degenerate) continue;
        yx = y(0);
        yy = y(1);
        yz = y(2);
      }
      const double d0 = e0x * yx + e0y * yy + e0z * yz, d1 = e1x * yx + e1y * yy + e1z * yz;
      r[i0] += d0;
      r[i1] += d1;
      r[i2] -= d0 + d1;
    }
  }
  // Poisson, in its factor's permuted order: the right-hand side made compatible (zero sum per component: its
  // area-weighted mean removed, as solvePoisson does), phi = 0 at the pinned vertices.
  Eigen::VectorXd y;
  if (!fac.free.empty()) {
    std::vector<double> sum(fac.numComponents, 0.0);
    if (fac.numComponents == 1) { // the usual case: one running sum, not a chain through memory
      sum[0] = rhs.sum();
    } else {
      for (int i = 0; i < nv; ++i) sum[fac.component[i]] += rhs(i);
    }
    for (int c = 0; c < fac.numComponents; ++c) sum[c] = fac.componentArea[c] > 0 ? sum[c] / fac.componentArea[c] : 0.0;
    y.resize(static_cast<Eigen::Index>(fac.free.size()));
    for (int i = 0; i < nv; ++i) {
      const int slot = fac.poissonSlot[i];
      if (slot >= 0) y(slot) = rhs(i) - sum[fac.component[i]] * body.vertexAreas()(i);
    }
    backSubstitutePermuted(fac.poisson, y);
  }
  auto phiAt = [&](int v) { return fac.free.empty() || fac.poissonSlot[v] < 0 ? 0.0 : y(fac.poissonSlot[v]); };

  // 4. Shift per component. The corners of the source faces and their neighbours (the corners of the faces sharing
  // a vertex with a source face) have a known distance, to the sources of the source faces they touch (a geodesic
  // that short is straight): the constant is the mean of phi minus that distance over them. Each source face visits
  // the precomputed rings of its corners (a vertex seen twice only takes the minimum).
  std::vector<double> known2(nv, std::numeric_limits<double>::infinity()); // squared known distances
  std::vector<int> touched;
  touched.reserve(12 * sourceFaces.size());
  std::vector<DistanceElement> prepared;
  for (size_t i = 0; i < sourceFaces.size(); ++i) {
    // Prefetch ahead (random sources miss the cache at every level): the ring bounds 16 faces on, the ring 8 on,
    // the ring's positions and known distances 4 on.
    if (i + 16 < sourceFaces.size()) __builtin_prefetch(&fac.faceRingStart[sourceFaces[i + 16].face]);
    if (i + 8 < sourceFaces.size()) __builtin_prefetch(&fac.faceRing[fac.faceRingStart[sourceFaces[i + 8].face]]);
    if (i + 4 < sourceFaces.size()) {
      const int g = sourceFaces[i + 4].face;
      for (int j = fac.faceRingStart[g]; j < fac.faceRingStart[g + 1]; ++j) {
        __builtin_prefetch(xyz + 3 * fac.faceRing[j]);
        __builtin_prefetch(&known2[fac.faceRing[j]], 1);
      }
    }
    const SourceFace& sf = sourceFaces[i];
    prepared.clear();
    for (int e = sf.begin; e < sf.end; ++e) {
      const Eigen::Vector3d ab = sorted[e].b - sorted[e].a;
      const double l2 = ab.squaredNorm();
      prepared.push_back({sorted[e].a, ab, l2 > 0.0 ? 1.0 / l2 : 0.0});
    }
    for (int j = fac.faceRingStart[sf.face]; j < fac.faceRingStart[sf.face + 1]; ++j) {
      const int v = fac.faceRing[j];
      double& kv = known2[v];
      if (kv == std::numeric_limits<double>::infinity()) touched.push_back(v);
      kv = std::min(kv, squaredDistanceTo(vertex(v), prepared.data(), static_cast<int>(prepared.size())));
    }
  }
  std::vector<double> offset(fac.numComponents, 0.0);
  std::vector<int> count(fac.numComponents, 0);
  for (int v : touched) {
    offset[fac.component[v]] += phiAt(v) - std::sqrt(known2[v]);
    ++count[fac.component[v]];
  }
  for (int c = 0; c < fac.numComponents; ++c)
    offset[c] = count[c] > 0 ? offset[c] / count[c] : std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd phi(nv);
  for (int i = 0; i < nv; ++i) {
    const double o = offset[fac.component[i]];
    phi(i) = std::isnan(o) ? std::numeric_limits<double>::infinity() : std::max(0.0, phiAt(i) - o);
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
