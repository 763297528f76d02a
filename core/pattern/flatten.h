#pragma once
// Flattening one panel (issue 15, paper §5.5): a seam-length-constrained ARAP, then the boundary is fitted so every
// seam keeps its 3D length ("when the boundary lengths have been kept, there is no difficulty in stitching"), so
// each seam's 2D length equals its 3D length and both sides of a seam match.
//
// Seam-constrained ARAP: from CGAL's LSCM map (arap_flatten.h), ARAP local/global iterations with every point free
// but one and springs on the seam edges (arap_solve.h EdgeSprings): the local step also takes, per seam (a run of
// edges between two junctions sewn to one neighbour or to the other side of a cut), the nearest edge vectors whose
// run has its 3D length (same directions, every edge lengthened by the same amount), so the piece itself finds the
// shape that keeps its seams' lengths with the least stretch; garment edges (hems, neckline, cuffs) stay free.
//
// Boundary fit: local/global iterations on the boundary polygon alone: each seam edge takes its current direction,
// at a length scaled so each seam has its 3D length; the closure gap is spread over the edges by weighted least
// squares (garment edges, which nothing is sewn to, take up most of it), repeated until every seam edge is within
// lengthTolerance. The seam and cut points are then held at the fitted polygon (points inside a garment edge stay
// free), the rest re-solved by ARAP, and the few triangles folded by strongly saddle-shaped vertices untangled
// (free points; a fold with every corner held is untangled with the seam points free and fitted again). After the
// constrained solve the seams are within about 1 % of their length, so the fit moves the boundary very little.
// Where the constrained map still folds, it starts again from the free-boundary ARAP map, and last the free map's
// boundary is fitted alone (as before the constrained solve).
//
// Why: fitting the free ARAP map's boundary alone grows saddle-shaped pieces (the crotch, the armpits; total
// Gaussian curvature, angleDefect, -2 to -10): their free maps keep the area within 1 % but have seams 2-18 % short,
// and scaling those seams out to length grew the pieces by up to +5.7 % and spiral_legs' area sum to +3.4 %. The
// constrained solve spreads the length change as stretch along the seams instead: measured on the ten exemplars,
// worst piece 1.3 %, area sums -0.5 ... +0.6 % (pattern_exemplars_slow_test). A piece past the bound is flagged
// with its figures in flagReason. Distortion is measured after the fit.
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
  double angleDefect = 0.0;   // radians: sum over interior vertices of 2 pi - their angles (total Gaussian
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
