// stylevo-cli evolve: runs the evolution (paper §3.1) from a set of exemplars into a session folder
// (core/evolve/session.h), or resumes one. One line per generation:
//   generation g: best F x, mean F x, worst F x, panels a-b, diversity X cm, T s
// and, on a terminal, a progress line (offspring done / 5n, stage, elapsed, estimated time left).
// Defaults: the default body and its full suit, the default streamlines, the ten exemplars (assets/designs on the
// default body, else made for the body like `stylevo-cli exemplars`), the optimal scheme, 10 generations, seed 1, all
// hardware threads.
#include "app/cli/commands.h"

#include "core/evolve/evolution_run.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/error.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

namespace {

using namespace stylevo;

std::string generationLine(const Generation& g, double seconds) {
  const GenerationStats& s = g.stats;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "generation %d: best F %.3f, mean F %.3f, worst F %.3f, panels %d-%d, diversity %.2f cm, %.1f s",
                g.index, s.bestF, s.meanF, s.worstF, s.minPanels, s.maxPanels, s.diversity, seconds);
  return buf;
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

  PreparedRun run;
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
    run = resumeRun(resume);
    std::printf("resuming %s at generation %d (%s)\n", run.dir.c_str(), run.first + 1,
                run.info.body.describe().c_str());
  } else {
    std::shared_ptr<const WorkSurface> ws = cli::buildSurface(surfaceArgs);
    const StrokeSet strokes = streamlines.empty() ? ws->defaultStrokes() : readStrokes(streamlines, ws->surface());
    EvolutionOptions options;
    options.population = population;
    options.scheme = parseScheme(scheme);
    std::vector<Design> designs = exemplars.empty() ? defaultExemplars(*ws) : readExemplarFiles(exemplars, *ws);
    run = newRun(ws, nullptr, strokes, std::move(designs), options, seed, session.empty() ? "evolve-session" : session);
    std::printf("session %s: %s, %zu exemplars, %s scheme, n = %d, seed %llu\n", run.dir.c_str(),
                ws->source().describe().c_str(), run.setup.exemplars->designs.size(), scheme.c_str(), population,
                static_cast<unsigned long long>(seed));
  }
  EngineSetup setup = std::move(run.setup);
  const std::string dir = run.dir;
  setup.options.threads = threads;
  setup.lastGeneration = generations;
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
