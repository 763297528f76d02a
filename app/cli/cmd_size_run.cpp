// stylevo-cli size-run DESIGN [--chart FILE] [--sizes S,M,...] [--streamlines FILE] [-o DIR] [body options]: the
// design on the generated body at every size of a size chart (default: S, M, L, XL graded from the body's preset,
// core/anatomy/size_chart.h), carried by its barycentric coordinates (core/work/size_run.h), with its panels and F
// re-scored on each body. Prints one line per size; -o writes DIR/<size>.json (the design on that body) and
// DIR/size-run.json (the sizes, their measurements, panels and F).
#include "app/cli/commands.h"

#include "core/anatomy/size_chart.h"
#include "core/design/design_io.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"
#include "core/work/size_run.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace {

using namespace stylevo;

int cmdSizeRun(const cli::Args& args) {
  auto app = cli::makeParser("size-run", "The design on the generated body at every size of a size chart, carried by "
                                         "its barycentric coordinates, with panels and F re-scored on each.");
  std::string file, chartPath, sizesText, streamlines, outDir;
  cli::SurfaceArgs surfaceArgs;
  app->add_option("DESIGN", file, "design file (made on the body the body options give)")->required();
  app->add_option("--chart", chartPath, "size chart JSON (default: S, M, L, XL graded from the body's preset)");
  app->add_option("--sizes", sizesText, "comma-separated sizes of the chart to make (default: all)");
  app->add_option("--streamlines", streamlines, "streamlines file (default: the default streamlines)");
  app->add_option("-o,--out", outDir, "folder for <size>.json designs and size-run.json");
  cli::addSurfaceOptions(*app, surfaceArgs);
  if (const int rc = cli::parse(*app, args); rc >= 0) return rc;

  // The chart and the sizes first: a bad chart or an unknown size is refused before the body is built.
  SizeChart chart =
      chartPath.empty() ? defaultSizeChart(cli::bodySource(surfaceArgs).measurements.preset) : readSizeChart(chartPath);
  if (!sizesText.empty()) {
    std::vector<SizeChart::Size> chosen;
    std::stringstream ss(sizesText);
    for (std::string name; std::getline(ss, name, ',');) {
      bool found = false;
      for (const SizeChart::Size& s : chart.sizes)
        if (s.name == name) chosen.push_back(s), found = true;
      if (!found) throw Error("--sizes: the chart has no size '" + name + "'");
    }
    chart.sizes = std::move(chosen);
  }
  const auto base = cli::buildSurface(surfaceArgs);
  const Design design = readDesign(file, base->surface());
  const StrokeSet strokes = streamlines.empty() ? base->defaultStrokes() : readStrokes(streamlines, base->surface());
  if (!outDir.empty()) std::filesystem::create_directories(outDir);
  const FitnessReport own = base->score(base->solveField(strokes), design.curves);
  std::printf("base body: %s, F %.4f\n", base->source().describe().c_str(), own.F);
  nlohmann::json summary;
  summary["design"] = file;
  summary["base_F"] = own.F;
  summary["sizes"] = nlohmann::json::array();
  for (const SizeChart::Size& size : chart.sizes) {
    const auto sized = WorkSurface::build(sizedSource(*base, size));
    const SizedDesign r = carryToSize(*base, sized, design, strokes, size.name);
    std::printf("size %s: height %.1f chest %.1f waist %.1f hip %.1f cm; %d panels, F %.4f (left %.4f, right %.4f), "
                "seams %.1f cm\n",
                size.name.c_str(), size.measurements.height, size.measurements.chest, size.measurements.waist,
                size.measurements.hip, r.panels.count(), r.fitness.F, r.fitness.leftF, r.fitness.rightF,
                r.fitness.totalLength);
    nlohmann::json e;
    e["name"] = size.name;
    for (const MeasurementName& n : measurementNames()) e[n.name] = size.measurements.*n.member;
    e["panels"] = r.panels.count();
    e["F"] = r.fitness.F;
    e["total_length_cm"] = r.fitness.totalLength;
    if (!outDir.empty()) {
      const std::string path = (std::filesystem::path(outDir) / (size.name + ".json")).string();
      writeDesign(path, r.design, sized->surface());
      e["file"] = size.name + ".json";
    }
    summary["sizes"].push_back(e);
  }
  if (!outDir.empty())
    writeFileAtomically((std::filesystem::path(outDir) / "size-run.json").string(), summary.dump(2) + "\n");
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("size-run", "the design on the generated body at every size of a size chart, F re-scored",
                    cmdSizeRun);
