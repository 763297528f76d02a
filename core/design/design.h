#pragma once
// A styling design: its curve network (explicit), optionally its design field (implicit), its fitness and
// where it came from. Both representations live on the garment domain's surface Body.
#include "core/design/curve_network.h"
#include "core/design/design_field.h"

#include <optional>
#include <string>
#include <vector>

namespace stylevo {

struct Lineage {
  std::vector<std::string> parents;   // names / ids of the parent designs (empty for an exemplar)
  std::vector<std::string> operators; // e.g. "crossover", "mutation:erosion", "symmetrize"
  int generation = 0;                 // 0 for exemplars and hand-drawn designs
};

struct Design {
  CurveNetwork curves;
  std::optional<DesignField> field; // #V of the domain surface
  std::optional<double> fitness;
  Lineage lineage;
  std::string name; // free text ("side_seams"); may be empty
};

} // namespace stylevo
