#pragma once
// The one way an evolution run is set up (paper §3.1), shared by `stylevo-cli evolve` and the app: the exemplars S^0
// (the shipped designs when they fit the body, else the recipes made on it, or design files), a new session folder or
// a resumed one, and the engine setup whose onGeneration saves every finished generation into that folder.
//
//   PreparedRun run = newRun(ws, field, strokes, exemplars, options, seed, "my-session");   // creates the folder
//   PreparedRun run = resumeRun("my-session");                                              // builds the body too
//   run.setup.operators, .onGeneration, .history ... are filled: EvolutionEngine engine(std::move(run.setup));
#include "core/evolve/evolution_engine.h"
#include "core/evolve/session.h"
#include "core/streamlines/anchor_stroke.h"
#include "core/work/work_surface.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace stylevo {

// One exemplar recipe (exemplars.h) on ws: the stored assets/designs/<name>.json when it was made on this very surface
// (same connectivity and geometry), else the recipe built from the domain's anatomy. Throws Error without a domain
// or when the recipe yields nothing on this body.
Design exemplarDesign(const WorkSurface& ws, const std::string& name);
// The ten recipes in catalogue order (exemplarDesign each).
std::vector<Design> defaultExemplars(const WorkSurface& ws);
// Design files or folders of them (their *.json, sorted), read on ws.surface(); a design without a name is named
// after its file. Throws InputError naming the file, Error for a folder without designs.
std::vector<Design> readExemplarFiles(const std::vector<std::string>& paths, const WorkSurface& ws);

struct PreparedRun {
  std::string dir;                             // the session folder
  std::shared_ptr<const WorkSurface> ws;       // the body the run is on
  std::shared_ptr<const DirectionField> field; // the streamline field it scores against
  StrokeSet strokes;                           // the streamlines of that field (the newest version)
  SessionInfo info;                            // what session.json says
  int first = 0;                               // the newest generation already made (0 for a new run)
  EngineSetup setup; // ws, field, exemplars, history, operators, options, steering, seed, onGeneration (saves to dir)
};

// A new run on ws with the streamline field of `strokes` (field may be null: it is solved here). Makes S^0 from the
// exemplars (exemplarGeneration: fields, fitness, ids) and creates the session folder (Error when it exists and is
// not empty). options are validated (Error naming the parameter).
PreparedRun newRun(std::shared_ptr<const WorkSurface> ws, std::shared_ptr<const DirectionField> field,
                   const StrokeSet& strokes, std::vector<Design> exemplars, const EvolutionOptions& options,
                   std::uint64_t seed, const std::string& dir);

// Reopens a session folder at its last whole generation: reads session.json, builds its body (or uses ws when given;
// it must be the session's body: InputError otherwise), reads every generation (InputError naming the file for any
// fault) and solves the field of its newest streamlines (the last ones the designer changed to mid-run, if any).
// setup continues from there; its onStreamlines saves later changes (saveStreamlines).
PreparedRun resumeRun(const std::string& dir, std::shared_ptr<const WorkSurface> ws = nullptr);

} // namespace stylevo
