#pragma once
// The band mesh and its chordal axis: the first steps of field -> curves (paper §3.3, Fig. 6; ALGORITHMS.md
// "Field -> curves" steps 1-4).
// 1. buildBandMesh: every body face where the design field changes sign is split at the zero crossings (one
//    point per crossed edge, shared by the two faces of that edge); the negative parts (a triangle, or a quad
//    split along its shorter diagonal) form an OpenMesh TriMesh whose boundary is the exact zero contour (plus
//    any stretch of the domain boundary the band touches).
// 2. decimateBand: greedy halfedge collapses of the interior vertices (nearest legal neighbour, boundary ones
//    first; no face turned by more than maxNormalDeviationDeg), boundary vertices kept, until only
//    boundary vertices remain (interior vertices that cannot go are left); then Delaunay edge flips, which make
//    the chordal axis follow the band's middle.
// 3. chordalAxis: triangles classified by their boundary EDGES: T (two), S (one), J (none). Chains of S
//    triangles run between T and J triangles; the axis joins internal edge midpoints and T / J centroids.
//    Branches from a T through fewer than minSleeve S triangles (or shorter than minBranchLength: the S count
//    depends on how densely the zero contour is sampled) to a J are pruned; two junctions joined by a chain
//    shorter than xJunctionDistance are merged into one X junction. Where the band runs along the domain boundary
//    over a panel too small to keep (filled into the band by removeSmallPanels), the axis between the band's far
//    contour and the boundary is cut out (minOpenLength): as a curve it left a thinner strip against the boundary on
//    every conversion (a neckline strip 33.7 -> 14.5 -> 6.7 cm^2 in regularisation's three passes); the curves that
//    met it end next to the cut (ChordalAxis::openEnd) and field -> curves runs them on onto the boundary.
#include "core/design/design_field.h"
#include "core/mesh/body.h"
#include "core/mesh/trimesh.h"

#include <vector>

namespace stylevo {

struct BandMesh {
  TriMesh mesh;                     // vertex i <-> points[i]
  std::vector<SurfacePoint> points; // where each band vertex lies on the body
  int skippedFaces = 0;             // negative face parts OpenMesh refused (non-manifold); 0 on sane input
  // Per body vertex next to the zero set: the slope of the field on its side (0: none), by which the crossings divide
  // the values before interpolating (see sideScales in the source), so that they fall where the distance is deltaD.
  std::vector<double> sideScale;
};

BandMesh buildBandMesh(const Body& body, const DesignField& field);

struct DecimationStats {
  int interiorBefore = 0;
  int interiorAfter = 0; // interior vertices the decimater could not remove
  int flips = 0;         // Delaunay flips after decimation
};

// In place: decimate to the boundary vertices, then flip to Delaunay. With collectGarbage, runs garbage collection
// (so BandMesh::points no longer matches vertex indices; positions stay in the mesh); without it the removed
// elements stay in the mesh, marked deleted (OpenMesh's ranges skip them), which saves the collection's time
// (~5 % of a regularisation). chordalAxis gives the same axis either way.
DecimationStats decimateBand(TriMesh& mesh, double maxNormalDeviationDeg = 90.0, bool collectGarbage = true);

struct ChordalAxisOptions {
  int minSleeve = 3;              // prune T-to-J branches through fewer S triangles (§3.3)
  double minBranchLength = 2.0;   // cm: also prune T-to-J branches shorter than this (spurs where the band bulges)
  double xJunctionDistance = 2.0; // cm: two junctions (3 live branches each) this close along the axis become one
                                  // X junction; the band is 2 deltaD wide, so its J triangles can be that far apart
  // cm: where a band runs along the domain boundary over a panel that removeSmallPanels filled into it, the axis
  // between the band's far contour and the boundary is no curve (the boundary there is the garment's edge): a run of
  // chords with an end on the domain boundary (see chordalAxis) that reaches such a filled panel goes when it spans
  // its whole chain or is at least this long (the chords at a band's flat end, 1-2 cm, stay). 0: off.
  double minOpenLength = 3.0;
};

// The axis as polylines between nodes. A node is a T or J triangle (or a merged group of J triangles).
struct ChordalAxis {
  struct Chain {
    int startNode = -1, endNode = -1;    // -1 for closed loops
    std::vector<Eigen::Vector3d> points; // including the node positions at both ends (closed: first == last)
  };
  std::vector<Eigen::Vector3d> nodePositions;
  std::vector<int> nodeDegree;
  std::vector<Chain> chains;
  int terminalTriangles = 0, sleeveTriangles = 0, junctionTriangles = 0, isolatedTriangles = 0;
  int prunedBranches = 0, mergedJunctions = 0;
  // Per node: 1 where a run along the domain boundary was cut out (minOpenLength) and the curve ends next to it: the
  // curve runs on onto the boundary (a seam that met the removed one there).
  std::vector<char> openEnd;
  int openRuns = 0; // runs cut out
};

// Per band vertex, for chordalAxis: not a body vertex of the domain boundary, one, or one of a filled panel.
enum class DomainEdge : char { None = 0, Boundary = 1, Filled = 2 };

// decimatedBand may hold deleted elements (decimateBand without garbage collection): its live vertices and faces
// are taken in the order garbage collection would leave them in. domainEdge: per band vertex (its index before any
// garbage collection, as BandMesh::points), empty: none on the domain boundary (no run is cut).
ChordalAxis chordalAxis(const TriMesh& decimatedBand, const ChordalAxisOptions& options = {},
                        const std::vector<DomainEdge>& domainEdge = {});

} // namespace stylevo
