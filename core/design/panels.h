#pragma once
// Panels (patches): the connected regions a design's curves cut the domain into, measured on the design field.
//
// A panel is a connected component of positive vertices (vertices joined by an edge with both ends positive,
// the patch definition of §3.3 / ALGORITHMS.md). Its region is the positive part of the surface: every face is
// clipped at the zero contour (linear interpolation along the edges), so the area of a cut face is split at
// d = 0. Its boundary is the zero contour inside its faces plus the positive part of the domain boundary
// (neckline, cuffs) it touches. Compactness C = L^2 / A (§4.2); a disc has 4 pi.
// Because curves are closed off by the band, a closed network of curves gives exactly one component per region
// it encloses; components smaller than minArea (islands between nearly touching bands) are not panels.
#include "core/design/design_field.h"
#include "core/mesh/body.h"

#include <vector>

namespace stylevo {

struct PanelOptions {
  double minArea = 5.0; // cm^2: smaller positive components are noise between bands (a real panel is wider than
                        // the 2 cm band; measured: round trips on the body leave 0.5-4 cm^2 islands)
};

struct Panel {
  double area = 0.0;           // cm^2 of the positive region
  double boundaryLength = 0.0; // cm: zero contour + domain boundary
  double compactness = 0.0;    // boundaryLength^2 / area
  std::vector<int> vertices;   // positive vertices of the component
};

struct PanelSet {
  std::vector<Panel> panels;
  // #V: panel index of each vertex, -1 on the band (d <= 0) and for dropped noise components.
  Eigen::VectorXi vertexPanel;
  int count() const { return static_cast<int>(panels.size()); }
};

// Throws Error when field.size() != body.numVertices() or the field has NaN.
PanelSet computePanels(const Body& body, const DesignField& field, const PanelOptions& options = {});
// The same from the field's positive components when they are at hand (positiveComponents of field, or of any field
// with the same signs, e.g. the distance minus deltaD that curvesToField scales): saves their flood fill.
PanelSet computePanels(const Body& body, const DesignField& field, const Eigen::VectorXi& components,
                       const PanelOptions& options = {});

// Connected components of positive vertices (edges with both ends > 0): #V labels, -1 for d <= 0. Returns the
// number of components.
int positiveComponents(const Body& body, const DesignField& field, Eigen::VectorXi& labels);

// Removes the panels (positive components, measured as computePanels measures them) smaller than minArea from a
// design field, in place, and returns how many went. A small panel whose band also borders other panels or the
// domain boundary (a panel among curves that meet) is filled into the band: its vertices become slightly negative,
// so field -> curves joins the curves around it in one junction (against the domain boundary, the band's axis along
// the boundary is cut out: band_mesh.h). A small panel alone in a ring of band (a free loop round it) goes with its
// ring: the ring's vertices become slightly positive, so the loop is gone.
int removeSmallPanels(const Body& body, DesignField& field, double minArea);

} // namespace stylevo
