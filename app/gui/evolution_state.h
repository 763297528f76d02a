#pragma once
// The app's side of an evolution run (paper §3.1): what the Evolution panel edits before a run (exemplars, Table 1
// parameters, seed, where the session goes) and the run itself: the engine (core/evolve/evolution_engine.h) running on
// its own threads, the snapshots the UI thread copied from it this frame, the generation the grid shows and the
// designer's steering. GL-free; AppState owns one and edits it through its evolution actions
// (app_state_evolution.cpp).
#include "core/evolve/evolution_engine.h"
#include "core/evolve/evolution_options.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace stylevo::gui {

class Workspace;
struct Population;

struct EvolutionSettings {
  std::vector<std::string> exemplars;     // ticked recipes (exemplars.h names); default: all ten
  std::vector<std::string> exemplarFiles; // design files added as exemplars
  EvolutionOptions options;               // Table 1 defaults; threads: one core left to the UI
  std::uint64_t seed = 1;
  int generations = 10;   // the run stops after this generation (0: no limit)
  std::string sessionDir; // "" = stylevo-sessions/session-YYYYMMDD-HHMMSS in the working folder

  EvolutionSettings();         // the paper's defaults and every exemplar ticked
  static int defaultThreads(); // hardware threads - 1, at least 1
  bool ticked(const std::string& exemplar) const;
  void tick(const std::string& exemplar, bool on);
};

// "stylevo-sessions/session-20261217-093000" (local time), made unique with a suffix when it exists.
std::string defaultSessionDir();

struct EvolutionRun {
  std::shared_ptr<EvolutionEngine> engine;     // null: no run
  std::shared_ptr<const Workspace> workspace;  // the body it runs on
  std::shared_ptr<const DirectionField> field; // the streamline field it scores against
  StrokeSet strokes;                           // its streamlines (the last sent to the engine)
  int streamlines = 0; // their version the copied snapshots are scored against (EngineProgress::streamlines)
  std::string dir;     // its session folder
  std::vector<std::shared_ptr<const Generation>> generations;   // S^0 .. newest, copied from the engine each frame
  EngineProgress progress;                                      // likewise
  int shown = -1;                                               // generation the grid shows; -1 follows the newest
  Steering steering;                                            // as last sent to the engine
  std::map<int, std::shared_ptr<const Population>> populations; // prepared generations (the last few)
  int requested = -1;                                           // generation whose population is being prepared
  // The design space (every design of the session): each design's id, generation, F and total seam length (cm),
  // filled on the UI thread as generations arrive (a sum over the curves' points, well under a millisecond a design).
  struct SpacePoint {
    std::string id;
    int generation = 0;
    double F = 0.0, length = 0.0;
  };
  std::vector<SpacePoint> space;
  int spaceUpTo = -1; // the newest generation in `space`

  bool active() const { return engine != nullptr; }
  int newest() const { return generations.empty() ? 0 : generations.back()->index; }
  int shownGeneration() const { return shown < 0 ? newest() : shown; }
  std::shared_ptr<const Generation> generation(int g) const; // nullptr when not (yet) copied
};

} // namespace stylevo::gui
