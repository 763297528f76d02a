// stylevo-cli convert [--roundtrips N] [--every K] [-o OUT] DESIGN [body options]: converts a design's curves to its
// design field and back N times (paper Fig. 7) on the work surface (the design's body fingerprint must match) and
// reports the drift from the original curves. The last line is
//   drift after N round trips: mean X cm, max Y cm; panels A -> B
// -o writes the design after the last round trip (curves and field).
#include "app/cli/commands.h"

#include "core/design/design_io.h"
#include "core/design/round_trip.h"
#include "core/util/error.h"

#include <cstdio>
#include <iostream>
#include <memory>

namespace {

using namespace stylevo;

int cmdConvert(const cli::Args& args) {
  auto app = cli::makeParser("convert", "Round-trips a design's curves through its design field (paper Fig. 7) and "
                                        "reports the drift from the original curves.");
  std::string file, out;
  int rounds = 1, every = 0;
  cli::SurfaceArgs surfaceArgs;
  app->add_option("DESIGN", file, "design file")->required();
  app->add_option("--roundtrips", rounds, "number of round trips")->check(CLI::PositiveNumber)->capture_default_str();
  app->add_option("--every", every, "print every K-th round (default: 10 for 10 or more rounds, else 1)")
      ->check(CLI::PositiveNumber);
  app->add_option("-o,--output", out, "write the design after the last round trip (curves and field)");
  FieldToCurvesOptions toCurves;
  bool custom = false, fitness = false;
  app->add_option_function<int>(
         "--smoothing", [&](int n) { toCurves.smoothingIterations = n, custom = true; },
         "field -> curves: Laplacian passes over the chordal axis (default 3)")
      ->check(CLI::NonNegativeNumber);
  app->add_option_function<double>(
         "--resample", [&](double cm) { toCurves.resampleSpacing = cm, custom = true; },
         "field -> curves: resampling spacing of the smoothed axis, cm (default 0.5)")
      ->check(CLI::NonNegativeNumber);
  app->add_flag("--fitness", fitness, "print F (default streamlines) of the original and of the last round trip");
  cli::addSurfaceOptions(*app, surfaceArgs);
  if (const int rc = cli::parse(*app, args); rc >= 0) return rc;
  if (every == 0) every = rounds >= 10 ? 10 : 1;

  const auto ws = cli::buildSurface(surfaceArgs);
  const Body& surface = ws->surface();
  Design design = readDesign(file, surface);
  if (design.curves.empty()) throw InputError(file, "the design has no curves");
  // The work surface's converter, or one with the field -> curves options given here (for tuning them).
  std::unique_ptr<DesignConverter> own;
  if (custom) own = std::make_unique<DesignConverter>(surface, CurvesToFieldOptions{}, toCurves);
  const DesignConverter& converter = custom ? *own : ws->converter();
  std::printf("design %s: %d curves, %d junctions, %.1f cm of curves on %s\n", file.c_str(), design.curves.numCurves(),
              design.curves.numJunctions(), design.curves.totalLength(surface), surface.name().c_str());
  const RoundTripResult r = runRoundTrips(converter, design.curves, rounds, [&](const RoundTripStep& s) {
    if (s.round == 1 || s.round % every == 0 || s.round == rounds)
      std::printf("round %d: drift mean %.3f cm, max %.3f cm; %d junctions, %d panels; curves->field %.0f ms, "
                  "field->curves %.0f ms\n",
                  s.round, s.drift.mean, s.drift.max, s.junctions, s.panels, 1000.0 * s.toFieldSeconds,
                  1000.0 * s.toCurvesSeconds);
  });
  const RoundTripStep& last = r.steps.back();
  if (!out.empty()) {
    Design result;
    result.name = design.name;
    result.curves = last.curves;
    if (!result.curves.empty()) result.field = converter.toField(result.curves);
    result.lineage = design.lineage;
    result.lineage.operators.push_back("roundtrip x" + std::to_string(last.round));
    writeDesign(out, result, surface);
  }
  if (fitness) {
    const DirectionField field = ws->solveField(ws->defaultStrokes());
    std::printf("F: original %.4f, after %d round trips %.4f\n", ws->score(field, design.curves).F, last.round,
                last.curves.empty() ? 0.0 : ws->score(field, last.curves).F);
  }
  std::printf("drift after %d round trips: mean %.3f cm, max %.3f cm; panels %d -> %d\n", last.round, last.drift.mean,
              last.drift.max, r.panelsBefore, last.panels);
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("convert", "round-trip a design's curves through its design field and report the drift",
                    cmdConvert);
