// stylevo-cli exemplars [-o DIR] [body options]: generates the ten exemplar designs on the work surface's garment
// domain from its landmarks (core/design/exemplars.h) and writes DIR/<name>.json (default DIR: assets/designs of the
// source tree, for the default body). Prints, per design, its curves, junctions, boundary ends, panels and mirror
// asymmetry.
#include "app/cli/commands.h"

#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/design/panels.h"
#include "core/util/error.h"

#include <cstdio>
#include <filesystem>

namespace {

using namespace stylevo;

int cmdExemplars(const cli::Args& args) {
  auto app = cli::makeParser("exemplars", "Generates the ten exemplar designs on the body's garment domain from its "
                                          "landmarks and writes DIR/<name>.json.");
  std::string dir = std::string(STYLEVO_ASSET_DIR) + "/designs";
  cli::SurfaceArgs surfaceArgs;
  app->add_option("-o,--output", dir, "output folder")->capture_default_str();
  cli::addSurfaceOptions(*app, surfaceArgs);
  if (const int rc = cli::parse(*app, args); rc >= 0) return rc;

  const auto ws = cli::buildSurface(surfaceArgs);
  const GarmentDomain& domain = ws->requireDomain();
  const Body& surface = ws->surface();
  const std::vector<Design> designs = makeExemplars(domain);
  std::filesystem::create_directories(dir);
  const auto& catalogue = exemplarCatalogue();
  for (size_t i = 0; i < designs.size(); ++i) {
    const Design& d = designs[i];
    const int panels = computePanels(surface, ws->converter().toField(d.curves)).count();
    const CurveDistance mirror = mirrorDistance(surface, domain.anatomy.sagittalPlane, d.curves);
    const std::string path = dir + "/" + d.name + ".json";
    writeDesign(path, d, surface);
    std::printf("%-16s %3d curves %3d junctions %3d boundary ends %3d panels  %7.1f cm  mirror max %.2f cm%s -> %s\n",
                d.name.c_str(), d.curves.numCurves(), d.curves.numJunctions(), d.curves.count(CurveNodeKind::Boundary),
                panels, d.curves.totalLength(surface), mirror.max,
                catalogue[i].symmetric ? "" : " (asymmetric by design)", path.c_str());
  }
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("exemplars", "generate the ten exemplar designs for a body (-o DIR)", cmdExemplars);
