#pragma once
// Panel extraction for flat patterns (issue 15, paper §5.5): the domain cut into one triangle mesh per panel.
//
// A panel is a connected positive component of the design field (computePanels). Its sew line is the seam, the
// middle of the band between two panels (where the design curve runs), not the band's edge d = 0: sewing the
// d = 0 contours of two neighbours together would drop the 2 deltaD wide band from the garment. So every band
// vertex joins its nearest panel (Dijkstra along edges, seeded at the exact d = 0 crossings), and every face whose
// corners belong to different panels is cut on its edges where the curve distance recovered from the band's field
// (g = deltaD (1 + d / dMin)) is zero by linear interpolation of g on both sides (a face with three panels also
// gets a centre point). Each panel's part is its own mesh; the garment boundary where the panel meets
// it stays its boundary (neckline, cuffs). Two neighbours share the seam's points (the same global point ids and
// positions), so both sides of a seam have the same 3D polyline and length.
//
// A panel must be a topological disc to be flattened. One with several boundary loops (a sleeve or leg tube) is
// cut along shortest paths (Dijkstra along edges, through interior vertices) from each further loop to the first
// loop or an earlier cut; the cuts are reported. A panel with a handle (genus > 0) or without boundary cannot be
// cut to a disc here: Error naming the panel.
#include "core/design/design_field.h"
#include "core/design/panels.h"
#include "core/mesh/body.h"

#include <string>
#include <vector>

namespace stylevo {

// What lies across a boundary edge of a panel mesh.
constexpr int kGarmentEdge = -1; // the garment domain's boundary (hem, neckline, cuff)
constexpr int kCutEdge = -2;     // a cut made to open the panel into a disc (sewn to its other side)

struct PanelCutPath {
  std::vector<Eigen::Vector3d> points; // 3D polyline from a boundary loop to the first loop or an earlier cut
  double length = 0.0;                 // cm
};

struct PanelMesh {
  int panel = -1;                     // index in the PanelSet
  Eigen::MatrixX3d positions;         // #v by 3, cm
  Eigen::MatrixX3i faces;             // #f by 3, counter-clockwise seen from outside (as the domain)
  std::vector<int> pointId;           // #v: global point (PanelMeshes::points); the two sides of a cut share one
  std::vector<int> domainVertex;      // #v: domain vertex, or -1 for a cut point
  std::vector<int> boundary;          // the single boundary loop, interior to the left (face orientation)
  std::vector<int> boundaryNeighbour; // per boundary edge boundary[i] -> boundary[i+1]: panel, kGarmentEdge, kCutEdge
  std::vector<bool> boundaryJunction; // per boundary point: a seam starts here (the neighbour changes on this or
                                      // another panel's boundary at this point); empty: where boundaryNeighbour
                                      // changes
  int loopsBefore = 0;                // boundary loops before cutting (1 for a disc)
  std::vector<PanelCutPath> cuts;     // cuts made to open the panel (loopsBefore - 1 of them)
  double area = 0.0;                  // cm^2
};

struct PanelMeshes {
  std::vector<Eigen::Vector3d> points; // global points: domain vertices first, then edge and face cut points
  std::vector<PanelMesh> panels;       // one per panel, in PanelSet order
};

// Throws Error when there are no panels ("design has no panels"), a band vertex cannot reach any panel is ignored
// (it stays in no mesh), and Error "panel i: ..." when a panel cannot be cut to a disc.
// `fieldOptions` are the field's band parameters (the seam lies where the band's distance to the curve is 0);
// `names` (optional, one per panel) name the panels in errors.
PanelMeshes extractPanelMeshes(const Body& domain, const DesignField& field, const PanelSet& panels,
                               const DesignFieldOptions& fieldOptions = {}, const std::vector<std::string>& names = {});

// The disc check and cutting alone, for any mesh (also used by the tests): opens `mesh` into a disc in place.
// `name` is used in error messages.
void cutToDisc(PanelMesh& mesh, const std::string& name);

} // namespace stylevo
