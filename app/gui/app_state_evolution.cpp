// AppState's evolution actions: a run set up by core (core/evolve/evolution_run.h, as `stylevo-cli evolve` does) in a
// background job, its engine running on its own threads; every frame the UI thread copies the engine's published
// snapshots (a copy of shared_ptrs under the engine's publish lock, never a wait for a generation) and prepares the
// shown generation's grid in the "population" lane.
#include "app/gui/app_state.h"

#include "core/evolve/evolution_run.h"
#include "core/util/error.h"

#include <algorithm>

namespace stylevo::gui {

namespace {

constexpr size_t kKeptPopulations = 8; // prepared generations kept for browsing

std::string generationName(int g) {
  return g == 0 ? "the exemplars (S^0)" : "generation " + std::to_string(g);
}

} // namespace

void AppState::startEvolution() {
  if (evolution.active()) {
    message("an evolution is already running: stop it first", true);
    return;
  }
  if (!workspace || !workspace->domain()) {
    message("evolution needs a body with a garment domain", true);
    return;
  }
  if (evolutionSettings.exemplars.size() + evolutionSettings.exemplarFiles.size() < 2) {
    message("evolution needs at least two exemplars: tick more", true);
    return;
  }
  try {
    validateOptions(evolutionSettings.options);
  } catch (const std::exception& e) {
    message(e.what(), true);
    return;
  }
  jobs_.submit(
      "evolution", "Preparing the evolution ...",
      [this]() -> JobScheduler::Work {
        if (!workspace || !workspace->domain()) return {};
        if (!field || field->workspace != workspace || strokes.count() == 0) {
          message("evolution needs streamlines: draw some or load the defaults", true);
          return {};
        }
        auto fieldCopy = std::make_shared<const DirectionField>(field->field);
        const EvolutionSettings settings = evolutionSettings;
        const std::string dir = settings.sessionDir.empty() ? defaultSessionDir() : settings.sessionDir;
        return [this, ws = workspace, fieldCopy, strokeSet = strokes.strokes(), settings,
                dir](const CancelToken& cancel) -> JobScheduler::Apply {
          std::vector<Design> designs;
          for (const std::string& name : settings.exemplars) designs.push_back(exemplarDesign(ws->work(), name));
          if (!settings.exemplarFiles.empty()) {
            std::vector<Design> more = readExemplarFiles(settings.exemplarFiles, ws->work());
            designs.insert(designs.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
          }
          if (cancel.cancelled()) return {};
          PreparedRun run =
              newRun(ws->workPtr(), fieldCopy, strokeSet, std::move(designs), settings.options, settings.seed, dir);
          run.setup.lastGeneration = settings.generations;
          auto engine = std::make_shared<EvolutionEngine>(std::move(run.setup));
          return [this, ws, engine, run = std::move(run)] {
            if (ws != workspace) return; // the body changed meanwhile: the engine is dropped (and joined) here
            evolution = EvolutionRun{};
            evolution.engine = engine;
            evolution.workspace = ws;
            evolution.field = run.field;
            evolution.dir = run.dir;
            engine->start();
            pollEvolution();
            message("evolution started: session " + run.dir, false);
          };
        };
      },
      JobScheduler::Running::Keep, {"body", "field"});
}

void AppState::openSession(const std::string& dir) {
  if (evolution.active()) endEvolution("");
  SessionInfo info;
  try {
    info = readSessionInfo(dir);
  } catch (const std::exception& e) {
    message(e.what(), true);
    return;
  }
  const bool sameBody = workspace && workspace->surface().fingerprint().sameConnectivity(info.fingerprint) &&
                        workspace->surface().fingerprint().geometryHash == info.fingerprint.geometryHash;
  if (!sameBody) {
    bodySource = info.body;
    garment = info.body.garment;
    startWorkspace(info.body);
  }
  jobs_.submit("evolution", "Opening the session ...",
               [this, dir]() -> JobScheduler::Work {
                 if (!workspace) return {};
                 return [this, ws = workspace, dir](const CancelToken&) -> JobScheduler::Apply {
                   PreparedRun run = resumeRun(dir, ws->workPtr());
                   auto engine = std::make_shared<EvolutionEngine>(std::move(run.setup));
                   return [this, ws, engine, run = std::move(run)] {
                     if (ws != workspace) return;
                     evolution = EvolutionRun{};
                     evolution.engine = engine;
                     evolution.workspace = ws;
                     evolution.field = run.field;
                     evolution.dir = run.dir;
                     evolution.steering = engine->steering();
                     evolutionSettings.options = engine->options();
                     evolutionSettings.seed = run.info.seed;
                     evolutionSettings.sessionDir = run.dir;
                     evolutionSettings.generations = std::max(evolutionSettings.generations, run.first);
                     showBestOnArrival_ = true; // the viewport shows the session's best design once its grid is ready
                     // The streamlines the run scores against become the ones shown (their field is the run's).
                     strokes.reset(run.strokes);
                     strokesEdited();
                     pollEvolution();
                     message("session " + run.dir + ": " + std::to_string(run.first) + " generations", false);
                   };
                 };
               },
               JobScheduler::Running::Cancel, {"body"});
}

void AppState::pauseEvolution() {
  if (evolution.active()) evolution.engine->pause();
}

void AppState::continueEvolution() {
  if (!evolution.active()) return;
  const int last = evolutionSettings.generations;
  // Reached the limit: go on without one (the designer asked for more).
  evolution.engine->setLastGeneration(last > 0 && last <= evolution.newest() ? 0 : last);
  evolution.engine->start();
}

void AppState::stepEvolution() {
  if (evolution.active()) evolution.engine->step();
}

void AppState::stopEvolution() {
  if (evolution.active()) endEvolution("evolution stopped; session " + evolution.dir + " kept");
}

void AppState::endEvolution(const std::string& why) {
  // The engine's destructor cancels the generation in flight and joins its threads (up to ~1 s): done on a worker.
  auto engine = std::make_shared<std::shared_ptr<EvolutionEngine>>(std::move(evolution.engine));
  (*engine)->cancel();
  jobs_.submit("retire", "", [engine]() -> JobScheduler::Work {
    return [engine](const CancelToken&) -> JobScheduler::Apply {
      engine->reset();
      return {};
    };
  });
  const bool showedRun = population && population->source;
  evolution = EvolutionRun{};
  if (showedRun) {
    population.reset();
    selectedEntry.reset();
    requestExemplarPopulation();
  }
  if (!why.empty()) message(why, false);
}

void AppState::showGeneration(int g) {
  if (!evolution.active()) return;
  evolution.shown = (g < 0 || g >= evolution.newest()) ? -1 : g;
}

void AppState::requestLineage() {
  const bool wanted =
      evolution.active() && design && design->workspace == workspace && !design->design.lineage.parents.empty();
  const std::string id = wanted ? design->design.name : std::string();
  if (id == lineageFor_) return;
  lineageFor_ = id;
  lineage.reset();
  if (!wanted) {
    jobs_.cancel("lineage");
    return;
  }
  // The parents' snapshots, newest generation first (an id is unique within a session).
  std::vector<std::pair<std::shared_ptr<const Generation>, int>> parents;
  for (const std::string& parent : design->design.lineage.parents)
    for (auto it = evolution.generations.rbegin(); it != evolution.generations.rend(); ++it)
      if (const int k = (*it)->find(parent); k >= 0) {
        parents.emplace_back(*it, k);
        break;
      }
  if (parents.empty() || !evolution.field) return;
  jobs_.submit(
      "lineage", "Preparing the parents ...",
      [this, id, parents, field = evolution.field]() -> JobScheduler::Work {
        if (lineageFor_ != id || !workspace) return {};
        return [this, ws = workspace, id, parents, field](const CancelToken& cancel) -> JobScheduler::Apply {
          auto p = std::make_shared<Population>();
          p->workspace = ws;
          p->title = id;
          for (const auto& [gen, k] : parents) {
            if (cancel.cancelled()) return {};
            p->entries.push_back(generationEntry(ws, *gen, k, *field));
          }
          return [this, p] {
            if (p->workspace == workspace && lineageFor_ == p->title) lineage = std::move(*p);
          };
        };
      },
      JobScheduler::Running::Cancel);
}

void AppState::goToDesign(const std::string& id) {
  if (!evolution.active()) return;
  for (const auto& gen : evolution.generations)
    if (gen->find(id) >= 0) {
      showGeneration(gen->index);
      pendingSelect_ = id;
      showBestOnArrival_ = false;
      return;
    }
  message(id + " is not in this session", true);
}

void AppState::toggleFavourite(const std::string& id) {
  toggleSteering(id, true);
}

void AppState::toggleBan(const std::string& id) {
  toggleSteering(id, false);
}

void AppState::toggleSteering(const std::string& id, bool favourite) {
  if (!evolution.active()) return;
  Steering s = evolution.steering;
  // A design is a favourite or banned, never both: setting one clears the other.
  std::vector<std::string>& list = favourite ? s.favourites : s.bans;
  std::vector<std::string>& other = favourite ? s.bans : s.favourites;
  auto it = std::find(list.begin(), list.end(), id);
  const bool on = it == list.end();
  if (on) {
    list.push_back(id);
    other.erase(std::remove(other.begin(), other.end(), id), other.end());
  } else {
    list.erase(it);
  }
  try {
    evolution.engine->setSteering(s);
    evolution.steering = s;
    const char* what = favourite ? (on ? " starred: it survives into every next generation" : " unstarred")
                                 : (on ? " banned: never a parent again" : " no longer banned");
    message(id + what, false);
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

void AppState::evolveTo(int g) {
  evolutionSettings.generations = g;
  pendingEvolveTo_ = g;
  if (!evolution.active() && !jobs_.busy("evolution")) startEvolution();
}

void AppState::pollEvolution() {
  requestLineage();
  if (!evolution.active()) return;
  EvolutionEngine& engine = *evolution.engine;
  if (pendingEvolveTo_ >= 0) {
    if (evolution.newest() < pendingEvolveTo_) {
      engine.setLastGeneration(pendingEvolveTo_);
      engine.start();
    }
    pendingEvolveTo_ = -1;
  }
  const EngineProgress progress = engine.progress();
  if (progress.published != evolution.newest() || evolution.generations.empty())
    evolution.generations = engine.generations();
  for (const auto& gen : evolution.generations) {
    if (gen->index <= evolution.spaceUpTo) continue;
    for (const Design& d : gen->designs) {
      // Favourites carried over appear once, in the generation that made them.
      if (gen->index > 0 && d.lineage.generation != gen->index) continue;
      evolution.space.push_back(
          {d.name, gen->index, d.fitness.value_or(0.0), d.curves.totalLength(evolution.workspace->surface())});
    }
    evolution.spaceUpTo = gen->index;
  }
  if (progress.state == RunState::Failed && evolution.progress.state != RunState::Failed)
    message("evolution failed: " + progress.error, true);
  evolution.progress = progress;
  if (evolution.workspace != workspace) {
    endEvolution("the body changed: the evolution stopped (session " + evolution.dir + " kept)");
    return;
  }
  const int want = evolution.shownGeneration();
  const bool shown =
      population && population->source && population->source->index == want && population->workspace == workspace;
  if (!shown) {
    auto cached = evolution.populations.find(want);
    if (cached == evolution.populations.end()) {
      if (evolution.requested != want) requestGenerationPopulation(want);
      return;
    }
    population = *cached->second;
    selectedEntry.reset();
    evolution.requested = -1;
  }
  // The grid now shows `want`: open what was asked for.
  if (!pendingSelect_.empty()) {
    const int entry = population->find(pendingSelect_);
    pendingSelect_.clear();
    if (entry >= 0) showPopulationDesign(static_cast<size_t>(entry));
  } else if (showBestOnArrival_ && !population->entries.empty()) {
    showBestOnArrival_ = false;
    size_t best = 0;
    for (size_t i = 1; i < population->entries.size(); ++i)
      if (population->entries[i].fitness && population->entries[best].fitness &&
          population->entries[i].fitness->F > population->entries[best].fitness->F)
        best = i;
    showPopulationDesign(best);
  }
}

void AppState::requestGenerationPopulation(int g) {
  std::shared_ptr<const Generation> gen = evolution.generation(g);
  if (!gen) return;
  evolution.requested = g;
  jobs_.submit("population", "Preparing " + generationName(g) + " ...",
               [this, gen]() -> JobScheduler::Work {
                 if (!evolution.active() || evolution.workspace != workspace) return {};
                 return [this, ws = workspace, field = evolution.field,
                         gen](const CancelToken& cancel) -> JobScheduler::Apply {
                   auto pop = std::make_shared<const Population>(generationPopulation(ws, gen, *field, cancel.flag()));
                   if (cancel.cancelled()) return {};
                   return [this, ws, pop] {
                     if (ws != workspace || !evolution.active()) return;
                     evolution.populations[pop->generation] = pop;
                     while (evolution.populations.size() > kKeptPopulations) {
                       // Drop the prepared generation farthest from the one shown.
                       const int shown = evolution.shownGeneration();
                       auto far = std::max_element(evolution.populations.begin(), evolution.populations.end(),
                                                   [shown](const auto& a, const auto& b) {
                                                     return std::abs(a.first - shown) < std::abs(b.first - shown);
                                                   });
                       evolution.populations.erase(far);
                     }
                     if (evolution.requested == pop->generation) evolution.requested = -1;
                   };
                 };
               },
               JobScheduler::Running::Cancel, {"body"});
}

} // namespace stylevo::gui
