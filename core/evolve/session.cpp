#include "core/evolve/session.h"

#include "core/design/design_io.h"
#include "core/evolve/generation_step.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace stylevo {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kSessionFormat = "stylevo-session";
constexpr const char* kGenerationFormat = "stylevo-generation";
constexpr const char* kRescoreFormat = "stylevo-rescore";
constexpr int kVersion = 1;

std::string join(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

json readJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file (missing?)");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return json::parse(ss.str());
  } catch (const json::exception& e) {
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
}

// Field access that turns nlohmann's type errors into InputError(path, ...).
template <class F>
auto guarded(const std::string& path, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const json::exception& e) {
    throw InputError(path, std::string("malformed: ") + e.what());
  } catch (const Error& e) {
    throw InputError(path, e.what());
  }
}

void checkHeader(const std::string& path, const json& j, const char* format) {
  if (!j.is_object()) throw InputError(path, "the document is not a JSON object");
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != format)
    throw InputError(path, std::string("format is not \"") + format + "\"");
  if (!j.contains("version") || !j["version"].is_number_integer()) throw InputError(path, "no integer \"version\"");
  const long long v = j["version"].get<long long>();
  if (v != kVersion)
    throw InputError(path, "unsupported version " + std::to_string(v) + " (this build reads version " +
                               std::to_string(kVersion) + ")");
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::uint64_t parseHex(const std::string& path, const std::string& s) {
  if (s.size() != 16 || s.find_first_not_of("0123456789abcdef") != std::string::npos)
    throw InputError(path, "'" + s + "' is not a 16-digit hex hash");
  return std::stoull(s, nullptr, 16);
}

json measurementsToJson(const BodyMeasurements& m) {
  return {{"preset", presetName(m.preset)},
          {"height", m.height},
          {"chest", m.chest},
          {"waist", m.waist},
          {"hip", m.hip},
          {"thigh", m.thigh},
          {"neck", m.neck},
          {"shoulder_width", m.shoulderWidth},
          {"arm_length", m.armLength},
          {"inseam", m.inseam}};
}

BodyMeasurements measurementsFromJson(const json& j) {
  BodyMeasurements m = presetMeasurements(parsePreset(j.at("preset").get<std::string>()));
  m.height = j.at("height").get<double>();
  m.chest = j.at("chest").get<double>();
  m.waist = j.at("waist").get<double>();
  m.hip = j.at("hip").get<double>();
  m.thigh = j.at("thigh").get<double>();
  m.neck = j.at("neck").get<double>();
  m.shoulderWidth = j.at("shoulder_width").get<double>();
  m.armLength = j.at("arm_length").get<double>();
  m.inseam = j.at("inseam").get<double>();
  validateMeasurements(m);
  return m;
}

json steeringToJson(const Steering& s) {
  return {{"favourites", s.favourites}, {"bans", s.bans}};
}

Steering steeringFromJson(const json& j) {
  Steering s;
  s.favourites = j.at("favourites").get<std::vector<std::string>>();
  s.bans = j.at("bans").get<std::vector<std::string>>();
  return s;
}

json sessionToJson(const SessionInfo& info) {
  json j;
  j["format"] = kSessionFormat;
  j["version"] = kVersion;
  json body;
  if (info.body.kind == BodySource::Kind::Generated) {
    body["kind"] = "generated";
    body["measurements"] = measurementsToJson(info.body.measurements);
  } else if (info.body.kind == BodySource::Kind::File) {
    body["kind"] = "file";
    body["path"] = info.body.path;
    body["landmarks"] = info.body.landmarksPath;
    // landmarks placed by hand in the app's Anatomy panel (the body's anatomy needs them again on resuming)
    if (!info.body.placedLandmarks.empty()) {
      json placed = json::object();
      for (const auto& [name, p] : info.body.placedLandmarks) placed[name] = {p.x(), p.y(), p.z()};
      body["placed_landmarks"] = placed;
    }
  } else {
    throw Error("a session needs a generated or loaded body (the sphere has no garment domain)");
  }
  body["garment"] = garmentKindName(info.body.garment);
  j["body"] = body;
  j["fingerprint"] = {{"vertices", info.fingerprint.vertices},
                      {"faces", info.fingerprint.faces},
                      {"hash", info.fingerprint.hex()},
                      {"geometry", hex64(info.fingerprint.geometryHash)}};
  j["streamlines"] = "streamlines.json";
  j["options"] = optionsToJson(info.options);
  j["seed"] = info.seed;
  j["steering"] = steeringToJson(info.steering);
  j["exemplars"] = info.exemplars;
  return j;
}

json candidateToJson(const Candidate& c) {
  return {{"id", c.id},           {"produced", c.produced},       {"attempts", c.attempts},
          {"parents", c.parents}, {"operators", c.operators},     {"rejections", c.rejections},
          {"mutated", c.mutated}, {"symmetrized", c.symmetrized}, {"fitness", c.fitness},
          {"panels", c.panels}};
}

Candidate candidateFromJson(const json& j) {
  Candidate c;
  c.id = j.at("id").get<std::string>();
  c.produced = j.at("produced").get<bool>();
  c.attempts = j.at("attempts").get<int>();
  c.parents = j.at("parents").get<std::vector<std::string>>();
  c.operators = j.at("operators").get<std::vector<std::string>>();
  c.rejections = j.at("rejections").get<std::vector<std::string>>();
  c.mutated = j.at("mutated").get<bool>();
  c.symmetrized = j.at("symmetrized").get<bool>();
  c.fitness = j.at("fitness").get<double>();
  c.panels = j.at("panels").get<int>();
  return c;
}

json statsToJson(const GenerationStats& s) {
  return {{"best_f", s.bestF},          {"mean_f", s.meanF},         {"worst_f", s.worstF},
          {"min_panels", s.minPanels},  {"max_panels", s.maxPanels}, {"distinct_panel_counts", s.distinctPanelCounts},
          {"diversity_cm", s.diversity}};
}

GenerationStats statsFromJson(const json& j) {
  GenerationStats s;
  s.bestF = j.at("best_f").get<double>();
  s.meanF = j.at("mean_f").get<double>();
  s.worstF = j.at("worst_f").get<double>();
  s.minPanels = j.at("min_panels").get<int>();
  s.maxPanels = j.at("max_panels").get<int>();
  s.distinctPanelCounts = j.at("distinct_panel_counts").get<int>();
  s.diversity = j.at("diversity_cm").get<double>();
  return s;
}

// A design file name for an id: ids are "g0001-k002" or exemplar names; anything but [A-Za-z0-9_-] becomes '_'.
std::string designFile(const std::string& id) {
  std::string f = id;
  for (char& c : f)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  return f + ".json";
}

void writeGenerationFolder(const std::string& folder, const WorkSurface& ws, const Generation& g) {
  // A folder without its index is what a killed run left of the generation in flight: its files are dropped.
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::exists(join(folder, "generation.json"), ec)) fs::remove_all(folder, ec);
  fs::create_directories(folder);
  (void)ws;
  for (size_t i = 0; i < g.designs.size(); ++i)
    writeFileAtomically(join(folder, designFile(g.designs[i].name)), g.files[i]);
  writeFileAtomically(join(folder, "generation.json"), generationIndexToJson(g).dump(1) + "\n");
}

json rescoreToJson(const Generation& g) {
  json j;
  j["format"] = kRescoreFormat;
  j["version"] = kVersion;
  j["generation"] = g.index;
  j["streamlines"] = g.streamlines;
  json designs = json::array();
  for (const Design& d : g.designs) designs.push_back({{"id", d.name}, {"fitness", d.fitness.value_or(0.0)}});
  j["designs"] = designs;
  return j;
}

// gen-XXXX/rescored.json: the F of each design of g against the session's newer streamlines. The designs' file texts
// get the same F (their "fitness" member, nothing else), as the engine's re-scored snapshot has them.
void applyRescore(const std::string& path, Generation& g) {
  const json j = readJson(path);
  checkHeader(path, j, kRescoreFormat);
  guarded(path, [&] {
    if (j.at("generation").get<int>() != g.index)
      throw InputError(path, "re-scores generation " + std::to_string(j.at("generation").get<int>()) +
                                 ", its folder holds " + std::to_string(g.index));
    const int version = j.at("streamlines").get<int>();
    if (version <= g.streamlines)
      throw InputError(path, "re-scores against streamlines " + std::to_string(version) +
                                 ", not newer than the generation's " + std::to_string(g.streamlines));
    const json& designs = j.at("designs");
    if (!designs.is_array() || designs.size() != g.designs.size())
      throw InputError(path, "lists " + std::to_string(designs.size()) + " designs, the generation has " +
                                 std::to_string(g.designs.size()));
    for (size_t i = 0; i < g.designs.size(); ++i) {
      const std::string id = designs[i].at("id").get<std::string>();
      if (id != g.designs[i].name)
        throw InputError(path, "design " + std::to_string(i) + " is '" + id + "', the generation has '" +
                                   g.designs[i].name + "'");
      const double f = designs[i].at("fitness").get<double>();
      if (!std::isfinite(f)) throw InputError(path, "design '" + id + "' has a non-finite fitness");
      setDesignFitness(g.designs[i], g.files[i], f, path + " (design '" + id + "')");
    }
    g.streamlines = version;
    fillFitnessStats(g.stats, g.designs);
    return 0;
  });
}

std::shared_ptr<const Generation> readGenerationFolder(const std::string& folder, int expected, const WorkSurface& ws) {
  const std::string indexPath = join(folder, "generation.json");
  const json j = readJson(indexPath);
  checkHeader(indexPath, j, kGenerationFormat);
  auto g = std::make_shared<Generation>();
  guarded(indexPath, [&] {
    g->index = j.at("generation").get<int>();
    if (g->index != expected)
      throw InputError(indexPath,
                       "holds generation " + std::to_string(g->index) + ", expected " + std::to_string(expected));
    g->options = optionsFromJson(j.at("options"), indexPath);
    g->steering = steeringFromJson(j.at("steering"));
    g->streamlines = j.value("streamlines", 0); // sessions written before mid-run streamlines have none
    if (g->streamlines < 0) throw InputError(indexPath, "streamlines must be a version >= 0");
    g->stats = statsFromJson(j.at("stats"));
    for (const json& c : j.at("candidates")) g->candidates.push_back(candidateFromJson(c));
    for (const json& e : j.at("designs")) {
      const std::string id = e.at("id").get<std::string>();
      const std::string file = e.at("file").get<std::string>();
      if (file != designFile(id)) throw InputError(indexPath, "design '" + id + "' has an unexpected file name");
      const std::string path = join(folder, file);
      std::ifstream in(path, std::ios::binary);
      if (!in) throw InputError(path, "cannot open the file (missing?)");
      std::stringstream text;
      text << in.rdbuf();
      json dj;
      try {
        dj = json::parse(text.str());
      } catch (const json::exception& err) {
        throw InputError(path, std::string("not valid JSON: ") + err.what());
      }
      Design d = designFromJson(dj, ws.surface(), path);
      g->files.push_back(text.str());
      if (d.name != id) throw InputError(path, "names design '" + d.name + "', the index says '" + id + "'");
      if (!d.fitness || *d.fitness != e.at("fitness").get<double>())
        throw InputError(path, "fitness differs from " + indexPath);
      if (!d.field) throw InputError(path, "has no design field (sessions store it)");
      g->designs.push_back(std::move(d));
      g->panels.push_back(e.at("panels").get<int>());
      g->origins.push_back(parseOrigin(e.at("origin").get<std::string>()));
    }
    if (g->designs.empty()) throw InputError(indexPath, "lists no designs");
    return 0;
  });
  const std::string rescorePath = join(folder, "rescored.json");
  if (fs::exists(rescorePath)) applyRescore(rescorePath, *g);
  return g;
}

} // namespace

std::string streamlinesFile(int version) {
  if (version == 0) return "streamlines.json";
  char buf[48];
  std::snprintf(buf, sizeof buf, "streamlines-%04d.json", version);
  return buf;
}

void saveStreamlines(const std::string& dir, const WorkSurface& ws, int version, const StrokeSet& strokes,
                     const Generation& rescored) {
  if (version < 1) throw Error("saveStreamlines: changed streamlines have versions 1, 2, ...");
  if (rescored.streamlines != version)
    throw Error("saveStreamlines: the generation is scored against version " + std::to_string(rescored.streamlines));
  const std::string folder = join(dir, generationFolder(rescored.index));
  if (!fs::exists(join(folder, "generation.json")))
    throw Error(join(folder, "generation.json") + ": generation " + std::to_string(rescored.index) +
                " is not saved, so it cannot be re-scored");
  // The strokes first: a kill between the two files leaves a newer version no generation is scored against, which
  // openSession re-scores (the same numbers as the file that was not written).
  writeStrokes(join(dir, streamlinesFile(version)), ws.surface(), strokes);
  writeFileAtomically(join(folder, "rescored.json"), rescoreToJson(rescored).dump(1) + "\n");
}

std::string generationFolder(int g) {
  if (g == 0) return "exemplars";
  char buf[32];
  std::snprintf(buf, sizeof buf, "gen-%04d", g);
  return buf;
}

json generationIndexToJson(const Generation& g) {
  json j;
  j["format"] = kGenerationFormat;
  j["version"] = kVersion;
  j["generation"] = g.index;
  j["options"] = optionsToJson(g.options, false);
  j["steering"] = steeringToJson(g.steering);
  j["streamlines"] = g.streamlines;
  json designs = json::array();
  for (size_t i = 0; i < g.designs.size(); ++i)
    designs.push_back({{"id", g.designs[i].name},
                       {"file", designFile(g.designs[i].name)},
                       {"origin", originName(g.origins[i])},
                       {"fitness", g.designs[i].fitness.value_or(0.0)},
                       {"panels", g.panels[i]}});
  j["designs"] = designs;
  j["stats"] = statsToJson(g.stats);
  json cands = json::array();
  for (const Candidate& c : g.candidates) cands.push_back(candidateToJson(c));
  j["candidates"] = cands;
  return j;
}

void createSession(const std::string& dir, const WorkSurface& ws, const StrokeSet& strokes, const Generation& exemplars,
                   const SessionInfo& info) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec)))
    throw Error(dir + ": the session folder exists and is not empty (nothing was overwritten; use --resume)");
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "cannot create the folder: " + ec.message());
  SessionInfo stored = info;
  stored.fingerprint = ws.surface().fingerprint();
  stored.exemplars = exemplars.ids();
  writeStrokes(join(dir, "streamlines.json"), ws.surface(), strokes);
  writeGenerationFolder(join(dir, "exemplars"), ws, exemplars);
  writeFileAtomically(join(dir, "session.json"), sessionToJson(stored).dump(1) + "\n");
}

SessionInfo readSessionInfo(const std::string& dir) {
  const std::string path = join(dir, "session.json");
  const json j = readJson(path);
  checkHeader(path, j, kSessionFormat);
  SessionInfo info;
  guarded(path, [&] {
    const json& b = j.at("body");
    const std::string kind = b.at("kind").get<std::string>();
    if (kind == "generated") {
      info.body = BodySource::generated(measurementsFromJson(b.at("measurements")));
    } else if (kind == "file") {
      info.body = BodySource::file(b.at("path").get<std::string>());
      info.body.landmarksPath = b.at("landmarks").get<std::string>();
      if (b.contains("placed_landmarks"))
        info.body.placedLandmarks = landmarkPositionsFromJson(json{{"landmarks", b.at("placed_landmarks")}}, path);
    } else {
      throw InputError(path, "unknown body kind '" + kind + "'");
    }
    info.body.garment = parseGarmentKind(b.at("garment").get<std::string>());
    const json& f = j.at("fingerprint");
    info.fingerprint.vertices = f.at("vertices").get<int>();
    info.fingerprint.faces = f.at("faces").get<int>();
    info.fingerprint.connectivityHash = parseHex(path, f.at("hash").get<std::string>());
    info.fingerprint.geometryHash = parseHex(path, f.at("geometry").get<std::string>());
    if (j.at("streamlines").get<std::string>() != "streamlines.json")
      throw InputError(path, "streamlines must be the session's streamlines.json");
    info.options = optionsFromJson(j.at("options"), path);
    info.seed = j.at("seed").get<std::uint64_t>();
    info.steering = steeringFromJson(j.at("steering"));
    info.exemplars = j.at("exemplars").get<std::vector<std::string>>();
    return 0;
  });
  return info;
}

OpenedSession openSession(const std::string& dir, const WorkSurface& ws) {
  OpenedSession s;
  s.info = readSessionInfo(dir);
  const std::string sessionPath = join(dir, "session.json");
  const BodyFingerprint& mine = ws.surface().fingerprint();
  if (!mine.sameConnectivity(s.info.fingerprint) || mine.geometryHash != s.info.fingerprint.geometryHash)
    throw InputError(sessionPath, "the session was made on another body (fingerprint " + s.info.fingerprint.hex() +
                                      "/" + hex64(s.info.fingerprint.geometryHash) + ", " +
                                      std::to_string(s.info.fingerprint.vertices) + " vertices; this body " +
                                      mine.hex() + "/" + hex64(mine.geometryHash) + ", " +
                                      std::to_string(mine.vertices) + " vertices)");
  while (fs::exists(join(dir, streamlinesFile(s.streamlines + 1)))) ++s.streamlines;
  s.strokes = readStrokes(join(dir, streamlinesFile(s.streamlines)), ws.surface());
  const auto checkVersion = [&](const Generation& g) {
    if (g.streamlines > s.streamlines)
      throw InputError(join(join(dir, generationFolder(g.index)), "generation.json"),
                       "is scored against streamlines " + std::to_string(g.streamlines) + " but " +
                           join(dir, streamlinesFile(g.streamlines)) + " is missing");
  };
  auto ex = readGenerationFolder(join(dir, "exemplars"), 0, ws);
  checkVersion(*ex);
  if (ex->ids() != s.info.exemplars)
    throw InputError(join(join(dir, "exemplars"), "generation.json"), "its exemplars differ from " + sessionPath);
  s.exemplars = ex;
  s.options = s.info.options;
  s.steering = s.info.steering;
  for (int g = 1;; ++g) {
    const std::string folder = join(dir, generationFolder(g));
    if (!fs::exists(join(folder, "generation.json"))) {
      // The generation in flight when the run stopped (or none): no later generation may exist.
      const std::string next = join(join(dir, generationFolder(g + 1)), "generation.json");
      if (fs::exists(next)) throw InputError(join(folder, "generation.json"), "is missing but " + next + " exists");
      break;
    }
    s.generations.push_back(readGenerationFolder(folder, g, ws));
    checkVersion(*s.generations.back());
  }
  if (!s.generations.empty()) {
    const int threads = s.info.options.threads;
    s.options = s.generations.back()->options;
    s.options.threads = threads;
    s.steering = s.generations.back()->steering;
  }
  return s;
}

void saveGeneration(const std::string& dir, const WorkSurface& ws, const Generation& g) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string folder = join(dir, generationFolder(g.index));
  if (fs::exists(join(folder, "generation.json")))
    throw Error(join(folder, "generation.json") + ": generation " + std::to_string(g.index) +
                " is already saved (nothing was overwritten)");
  writeGenerationFolder(folder, ws, g);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const GenerationTiming& t = g.timing;
  char line[512];
  std::snprintf(line, sizeof line,
                "generation %d: wall %.2f s, threads %d, crossover %.2f s, mutation %.2f s, symmetrisation %.2f s, "
                "regularisation %.2f s, fitness %.2f s, selection %.3f s, statistics %.2f s, saving %.2f s\n",
                g.index, t.wall + seconds, t.threads, t.crossover, t.mutation, t.symmetrization, t.regularization,
                t.fitness, t.selection, t.statistics, seconds);
  std::ofstream log(join(dir, "timings.log"), std::ios::app);
  log << line;
}

} // namespace stylevo
