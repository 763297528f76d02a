#include "core/evolve/evolution_engine.h"

#include "core/util/error.h"

#include <algorithm>
#include <optional>

namespace stylevo {

namespace {

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

} // namespace

std::string runStateName(RunState s) {
  switch (s) {
  case RunState::Paused:
    return "paused";
  case RunState::Running:
    return "running";
  case RunState::Finished:
    return "finished";
  case RunState::Failed:
    return "failed";
  }
  return "paused";
}

EvolutionEngine::EvolutionEngine(EngineSetup setup) : setup_(std::move(setup)) {
  if (!setup_.ws || !setup_.field || !setup_.exemplars || !setup_.operators)
    throw Error("EvolutionEngine: the setup needs a work surface, a field, the exemplars and the operators");
  if (setup_.exemplars->index != 0) throw Error("EvolutionEngine: the exemplars must be generation 0");
  validateOptions(setup_.options);
  published_.push_back(setup_.exemplars);
  for (const auto& g : setup_.history) {
    if (!g || g->index != published_.back()->index + 1)
      throw Error("EvolutionEngine: the history must be generations 1, 2, ... in order");
    published_.push_back(g);
  }
  setup_.history.clear();
  field_ = setup_.field;
  streamlines_.store(published_.back()->streamlines);
  pendingOptions_ = setup_.options;
  pendingSteering_ = setup_.steering;
  // Favourites of the setup must exist.
  resolveFavourites(setup_.steering);
  if (setup_.lastGeneration > 0 && published_.back()->index >= setup_.lastGeneration)
    state_.store(static_cast<int>(RunState::Finished));
  runner_ = std::thread([this] { runnerLoop(); });
}

EvolutionEngine::~EvolutionEngine() {
  {
    std::lock_guard<std::mutex> lock(queueMutex_);
    stopFlag_.store(true);
    queue_.push_back(commandOf(Command::Kind::Quit));
  }
  queueCv_.notify_all();
  runner_.join();
}

EvolutionEngine::Command EvolutionEngine::commandOf(Command::Kind kind) {
  Command c;
  c.kind = kind;
  return c;
}

void EvolutionEngine::push(Command c) {
  {
    std::lock_guard<std::mutex> lock(queueMutex_);
    if (c.kind == Command::Kind::Cancel) stopFlag_.store(true);
    if (c.kind == Command::Kind::Start || c.kind == Command::Kind::Step)
      state_.store(static_cast<int>(RunState::Running));
    if (c.kind == Command::Kind::Options) pendingOptions_ = c.options;
    if (c.kind == Command::Kind::Steering) pendingSteering_ = c.steering;
    queue_.push_back(std::move(c));
  }
  queueCv_.notify_all();
}

void EvolutionEngine::start() {
  push(commandOf(Command::Kind::Start));
}
void EvolutionEngine::pause() {
  push(commandOf(Command::Kind::Pause));
}
void EvolutionEngine::step() {
  push(commandOf(Command::Kind::Step));
}
void EvolutionEngine::cancel() {
  push(commandOf(Command::Kind::Cancel));
}

void EvolutionEngine::setOptions(const EvolutionOptions& options) {
  validateOptions(options);
  Command c = commandOf(Command::Kind::Options);
  c.options = options;
  push(std::move(c));
}

void EvolutionEngine::setSteering(const Steering& steering) {
  resolveFavourites(steering); // throws for unknown ids
  for (const std::string& id : steering.bans) {
    bool found = false;
    for (const auto& g : generations()) found = found || g->find(id) >= 0;
    if (!found) throw Error("cannot ban '" + id + "': no published design has that id");
  }
  Command c = commandOf(Command::Kind::Steering);
  c.steering = steering;
  push(std::move(c));
}

void EvolutionEngine::setField(std::shared_ptr<const DirectionField> field, OperatorFactory operators,
                               StrokeSet strokes) {
  if (!field || !operators) throw Error("EvolutionEngine::setField: a field and its operators are needed");
  Command c = commandOf(Command::Kind::Field);
  c.field = std::move(field);
  c.operators = std::move(operators);
  c.strokes = std::move(strokes);
  push(std::move(c));
}

std::shared_ptr<const DirectionField> EvolutionEngine::field() const {
  std::lock_guard<std::mutex> lock(publishMutex_);
  return field_;
}

void EvolutionEngine::setLastGeneration(int last) {
  Command c = commandOf(Command::Kind::Last);
  c.last = last;
  push(std::move(c));
}

std::shared_ptr<const Generation> EvolutionEngine::latest() const {
  std::lock_guard<std::mutex> lock(publishMutex_);
  return published_.back();
}

std::shared_ptr<const Generation> EvolutionEngine::generation(int g) const {
  std::lock_guard<std::mutex> lock(publishMutex_);
  if (g < 0 || g >= static_cast<int>(published_.size())) return nullptr;
  return published_[static_cast<size_t>(g)];
}

std::vector<std::shared_ptr<const Generation>> EvolutionEngine::generations() const {
  std::lock_guard<std::mutex> lock(publishMutex_);
  return published_;
}

EngineProgress EvolutionEngine::progress() const {
  EngineProgress p;
  p.state = static_cast<RunState>(state_.load());
  p.published = latest()->index;
  const std::int64_t t0 = generationStart_.load();
  if (t0 != 0) {
    p.generation = stepProgress_.generation.load(std::memory_order_relaxed);
    p.done = stepProgress_.done.load(std::memory_order_relaxed);
    p.total = stepProgress_.total.load(std::memory_order_relaxed);
    p.stage = static_cast<StepStage>(stepProgress_.stage.load(std::memory_order_relaxed));
    p.elapsed = static_cast<double>(nowNs() - t0) * 1e-9;
  }
  std::lock_guard<std::mutex> lock(queueMutex_); // held by the runner only between its steps, never while working
  p.streamlines = streamlines_.load(); // under the lock: applyField stores it before applyingField_ is cleared
  p.fieldPending = applyingField_ || std::any_of(queue_.begin(), queue_.end(),
                                                 [](const Command& c) { return c.kind == Command::Kind::Field; });
  if (p.state == RunState::Failed) p.error = error_;
  return p;
}

EvolutionOptions EvolutionEngine::options() const {
  std::lock_guard<std::mutex> lock(queueMutex_);
  return pendingOptions_;
}

Steering EvolutionEngine::steering() const {
  std::lock_guard<std::mutex> lock(queueMutex_);
  return pendingSteering_;
}

bool EvolutionEngine::waitIdle(double timeoutSeconds) const {
  std::unique_lock<std::mutex> lock(queueMutex_);
  return queueCv_.wait_for(lock, std::chrono::duration<double>(timeoutSeconds), [&] {
    return queue_.empty() && !applyingField_ && static_cast<RunState>(state_.load()) != RunState::Running;
  });
}

bool EvolutionEngine::waitFor(int g, double timeoutSeconds) const {
  std::unique_lock<std::mutex> lock(queueMutex_);
  queueCv_.wait_for(lock, std::chrono::duration<double>(timeoutSeconds), [&] {
    return latest()->index >= g || (queue_.empty() && static_cast<RunState>(state_.load()) != RunState::Running);
  });
  return latest()->index >= g;
}

std::vector<Member> EvolutionEngine::resolveFavourites(const Steering& steering) const {
  const auto all = generations();
  std::vector<Member> out;
  for (const std::string& id : steering.favourites) {
    bool found = false;
    for (auto g = all.rbegin(); g != all.rend() && !found; ++g) {
      const int i = (*g)->find(id);
      if (i < 0) continue;
      out.push_back(Member{&(*g)->designs[static_cast<size_t>(i)], &(*g)->files[static_cast<size_t>(i)],
                           (*g)->panels[static_cast<size_t>(i)], (*g)->streamlines});
      found = true;
    }
    if (!found) throw Error("cannot mark '" + id + "' as a favourite: no published design has that id");
  }
  return out;
}

void EvolutionEngine::runnerLoop() {
  bool running = false;
  int stepsLeft = -1; // -1: run until paused or lastGeneration
  std::unique_ptr<WorkerPool> pool;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(queueMutex_);
      const auto reachedLast = [&] { return setup_.lastGeneration > 0 && latest()->index >= setup_.lastGeneration; };
      for (;;) {
        std::optional<Command> fieldChange; // the last one queued
        while (!queue_.empty()) {
          Command c = std::move(queue_.front());
          queue_.pop_front();
          switch (c.kind) {
          case Command::Kind::Quit:
            return;
          case Command::Kind::Start:
            running = true;
            stepsLeft = -1;
            error_.clear();
            break;
          case Command::Kind::Step:
            running = true;
            stepsLeft = 1;
            error_.clear();
            break;
          case Command::Kind::Pause:
            running = false;
            break;
          case Command::Kind::Cancel:
            running = false;
            stopFlag_.store(false);
            break;
          case Command::Kind::Options:
            setup_.options = c.options;
            break;
          case Command::Kind::Steering:
            setup_.steering = c.steering;
            break;
          case Command::Kind::Last:
            setup_.lastGeneration = c.last;
            break;
          case Command::Kind::Field:
            fieldChange = std::move(c);
            applyingField_ = true;
            break;
          }
        }
        if (fieldChange) {
          // Re-scoring takes a few ms a design: done without the lock, so the UI's calls never wait on it.
          lock.unlock();
          std::string failure;
          try {
            applyField(*fieldChange);
          } catch (const std::exception& e) {
            failure = e.what();
          }
          lock.lock();
          applyingField_ = false;
          if (!failure.empty()) {
            error_ = "changing the streamlines: " + failure;
            running = false;
          }
          queueCv_.notify_all();
          continue; // commands may have arrived meanwhile
        }
        if (running && reachedLast()) running = false;
        if (running) break;
        RunState idle = RunState::Paused;
        if (!error_.empty())
          idle = RunState::Failed;
        else if (reachedLast())
          idle = RunState::Finished;
        state_.store(static_cast<int>(idle));
        queueCv_.notify_all();
        queueCv_.wait(lock, [&] { return !queue_.empty(); });
      }
      state_.store(static_cast<int>(RunState::Running));
    }

    std::string failure;
    bool cancelled = false;
    try {
      const int threads = setup_.options.workerThreads();
      if (!pool || pool->size() != threads) pool = std::make_unique<WorkerPool>(threads);
      runOne(*pool);
    } catch (const Cancelled&) {
      cancelled = true;
    } catch (const std::exception& e) {
      failure = e.what();
    }
    generationStart_.store(0);
    stepProgress_.setStage(StepStage::Idle);
    {
      std::lock_guard<std::mutex> lock(queueMutex_);
      if (cancelled) running = false;
      if (!failure.empty()) {
        error_ = failure;
        running = false;
      }
      if (!cancelled && failure.empty() && stepsLeft > 0 && --stepsLeft == 0) running = false;
    }
    queueCv_.notify_all();
  }
}

void EvolutionEngine::applyField(const Command& change) {
  const int version = streamlines_.load() + 1;
  const std::shared_ptr<const Generation> newest = latest();
  auto rescored = std::make_shared<const Generation>(rescoreGeneration(*newest, *setup_.ws, *change.field, version));
  std::shared_ptr<const Generation> exemplars =
      newest->index == 0 ? rescored
                         : std::make_shared<const Generation>(
                               rescoreGeneration(*setup_.exemplars, *setup_.ws, *change.field, version));
  if (setup_.onStreamlines) setup_.onStreamlines(version, change.strokes, *rescored);
  setup_.field = change.field;
  setup_.operators = change.operators;
  setup_.exemplars = std::move(exemplars);
  {
    std::lock_guard<std::mutex> lock(publishMutex_);
    published_.back() = std::move(rescored);
    field_ = change.field;
  }
  streamlines_.store(version);
}

void EvolutionEngine::runOne(WorkerPool& pool) {
  const std::shared_ptr<const Generation> parents = latest();
  StepInput in;
  in.ws = setup_.ws.get();
  in.field = setup_.field.get();
  in.seed = setup_.seed;
  in.generation = parents->index + 1;
  in.parents = parents.get();
  in.exemplars = setup_.exemplars.get();
  in.favourites = resolveFavourites(setup_.steering);
  in.options = setup_.options;
  in.steering = setup_.steering;
  in.streamlines = parents->streamlines;
  const EvolutionOperators ops = setup_.operators(in.options);
  stepProgress_.reset(in.generation, in.options.offspringCount());
  generationStart_.store(nowNs());
  Generation gen = makeGeneration(in, ops, pool, &stepProgress_, StopToken(&stopFlag_));
  stepProgress_.setStage(StepStage::Saving);
  const auto t0 = std::chrono::steady_clock::now();
  if (setup_.onGeneration) setup_.onGeneration(gen);
  gen.timing.saving = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  gen.timing.wall += gen.timing.saving;
  auto snapshot = std::make_shared<const Generation>(std::move(gen));
  {
    std::lock_guard<std::mutex> lock(publishMutex_);
    published_.push_back(std::move(snapshot));
  }
}

} // namespace stylevo
