// The evolution engine on the default body with real test operators (engine_fixtures.h): one generation step
// (reproducible on 1 and 2 threads, both selection schemes, favourites and bans) and the runner thread (step, pause,
// a parameter change applying from the next generation, cancellation). Cost: ~1 s of setup (work surface, field,
// ten exemplar fields), the blend generations at n = 4 (20 offspring) ~2-4 s each, the copy generations ~0.1 s.
#include "engine_fixtures.h"

#include "core/evolve/selection.h"

#include <set>

namespace stylevo {
namespace {

using test::engineExemplars;
using test::engineField;
using test::engineSurface;

StepInput stepInput(const Generation& parents, int population, SelectionScheme scheme, std::uint64_t seed = 11) {
  StepInput in;
  in.ws = engineSurface().get();
  in.field = engineField().get();
  in.seed = seed;
  in.generation = parents.index + 1;
  in.parents = &parents;
  in.exemplars = engineExemplars().get();
  in.options.population = population;
  in.options.scheme = scheme;
  return in;
}

TEST(EvolutionEngine, ExemplarsAreScoredWithFieldsAndPanels) {
  const Generation& s0 = *engineExemplars();
  ASSERT_EQ(s0.designs.size(), 10u);
  for (size_t i = 0; i < s0.designs.size(); ++i) {
    EXPECT_TRUE(s0.designs[i].fitness.has_value());
    EXPECT_GT(*s0.designs[i].fitness, 0.0);
    ASSERT_TRUE(s0.designs[i].field.has_value());
    EXPECT_GT(s0.panels[i], 1);
  }
  EXPECT_GT(s0.stats.bestF, s0.stats.worstF);
  EXPECT_GT(s0.stats.diversity, 0.5);
  EXPECT_GE(s0.stats.distinctPanelCounts, 2);
}

TEST(EvolutionEngine, OneGenerationIsIdenticalOnOneAndTwoThreads) {
  const Generation& s0 = *engineExemplars();
  const OperatorFactory ops = test::blendOperators(engineSurface());
  StepInput in = stepInput(s0, 2, SelectionScheme::Optimal);
  in.options.offspringFactor = 3; // 6 blend offspring (each ~2 regularisations, ~0.5 s)
  WorkerPool one(1), two(2);
  const Generation a = makeGeneration(in, ops(in.options), one);
  const Generation b = makeGeneration(in, ops(in.options), two);
  ASSERT_EQ(a.candidates.size(), 6u);
  EXPECT_EQ(a.designs.size(), 2u);
  EXPECT_EQ(test::generationText(a), test::generationText(b));
  for (size_t k = 0; k < a.candidates.size(); ++k) {
    EXPECT_EQ(a.candidates[k].id, offspringId(1, static_cast<int>(k)));
    EXPECT_EQ(a.candidates[k].parents, b.candidates[k].parents);
    EXPECT_EQ(a.candidates[k].fitness, b.candidates[k].fitness);
  }
  // P_m = 10 % and P_s = 30 % of 6 offspring: round(0.6) = 1 and round(1.8) = 2.
  int mutated = 0, symmetrized = 0;
  for (const Candidate& c : a.candidates) {
    mutated += c.mutated;
    symmetrized += c.symmetrized;
    if (c.produced) {
      ASSERT_EQ(c.parents.size(), 2u);
      EXPECT_NE(c.parents[0], c.parents[1]);
      EXPECT_GE(s0.find(c.parents[0]), 0);
    }
  }
  EXPECT_EQ(mutated, 1);
  EXPECT_EQ(symmetrized, 2);
  // Survivors carry their lineage and the best 80 % (2 of 2) are the best candidates.
  std::vector<double> f;
  for (const Candidate& c : a.candidates) f.push_back(c.produced ? c.fitness : -1.0);
  const std::vector<int> ranked = rankByFitness(f);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(a.designs[static_cast<size_t>(i)].name, a.candidates[ranked[i]].id);
  for (const Design& d : a.designs) {
    EXPECT_EQ(d.lineage.generation, 1);
    EXPECT_EQ(d.lineage.parents.size(), 2u);
    EXPECT_FALSE(d.lineage.operators.empty());
  }
  // Another seed gives other offspring.
  in.seed = 12;
  const Generation c = makeGeneration(in, ops(in.options), one);
  EXPECT_NE(test::generationText(a), test::generationText(c));
}

TEST(EvolutionEngine, GeneralSchemeKeepsThreeExemplarsAndOnePerBin) {
  const Generation& s0 = *engineExemplars();
  const OperatorFactory ops = test::copyOperators();
  StepInput in = stepInput(s0, 5, SelectionScheme::General); // 25 offspring, 2 bins, 3 exemplars
  WorkerPool pool(2);
  const Generation g = makeGeneration(in, ops(in.options), pool);
  ASSERT_EQ(g.designs.size(), 5u);
  int exemplars = 0;
  std::vector<double> f;
  for (const Candidate& c : g.candidates) f.push_back(c.produced ? c.fitness : -1.0);
  const std::vector<int> ranked = rankByFitness(f);
  std::set<int> bins;
  for (size_t i = 0; i < g.designs.size(); ++i) {
    if (g.origins[i] == Origin::Exemplar) {
      ++exemplars;
      EXPECT_GE(s0.find(g.designs[i].name), 0);
      continue;
    }
    const int k = static_cast<int>(std::find_if(g.candidates.begin(), g.candidates.end(),
                                                [&](const Candidate& c) { return c.id == g.designs[i].name; }) -
                                   g.candidates.begin());
    const int rank = static_cast<int>(std::find(ranked.begin(), ranked.end(), k) - ranked.begin());
    bins.insert(binOfRank(rank, 25, 2));
  }
  EXPECT_EQ(exemplars, 3);
  EXPECT_EQ(bins, (std::set<int>{0, 1}));
}

TEST(EvolutionEngine, FavouritesSurviveAndBannedDesignsAreNeverParents) {
  const Generation& s0 = *engineExemplars();
  const OperatorFactory ops = test::copyOperators();
  StepInput in = stepInput(s0, 4, SelectionScheme::Optimal);
  in.options.offspringFactor = 15; // 60 pairs
  in.steering.favourites = {"zip_line"};
  in.steering.bans = {"side_seams", "raglan"};
  const size_t zip = static_cast<size_t>(s0.find("zip_line"));
  in.favourites = {Member{&s0.designs[zip], &s0.files[zip], s0.panels[zip]}};
  WorkerPool pool(2);
  const Generation g = makeGeneration(in, ops(in.options), pool);
  ASSERT_EQ(g.designs.size(), 4u);
  EXPECT_EQ(g.designs[0].name, "zip_line");
  EXPECT_EQ(g.origins[0], Origin::Favourite);
  int fromFavourite = 0;
  for (const Candidate& c : g.candidates)
    for (const std::string& p : c.parents) {
      EXPECT_NE(p, "side_seams");
      EXPECT_NE(p, "raglan");
      fromFavourite += p == "zip_line";
    }
  // Weight 3 among 7 others of weight 1: zip_line is in 3/10 + 7/10 x 3/9 = 53 % of the pairs (32 of 60), against
  // 2/8 = 25 % (15) without the favour.
  EXPECT_GT(fromFavourite, 22);

  // Everything but one banned: no pair can be drawn.
  in.steering.bans = {};
  for (const Design& d : s0.designs)
    if (d.name != "chest_yoke") in.steering.bans.push_back(d.name);
  in.steering.favourites = {};
  in.favourites = {};
  EXPECT_THROW(makeGeneration(in, ops(in.options), pool), Error);
}

TEST(EvolutionEngine, StepPublishesOneGenerationThenPauses) {
  EvolutionEngine engine(test::engineSetup(test::copyOperators(), 4));
  EXPECT_EQ(engine.latest()->index, 0);
  EXPECT_EQ(engine.progress().state, RunState::Paused);
  engine.step();
  ASSERT_TRUE(engine.waitFor(1, 60.0));
  ASSERT_TRUE(engine.waitIdle(60.0));
  EXPECT_EQ(engine.progress().state, RunState::Paused);
  EXPECT_EQ(engine.latest()->index, 1);
  EXPECT_EQ(engine.latest()->designs.size(), 4u);
  engine.step();
  ASSERT_TRUE(engine.waitFor(2, 60.0));
  ASSERT_TRUE(engine.waitIdle(60.0));
  EXPECT_EQ(engine.latest()->index, 2);
  EXPECT_EQ(engine.generation(1)->index, 1);
  EXPECT_EQ(engine.generations().size(), 3u);
}

TEST(EvolutionEngine, ParameterAndSteeringChangesApplyFromTheNextGeneration) {
  EngineSetup setup = test::engineSetup(test::copyOperators(), 4);
  setup.lastGeneration = 3;
  std::mutex m;
  std::vector<int> sizes;
  EvolutionEngine* self = nullptr;
  setup.onGeneration = [&](const Generation& g) {
    std::lock_guard<std::mutex> lock(m);
    sizes.push_back(static_cast<int>(g.designs.size()));
    (void)self;
  };
  EvolutionEngine engine(std::move(setup));
  self = &engine;
  engine.step();
  ASSERT_TRUE(engine.waitFor(1, 60.0));
  ASSERT_TRUE(engine.waitIdle(60.0));
  EvolutionOptions o = engine.options();
  o.population = 6;
  engine.setOptions(o);
  const std::string fav = engine.latest()->designs[1].name;
  engine.setSteering(Steering{{fav}, {}});
  EXPECT_THROW(engine.setSteering(Steering{{"no-such-design"}, {}}), Error);
  o.mutationRate = 2.0;
  EXPECT_THROW(engine.setOptions(o), Error);
  engine.start();
  ASSERT_TRUE(engine.waitFor(3, 60.0));
  ASSERT_TRUE(engine.waitIdle(60.0));
  EXPECT_EQ(engine.progress().state, RunState::Finished);
  EXPECT_EQ(engine.generation(1)->designs.size(), 4u);
  EXPECT_EQ(engine.generation(1)->candidates.size(), 20u);
  EXPECT_EQ(engine.generation(2)->designs.size(), 6u);
  EXPECT_EQ(engine.generation(2)->candidates.size(), 30u);
  EXPECT_EQ(engine.generation(2)->designs[0].name, fav);
  EXPECT_EQ(engine.generation(3)->designs[0].name, fav);
  EXPECT_TRUE(engine.generation(1)->steering.empty());
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(sizes, (std::vector<int>{4, 6, 6}));
}

TEST(EvolutionEngine, CancelStopsAGenerationInFlightWithinASecond) {
  // n = 20: 100 offspring scored 400 times each (minutes of work); cancelled once a few are done.
  EvolutionEngine engine(test::engineSetup(test::slowCopyOperators(engineSurface(), engineField(), 400), 20));
  engine.start();
  for (int i = 0; i < 60000 && engine.progress().done < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const EngineProgress p = engine.progress();
  EXPECT_EQ(p.state, RunState::Running);
  EXPECT_EQ(p.generation, 1);
  EXPECT_EQ(p.total, 100);
  EXPECT_EQ(p.stage, StepStage::Offspring);
  EXPECT_GE(p.done, 2);
  engine.cancel();
  EXPECT_TRUE(engine.waitIdle(1.0));
  EXPECT_EQ(engine.progress().state, RunState::Paused);
  EXPECT_EQ(engine.latest()->index, 0); // nothing half-made is published
}

TEST(EvolutionEngine, AFailingSaveStopsTheRunWithItsMessage) {
  EngineSetup setup = test::engineSetup(test::copyOperators(), 4);
  setup.onGeneration = [](const Generation&) { throw Error("disk full"); };
  EvolutionEngine engine(std::move(setup));
  engine.start();
  ASSERT_TRUE(engine.waitIdle(60.0));
  const EngineProgress p = engine.progress();
  EXPECT_EQ(p.state, RunState::Failed);
  EXPECT_EQ(p.error, "disk full");
  EXPECT_EQ(engine.latest()->index, 0);
}

} // namespace
} // namespace stylevo
