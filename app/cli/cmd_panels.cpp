// stylevo-cli panels [--json] DESIGN: the panels a design's curves cut the default body's full-suit domain into
// (the design's fingerprint must match): area, boundary length and compactness C = L^2 / A of each. Uses the
// design's field when the file has one, else curves -> field.
#include "app/cli/commands.h"

#include "core/anatomy/body_generator.h"
#include "core/design/design_io.h"
#include "core/design/round_trip.h"
#include "core/util/error.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace {

using namespace stylevo;

int cmdPanels(const cli::Args& args) {
  const auto files = cli::positionals(args, {});
  if (files.size() != 1) throw Error("usage: stylevo-cli panels [--json] DESIGN");
  const bool json = cli::hasFlag(args, "--json");
  const DefaultBody body = makeDefaultBody();
  const Body& surface = body.domain.surface;
  const Design design = readDesign(files[0], surface);
  DesignField field;
  if (design.field) {
    field = *design.field;
  } else {
    if (design.curves.empty()) throw InputError(files[0], "the design has neither curves nor a field");
    const HeatGeodesicSolver solver(surface, designFieldHeatOptions());
    field = curvesToField(solver, design.curves, CurvesToFieldOptions{});
  }
  const PanelSet panels = computePanels(surface, field);
  if (json) {
    nlohmann::json j;
    j["design"] = files[0];
    j["count"] = panels.count();
    for (const Panel& p : panels.panels)
      j["panels"].push_back({{"area", p.area}, {"boundaryLength", p.boundaryLength}, {"compactness", p.compactness}});
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s: %d panels (%s field)\n", files[0].c_str(), panels.count(), design.field ? "stored" : "computed");
  std::printf("%6s %12s %14s %12s\n", "panel", "area cm^2", "boundary cm", "compactness");
  for (int i = 0; i < panels.count(); ++i) {
    const Panel& p = panels.panels[i];
    std::printf("%6d %12.1f %14.1f %12.2f\n", i, p.area, p.boundaryLength, p.compactness);
  }
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("panels", "list a design's panels: area, boundary length, compactness", cmdPanels);
