// Sessions on disk: a run saved generation by generation reopens to the same designs; a resumed run (after the
// generation in flight was lost) writes exactly the files of an uninterrupted one, on another thread count; every
// corruption gives an InputError naming its file and nothing is written. Copy operators (engine_fixtures.h), n = 4:
// ~1 s setup, ~0.5 s per generation.
#include "engine_fixtures.h"

#include "core/evolve/evolution_run.h"
#include "core/evolve/session.h"
#include "core/util/error.h"

#include <fstream>

namespace stylevo {
namespace {

namespace fs = std::filesystem;
using test::engineSurface;

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// Every file under exemplars/ and gen-*/ (relative path -> content).
std::map<std::string, std::string> generationFiles(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel.rfind("gen-", 0) == 0 || rel.rfind("exemplars", 0) == 0) out[rel] = readText(e.path());
  }
  return out;
}

SessionInfo info(int population) {
  SessionInfo i;
  i.body = BodySource::defaultBody();
  i.options.population = population;
  i.options.threads = 1;
  i.seed = 5;
  return i;
}

// Creates dir and runs its generations up to `last` with `threads` threads (continuing what is there).
void runSession(const std::string& dir, int last, int threads, bool create) {
  const WorkSurface& ws = *engineSurface();
  if (create) createSession(dir, ws, ws.defaultStrokes(), *test::engineExemplars(), info(4));
  const OpenedSession s = openSession(dir, ws);
  EngineSetup setup = test::engineSetup(test::copyOperators(), 4);
  setup.exemplars = s.exemplars;
  setup.history = s.generations;
  setup.options = s.options;
  setup.options.threads = threads;
  setup.steering = s.steering;
  setup.seed = s.info.seed;
  setup.lastGeneration = last;
  setup.onGeneration = [dir](const Generation& g) { saveGeneration(dir, *engineSurface(), g); };
  EvolutionEngine engine(std::move(setup));
  engine.start();
  ASSERT_TRUE(engine.waitIdle(600.0));
  ASSERT_EQ(engine.progress().state, RunState::Finished) << engine.progress().error;
}

TEST(Session, ARunReopensToTheSameDesigns) {
  const std::string dir = test::outputDir("session_reopen");
  runSession(dir, 2, 2, true);
  const OpenedSession s = openSession(dir, *engineSurface());
  ASSERT_EQ(s.generations.size(), 2u);
  EXPECT_EQ(s.last(), 2);
  EXPECT_EQ(s.info.seed, 5u);
  EXPECT_EQ(s.info.exemplars, test::engineExemplars()->ids());
  EXPECT_EQ(test::generationText(*s.exemplars), test::generationText(*test::engineExemplars()));
  for (const auto& g : s.generations) {
    EXPECT_EQ(g->designs.size(), 4u);
    EXPECT_EQ(g->candidates.size(), 20u);
    for (const Design& d : g->designs) EXPECT_TRUE(d.field.has_value());
  }
  EXPECT_TRUE(fs::exists(fs::path(dir) / "timings.log"));
  EXPECT_TRUE(fs::exists(fs::path(dir) / "streamlines.json"));
  // A whole generation is never overwritten.
  EXPECT_THROW(saveGeneration(dir, *engineSurface(), *s.generations[0]), Error);
  // Creating over a session is refused.
  EXPECT_THROW(createSession(dir, *engineSurface(), engineSurface()->defaultStrokes(), *s.exemplars, info(4)), Error);
}

TEST(Session, AResumedRunWritesTheFilesOfAnUninterruptedOne) {
  const std::string whole = test::outputDir("session_whole");
  runSession(whole, 3, 1, true);
  const std::string resumed = test::outputDir("session_resumed");
  runSession(resumed, 1, 2, true);
  // The generation in flight when the process died: a folder without its index, with a half-written design.
  fs::create_directories(fs::path(resumed) / "gen-0002");
  writeText(fs::path(resumed) / "gen-0002" / "g0002-k003.json", "{\"format\": \"stylevo-des");
  EXPECT_EQ(openSession(resumed, *engineSurface()).last(), 1);
  runSession(resumed, 3, 2, false);
  const auto a = generationFiles(whole), b = generationFiles(resumed);
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [name, text] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(b.at(name) == text) << name << " differs";
  }
}

// The first `keep` of the default streamlines: another field, so the same curves score differently.
StrokeSet someStrokes(size_t first, size_t count) {
  StrokeSet s = engineSurface()->defaultStrokes();
  std::vector<AnchorStroke> kept;
  for (size_t i = first; i < s.strokes.size() && kept.size() < count; ++i) kept.push_back(s.strokes[i]);
  s.strokes = std::move(kept);
  return s;
}

// Every design of g is scored against `field` (its F and its file's), and the statistics follow.
void expectScoredAgainst(const Generation& g, const DirectionField& field, int version) {
  EXPECT_EQ(g.streamlines, version) << "generation " << g.index;
  double best = -1e300;
  for (size_t i = 0; i < g.designs.size(); ++i) {
    const double f = engineSurface()->score(field, g.designs[i].curves).F;
    EXPECT_DOUBLE_EQ(*g.designs[i].fitness, f) << g.designs[i].name << " of generation " << g.index;
    EXPECT_DOUBLE_EQ(nlohmann::json::parse(g.files[i]).at("fitness").get<double>(), f) << g.designs[i].name;
    best = std::max(best, f);
  }
  EXPECT_DOUBLE_EQ(g.stats.bestF, best);
}

TEST(Session, StreamlinesChangedMidRunRescoreThePopulationAndDriveTheNextGeneration) {
  const WorkSurface& ws = *engineSurface();
  const std::string dir = test::outputDir("session_streamlines");
  createSession(dir, ws, ws.defaultStrokes(), *test::engineExemplars(), info(4));
  EngineSetup setup = test::engineSetup(test::copyOperators(), 4);
  setup.seed = 5;
  setup.options.scheme = SelectionScheme::General; // carries exemplars (S^0, scored against the first streamlines)
  setup.onGeneration = [dir](const Generation& g) { saveGeneration(dir, *engineSurface(), g); };
  setup.onStreamlines = [dir](int version, const StrokeSet& strokes, const Generation& rescored) {
    saveStreamlines(dir, *engineSurface(), version, strokes, rescored);
  };
  EvolutionEngine engine(std::move(setup));
  engine.step();
  ASSERT_TRUE(engine.waitIdle(600.0));
  const auto before = engine.latest();
  ASSERT_EQ(before->index, 1) << engine.progress().error;
  EXPECT_EQ(before->streamlines, 0);

  const StrokeSet strokes1 = someStrokes(0, 2);
  ASSERT_EQ(strokes1.strokes.size(), 2u);
  const auto field1 = std::make_shared<const DirectionField>(ws.solveField(strokes1));
  engine.setField(field1, test::copyOperators(), strokes1);
  {
    // Until the change is applied it is pending (what the app waits on before it trusts its grid); once applied,
    // the version is the new one. Never neither: no snapshot of the progress says "done" with the old version.
    const EngineProgress p = engine.progress();
    EXPECT_TRUE(p.fieldPending || p.streamlines == 1) << p.streamlines;
  }
  ASSERT_TRUE(engine.waitIdle(60.0));
  ASSERT_NE(engine.progress().state, RunState::Failed) << engine.progress().error;
  EXPECT_EQ(engine.progress().streamlines, 1);
  EXPECT_FALSE(engine.progress().fieldPending);
  EXPECT_EQ(engine.field(), field1);
  // Re-published at its index, the old snapshot untouched; the F differ (other streamlines), the designs do not.
  const auto rescored = engine.latest();
  ASSERT_EQ(rescored->index, 1);
  EXPECT_NE(rescored, before);
  EXPECT_EQ(before->streamlines, 0);
  expectScoredAgainst(*rescored, *field1, 1);
  int changed = 0;
  for (size_t i = 0; i < before->designs.size(); ++i) {
    EXPECT_EQ(rescored->designs[i].name, before->designs[i].name);
    changed += std::abs(*rescored->designs[i].fitness - *before->designs[i].fitness) > 1e-6 ? 1 : 0;
  }
  EXPECT_GT(changed, 0) << "two strokes instead of the default set left every F unchanged";
  EXPECT_TRUE(fs::exists(fs::path(dir) / "streamlines-0001.json"));
  EXPECT_TRUE(fs::exists(fs::path(dir) / "gen-0001" / "rescored.json"));

  // The next generation is made and scored with the new field, exemplars carried by the paper scheme included.
  engine.step();
  ASSERT_TRUE(engine.waitIdle(600.0));
  ASSERT_EQ(engine.latest()->index, 2) << engine.progress().error;
  expectScoredAgainst(*engine.latest(), *field1, 1);
  int exemplars = 0;
  for (Origin o : engine.latest()->origins) exemplars += o == Origin::Exemplar ? 1 : 0;
  EXPECT_GT(exemplars, 0);

  // Reopened: the newest streamlines, generation 1 as re-scored, generation 2 as made.
  {
    const OpenedSession s = openSession(dir, ws);
    EXPECT_EQ(s.streamlines, 1);
    EXPECT_EQ(s.strokes.strokes.size(), 2u);
    ASSERT_EQ(s.generations.size(), 2u);
    EXPECT_EQ(test::generationText(*s.generations[0]), test::generationText(*rescored));
    EXPECT_EQ(s.generations[0]->stats.bestF, rescored->stats.bestF);
    EXPECT_EQ(test::generationText(*s.generations[1]), test::generationText(*engine.latest()));
    EXPECT_EQ(s.generations[1]->streamlines, 1);
  }

  // A second change, killed between its two files (the strokes written, not the re-score): resuming re-scores.
  const StrokeSet strokes2 = someStrokes(2, 3);
  engine.setField(std::make_shared<const DirectionField>(ws.solveField(strokes2)), test::copyOperators(), strokes2);
  ASSERT_TRUE(engine.waitIdle(60.0));
  EXPECT_EQ(engine.progress().streamlines, 2);
  fs::remove(fs::path(dir) / "gen-0002" / "rescored.json");
  const PreparedRun resumed = resumeRun(dir, engineSurface());
  EXPECT_EQ(resumed.first, 2);
  EXPECT_EQ(resumed.strokes.strokes.size(), strokes2.strokes.size());
  ASSERT_EQ(resumed.setup.history.size(), 2u);
  expectScoredAgainst(*resumed.setup.history.back(), *resumed.field, 2);
  EXPECT_EQ(resumed.setup.history.back()->stats.bestF, engine.latest()->stats.bestF);

  // A corrupt re-score names its file.
  const fs::path bad = fs::path(dir) / "gen-0001" / "rescored.json";
  nlohmann::json j = nlohmann::json::parse(readText(bad));
  j["designs"][0]["id"] = "nobody";
  writeText(bad, j.dump());
  try {
    openSession(dir, ws);
    ADD_FAILURE() << "a re-score of another design opened";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
}

class BadSession : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    good_ = test::outputDir("session_good");
    runSession(good_, 2, 2, true);
  }
  // A copy of the good session to break.
  std::string copy(const std::string& name) {
    const std::string dir = test::outputDir(name);
    fs::copy(good_, dir, fs::copy_options::recursive);
    return dir;
  }
  // The InputError message of opening dir ("" when it opens).
  static std::string openError(const std::string& dir) {
    const auto before = generationFiles(dir);
    std::string message;
    try {
      openSession(dir, *engineSurface());
    } catch (const InputError& e) {
      message = e.what();
    }
    EXPECT_EQ(generationFiles(dir), before) << "opening wrote into " << dir;
    return message;
  }
  static std::string good_;
};
std::string BadSession::good_;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(BadSession, TheGoodOneOpens) {
  EXPECT_EQ(openError(good_), "");
}

TEST_F(BadSession, MissingOrCorruptSessionFile) {
  const std::string dir = copy("session_bad_json");
  const fs::path file = fs::path(dir) / "session.json";
  const std::string text = readText(file);
  writeText(file, text.substr(0, text.size() / 2));
  const std::string e = openError(dir);
  EXPECT_TRUE(contains(e, file.string()) && contains(e, "not valid JSON")) << e;
  fs::remove(file);
  EXPECT_TRUE(contains(openError(dir), file.string())) << openError(dir);
}

TEST_F(BadSession, UnknownVersion) {
  const std::string dir = copy("session_bad_version");
  const fs::path file = fs::path(dir) / "session.json";
  nlohmann::json j = nlohmann::json::parse(readText(file));
  j["version"] = 7;
  writeText(file, j.dump());
  const std::string e = openError(dir);
  EXPECT_TRUE(contains(e, file.string()) && contains(e, "unsupported version 7")) << e;
}

TEST_F(BadSession, AnotherBody) {
  const std::string dir = copy("session_bad_body");
  const fs::path file = fs::path(dir) / "session.json";
  nlohmann::json j = nlohmann::json::parse(readText(file));
  j["fingerprint"]["geometry"] = "0123456789abcdef";
  writeText(file, j.dump());
  const std::string e = openError(dir);
  EXPECT_TRUE(contains(e, file.string()) && contains(e, "another body")) << e;
}

TEST_F(BadSession, CorruptGenerationIndex) {
  const std::string dir = copy("session_bad_index");
  const fs::path file = fs::path(dir) / "gen-0002" / "generation.json";
  nlohmann::json j = nlohmann::json::parse(readText(file));
  j["designs"][0]["panels"] = "many";
  writeText(file, j.dump());
  const std::string e = openError(dir);
  EXPECT_TRUE(contains(e, file.string()) && contains(e, "malformed")) << e;
}

TEST_F(BadSession, MissingOrCorruptDesignFile) {
  const std::string dir = copy("session_bad_design");
  const fs::path index = fs::path(dir) / "gen-0001" / "generation.json";
  const std::string id = nlohmann::json::parse(readText(index))["designs"][1]["id"].get<std::string>();
  const fs::path file = fs::path(dir) / "gen-0001" / (id + ".json");
  writeText(file, readText(file).substr(0, 100));
  std::string e = openError(dir);
  EXPECT_TRUE(contains(e, file.string())) << e;
  fs::remove(file);
  e = openError(dir);
  EXPECT_TRUE(contains(e, file.string()) && contains(e, "cannot open")) << e;
}

TEST_F(BadSession, AMissingGenerationBeforeAWholeOne) {
  const std::string dir = copy("session_bad_gap");
  const fs::path file = fs::path(dir) / "gen-0001" / "generation.json";
  fs::remove(file);
  const std::string e = openError(dir);
  EXPECT_TRUE(contains(e, file.string()) && contains(e, "is missing")) << e;
}

TEST_F(BadSession, ExemplarsThatDifferFromTheSessionFile) {
  const std::string dir = copy("session_bad_exemplars");
  const fs::path file = fs::path(dir) / "session.json";
  nlohmann::json j = nlohmann::json::parse(readText(file));
  j["exemplars"][0] = "something_else";
  writeText(file, j.dump());
  const std::string e = openError(dir);
  EXPECT_TRUE(contains(e, "exemplars") && contains(e, "differ")) << e;
}

} // namespace
} // namespace stylevo
