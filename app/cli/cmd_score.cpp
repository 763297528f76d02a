// stylevo-cli score DESIGN [--streamlines FILE] [body options]: the fitness of a design (Eqs. (1), (2), (4)) on the
// work surface against the field of the streamlines (default: the default streamlines), left/right halves split at
// the fitted sagittal plane. Prints JSON:
// {"F": .., "histogram": [m values], "curves": [E(C) per curve], "left_F": .., "right_F": .., "total_length_cm": ..,
//  "junctions": .., "free_ends": .., "boundary_ends": ..} (the junction graph as rebuilt on reading the file).
#include "app/cli/commands.h"

#include "core/design/design_io.h"
#include "core/design/fitness.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/error.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace {

using namespace stylevo;

int cmdScore(const cli::Args& args) {
  auto app = cli::makeParser("score", "Prints the fitness of a design as JSON: F, histogram (m values), curves "
                                      "(per-curve E), left_F, right_F, total_length_cm, junctions, free_ends, "
                                      "boundary_ends.");
  std::string file, streamlines;
  cli::SurfaceArgs surfaceArgs;
  app->add_option("DESIGN", file, "design file")->required();
  app->add_option("--streamlines", streamlines, "streamlines file (default: the default streamlines)");
  cli::addSurfaceOptions(*app, surfaceArgs);
  if (const int rc = cli::parse(*app, args); rc >= 0) return rc;

  const auto ws = cli::buildSurface(surfaceArgs);
  const Body& surface = ws->surface();
  const Design design = readDesign(file, surface);
  const StrokeSet strokes = streamlines.empty() ? ws->defaultStrokes() : readStrokes(streamlines, surface);
  const DirectionField field = ws->solveField(strokes);
  const FitnessReport r = ws->score(field, design.curves);

  nlohmann::json j;
  j["F"] = r.F;
  j["histogram"] = r.histogram;
  j["curves"] = r.curveScores;
  j["left_F"] = r.leftF;
  j["right_F"] = r.rightF;
  j["total_length_cm"] = r.totalLength;
  j["junctions"] = design.curves.numJunctions();
  j["free_ends"] = design.curves.numTerminals();
  j["boundary_ends"] = design.curves.count(CurveNodeKind::Boundary);
  std::cout << j.dump(2) << "\n";
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("score", "fitness of a design (F, histogram, per-curve E) against the streamlines", cmdScore);
