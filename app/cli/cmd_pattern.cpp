// stylevo-cli pattern DESIGN -o DIR: the design's panels as flat pattern pieces (core/pattern): pieces.svg,
// pieces.dxf (DXF-AAMA), pieces.pdf, pieces-tiled-a4.pdf, pieces-tiled-letter.pdf and sewing.json in DIR; prints one
// line per piece (name, area 3D -> 2D, distortion, seams) and the marker length.
#include "app/cli/commands.h"

#include "core/design/design_io.h"
#include "core/pattern/pattern_export.h"
#include "core/util/error.h"

#include <cstdio>
#include <iostream>
#include <sstream>

namespace {

using namespace stylevo;

// "8,5" -> along 8 %, across 5 %; "8" -> both 8 %.
void parseReduction(const std::string& text, PatternOptions& options) {
  std::stringstream in(text);
  std::string a, b;
  std::getline(in, a, ',');
  std::getline(in, b, ',');
  try {
    size_t used = 0;
    options.reductionAlong = std::stod(a, &used);
    if (used != a.size()) throw std::invalid_argument(a);
    options.reductionAcross = b.empty() ? options.reductionAlong : std::stod(b, &used);
    if (!b.empty() && used != b.size()) throw std::invalid_argument(b);
  } catch (const std::exception&) {
    throw Error("--reduction: expected ALONG[,ACROSS] in %, got \"" + text + "\"");
  }
}

int cmdPattern(const cli::Args& args) {
  auto app = cli::makeParser("pattern", "Flattens a design's panels into pattern pieces (seam allowance, notches, "
                                        "grain, labels), packs them on a fabric sheet and writes SVG, DXF-AAMA, PDF "
                                        "(true size and tiled A4 / Letter) and sewing.json.");
  std::string file, out, reduction = "0,0";
  PatternOptions options;
  cli::SurfaceArgs surfaceArgs;
  app->add_option("DESIGN", file, "design file")->required();
  app->add_option("-o,--output", out, "output directory")->required();
  app->add_option("--allowance", options.seamAllowance, "seam allowance, cm")->capture_default_str();
  app->add_option("--hem-allowance", options.hemAllowance, "allowance on garment edges (neckline, cuffs), cm")
      ->capture_default_str();
  app->add_option("--notch-every", options.notchEvery, "notch spacing along each seam, cm (0: junctions only)")
      ->capture_default_str();
  app->add_option("--reduction", reduction, "stretch reduction ALONG[,ACROSS] the grain, %")->capture_default_str();
  app->add_option("--sheet-width", options.sheetWidth, "fabric width, cm")->capture_default_str();
  app->add_option("--area-bound", options.flatten.areaDistortionBound, "flag pieces past this area distortion")
      ->capture_default_str();
  cli::addSurfaceOptions(*app, surfaceArgs);
  if (const int rc = cli::parse(*app, args); rc >= 0) return rc;
  parseReduction(reduction, options);
  if (options.seamAllowance < 0.0 || options.hemAllowance < 0.0) throw Error("--allowance: must not be negative");

  const auto ws = cli::buildSurface(surfaceArgs);
  const GarmentDomain& domain = ws->requireDomain();
  Design design = readDesign(file, ws->surface());
  if (!design.field && design.curves.empty()) throw InputError(file, "the design has neither curves nor a field");
  if (design.name.empty()) design.name = file;
  const DesignField field = ws->fieldOf(design);
  const BodyMeasurements size = ws->measured() ? *ws->measured() : presetMeasurements(BodyPreset::Male);
  const Pattern pattern = makePattern({&domain, &design, &field, measurementsLabel(size)}, options);
  const ExportResult written = exportPattern(pattern, out);
  std::cout << patternSummary(pattern);
  for (const auto& f : written.files) std::cout << "wrote " << f << "\n";
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("pattern", "flat pattern pieces of a design: SVG, DXF-AAMA, PDF, sewing.json", cmdPattern);
