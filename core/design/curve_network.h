#pragma once
// The explicit representation of a styling design (paper §3.3): curves made of face-coupled segments (each
// segment inside one face, its end points by barycentric coordinates) and the junction graph that says where
// curves meet. Curves lie in the garment domain; the domain's own boundary (neckline, cuffs) is not a curve,
// but a curve may end on it.
#include "core/mesh/body.h"
#include "core/mesh/face_segment.h"

#include <vector>

namespace stylevo {

enum class CurveNodeKind {
  Junction, // three or more curve ends meet (a T or an X junction)
  Terminal, // a curve ends freely inside the domain
  Boundary, // a curve ends on the domain boundary (a seam running into a cuff)
};

struct CurveNode {
  SurfacePoint point;
  Eigen::Vector3d position = Eigen::Vector3d::Zero(); // cm
  CurveNodeKind kind = CurveNodeKind::Terminal;
  std::vector<int> curves; // curve indices, one entry per curve end at this node (a curve may appear twice)
};

struct Curve {
  SurfacePolyline segments;
  int startNode = -1; // node at segments.front().a, or -1 for a closed curve
  int endNode = -1;   // node at segments.back().b, or -1 for a closed curve
  bool closed() const { return startNode < 0; }
};

struct JunctionGraphOptions {
  double weldDistance = 0.1;      // cm: curve ends closer than this are one node
  double boundaryDistance = 0.05; // cm: an end this close to the domain boundary is a Boundary node
};

class CurveNetwork {
public:
  std::vector<Curve> curves;
  std::vector<CurveNode> nodes;

  // Builds the junction graph from raw polylines (each non-empty, consecutive segments joined): ends within
  // weldDistance become one node; nodes where exactly two ends meet are dissolved by joining the two curves;
  // a polyline that closes on itself with nothing else there becomes a closed curve. Empty polylines are
  // dropped.
  static CurveNetwork fromPolylines(const Body& body, const std::vector<SurfacePolyline>& polylines,
                                    const JunctionGraphOptions& options = {});

  bool empty() const { return curves.empty(); }
  int numCurves() const { return static_cast<int>(curves.size()); }
  int count(CurveNodeKind kind) const;
  int numJunctions() const { return count(CurveNodeKind::Junction); }
  int numTerminals() const { return count(CurveNodeKind::Terminal); }
  // All segments of all curves, in curve order.
  SurfacePolyline allSegments() const;
  std::vector<SurfacePolyline> polylines() const;
  double totalLength(const Body& body) const;
};

// Reverse a polyline (segment order and each segment's ends).
SurfacePolyline reversed(const SurfacePolyline& p);

// Points along the network in cm, at most `spacing` apart along every curve (segment ends always included).
std::vector<Eigen::Vector3d> samplePoints(const Body& body, const CurveNetwork& network, double spacing);

// 3D segments of the network (start, end in cm), for distance queries.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments3d(const Body& body, const CurveNetwork& network);

struct CurveDistance {
  double mean = 0.0; // cm
  double max = 0.0;  // cm
};

// Distances from points sampled on `from` (spacing in cm) to the nearest point of `to`: mean and max.
// Infinite when `to` is empty and `from` is not.
CurveDistance curveDistance(const Body& body, const CurveNetwork& from, const CurveNetwork& to, double spacing = 0.2);
// Symmetric Hausdorff distance (cm) between two networks, sampled at `spacing`.
double hausdorffDistance(const Body& body, const CurveNetwork& a, const CurveNetwork& b, double spacing = 0.2);

} // namespace stylevo
