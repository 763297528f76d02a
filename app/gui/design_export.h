#pragma once
// Exports of a design (issue 13, "Exports"): the design file (JSON), its curves as OBJ polylines, and a GLB with
// the panels as separate coloured primitives and the curves as line strips. GL-free; files are written atomically.
//   - OBJ: one `l` element per curve piece, positions in the body's units (cm), as the body files stylevo reads.
//   - GLB (glTF 2.0): metres, +Y up (the body's frame scaled by 0.01); one mesh "panels" with one triangle
//     primitive per panel (its faces: the band between panels goes to the nearest panel) and material, one mesh
//     "curves" with one LINE_STRIP primitive per curve piece; the node's extras hold the design's name, F (when
//     known), the panel count and the lineage (parents, operators, generation).
#include "core/design/design.h"
#include "core/design/panels.h"
#include "core/mesh/body.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace stylevo::gui {

// Throws Error naming the path when it cannot be written.
void exportDesignJson(const std::string& path, const Design& design, const Body& surface);
void exportCurvesObj(const std::string& path, const Design& design, const Body& surface);

struct GlbExportOptions {
  std::optional<double> fitness;                 // F written to extras when known
  std::vector<std::array<float, 4>> panelColors; // sRGB + alpha per panel (cycled); empty: a grey
  std::array<float, 4> curveColor{0.80f, 0.05f, 0.16f, 1.0f};
  double scale = 0.01; // body units (cm) to metres
};
void exportDesignGlb(const std::string& path, const Design& design, const PanelSet& panels, const Body& surface,
                     const GlbExportOptions& options = {});

// Panel label per vertex with the band (label -1) filled from the nearest labelled vertex (breadth-first over
// edges), so every face can be given to a panel.
std::vector<int> spreadPanelLabels(const Body& surface, const Eigen::VectorXi& labels);

} // namespace stylevo::gui
