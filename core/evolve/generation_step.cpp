#include "core/evolve/generation_step.h"

#include "core/design/design_io.h"
#include "core/design/panels.h"
#include "core/evolve/selection.h"
#include "core/util/error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

namespace stylevo {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

constexpr int kPlanStream = 1;
constexpr int kSelectionStream = 2;
constexpr int kGenerationDraw = -1; // the "offspring" index of the generation-wide generators

// Adds an operator's stage times to its bucket, the regularisation stages to their own.
void addStages(const OperatorResult& r, double& bucket, double& regularization) {
  for (const OperatorStage& s : r.stages) {
    if (s.name.find("regular") != std::string::npos)
      regularization += s.seconds;
    else
      bucket += s.seconds;
  }
}

struct Slot {
  Candidate candidate;
  std::optional<Design> design;
  std::string file;
  GenerationTiming timing;
};

} // namespace

std::string stageName(StepStage s) {
  switch (s) {
  case StepStage::Idle:
    return "idle";
  case StepStage::Offspring:
    return "offspring";
  case StepStage::Selection:
    return "selection";
  case StepStage::Statistics:
    return "statistics";
  case StepStage::Saving:
    return "saving";
  }
  return "idle";
}

void StepProgress::reset(int g, int offspring) {
  generation.store(g, std::memory_order_relaxed);
  done.store(0, std::memory_order_relaxed);
  total.store(offspring, std::memory_order_relaxed);
  setStage(StepStage::Offspring);
}

FiledDesign fileDesign(const Design& design, const WorkSurface& ws, const DirectionField& field) {
  nlohmann::json j = designToJson(design, ws.surface());
  j["fitness"] = nullptr;
  FiledDesign out;
  // JSON numbers keep every double exactly (dump writes round-trip digits), so reading the object is reading the file.
  out.design = designFromJson(j, ws.surface(), design.name.empty() ? "design" : design.name);
  const double f = ws.score(field, out.design.curves).F;
  out.design.fitness = f;
  j["fitness"] = f;
  out.file = j.dump(1) + "\n";
  return out;
}

void setDesignFitness(Design& design, std::string& file, double f, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(file);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, std::string("its file text is not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("fitness")) throw InputError(source, "its file text is not a design file");
  design.fitness = f;
  j["fitness"] = f;
  file = j.dump(1) + "\n";
}

void rescoreDesign(Design& design, std::string& file, const WorkSurface& ws, const DirectionField& field) {
  const std::string source = design.name.empty() ? "design" : design.name;
  const double f = ws.score(field, design.curves).F;
  if (!std::isfinite(f)) throw InputError(source, "re-scored to a non-finite F");
  setDesignFitness(design, file, f, source);
}

Generation rescoreGeneration(const Generation& g, const WorkSurface& ws, const DirectionField& field, int version) {
  if (g.files.size() != g.designs.size()) throw Error("rescoreGeneration: a generation without its design files");
  Generation out = g;
  for (size_t i = 0; i < out.designs.size(); ++i) rescoreDesign(out.designs[i], out.files[i], ws, field);
  fillFitnessStats(out.stats, out.designs);
  out.streamlines = version;
  return out;
}

Generation exemplarGeneration(const WorkSurface& ws, const DirectionField& field, std::vector<Design> exemplars,
                              const EvolutionOptions& options) {
  Generation g;
  g.index = 0;
  g.options = options;
  std::set<std::string> names;
  for (Design& d : exemplars) {
    if (d.name.empty()) throw Error("an exemplar has no name (exemplar names are their ids)");
    if (!names.insert(d.name).second) throw Error("two exemplars are named '" + d.name + "'");
    if (d.curves.empty()) throw Error("exemplar '" + d.name + "' has no curves");
    d.field = ws.fieldOf(d);
    d.lineage = Lineage{};
    FiledDesign c = fileDesign(d, ws, field);
    g.panels.push_back(computePanels(ws.surface(), *c.design.field).count());
    g.designs.push_back(std::move(c.design));
    g.files.push_back(std::move(c.file));
    g.origins.push_back(Origin::Exemplar);
  }
  if (g.designs.size() < 2) throw Error("evolution needs at least two exemplars");
  g.stats = computeStats(ws.surface(), g.designs, g.panels);
  return g;
}

Generation makeGeneration(const StepInput& in, const EvolutionOperators& ops, WorkerPool& pool, StepProgress* progress,
                          const StopToken& stop) {
  const auto tStart = Clock::now();
  if (!in.ws || !in.field || !in.parents || !in.exemplars) throw Error("makeGeneration: incomplete input");
  validateOptions(in.options);
  const WorkSurface& ws = *in.ws;
  const int g = in.generation;
  const int count = in.options.offspringCount();

  // The parent pool: S^{g-1}, then the favourites from earlier generations; weights by the steering.
  std::vector<const Design*> parentPool;
  for (const Design& d : in.parents->designs) parentPool.push_back(&d);
  for (const Member& m : in.favourites)
    if (in.parents->find(m.design->name) < 0) parentPool.push_back(m.design);
  std::vector<double> weights;
  int drawable = 0;
  for (const Design* d : parentPool) {
    double w = 1.0;
    if (in.steering.isBanned(d->name))
      w = 0.0;
    else if (in.steering.isFavourite(d->name))
      w = in.options.favouriteWeight;
    weights.push_back(w);
    drawable += w > 0.0 ? 1 : 0;
  }
  if (drawable < 2)
    throw Error("generation " + std::to_string(g) + ": fewer than two designs can be parents (the others are banned)");

  // Step 2's draws: which offspring are mutated and which symmetrised.
  Rng plan = offspringRng(in.seed, g, kGenerationDraw, kPlanStream);
  std::vector<char> mutated(static_cast<size_t>(count), 0), symmetrized(static_cast<size_t>(count), 0);
  for (int k : drawDistinct(count, static_cast<int>(std::lround(in.options.mutationRate * count)), plan))
    mutated[static_cast<size_t>(k)] = 1;
  for (int k : drawDistinct(count, static_cast<int>(std::lround(in.options.symmetrizeRate * count)), plan))
    symmetrized[static_cast<size_t>(k)] = 1;

  if (progress) progress->reset(g, count);
  std::vector<Slot> slots(static_cast<size_t>(count));
  pool.run(count, [&](int k) {
    stop.throwIfStopped();
    Slot& slot = slots[static_cast<size_t>(k)];
    Candidate& c = slot.candidate;
    c.id = offspringId(g, k);
    c.mutated = mutated[static_cast<size_t>(k)] != 0;
    c.symmetrized = symmetrized[static_cast<size_t>(k)] != 0;
    Rng rng = offspringRng(in.seed, g, k, 0);
    std::optional<Design> d;
    for (int attempt = 0; attempt < in.options.crossoverAttempts && !d; ++attempt) {
      const int i = weightedIndex(rng, weights);
      std::vector<double> others = weights;
      others[static_cast<size_t>(i)] = 0.0;
      const int j = weightedIndex(rng, others);
      const Design& a = *parentPool[static_cast<size_t>(i)];
      const Design& b = *parentPool[static_cast<size_t>(j)];
      ++c.attempts;
      OperatorResult r = ops.crossover(a, b, rng, stop);
      addStages(r, slot.timing.crossover, slot.timing.regularization);
      if (r.ok()) {
        d = std::move(r.design);
        c.parents = {a.name, b.name};
        c.operators.push_back(r.description);
        c.panels = r.panels;
      } else {
        c.rejections.push_back("crossover " + a.name + " x " + b.name + ": " + r.rejection);
      }
    }
    if (d && c.mutated) {
      OperatorResult r = ops.mutate(*d, rng, stop);
      addStages(r, slot.timing.mutation, slot.timing.regularization);
      if (r.ok()) {
        d = std::move(r.design);
        c.operators.push_back(r.description);
        c.panels = r.panels;
      } else {
        c.rejections.push_back("mutation: " + r.rejection);
      }
    }
    if (d && c.symmetrized) {
      OperatorResult r = ops.symmetrize(*d, stop);
      addStages(r, slot.timing.symmetrization, slot.timing.regularization);
      if (r.ok()) {
        d = std::move(r.design);
        c.operators.push_back(r.description);
        c.panels = r.panels;
      } else {
        c.rejections.push_back("symmetrisation: " + r.rejection);
      }
    }
    if (d) {
      const auto t0 = Clock::now();
      d->name = c.id;
      d->lineage.parents = c.parents;
      d->lineage.operators = c.operators;
      d->lineage.generation = g;
      d->fitness.reset();
      try {
        FiledDesign filed = fileDesign(*d, ws, *in.field);
        c.fitness = *filed.design.fitness;
        c.produced = true;
        slot.design = std::move(filed.design);
        slot.file = std::move(filed.file);
      } catch (const InputError& e) {
        c.rejections.push_back(std::string("not a valid design: ") + e.what());
      }
      slot.timing.fitness += since(t0);
    }
    if (progress) progress->done.fetch_add(1, std::memory_order_relaxed);
  });
  stop.throwIfStopped();

  // Step 4: favourites, then the scheme over the produced offspring.
  if (progress) progress->setStage(StepStage::Selection);
  const auto tSel = Clock::now();
  Generation out;
  out.index = g;
  out.options = in.options;
  out.steering = in.steering;
  out.streamlines = in.streamlines;
  for (Slot& s : slots) out.candidates.push_back(s.candidate);
  // Designs carried over from a generation scored against other streamlines are scored against this one's.
  const auto carry = [&](const Design& d, const std::string& file, int panels, Origin origin, int scoredWith) {
    out.designs.push_back(d);
    out.files.push_back(file);
    out.panels.push_back(panels);
    out.origins.push_back(origin);
    if (scoredWith != in.streamlines) rescoreDesign(out.designs.back(), out.files.back(), ws, *in.field);
  };
  for (const Member& m : in.favourites) {
    if (in.steering.isBanned(m.design->name) || out.find(m.design->name) >= 0) continue;
    carry(*m.design, *m.file, m.panels, Origin::Favourite, m.streamlines);
  }
  const int slotsLeft = std::max(0, in.options.population - static_cast<int>(out.designs.size()));
  std::vector<int> produced;
  std::vector<double> fitness;
  for (int k = 0; k < count; ++k)
    if (slots[static_cast<size_t>(k)].design) {
      produced.push_back(k);
      fitness.push_back(slots[static_cast<size_t>(k)].candidate.fitness);
    }
  Rng sel = offspringRng(in.seed, g, kGenerationDraw, kSelectionStream);
  std::vector<int> chosen;
  std::vector<size_t> fromExemplars;
  if (in.options.scheme == SelectionScheme::Optimal) {
    chosen = selectOptimal(fitness, slotsLeft, in.options.bestFraction, sel);
  } else {
    std::vector<int> available; // exemplars not already in as favourites
    for (size_t e = 0; e < in.exemplars->designs.size(); ++e)
      if (out.find(in.exemplars->designs[e].name) < 0) available.push_back(static_cast<int>(e));
    const int keep = std::min({in.options.exemplarsKept, slotsLeft, static_cast<int>(available.size())});
    chosen = selectFromBins(fitness, slotsLeft - keep, sel);
    for (int e : drawDistinct(static_cast<int>(available.size()), keep, sel)) {
      fromExemplars.push_back(static_cast<size_t>(available[static_cast<size_t>(e)]));
    }
  }
  for (int c : chosen) {
    Slot& s = slots[static_cast<size_t>(produced[static_cast<size_t>(c)])];
    out.designs.push_back(std::move(*s.design));
    out.files.push_back(std::move(s.file));
    out.panels.push_back(s.candidate.panels);
    out.origins.push_back(Origin::Offspring);
  }
  for (size_t e : fromExemplars)
    carry(in.exemplars->designs[e], in.exemplars->files[e], in.exemplars->panels[e], Origin::Exemplar,
          in.exemplars->streamlines);
  if (out.designs.empty())
    throw Error("generation " + std::to_string(g) + ": no offspring survived (every crossover was rejected)");
  out.timing.selection = since(tSel);

  if (progress) progress->setStage(StepStage::Statistics);
  const auto tStats = Clock::now();
  out.stats = computeStats(ws.surface(), out.designs, out.panels);
  out.timing.statistics = since(tStats);
  for (const Slot& s : slots) {
    out.timing.crossover += s.timing.crossover;
    out.timing.mutation += s.timing.mutation;
    out.timing.symmetrization += s.timing.symmetrization;
    out.timing.regularization += s.timing.regularization;
    out.timing.fitness += s.timing.fitness;
  }
  out.timing.threads = pool.size();
  out.timing.wall = since(tStart);
  return out;
}

} // namespace stylevo
