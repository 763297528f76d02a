#include "core/evolve/evolution_run.h"

#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/util/error.h"

#include <algorithm>
#include <filesystem>

namespace stylevo {

namespace fs = std::filesystem;

Design exemplarDesign(const WorkSurface& ws, const std::string& name) {
  const GarmentDomain& domain = ws.requireDomain();
  const fs::path stored = fs::path(STYLEVO_ASSET_DIR) / "designs" / (name + ".json");
  std::error_code ec;
  if (fs::is_regular_file(stored, ec)) {
    // The shipped designs are made on the default body: used only on that very surface.
    const BodyFingerprint& mine = ws.surface().fingerprint();
    try {
      const BodyFingerprint theirs = readDesignFingerprint(stored.string());
      if (theirs.sameConnectivity(mine) && theirs.geometryHash == mine.geometryHash) {
        Design d = readDesign(stored.string(), ws.surface());
        if (d.name.empty()) d.name = name;
        return d;
      }
    } catch (const InputError&) {
      // a damaged asset: the recipe below makes the design anyway
    }
  }
  Design d = makeExemplar(domain, name);
  if (d.name.empty()) d.name = name;
  return d;
}

std::vector<Design> defaultExemplars(const WorkSurface& ws) {
  std::vector<Design> out;
  for (const ExemplarInfo& info : exemplarCatalogue()) out.push_back(exemplarDesign(ws, info.name));
  return out;
}

std::vector<Design> readExemplarFiles(const std::vector<std::string>& paths, const WorkSurface& ws) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> in;
      for (const auto& e : fs::directory_iterator(p))
        if (e.path().extension() == ".json") in.push_back(e.path().string());
      std::sort(in.begin(), in.end());
      if (in.empty()) throw Error(p + ": no design files (*.json) in the folder");
      files.insert(files.end(), in.begin(), in.end());
    } else {
      files.push_back(p);
    }
  }
  std::vector<Design> out;
  for (const std::string& f : files) {
    Design d = readDesign(f, ws.surface());
    if (d.name.empty()) d.name = fs::path(f).stem().string();
    out.push_back(std::move(d));
  }
  return out;
}

namespace {

void finishSetup(PreparedRun& run) {
  run.setup.ws = run.ws;
  run.setup.field = run.field;
  run.setup.operators = paperOperatorFactory(run.ws, run.field);
  const std::string dir = run.dir;
  const std::shared_ptr<const WorkSurface> ws = run.ws;
  run.setup.onGeneration = [dir, ws](const Generation& g) { saveGeneration(dir, *ws, g); };
  run.setup.onStreamlines = [dir, ws](int version, const StrokeSet& strokes, const Generation& rescored) {
    saveStreamlines(dir, *ws, version, strokes, rescored);
  };
}

} // namespace

PreparedRun newRun(std::shared_ptr<const WorkSurface> ws, std::shared_ptr<const DirectionField> field,
                   const StrokeSet& strokes, std::vector<Design> exemplars, const EvolutionOptions& options,
                   std::uint64_t seed, const std::string& dir) {
  if (!ws) throw Error("newRun: no work surface");
  if (exemplars.size() < 2)
    throw Error("an evolution needs at least two exemplars (" + std::to_string(exemplars.size()) + " given)");
  validateOptions(options);
  PreparedRun run;
  run.dir = dir;
  run.ws = ws;
  run.strokes = strokes;
  run.field = field ? field : std::make_shared<const DirectionField>(ws->solveField(strokes));
  run.setup.options = options;
  run.setup.seed = seed;
  run.setup.exemplars =
      std::make_shared<const Generation>(exemplarGeneration(*ws, *run.field, std::move(exemplars), options));
  run.info.body = ws->source();
  run.info.options = options;
  run.info.seed = seed;
  run.info.exemplars = run.setup.exemplars->ids();
  createSession(dir, *ws, strokes, *run.setup.exemplars, run.info);
  run.info.fingerprint = ws->surface().fingerprint();
  finishSetup(run);
  return run;
}

PreparedRun resumeRun(const std::string& dir, std::shared_ptr<const WorkSurface> ws) {
  PreparedRun run;
  run.dir = dir;
  const SessionInfo info = readSessionInfo(dir);
  run.ws = ws ? ws : WorkSurface::build(info.body);
  OpenedSession s = openSession(dir, *run.ws);
  run.info = s.info;
  run.strokes = s.strokes;
  run.field = std::make_shared<const DirectionField>(run.ws->solveField(s.strokes));
  run.first = s.last();
  // Streamlines changed after the newest generation but its re-score not saved (the run was killed between the two
  // files): re-scored here, as the engine would have.
  std::shared_ptr<const Generation>& newest = s.generations.empty() ? s.exemplars : s.generations.back();
  if (newest->streamlines < s.streamlines)
    newest = std::make_shared<const Generation>(rescoreGeneration(*newest, *run.ws, *run.field, s.streamlines));
  run.setup.exemplars = s.exemplars;
  run.setup.history = s.generations;
  run.setup.options = s.options;
  run.setup.steering = s.steering;
  run.setup.seed = s.info.seed;
  finishSetup(run);
  return run;
}

} // namespace stylevo
