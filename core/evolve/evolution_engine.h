#pragma once
// The evolution engine (paper §3.1; STYLE.md "Threading"): a runner thread that makes one generation after another
// (generation_step.h) on a pool of worker threads and publishes each finished one as an immutable snapshot.
//
// Use from the UI (or the CLI):
//   EngineSetup s; s.ws = ...; s.field = ...; s.exemplars = exemplarGeneration(...); s.operators =
//   paperOperatorFactory(ws, field); EvolutionEngine engine(std::move(s));   // paused, S^0 published
//   engine.start();                                   // runs until lastGeneration (or forever when 0)
//   each frame: auto g = engine.latest();             // shared_ptr<const Generation>, never blocks on the runner
//               EngineProgress p = engine.progress(); // state, generation in flight, offspring done / 5n, stage
//   engine.setSteering({favourites, bans}); engine.setOptions(o);   // apply from the next generation
//   engine.setField(field, paperOperatorFactory(ws, field), strokes); // new streamlines (§5.3), between generations
//   engine.pause();  // stops after the generation in flight;  engine.cancel(): drops it within ~1 s
//   engine.step();   // one generation, then paused
// Every command is a copied struct put on a queue the runner drains between generations; cancel() also raises the
// stop flag the operators check between their stages. Snapshots are replaced, never modified: keep the shared_ptr as
// long as you draw from it. All member functions are thread-safe and return at once (waitIdle/waitFor block by design).
#include "core/evolve/evolution_operators.h"
#include "core/evolve/generation.h"
#include "core/evolve/generation_step.h"
#include "core/streamlines/anchor_stroke.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace stylevo {

struct EngineSetup {
  std::shared_ptr<const WorkSurface> ws;
  std::shared_ptr<const DirectionField> field;            // the streamline field fitness is scored against
  std::shared_ptr<const Generation> exemplars;            // S^0 (exemplarGeneration)
  std::vector<std::shared_ptr<const Generation>> history; // generations 1..G already made (a resumed session)
  OperatorFactory operators;                              // production: paperOperatorFactory(ws, field)
  EvolutionOptions options;                               // for the next generation
  Steering steering;                                      // for the next generation
  std::uint64_t seed = 1;
  int lastGeneration = 0; // the runner stops (Finished) after this generation; 0 = no limit
  // Called on the runner thread with each finished generation before it is published (the session saves it here).
  // When it throws, the generation is not published and the engine fails with the message.
  std::function<void(const Generation&)> onGeneration;
  // Called on the runner thread when a setField has been applied: the streamlines' new version (1, 2, ...), the
  // strokes, and the newest generation re-scored against them (the session saves both here). When it throws, the
  // change is not applied and the engine fails with the message.
  std::function<void(int version, const StrokeSet& strokes, const Generation& rescored)> onStreamlines;
};

enum class RunState {
  Paused,   // waiting for start() or step()
  Running,  // making a generation (or about to)
  Finished, // lastGeneration reached (setLastGeneration + start continue)
  Failed,   // an error stopped the run: progress().error says which
};
std::string runStateName(RunState s); // "paused", "running", "finished", "failed"

struct EngineProgress {
  RunState state = RunState::Paused;
  int published = 0;       // index of the newest published generation (0 = only S^0)
  int generation = 0;      // the generation in flight (published + 1 while running)
  int done = 0, total = 0; // offspring finished / 5n of the generation in flight
  StepStage stage = StepStage::Idle;
  double elapsed = 0.0;      // seconds since the generation in flight started (0 when idle)
  int streamlines = 0;       // version of the streamlines the newest published generation is scored against
  bool fieldPending = false; // a setField is queued or being applied: `streamlines` is about to change
  std::string error;         // why the run failed (state Failed)
};

class EvolutionEngine {
public:
  // Validates the setup (Error: missing parts, invalid options) and starts the runner thread, paused.
  explicit EvolutionEngine(EngineSetup setup);
  // Cancels the generation in flight and joins the runner and worker threads.
  ~EvolutionEngine();
  EvolutionEngine(const EvolutionEngine&) = delete;
  EvolutionEngine& operator=(const EvolutionEngine&) = delete;

  void start();  // run generation after generation
  void pause();  // stop after the generation in flight
  void step();   // make one generation, then pause
  void cancel(); // drop the generation in flight (within ~1 s) and pause; it is made again, identical, on start
  // From the next generation on. setOptions throws Error for invalid options; setSteering for an id that is not a
  // published design. A change of threads resizes the pool before the next generation.
  void setOptions(const EvolutionOptions& options);
  void setSteering(const Steering& steering);
  void setLastGeneration(int last);
  // New streamlines mid-run (paper §5.3: "changing the distribution of streamlines can drive the evolution"). Applied
  // between generations (the one in flight finishes with the old field): the newest generation is re-scored against
  // `field` and re-published at its index (a new snapshot; the old one stays valid for whoever holds it), S^0 is
  // re-scored for the exemplars the paper scheme carries, onStreamlines saves it, and the next generation is made
  // with `field` and `operators` (paperOperatorFactory(ws, field)). Several changes queued while a generation runs
  // are applied as the last one. Throws Error for a null field or factory.
  void setField(std::shared_ptr<const DirectionField> field, OperatorFactory operators, StrokeSet strokes);

  std::shared_ptr<const Generation> latest() const;                   // newest published (S^0 at first); never null
  std::shared_ptr<const Generation> generation(int g) const;          // nullptr when g is not published
  std::vector<std::shared_ptr<const Generation>> generations() const; // S^0 .. newest
  EngineProgress progress() const;
  // The options and steering the next generation will use (the last ones set).
  EvolutionOptions options() const;
  Steering steering() const;
  // The field the newest published generation is scored against (the setup's until a setField is applied).
  std::shared_ptr<const DirectionField> field() const;

  // Block until the runner is not Running (paused, finished or failed), or the timeout: true when it is not.
  bool waitIdle(double timeoutSeconds) const;
  // Block until generation g is published or the run stops: true when it is published.
  bool waitFor(int g, double timeoutSeconds) const;

private:
  struct Command {
    enum class Kind { Start, Pause, Step, Cancel, Options, Steering, Last, Field, Quit } kind = Kind::Start;
    EvolutionOptions options;
    Steering steering;
    int last = 0;
    std::shared_ptr<const DirectionField> field; // Field
    OperatorFactory operators;                   // Field
    StrokeSet strokes;                           // Field
  };
  static Command commandOf(Command::Kind kind);
  void push(Command c);
  void runnerLoop();
  void runOne(WorkerPool& pool);
  void applyField(const Command& change); // runner thread, without queueMutex_; throws on failure
  std::vector<Member> resolveFavourites(const Steering& steering) const;

  EngineSetup setup_; // runner-owned after construction (field, operators and exemplars change with setField)

  mutable std::mutex queueMutex_;
  mutable std::condition_variable queueCv_; // commands arrived / state changed / generation published
  std::deque<Command> queue_;
  EvolutionOptions pendingOptions_; // the last options set (under queueMutex_)
  Steering pendingSteering_;

  mutable std::mutex publishMutex_; // held only to copy or append shared_ptrs
  std::vector<std::shared_ptr<const Generation>> published_;
  std::shared_ptr<const DirectionField> field_; // what published_.back() is scored against
  std::atomic<int> streamlines_{0};             // its version

  std::atomic<bool> stopFlag_{false};
  std::atomic<int> state_{static_cast<int>(RunState::Paused)};
  std::atomic<std::int64_t> generationStart_{0}; // steady_clock ns of the generation in flight, 0 when idle
  std::string error_;                            // under queueMutex_
  bool applyingField_ = false;                   // a setField taken from the queue is being applied (queueMutex_)
  StepProgress stepProgress_;
  std::thread runner_;
};

} // namespace stylevo
