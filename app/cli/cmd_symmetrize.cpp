// stylevo-cli symmetrize DESIGN -o OUT [--streamlines FILE] [--keep better|left|right]: the symmetrisation operator
// (paper §4.3) on the default body's garment domain: F of the left and right halves (Eq. 2), the better half's
// design field copied onto the other through the left<->right map, regularised. Prints F before and after, the
// halves, the panels and the stage times; writes the result to OUT.
#include "app/cli/commands.h"

#include "core/design/design_io.h"
#include "core/evolve/symmetrize.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/error.h"
#include "core/work/work_surface.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <map>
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

int cmdSymmetrize(const cli::Args& args) {
  CLI::App app("Symmetrisation (paper §4.3) of a design on the default body: the better half copied onto the other.",
               "stylevo-cli symmetrize");
  std::string input, output, streamlines, keep = "better";
  app.add_option("design", input, "design file (JSON) on the default body")->required();
  app.add_option("-o,--output", output, "where to write the symmetrised design")->required();
  app.add_option("--streamlines", streamlines, "strokes file (default: the default streamlines)");
  app.add_option("--keep", keep, "the half copied onto the other")
      ->check(CLI::IsMember({"better", "left", "right"}))
      ->capture_default_str();
  if (const auto code = parseWithCli11(app, args)) return *code;
  SymmetrizeOptions options;
  options.keep = keep == "left" ? SymmetrySide::Left : keep == "right" ? SymmetrySide::Right : SymmetrySide::Better;

  const auto ws = WorkSurface::build(BodySource::defaultBody());
  const Body& surface = ws->surface();
  const Design design = readDesign(input, surface);
  const StrokeSet strokes = streamlines.empty() ? ws->defaultStrokes() : readStrokes(streamlines, surface);
  const DirectionField field = ws->solveField(strokes);
  const FitnessReport before = ws->score(field, design.curves);
  std::printf("input %s: %d curves, %.1f cm, %d panels; F %.3f (left %.3f, right %.3f)\n", input.c_str(),
              design.curves.numCurves(), design.curves.totalLength(surface),
              computePanels(surface, ws->fieldOf(design)).count(), before.F, before.leftF, before.rightF);
  const OperatorResult r = symmetrize(*ws, design, field, options);
  std::printf("%s\n", r.description.c_str());
  for (const OperatorStage& s : r.stages) std::printf("  %-20s %7.0f ms\n", s.name.c_str(), 1000.0 * s.seconds);
  if (!r.ok()) throw Error("symmetrize: no design: " + r.rejection);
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

STYLEVO_CLI_COMMAND("symmetrize", "symmetrisation (paper §4.3) of a design: symmetrize A -o B", cmdSymmetrize);
