// stylevo-cli exemplars [-o DIR]: generates the ten exemplar designs on the default body's full-suit domain
// (core/design/exemplars.h) and writes DIR/<name>.json (default DIR: assets/designs of the source tree).
// Prints, per design, its curves, junctions, boundary ends, panels and mirror asymmetry.
#include "app/cli/commands.h"

#include "core/anatomy/body_generator.h"
#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/design/round_trip.h"
#include "core/util/error.h"

#include <cstdio>
#include <filesystem>

namespace {

using namespace stylevo;

int cmdExemplars(const cli::Args& args) {
  if (cli::hasFlag(args, "--help") || cli::hasFlag(args, "-h")) {
    std::printf("usage: stylevo-cli exemplars [-o DIR]\n"
                "Generates the ten exemplar designs on the default body's full-suit domain from its landmarks and\n"
                "writes DIR/<name>.json (default: %s/designs).\n",
                STYLEVO_ASSET_DIR);
    return 0;
  }
  const auto extra = cli::positionals(args, {"-o"});
  if (!extra.empty()) throw Error("exemplars takes no positional argument ('" + extra[0] + "'); see --help");
  const std::string dir = cli::option(args, "-o", std::string(STYLEVO_ASSET_DIR) + "/designs");
  std::filesystem::create_directories(dir);
  const DefaultBody body = makeDefaultBody();
  const Body& surface = body.domain.surface;
  const HeatGeodesicSolver solver(surface, designFieldHeatOptions());
  const std::vector<Design> designs = makeExemplars(body.domain);
  const auto& catalogue = exemplarCatalogue();
  for (size_t i = 0; i < designs.size(); ++i) {
    const Design& d = designs[i];
    const int panels = computePanels(surface, curvesToField(solver, d.curves, CurvesToFieldOptions{})).count();
    const CurveDistance mirror = mirrorDistance(surface, body.domain.anatomy.sagittalPlane, d.curves);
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

STYLEVO_CLI_COMMAND("exemplars", "generate the ten exemplar designs for the default body (-o DIR)", cmdExemplars);
