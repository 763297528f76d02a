// stylevo-cli score DESIGN [--streamlines FILE]: the fitness of a design (Eqs. (1), (2), (4)) on the default body's
// garment domain against the field of the streamlines (default: the default streamlines). Prints JSON:
// {"F": .., "histogram": [m values], "curves": [E(C) per curve], "left_F": .., "right_F": .., "total_length_cm": ..}.
#include "app/cli/commands.h"

#include "core/anatomy/body_generator.h"
#include "core/design/design_io.h"
#include "core/design/fitness.h"
#include "core/streamlines/default_streamlines.h"
#include "core/streamlines/direction_field.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/error.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace {

using namespace stylevo;

int cmdScore(const cli::Args& args) {
  if (cli::hasFlag(args, "--help")) {
    std::cout << "usage: stylevo-cli score DESIGN [--streamlines FILE]\n"
                 "Prints the fitness of the design as JSON: F, histogram (m values), curves (per-curve E), left_F,\n"
                 "right_F, total_length_cm. Default streamlines of the default body when --streamlines is not given.\n";
    return 0;
  }
  const std::vector<std::string> pos = cli::positionals(args, {"--streamlines"});
  if (pos.size() != 1) throw Error("score: expected one DESIGN file (see stylevo-cli score --help)");
  const std::string streamlines = cli::option(args, "--streamlines");

  const DefaultBody def = makeDefaultBody();
  const Body& surface = def.domain.surface;
  const Design design = readDesign(pos[0], surface);
  const StrokeSet strokes =
      streamlines.empty() ? loadDefaultStreamlines(def.domain) : readStrokes(streamlines, surface);
  FieldOptions fo;
  fo.symmetry = strokes.symmetry;
  const DirectionFieldSolver solver(surface, fo);
  const DirectionField field = solver.solve(strokes);
  FitnessOptions opt;
  opt.sagittalPlane = def.domain.anatomy.sagittalPlane;
  const FitnessReport r = evaluateFitness(surface, field, design.curves.polylines(), opt);

  nlohmann::json j;
  j["F"] = r.F;
  j["histogram"] = r.histogram;
  j["curves"] = r.curveScores;
  j["left_F"] = r.leftF;
  j["right_F"] = r.rightF;
  j["total_length_cm"] = r.totalLength;
  std::cout << j.dump(2) << "\n";
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("score", "fitness of a design (F, histogram, per-curve E) against the streamlines", cmdScore);
