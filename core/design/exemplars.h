#pragma once
// Ten wetsuit styling designs authored from a body's anatomy (paper §5: the exemplars S^0), so the same
// recipes work on any body with landmarks. Every recipe cuts the garment domain's surface with planes or other
// smooth level sets placed from the landmarks and the skeleton (level_set_curves.h), clips the sections to
// half-spaces and regions, splits the curves where they meet (T and X junctions) and keeps a closed network:
// curves that end freely are removed, so every curve ends at a junction or on the domain boundary (neck,
// wrists, ankles).
//   side_seams      the coronal section through the armpits: side, underarm, inseam and shoulder/top-arm seams
//   princess_lines  side seams + front and back princess lines from the shoulder seam to the ankles
//   chest_yoke      side seams + a chest line around the torso below the armpits + a waist line
//   back_yoke       side seams + a yoke across the upper back and arms + a hip line
//   raglan          side seams + raglan lines from the neckline to the underarm, front and back
//   set_in_sleeves  side seams + armholes around both shoulders + elbow lines
//   diagonal_wrap   side seams + a diagonal across the front (left shoulder to right hip) and one across the back
//   spiral_legs     side seams + hip loops + a double helix down each leg
//   zip_line        side seams + a back-centre zip from the neckline to the crotch + a waist line
//   contrast_sides  side seams + an oval contrast panel on each side of the torso
#include "core/anatomy/garment_domain.h"
#include "core/design/design.h"

#include <string>
#include <vector>

namespace stylevo {

struct ExemplarInfo {
  std::string name;
  bool symmetric = true; // left-right mirror symmetric by design
};

// The names and symmetry of the ten recipes, in order.
const std::vector<ExemplarInfo>& exemplarCatalogue();

// The ten designs on domain.surface (curves only: no field, no fitness; lineage generation 0). Throws Error
// naming the recipe when a recipe yields no curves on this body.
std::vector<Design> makeExemplars(const GarmentDomain& domain);
Design makeExemplar(const GarmentDomain& domain, const std::string& name);
// The recipe's raw curve pieces (plane sections, clipped), before junction splitting and closing.
std::vector<SurfacePolyline> exemplarPieces(const GarmentDomain& domain, const std::string& name);

// Splits curves where another curve's end lies on their interior (within tolerance cm), so that T and X
// crossings become nodes of the junction graph.
std::vector<SurfacePolyline> splitAtJunctions(const Body& body, const std::vector<SurfacePolyline>& lines,
                                              double tolerance = 0.05);
struct CrossOnceOptions {
  double span = 2.0;  // cm: contacts closer than this along a piece are one cluster
  double pad = 1.0;   // cm: the re-traced stretch starts and ends this far outside the cluster
  double touch = 0.1; // |h| (about cm) under which a point that turns back toward the zero set is a contact
};
// The pieces with every cluster of contacts with h's zero set (crossings, and touches: a point within `touch` of it
// that is a local minimum of |h| and no end of a crossing segment; consecutive contacts less than `span` cm apart
// along the piece; contacts 1 mm apart are one) replaced by one crossing: the stretch from `pad` cm before the
// cluster's first contact to `pad` cm after its last is re-traced as a surface path between those two points (a
// closed piece is first started away from its clusters). Pieces without such a cluster, and clusters within `pad` of
// an open piece's end, are left as they are. A plane section that runs along a fold of the mesh (the armpit's crease)
// zig-zags across a seam that crosses the fold: crossings and touches a few millimetres apart, each a junction once
// split (splitAtJunctions), with curves of a few millimetres between them that no band of the design field can hold.
std::vector<SurfacePolyline> crossOnce(const Body& body, const std::vector<SurfacePolyline>& pieces,
                                       const Eigen::VectorXd& h, const CrossOnceOptions& options = {});
// Removes curves with a free (Terminal) end until none is left: the network becomes closed.
CurveNetwork closeNetwork(const Body& body, CurveNetwork network, const JunctionGraphOptions& graph = {});

// Mirror asymmetry of a network: mean and max distance (cm) from its points, reflected across the sagittal
// plane, to the network.
CurveDistance mirrorDistance(const Body& body, const Eigen::Vector4d& sagittalPlane, const CurveNetwork& network,
                             double spacing = 0.5);

} // namespace stylevo
