// stylevo-cli mutate DESIGN --seed S -o OUT [--streamlines FILE] [--no-erosion] [--no-removal]: the mutation
// operator (paper §4.2: patch erosion, Eq. 3, then curve removal, Eq. 4, each regularised) on the default body's
// garment domain. Prints F before and after (against the default streamlines unless --streamlines), the panels and
// what was chosen (the operator description, the stage times); writes the mutated design to OUT.
#include "app/cli/commands.h"

#include "core/design/design_io.h"
#include "core/evolve/mutation.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/error.h"
#include "core/work/work_surface.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <optional>

namespace {

using namespace stylevo;

// CLI11 on the arguments after the command name: --help prints the usage (exit 0); an unknown flag or a bad value
// prints the error and the usage (exit 2).
// Returns nullopt when parsing succeeded, else the exit code to return.
std::optional<int> parseWithCli11(CLI::App& app, const cli::Args& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend()); // CLI11 takes the arguments in reverse order
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n" << app.help();
    return 2;
  }
  return std::nullopt;
}

int cmdMutate(const cli::Args& args) {
  CLI::App app("Mutation (paper §4.2) of a design on the default body: patch erosion then curve removal.",
               "stylevo-cli mutate");
  std::string input, output, streamlines;
  std::uint64_t seed = 1;
  bool noErosion = false, noRemoval = false;
  MutationOptions options;
  app.add_option("design", input, "design file (JSON) on the default body")->required();
  app.add_option("--seed", seed, "random seed (same seed, same result)")->required();
  app.add_option("-o,--output", output, "where to write the mutated design")->required();
  app.add_option("--streamlines", streamlines, "strokes file (default: the default streamlines)");
  app.add_flag("--no-erosion", noErosion, "skip patch erosion");
  app.add_flag("--no-removal", noRemoval, "skip curve removal");
  app.add_option("--alpha-min", options.alphaMin, "Eq. (3) alpha lower bound")->capture_default_str();
  app.add_option("--alpha-max", options.alphaMax, "Eq. (3) alpha upper bound")->capture_default_str();
  if (const auto code = parseWithCli11(app, args)) return *code;
  options.erosion = !noErosion;
  options.curveRemoval = !noRemoval;
  if (!(options.alphaMin <= options.alphaMax)) throw Error("mutate: --alpha-min must not exceed --alpha-max");

  const auto ws = WorkSurface::build(BodySource::defaultBody());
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
