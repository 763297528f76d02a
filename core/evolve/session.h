#pragma once
// Evolution sessions on disk (DESIGN.md "File formats"). A session is a folder:
//   session.json       {"format": "stylevo-session", "version": 1, "body": {...source...}, "fingerprint": {...},
//                       "garment": "...", "streamlines": "streamlines.json", "options": {...}, "seed": S,
//                       "steering": {"favourites": [...], "bans": [...]}, "exemplars": [ids]}
//   streamlines.json   a copy of the streamlines the run scores against (strokes_io.h)
//   streamlines-0001.json ...  the streamlines the designer changed to mid-run, version 1, 2, ... (§5.3)
//   exemplars/         S^0: one design file per exemplar (design_io.h) and generation.json
//   gen-0001/ ...      S^g: one design file per design, <id>.json, lineage filled, and generation.json (the index:
//                      ids, origins, F, panels, statistics, the 5n candidates, the options and steering used),
//                      written last, by rename: a generation exists only when its generation.json does.
//                      "streamlines": k says which streamlines its F are scored against.
//   gen-XXXX/rescored.json  when the streamlines changed after S^g was made: {"format": "stylevo-rescore",
//                      "generation": g, "streamlines": k, "designs": [{"id", "fitness"}]}, the F of S^g against
//                      version k; generation g+1 is made with version k (exemplars/rescored.json for S^0).
//   timings.log        one line per generation (wall time, threads, per-stage seconds): the only file with times.
// Nothing in exemplars/ or gen-*/ depends on time or the thread count, so two runs with the same seed compare file by
// file. A kill at any moment loses at most the generation in flight (a gen-* folder without generation.json, which
// the next save of that generation overwrites).
//
// Reading validates everything before returning: a missing or corrupt file, a session of another body (fingerprint
// mismatch), an unknown format or version, a gap in the generations: InputError naming the file; nothing is written.
#include "core/evolve/generation.h"
#include "core/streamlines/anchor_stroke.h"
#include "core/work/work_surface.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace stylevo {

struct SessionInfo {
  BodySource body;             // Generated (measurements) or File (path, landmarks); garment in body.garment
  BodyFingerprint fingerprint; // of the work surface the session was made on
  EvolutionOptions options;    // the options the run started with
  Steering steering;
  std::uint64_t seed = 1;
  std::vector<std::string> exemplars; // S^0 ids, in order
};

// Creates the session folder (which must not exist, or be empty): session.json, streamlines.json and exemplars/.
// Throws Error when the folder is not empty (nothing is overwritten), InputError(file) on I/O failure.
void createSession(const std::string& dir, const WorkSurface& ws, const StrokeSet& strokes, const Generation& exemplars,
                   const SessionInfo& info);

// session.json alone (to know which body to build before opening the rest).
SessionInfo readSessionInfo(const std::string& dir);

struct OpenedSession {
  SessionInfo info;
  int streamlines = 0;                                        // the newest version of the streamlines (streamlinesFile)
  StrokeSet strokes;                                          // that version's strokes
  std::shared_ptr<const Generation> exemplars;                // S^0
  std::vector<std::shared_ptr<const Generation>> generations; // 1..G, every whole one
  EvolutionOptions options; // for the next generation: the last generation's (threads from session.json)
  Steering steering;        // likewise
  int last() const { return generations.empty() ? 0 : generations.back()->index; }
};

// Reads the whole session on ws (which must be the body of the session: fingerprint checked).
OpenedSession openSession(const std::string& dir, const WorkSurface& ws);

// Writes gen-XXXX/ for g (designs, then generation.json by rename) and appends its line to timings.log. Throws Error
// when that generation is already whole on disk.
void saveGeneration(const std::string& dir, const WorkSurface& ws, const Generation& g);

// "gen-0003" (0: "exemplars").
std::string generationFolder(int g);
// "streamlines.json" (version 0), "streamlines-0002.json".
std::string streamlinesFile(int version);

// The streamlines changed mid-run: writes streamlinesFile(version) and the re-score of `rescored` (the newest saved
// generation scored against them, streamlines == version) as its folder's rescored.json, both atomically. Throws
// Error when rescored's generation is not saved or its version is not `version`, InputError(file) on I/O failure.
void saveStreamlines(const std::string& dir, const WorkSurface& ws, int version, const StrokeSet& strokes,
                     const Generation& rescored);

// The deterministic index of a generation (what generation.json holds) and back. fromJson needs the designs read
// separately; it validates the structure and throws InputError(source, ...).
nlohmann::json generationIndexToJson(const Generation& g);

} // namespace stylevo
