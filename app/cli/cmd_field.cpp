// stylevo-cli field [--strokes FILE] [-o field.json] [--obj streamlines.obj] [--save-strokes FILE]
//                   [--separation CM] [--formulation guidance|constrained] [--tolerance DEG]
//                   [--max-iterations N] [--smoothness CM] [--strokes-obj FILE] [--rebuild]
// Regenerate the shipped asset: stylevo-cli field --rebuild --save-strokes assets/streamlines/default.json
// Interpolates anchor strokes into the direction field on the default body's garment domain (default strokes:
// the default streamlines) and writes the field as JSON and/or the traced streamlines as OBJ polylines.
#include "app/cli/commands.h"

#include "core/util/atomic_file.h"

#include "core/anatomy/body_generator.h"
#include "core/streamlines/default_streamlines.h"
#include "core/streamlines/direction_field.h"
#include "core/streamlines/streamline_tracer.h"
#include "core/streamlines/strokes_io.h"
#include "core/util/error.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {

using namespace stylevo;

nlohmann::json fieldJson(const Body& body, const DirectionField& field) {
  nlohmann::json j;
  j["format"] = "stylevo-field";
  j["version"] = 1;
  j["body"] = {{"vertices", body.numVertices()}, {"faces", body.numFaces()}, {"hash", body.fingerprint().hex()}};
  j["symmetry"] = field.symmetry;
  nlohmann::json dirs = nlohmann::json::array(), mags = nlohmann::json::array();
  for (int f = 0; f < field.numFaces(); ++f) {
    const Eigen::Vector3d d = field.direction(f);
    dirs.push_back({d.x(), d.y(), d.z()});
    mags.push_back(field.magnitudes(f));
  }
  j["directions"] = dirs;
  j["magnitudes"] = mags;
  j["max_stroke_error_deg"] = field.maxStrokeErrorDegrees;
  j["solves"] = field.iterations;
  return j;
}

std::string objText(const Body& body, const std::vector<SurfacePolyline>& lines) {
  std::ostringstream os;
  os << "# stylevo streamlines: " << lines.size() << " polylines on " << body.name() << "\n";
  os.precision(9);
  int next = 1;
  for (const SurfacePolyline& line : lines) {
    if (line.empty()) continue;
    const int first = next;
    const Eigen::Vector3d p0 = body.position(line.front().start());
    os << "v " << p0.x() << ' ' << p0.y() << ' ' << p0.z() << '\n';
    ++next;
    for (const FaceSegment& s : line) {
      const Eigen::Vector3d p = body.position(s.end());
      os << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
      ++next;
    }
    os << 'l';
    for (int i = first; i < next; ++i) os << ' ' << i;
    os << '\n';
  }
  return os.str();
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int cmdField(const cli::Args& args) {
  if (cli::hasFlag(args, "--help")) {
    std::cout
        << "usage: stylevo-cli field [--strokes FILE] [-o field.json] [--obj streamlines.obj]\n"
           "                         [--save-strokes FILE] [--separation CM] [--formulation guidance|constrained]\n"
           "Interpolates strokes (default: the default streamlines) into the direction field on the default\n"
           "body's full-suit domain; writes the field (JSON) and the traced streamlines (OBJ polylines).\n";
    return 0;
  }
  const std::string strokesPath = cli::option(args, "--strokes");
  const std::string outPath = cli::option(args, "-o");
  const std::string objPath = cli::option(args, "--obj");
  const std::string savePath = cli::option(args, "--save-strokes");
  const std::string strokesObjPath = cli::option(args, "--strokes-obj");
  TraceOptions trace;
  trace.separation = cli::optionDouble(args, "--separation", trace.separation);
  FieldOptions fieldOptions;
  fieldOptions.guidanceToleranceDegrees = cli::optionDouble(args, "--tolerance", fieldOptions.guidanceToleranceDegrees);
  fieldOptions.maxGuidanceIterations = cli::optionInt(args, "--max-iterations", fieldOptions.maxGuidanceIterations);
  fieldOptions.smoothnessLength = cli::optionDouble(args, "--smoothness", fieldOptions.smoothnessLength);
  const std::string form = cli::option(args, "--formulation", "guidance");
  if (form == "constrained")
    fieldOptions.formulation = FieldFormulation::Constrained;
  else if (form != "guidance")
    throw Error("field: --formulation must be guidance or constrained, got '" + form + "'");

  auto t0 = std::chrono::steady_clock::now();
  const DefaultBody def = makeDefaultBody();
  const Body& surface = def.domain.surface;
  std::cerr << "body: " << surface.name() << ", " << surface.numVertices() << " vertices, " << surface.numFaces()
            << " faces (" << msSince(t0) << " ms)\n";
  t0 = std::chrono::steady_clock::now();
  // --rebuild: the default streamlines from this body's landmarks, ignoring the stored asset (to regenerate it).
  const StrokeSet strokes = !strokesPath.empty()              ? readStrokes(strokesPath, surface)
                            : cli::hasFlag(args, "--rebuild") ? defaultStreamlines(def.domain)
                                                              : loadDefaultStreamlines(def.domain);
  std::cerr << "strokes: " << strokes.strokes.size() << (strokesPath.empty() ? " (default streamlines)" : "") << " ("
            << msSince(t0) << " ms)\n";
  if (!savePath.empty()) writeStrokes(savePath, surface, strokes);
  if (!strokesObjPath.empty()) {
    std::vector<SurfacePolyline> polylines;
    for (const AnchorStroke& s : strokes.strokes) polylines.push_back(s.segments);
    writeFileAtomically(strokesObjPath, objText(surface, polylines));
  }

  t0 = std::chrono::steady_clock::now();
  fieldOptions.symmetry = strokes.symmetry;
  const DirectionFieldSolver solver(surface, fieldOptions);
  const double factorMs = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  const DirectionField field = solver.solve(strokes);
  const double solveMs = msSince(t0);
  std::cerr << "field: N = " << field.symmetry << ", factor " << factorMs << " ms, solve " << solveMs << " ms ("
            << field.iterations << " back-substitutions), max stroke error " << field.maxStrokeErrorDegrees << " deg\n";
  if (!outPath.empty()) writeFileAtomically(outPath, fieldJson(surface, field).dump() + "\n");
  if (!objPath.empty()) {
    t0 = std::chrono::steady_clock::now();
    const std::vector<SurfacePolyline> lines = traceStreamlines(surface, field, trace);
    std::cerr << "streamlines: " << lines.size() << " (" << msSince(t0) << " ms)\n";
    writeFileAtomically(objPath, objText(surface, lines));
  }
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("field", "strokes -> direction field (JSON) and traced streamlines (OBJ) on the default body",
                    cmdField);
