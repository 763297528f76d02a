// stylevo-cli convert [--roundtrips N] [--every K] [-o OUT] DESIGN... [body options]: converts each design's curves to
// its design field and back N times (paper Fig. 7) on the work surface (the design's body fingerprint must match) and
// reports the drift from the original curves. The last line of each design is
//   drift after N round trips: mean X cm, max Y cm; panels A -> B
// With several designs a table follows: per design the panel and junction counts before and after, the change of
// trip 2 from trip 1 (how close a regularised design is to a fixed point), the drift after the last trip, and whether
// it meets issue 11's goal (<= 0.15 cm mean, <= 1.0 cm max, counts kept, trip 2 change <= 0.02 cm mean).
// -o (one design only) writes the design after the last round trip (curves and field).
#include "app/cli/commands.h"

#include "core/design/design_io.h"
#include "core/design/round_trip.h"
#include "core/util/error.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace {

using namespace stylevo;

int cmdConvert(const cli::Args& args) {
  auto app = cli::makeParser("convert", "Round-trips a design's curves through its design field (paper Fig. 7) and "
                                        "reports the drift from the original curves.");
  std::vector<std::string> files;
  std::string out;
  int rounds = 1, every = 0;
  cli::SurfaceArgs surfaceArgs;
  app->add_option("DESIGN", files, "design files")->required();
  app->add_option("--roundtrips", rounds, "number of round trips")->check(CLI::PositiveNumber)->capture_default_str();
  app->add_option("--every", every, "print every K-th round (default: 10 for 10 or more rounds, else 1)")
      ->check(CLI::PositiveNumber);
  app->add_option("-o,--output", out, "write the design after the last round trip (curves and field; one design)");
  FieldToCurvesOptions toCurves;
  bool custom = false, fitness = false;
  auto shortNumber = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    return std::string(text);
  };
  app->add_option_function<int>(
         "--smoothing", [&](int n) { toCurves.smoothingIterations = n, custom = true; },
         "field -> curves: Laplacian passes over the chordal axis (default " +
             std::to_string(toCurves.smoothingIterations) + ")")
      ->check(CLI::NonNegativeNumber);
  app->add_option_function<double>(
         "--resample", [&](double cm) { toCurves.resampleSpacing = cm, custom = true; },
         "field -> curves: resampling spacing of the smoothed axis, cm (default " +
             shortNumber(toCurves.resampleSpacing) + ")")
      ->check(CLI::NonNegativeNumber);
  app->add_flag("--fitness", fitness, "print F (default streamlines) of the original and of the last round trip");
  cli::addSurfaceOptions(*app, surfaceArgs);
  if (const int rc = cli::parse(*app, args); rc >= 0) return rc;
  if (every == 0) every = rounds >= 10 ? 10 : 1;
  if (!out.empty() && files.size() > 1)
    throw Error("convert: -o writes one design, but " + std::to_string(files.size()) + " were given");

  const auto ws = cli::buildSurface(surfaceArgs);
  const Body& surface = ws->surface();
  // Read them all first: a bad file is reported before minutes of round trips.
  std::vector<Design> designs;
  for (const std::string& file : files) {
    designs.push_back(readDesign(file, surface));
    if (designs.back().curves.empty()) throw InputError(file, "the design has no curves");
  }
  // The work surface's converter, or one with the field -> curves options given here (for tuning them).
  std::unique_ptr<DesignConverter> own;
  if (custom) own = std::make_unique<DesignConverter>(surface, CurvesToFieldOptions{}, toCurves);
  const DesignConverter& converter = custom ? *own : ws->converter();
  std::unique_ptr<DirectionField> field;
  if (fitness) field = std::make_unique<DirectionField>(ws->solveField(ws->defaultStrokes()));

  struct Row {
    std::string name;
    int panelsBefore = 0, panelsAfter = 0, junctionsBefore = 0, junctionsAfter = 0;
    double change2 = 0.0; // mean distance of trip 2's curves from trip 1's (cm)
    CurveDistance drift;
  };
  std::vector<Row> rows;
  for (size_t k = 0; k < designs.size(); ++k) {
    const Design& design = designs[k];
    std::printf("design %s: %d curves, %d junctions, %.1f cm of curves on %s\n", files[k].c_str(),
                design.curves.numCurves(), design.curves.numJunctions(), design.curves.totalLength(surface),
                surface.name().c_str());
    CurveNetwork previous;
    double change2 = 0.0;
    const RoundTripResult r = runRoundTrips(converter, design.curves, rounds, [&](const RoundTripStep& s) {
      if (s.round == 1 || s.round % every == 0 || s.round == rounds)
        std::printf("round %d: drift mean %.3f cm, max %.3f cm; %d junctions, %d panels; curves->field %.0f ms, "
                    "field->curves %.0f ms\n",
                    s.round, s.drift.mean, s.drift.max, s.junctions, s.panels, 1000.0 * s.toFieldSeconds,
                    1000.0 * s.toCurvesSeconds);
      if (s.round == 2 && !s.curves.empty() && !previous.empty())
        change2 = curveDistance(surface, s.curves, previous).mean;
      if (s.round == 1) previous = s.curves;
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
    if (fitness)
      std::printf("F: original %.4f, after %d round trips %.4f\n", ws->score(*field, design.curves).F, last.round,
                  last.curves.empty() ? 0.0 : ws->score(*field, last.curves).F);
    std::printf("drift after %d round trips: mean %.3f cm, max %.3f cm; panels %d -> %d\n", last.round, last.drift.mean,
                last.drift.max, r.panelsBefore, last.panels);
    rows.push_back({std::filesystem::path(files[k]).stem().string(), r.panelsBefore, last.panels,
                    design.curves.numJunctions(), last.junctions, change2, last.drift});
  }
  if (rows.size() > 1) {
    std::printf("\n%-28s %9s %11s %9s %9s %9s  goal\n", "design", "panels", "junctions", "trip2 cm", "mean cm",
                "max cm");
    int met = 0;
    for (const Row& row : rows) {
      const bool ok = row.panelsAfter == row.panelsBefore && row.junctionsAfter == row.junctionsBefore &&
                      row.drift.mean <= 0.15 && row.drift.max <= 1.0 && (rounds < 2 || row.change2 <= 0.02);
      met += ok;
      std::printf("%-28s %4d->%-4d %5d->%-5d %9.3f %9.3f %9.3f  %s\n", row.name.c_str(), row.panelsBefore,
                  row.panelsAfter, row.junctionsBefore, row.junctionsAfter, row.change2, row.drift.mean, row.drift.max,
                  ok ? "met" : "missed");
    }
    std::printf("%d of %zu designs meet the goal after %d round trips\n", met, rows.size(), rounds);
  }
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("convert", "round-trip a design's curves through its design field and report the drift",
                    cmdConvert);
