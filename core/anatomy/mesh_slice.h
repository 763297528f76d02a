#pragma once
// Internal to core/anatomy: plane slices of a triangle mesh (loops of edge crossings, face by face), tape girths
// (2D convex hull length), vertex adjacency and flood fills. Works on raw arrays so the generator can measure a
// body before it builds a Body.
#include "core/mesh/face_segment.h"

#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace stylevo::anatomy_detail {

// Faces by height, for slicing one mesh by many horizontal planes (the generator's measurements and landmarks):
// bin b holds, in increasing order, every face whose y-range meets [y0 + b * bin, y0 + (b + 1) * bin].
struct HeightIndex {
  double y0 = 0, bin = 1;
  std::vector<int> start, faces; // CSR: faces of bin b are faces[start[b] .. start[b+1])
};
HeightIndex heightIndex(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces, double bin = 1.0);

struct MeshArrays {
  const Eigen::MatrixX3d* positions = nullptr;
  const Eigen::MatrixX3i* faces = nullptr;
  const Eigen::MatrixX3i* adjacency = nullptr; // face across edge k (edge k: corner k -> k+1), -1 on the boundary
  const HeightIndex* heights = nullptr;        // optional, for these positions: speeds up slices with n = +Y
};

// Face adjacency of a triangle mesh (edge k of face f runs faces(f,k) -> faces(f,(k+1)%3)).
Eigen::MatrixX3i faceAdjacency(const Eigen::MatrixX3i& faces);
// Vertex neighbours (CSR: neighbours of i are adj[start[i] .. start[i+1])).
struct VertexGraph {
  std::vector<int> start, adj;
};
VertexGraph vertexGraph(int numVertices, const Eigen::MatrixX3i& faces);

struct SliceLoop {
  std::vector<Eigen::Vector3d> points; // one per crossed edge, in walking order
  std::vector<SurfacePoint> where;     // the same points as surface points (in the face entered next)
  std::vector<int> faces;              // faces[k] lies between points[k] and points[k+1] (wrapping when closed)
  bool closed = true;
};

// Loops of the plane n.x = c on the mesh (vertices exactly on the plane count as positive).
std::vector<SliceLoop> slice(const MeshArrays& m, const Eigen::Vector3d& n, double c);

// The polyline from point i to point j of a loop walking forward, as face segments.
SurfacePolyline loopPolyline(const MeshArrays& m, const SliceLoop& loop, int i, int j);

// Length of the convex hull of points projected onto the plane with normal n.
double hullPerimeter(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& n);
// Whether the loop (projected onto the plane with normal n) encloses p (winding number).
bool loopEncloses(const SliceLoop& loop, const Eigen::Vector3d& n, const Eigen::Vector3d& p);
// Index of the loop enclosing p; when none does, the loop whose points come nearest p. -1 for no loops.
int loopAround(const std::vector<SliceLoop>& loops, const Eigen::Vector3d& n, const Eigen::Vector3d& p);

// Vertices reachable from seed through vertices for which keep(v) holds (seed must satisfy keep).
std::vector<int> floodFill(const VertexGraph& g, int seed, const std::function<bool(int)>& keep);
// Nearest vertex to p among those with keep(v) (all when keep is empty); -1 when none.
int nearestVertex(const Eigen::MatrixX3d& P, const Eigen::Vector3d& p, const std::function<bool(int)>& keep = {});

// Barycentric coordinates of x (a point on or near the face) in face f, clamped to the triangle.
Eigen::Vector3d baryOf(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F, int f, const Eigen::Vector3d& x);

// Orthonormal basis (e1, e2) perpendicular to unit n.
void perpendicularBasis(const Eigen::Vector3d& n, Eigen::Vector3d& e1, Eigen::Vector3d& e2);

} // namespace stylevo::anatomy_detail
