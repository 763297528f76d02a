// stylevo-cli evolve: runs the evolution (paper §3.1) from a set of exemplars into a session folder
// (core/evolve/session.h), or resumes one. One line per generation:
//   generation g: best F x, mean F x, worst F x, panels a-b, diversity X cm, T s
// and, on a terminal, a progress line (offspring done / 5n, stage, elapsed, estimated time left).
// Defaults: the default body and its full suit, the default streamlines, the ten exemplars (assets/designs on the
// default body, else made for the body like `stylevo-cli exemplars`), the optimal scheme, 10 generations, seed 1, all
// hardware threads.
#include "app/cli/commands.h"

#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/evolve/evolution_engine.h"
#include "core/evolve/session.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/error.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

namespace {

using namespace stylevo;
namespace fs = std::filesystem;

std::string generationLine(const Generation& g, double seconds) {
  const GenerationStats& s = g.stats;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "generation %d: best F %.3f, mean F %.3f, worst F %.3f, panels %d-%d, diversity %.2f cm, %.1f s",
                g.index, s.bestF, s.meanF, s.worstF, s.minPanels, s.maxPanels, s.diversity, seconds);
  return buf;
}

// The exemplar designs: files named on the command line, the *.json of a folder (sorted), or the defaults.
std::vector<Design> loadExemplars(const std::vector<std::string>& given, const WorkSurface& ws) {
  std::vector<std::string> files;
  if (given.empty()) {
    const std::string dir = std::string(STYLEVO_ASSET_DIR) + "/designs";
    std::vector<std::string> shipped;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".json") shipped.push_back(e.path().string());
    std::sort(shipped.begin(), shipped.end());
    // The shipped exemplars are made on the default body; another body gets its own (stylevo-cli exemplars).
    const BodyFingerprint& mine = ws.surface().fingerprint();
    const BodyFingerprint theirs = shipped.empty() ? BodyFingerprint{} : readDesignFingerprint(shipped.front());
    if (!shipped.empty() && theirs.sameConnectivity(mine) && theirs.geometryHash == mine.geometryHash)
      files = shipped;
    else
      return makeExemplars(ws.requireDomain());
  } else {
    for (const std::string& g : given) {
      if (fs::is_directory(g)) {
        std::vector<std::string> in;
        for (const auto& e : fs::directory_iterator(g))
          if (e.path().extension() == ".json") in.push_back(e.path().string());
        std::sort(in.begin(), in.end());
        if (in.empty()) throw Error(g + ": no design files (*.json) in the folder");
        files.insert(files.end(), in.begin(), in.end());
      } else {
        files.push_back(g);
      }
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

int cmdEvolve(const cli::Args& args) {
  auto app = cli::makeParser("evolve", "Evolves styling designs from exemplars (paper §3.1) into a session folder: "
                                       "session.json, exemplars/, gen-0001/ ... Prints one line per generation.");
  std::string session, streamlines, resume, scheme = "optimal";
  std::vector<std::string> exemplars;
  int generations = 10, population = 10, threads = 0;
  std::uint64_t seed = 1;
  cli::SurfaceArgs surfaceArgs;
  auto* sessionOpt = app->add_option("--session", session, "session folder to create (default: evolve-session)");
  auto* exOpt = app->add_option("--exemplars", exemplars, "exemplar design files or a folder of them");
  auto* strOpt = app->add_option("--streamlines", streamlines, "streamlines file (default: the default streamlines)");
  cli::addSurfaceOptions(*app, surfaceArgs);
  auto* schemeOpt = app->add_option("--scheme", scheme, "selection: optimal or general")
                        ->check(CLI::IsMember({"optimal", "general"}));
  app->add_option("--generations", generations, "run until this generation (default 10)")->check(CLI::Range(0, 100000));
  auto* popOpt =
      app->add_option("--population", population, "n, designs per generation (default 10)")->check(CLI::Range(2, 1000));
  auto* seedOpt = app->add_option("--seed", seed, "run seed (default 1)");
  app->add_option("--threads", threads, "worker threads (default: all hardware threads)")->check(CLI::Range(0, 1024));
  app->add_option("--resume", resume, "continue the session in this folder from its last whole generation");
  if (const int rc = cli::parse(*app, args); rc >= 0) return rc;

  std::shared_ptr<const WorkSurface> ws;
  std::shared_ptr<const DirectionField> field;
  EngineSetup setup;
  std::string dir;
  if (!resume.empty()) {
    for (const CLI::Option* o : {sessionOpt, exOpt, strOpt, schemeOpt, popOpt, seedOpt})
      if (o->count()) {
        std::fprintf(stderr, "stylevo-cli evolve: %s cannot be changed when resuming (it is in the session)\n",
                     o->get_name().c_str());
        return 2;
      }
    if (app->get_option("--body")->count() || app->get_option("--preset")->count() ||
        app->get_option("--garment")->count()) {
      std::fprintf(stderr, "stylevo-cli evolve: the body of a resumed session is the session's\n");
      return 2;
    }
    dir = resume;
    const SessionInfo info = readSessionInfo(dir);
    ws = WorkSurface::build(info.body);
    OpenedSession s = openSession(dir, *ws);
    field = std::make_shared<const DirectionField>(ws->solveField(s.strokes));
    setup.exemplars = s.exemplars;
    setup.history = s.generations;
    setup.options = s.options;
    setup.steering = s.steering;
    setup.seed = s.info.seed;
    std::printf("resuming %s at generation %d (%s)\n", dir.c_str(), s.last() + 1, info.body.describe().c_str());
  } else {
    dir = session.empty() ? "evolve-session" : session;
    ws = cli::buildSurface(surfaceArgs);
    const StrokeSet strokes = streamlines.empty() ? ws->defaultStrokes() : readStrokes(streamlines, ws->surface());
    field = std::make_shared<const DirectionField>(ws->solveField(strokes));
    setup.options.population = population;
    setup.options.scheme = parseScheme(scheme);
    validateOptions(setup.options);
    setup.exemplars = std::make_shared<const Generation>(
        exemplarGeneration(*ws, *field, loadExemplars(exemplars, *ws), setup.options));
    setup.seed = seed;
    SessionInfo info;
    info.body = ws->source();
    info.options = setup.options;
    info.seed = seed;
    createSession(dir, *ws, strokes, *setup.exemplars, info);
    std::printf("session %s: %s, %zu exemplars, %s scheme, n = %d, seed %llu\n", dir.c_str(),
                ws->source().describe().c_str(), setup.exemplars->designs.size(), scheme.c_str(), population,
                static_cast<unsigned long long>(seed));
  }
  setup.options.threads = threads;
  setup.ws = ws;
  setup.field = field;
  setup.operators = paperOperatorFactory(ws, field);
  setup.lastGeneration = generations;
  setup.onGeneration = [dir, ws](const Generation& g) { saveGeneration(dir, *ws, g); };
  const int first = setup.history.empty() ? 0 : setup.history.back()->index;
  if (first == 0) std::printf("%s\n", generationLine(*setup.exemplars, 0.0).c_str());
  std::fflush(stdout);

  EvolutionEngine engine(std::move(setup));
  const bool tty = isatty(fileno(stdout)) != 0;
  int printed = first;
  double sumWall = 0.0;
  engine.start();
  for (;;) {
    const bool idle = engine.waitIdle(tty ? 0.2 : 1.0);
    for (const auto& g : engine.generations()) {
      if (g->index <= printed) continue;
      sumWall += g->timing.wall;
      if (tty) std::printf("\r\033[K");
      std::printf("%s\n", generationLine(*g, g->timing.wall).c_str());
      printed = g->index;
    }
    const EngineProgress p = engine.progress();
    if (tty && !idle && p.total > 0) {
      const int made = printed - first;
      const double perGeneration = made > 0 ? sumWall / made : (p.done > 0 ? p.elapsed * p.total / p.done : 0.0);
      const double left =
          std::max(0.0, perGeneration - p.elapsed) + perGeneration * std::max(0, generations - p.generation);
      const int width = 30, filled = p.total ? width * p.done / p.total : 0;
      std::printf("\r\033[Kgeneration %d [%s%s] %d/%d %s, %.0f s, ~%.0f s left", p.generation,
                  std::string(static_cast<size_t>(filled), '#').c_str(),
                  std::string(static_cast<size_t>(width - filled), '.').c_str(), p.done, p.total,
                  stageName(p.stage).c_str(), p.elapsed, left);
    }
    std::fflush(stdout);
    if (idle) break;
  }
  const EngineProgress p = engine.progress();
  if (p.state == RunState::Failed) throw Error(p.error);
  std::printf("session %s: generations %d-%d written\n", dir.c_str(), first + 1, printed);
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("evolve", "evolve styling designs from exemplars into a session folder (--resume to continue)",
                    cmdEvolve);
