// Sessions on disk: a run saved generation by generation reopens to the same designs; a resumed run (after the
// generation in flight was lost) writes exactly the files of an uninterrupted one, on another thread count; every
// corruption gives an InputError naming its file and nothing is written. Copy operators (engine_fixtures.h), n = 4:
// ~1 s setup, ~0.5 s per generation.
#include "engine_fixtures.h"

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
