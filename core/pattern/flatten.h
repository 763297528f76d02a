#pragma once
// Flattening one panel (issue 15, paper §5.5): ARAP (arap_flatten.h), then the boundary is fitted so every
// boundary edge keeps its 3D length ("when the boundary lengths have been kept, there is no difficulty in
// stitching"), so each seam's 2D length equals its 3D length and both sides of a seam match.
//
// Boundary fit: local/global iterations on the boundary polygon alone: each seam edge (sewn to a neighbour or to
// the other side of a cut) takes its current direction at its 3D length, the closure gap is spread over the edges
// by weighted least squares (garment edges, which nothing is sewn to, take up most of it), repeated until every
// seam edge is within lengthTolerance; the interior follows the boundary's displacement harmonically (uniform
// Laplacian), which keeps the ARAP shape inside. Distortion is measured after the fit.
#include "core/pattern/arap_flatten.h"
#include "core/pattern/panel_mesh.h"

namespace stylevo {

struct FlattenOptions {
  ArapOptions arap;
  double lengthTolerance = 1e-4;     // relative: stop fitting when every boundary edge is this close to its 3D length
  int boundaryIterations = 400;      // at most
  double areaDistortionBound = 0.03; // flag a panel whose |area 2D / area 3D - 1| exceeds this
};

// Per panel, over its triangles: the singular values s1 >= s2 of the 3D -> 2D map; stretch = max(s1 - 1, 1 - s2).
struct PanelDistortion {
  double area3d = 0.0, area2d = 0.0; // cm^2
  double areaRatio = 1.0;            // area2d / area3d
  double maxStretch = 0.0;
  double p95Stretch = 0.0;         // area-weighted 95th percentile
  int flippedTriangles = 0;        // 2D signed area <= 0
  double maxEdgeLengthError = 0.0; // relative, over the seam edges (not garment edges) after the fit
  bool flagged = false;            // |areaRatio - 1| > areaDistortionBound, flipped triangles, or the LSCM fallback
  bool lscmFallback = false;       // ARAP's system was singular: CGAL's LSCM map was used
};

struct FlatPanel {
  Eigen::MatrixX2d uv; // #v by 2, cm, faces counter-clockwise
  PanelDistortion distortion;
};

// Throws Error naming the panel when ARAP fails.
FlatPanel flattenPanel(const PanelMesh& mesh, const std::string& name, const FlattenOptions& options = {});

// Distortion of a given map (used after scaling, e.g. stretch reduction).
PanelDistortion measureDistortion(const PanelMesh& mesh, const Eigen::MatrixX2d& uv, double areaDistortionBound);

} // namespace stylevo
