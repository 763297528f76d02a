// stylevo-cli mutate DESIGN --seed S -o OUT [--streamlines FILE] [--no-erosion] [--no-removal]: the mutation
// operator (paper §4.2: patch erosion, Eq. 3, then curve removal, Eq. 4, each regularised) on the garment domain
// of the body options (default: the default body). Prints F before and after (against the default streamlines unless
// --streamlines), the panels and what was chosen (the operator description, the stage times); writes the mutated design
// to OUT.
#include "app/cli/commands.h"

#include "core/design/design_io.h"
#include "core/evolve/mutation.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/error.h"
#include "core/work/work_surface.h"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace {

using namespace stylevo;

int cmdMutate(const cli::Args& args) {
  const auto parser = cli::makeParser("mutate", "Mutation (paper §4.2) of a design: patch erosion then curve removal.");
  CLI::App& app = *parser;
  std::string input, output, streamlines;
  std::uint64_t seed = 1;
  bool noErosion = false, noRemoval = false;
  MutationOptions options;
  app.add_option("design", input, "design file (JSON) on the body")->required();
  app.add_option("--seed", seed, "random seed (same seed, same result)")->required();
  app.add_option("-o,--output", output, "where to write the mutated design")->required();
  app.add_option("--streamlines", streamlines, "strokes file (default: the default streamlines)");
  app.add_flag("--no-erosion", noErosion, "skip patch erosion");
  app.add_flag("--no-removal", noRemoval, "skip curve removal");
  app.add_option("--alpha-min", options.alphaMin, "Eq. (3) alpha lower bound")->capture_default_str();
  app.add_option("--alpha-max", options.alphaMax, "Eq. (3) alpha upper bound")->capture_default_str();
  cli::SurfaceArgs surfaceArgs;
  cli::addSurfaceOptions(app, surfaceArgs);
  if (const int code = cli::parse(app, args); code >= 0) return code;
  options.erosion = !noErosion;
  options.curveRemoval = !noRemoval;
  if (!(options.alphaMin <= options.alphaMax)) throw Error("mutate: --alpha-min must not exceed --alpha-max");

  const auto ws = cli::buildSurface(surfaceArgs);
  const Body& surface = ws->surface();
  const Design design = readDesign(input, surface);
  const StrokeSet strokes = streamlines.empty() ? ws->defaultStrokes() : readStrokes(streamlines, surface);
  const DirectionField field = ws->solveField(strokes);
  const FitnessReport before = ws->score(field, design.curves);
  std::printf("input %s: %d curves, %.1f cm, %d panels; F %.3f (left %.3f, right %.3f)\n", input.c_str(),
              design.curves.numCurves(), design.curves.totalLength(surface),
              computePanels(surface, ws->fieldOf(design)).count(), before.F, before.leftF, before.rightF);
  Rng rng(seed);
  const OperatorResult r = mutate(*ws, design, field, rng, options);
  std::printf("%s\n", r.description.c_str());
  for (const OperatorStage& s : r.stages) std::printf("  %-20s %7.0f ms\n", s.name.c_str(), 1000.0 * s.seconds);
  if (!r.ok()) throw Error("mutate: no design: " + r.rejection);
  const FitnessReport after = ws->score(field, r.design->curves);
  std::printf("output %s: %d curves, %.1f cm, %d panels; F %.3f (left %.3f, right %.3f); F %.3f -> %.3f\n",
              output.c_str(), r.design->curves.numCurves(), r.design->curves.totalLength(surface), r.panels, after.F,
              after.leftF, after.rightF, before.F, after.F);
  Design out = *r.design;
  out.fitness = after.F;
  writeDesign(output, out, surface);
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("mutate",
                    "mutation (patch erosion + curve removal, paper §4.2) of a design: mutate A --seed S -o B",
                    cmdMutate);
