// stylevo-cli panels [--json] DESIGN [body options]: the panels a design's curves cut the work surface into (the
// design's fingerprint must match): area, boundary length and compactness C = L^2 / A of each. Uses the design's field
// when the file has one, else curves -> field.
#include "app/cli/commands.h"

#include "core/design/design_io.h"
#include "core/design/panels.h"
#include "core/util/error.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace {

using namespace stylevo;

int cmdPanels(const cli::Args& args) {
  auto app = cli::makeParser("panels", "Lists the panels a design cuts the garment domain into: area, boundary "
                                       "length and compactness C = L^2/A.");
  std::string file;
  bool json = false;
  cli::SurfaceArgs surfaceArgs;
  app->add_option("DESIGN", file, "design file")->required();
  app->add_flag("--json", json, "print JSON");
  cli::addSurfaceOptions(*app, surfaceArgs);
  if (const int rc = cli::parse(*app, args); rc >= 0) return rc;

  const auto ws = cli::buildSurface(surfaceArgs);
  const Body& surface = ws->surface();
  const Design design = readDesign(file, surface);
  if (!design.field && design.curves.empty()) throw InputError(file, "the design has neither curves nor a field");
  const DesignField field = ws->fieldOf(design);
  const PanelSet panels = computePanels(surface, field);
  if (json) {
    nlohmann::json j;
    j["design"] = file;
    j["count"] = panels.count();
    j["panels"] = nlohmann::json::array();
    for (const Panel& p : panels.panels)
      j["panels"].push_back({{"area", p.area}, {"boundaryLength", p.boundaryLength}, {"compactness", p.compactness}});
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s: %d panels (%s field)\n", file.c_str(), panels.count(), design.field ? "stored" : "computed");
  std::printf("%6s %12s %14s %12s\n", "panel", "area cm^2", "boundary cm", "compactness");
  for (int i = 0; i < panels.count(); ++i) {
    const Panel& p = panels.panels[static_cast<size_t>(i)];
    std::printf("%6d %12.1f %14.1f %12.2f\n", i, p.area, p.boundaryLength, p.compactness);
  }
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("panels", "list a design's panels: area, boundary length, compactness", cmdPanels);
