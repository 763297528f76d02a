#pragma once
// Closing a child's curve network (crossover, §4.1): blending two design fields ends bands where one parent's band
// fades into the other's positive field, so field -> curves often leaves curves with a free end (a Terminal node)
// inside a panel. They separate nothing (panels are the positive components of the field either way), and the
// styling designs of the paper are closed networks, so an operator removes them: every curve with a terminal end,
// repeatedly (a junction left with two curves joins them), until the network has no terminal.
#include "core/design/curve_network.h"

namespace stylevo {

struct ClosedNetwork {
  CurveNetwork curves;
  int removedCurves = 0;
  double removedLength = 0.0; // cm
};

ClosedNetwork removeOpenCurves(const Body& body, const CurveNetwork& curves, const JunctionGraphOptions& graph = {});

} // namespace stylevo
