#pragma once
// Flattening one panel (issue 15, paper §5.5): ARAP (arap_flatten.h), then the boundary is fitted so every
// boundary edge keeps its 3D length ("when the boundary lengths have been kept, there is no difficulty in
// stitching"), so each seam's 2D length equals its 3D length and both sides of a seam match.
//
// Boundary fit: local/global iterations on the boundary polygon alone: each seam edge (sewn to a neighbour or to
// the other side of a cut) takes its current direction, at a length scaled so each seam (a run between two
// junctions) has its 3D length; the closure gap is spread over the edges by weighted least squares (garment edges,
// which nothing is sewn to, take up most of it), repeated until every seam edge is within lengthTolerance. The
// seam and cut points are then held at the fitted polygon (points inside a garment edge stay free) and the rest
// re-solved by ARAP (arap_solve.h) from the free map, and the few triangles folded by strongly saddle-shaped
// vertices are untangled (free points only). Moving the boundary alone and following it harmonically, as before,
// folded 700-13 000 triangles on some exemplars.
//
// Keeping the boundary lengths fixes the area a curved piece can have: a piece of total Gaussian curvature K
// (angleDefect) flattened with its boundary length grows by up to about -K / (4 pi) of its area (a geodesic disc: L^2 /
// 4 pi against its area; less where the free garment edges take up the difference), so saddle-shaped pieces by the
// crotch and the armpits (K from -2 to -10) can grow past the 3 % bound (measured up to +5.7 % on the exemplars) while
// their free ARAP maps are within 1 %: flagged, with the figures in flagReason. Distortion is measured after the fit.
#include "core/pattern/arap_flatten.h"
#include "core/pattern/panel_mesh.h"

namespace stylevo {

struct FlattenOptions {
  ArapOptions arap;
  double lengthTolerance = 1e-4;     // relative: stop fitting when every boundary edge is this close to its 3D length
  int boundaryIterations = 400;      // at most
  double areaDistortionBound = 0.03; // flag a panel whose |area 2D / area 3D - 1| exceeds this
  double seamSpringWeight = 30.0;    // seam-length-constrained ARAP before the fit (springs on the seam edges); 0: off
  int seamSpringIterations = 60;     // its local/global iterations at most
};

// Per panel, over its triangles: the singular values s1 >= s2 of the 3D -> 2D map; stretch = max(s1 - 1, 1 - s2).
struct PanelDistortion {
  double area3d = 0.0, area2d = 0.0; // cm^2
  double areaRatio = 1.0;            // area2d / area3d
  double maxStretch = 0.0;
  double p95Stretch = 0.0;         // area-weighted 95th percentile
  int flippedTriangles = 0;        // 2D signed area <= 0
  double maxEdgeLengthError = 0.0; // relative, over the seam edges (not garment edges) after the fit
  bool flagged = false;            // |areaRatio - 1| > areaDistortionBound, or flipped triangles
  std::string flagReason;          // why it is flagged, with figures (empty when not)
  bool seamConstrained = false;    // flattened by the seam-constrained ARAP (else: fitted from the free map)
  // The free-boundary ARAP map (no seam lengths kept), measured for flagged pieces and when the seam-constrained
  // solve folded (freeMeasured); 1 / 0 / 0 otherwise.
  bool freeMeasured = false;
  double freeAreaRatio = 1.0; // its area / the 3D area
  double freeSeamError = 0.0; // largest |2D / 3D length - 1| of a seam in it (the seam fit brings it to 0)
  int freeFlipped = 0;        // its flipped triangles
  double angleDefect = 0.0;        // radians: sum over interior vertices of 2 pi - their angles (total Gaussian
                                   // curvature; a piece that keeps its boundary lengths cannot keep its area
                                   // unless this is near 0)
};

struct FlatPanel {
  Eigen::MatrixX2d uv; // #v by 2, cm, faces counter-clockwise
  PanelDistortion distortion;
};

// Throws Error naming the panel when LSCM or ARAP fail.
FlatPanel flattenPanel(const PanelMesh& mesh, const std::string& name, const FlattenOptions& options = {});

// Distortion of a given map (used after scaling, e.g. stretch reduction).
PanelDistortion measureDistortion(const PanelMesh& mesh, const Eigen::MatrixX2d& uv, double areaDistortionBound);

} // namespace stylevo
