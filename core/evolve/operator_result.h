#pragma once
// What every evolution operator (crossover, mutation, symmetrisation; paper §4) returns: the new design, or why there
// is none, what it chose (for the lineage and for inspecting operators from the CLI), and how long each stage took.
#include "core/design/design.h"

#include <optional>
#include <string>
#include <vector>

namespace stylevo {

struct OperatorStage {
  std::string name;     // "selection", "buffers", "biharmonic", "blend", "regularise", ...
  double seconds = 0.0; // wall time; reported by benchmarks and the engine, never written to design files
};

struct OperatorResult {
  // Set on success: curves and field regularised (field -> curves -> field, §4.1), lineage filled (parents = the
  // input designs' names, operators = {description}, generation = the first input's). fitness is left unset: the
  // caller scores against its streamlines.
  std::optional<Design> design;
  std::string
      description; // the operator and its random choices, e.g. "crossover(k=2, parts=left_arm+legs, buffer=8.5cm)"
  std::string rejection; // why there is no design (empty on success): "no undefined vertices", "61 panels > 50", ...
  int panels = 0;        // panels of the result (or of the rejected result when it got that far)
  std::vector<OperatorStage> stages;
  int activeSetIterations = 0; // crossover: iterations of the bounded biharmonic solve
  bool ok() const { return design.has_value(); }
  double seconds() const {
    double s = 0.0;
    for (const OperatorStage& st : stages) s += st.seconds;
    return s;
  }
};

} // namespace stylevo
