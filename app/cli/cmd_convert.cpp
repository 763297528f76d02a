// stylevo-cli convert [--roundtrips N] [--every K] [-o OUT] DESIGN: converts a design's curves to its design field
// and back N times (paper Fig. 7) on the default body's full-suit domain (the design's body fingerprint must
// match) and reports the drift from the original curves. The last line is
//   drift after N round trips: mean X cm, max Y cm; panels A -> B
// -o writes the design after the last round trip (curves and field).
#include "app/cli/commands.h"

#include "core/anatomy/body_generator.h"
#include "core/design/design_io.h"
#include "core/design/round_trip.h"
#include "core/util/error.h"

#include <cstdio>
#include <iostream>

namespace {

using namespace stylevo;

int cmdConvert(const cli::Args& args) {
  const auto files = cli::positionals(args, {"--roundtrips", "--every", "-o"});
  if (files.size() != 1) throw Error("usage: stylevo-cli convert [--roundtrips N] [--every K] [-o OUT] DESIGN");
  const int rounds = cli::optionInt(args, "--roundtrips", 1);
  if (rounds < 1) throw Error("--roundtrips must be at least 1");
  const int every = cli::optionInt(args, "--every", rounds >= 10 ? 10 : 1);
  const std::string out = cli::option(args, "-o");

  const DefaultBody body = makeDefaultBody();
  const Body& surface = body.domain.surface;
  Design design = readDesign(files[0], surface);
  if (design.curves.empty()) throw InputError(files[0], "the design has no curves");
  const DesignConverter converter(surface);
  std::printf("design %s: %d curves, %d junctions, %.1f cm of curves on %s\n", files[0].c_str(),
              design.curves.numCurves(), design.curves.numJunctions(), design.curves.totalLength(surface),
              surface.name().c_str());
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
  std::printf("drift after %d round trips: mean %.3f cm, max %.3f cm; panels %d -> %d\n", last.round, last.drift.mean,
              last.drift.max, r.panelsBefore, last.panels);
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("convert", "round-trip a design's curves through its design field and report the drift",
                    cmdConvert);
