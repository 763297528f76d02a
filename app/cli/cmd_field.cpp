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
  auto app = cli::makeParser("field", "Interpolates strokes (default: the default streamlines) into the direction "
                                      "field on the body's garment domain; writes the field (JSON) and the traced "
                                      "streamlines (OBJ polylines).");
  std::string strokesPath, outPath, objPath, savePath, strokesObjPath, form = "guidance";
  bool rebuild = false;
  TraceOptions trace;
  FieldOptions fieldOptions;
  cli::SurfaceArgs surfaceArgs;
  app->add_option("--strokes", strokesPath, "strokes file (default: the default streamlines)");
  app->add_option("-o,--output", outPath, "write the field as JSON");
  app->add_option("--obj", objPath, "write the traced streamlines as OBJ polylines");
  app->add_option("--save-strokes", savePath, "write the strokes used as a streamlines file");
  app->add_option("--strokes-obj", strokesObjPath, "write the strokes as OBJ polylines");
  app->add_flag("--rebuild", rebuild, "make the default streamlines from the landmarks instead of the stored asset");
  app->add_option("--separation", trace.separation, "streamline separation (cm)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--formulation", form, "guidance or constrained")
      ->check(CLI::IsMember({"guidance", "constrained"}))
      ->capture_default_str();
  app->add_option("--tolerance", fieldOptions.guidanceToleranceDegrees, "guidance tolerance (degrees)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--max-iterations", fieldOptions.maxGuidanceIterations, "guidance CG iterations")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--smoothness", fieldOptions.smoothnessLength, "smoothness length (cm)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cli::addSurfaceOptions(*app, surfaceArgs);
  if (const int rc = cli::parse(*app, args); rc >= 0) return rc;
  if (form == "constrained") fieldOptions.formulation = FieldFormulation::Constrained;

  auto t0 = std::chrono::steady_clock::now();
  const auto ws = cli::buildSurface(surfaceArgs);
  const GarmentDomain& domain = ws->requireDomain();
  const Body& surface = ws->surface();
  std::cerr << "body: " << surface.name() << ", " << surface.numVertices() << " vertices, " << surface.numFaces()
            << " faces (" << msSince(t0) << " ms)\n";
  t0 = std::chrono::steady_clock::now();
  // --rebuild: the default streamlines from this body's landmarks, ignoring the stored asset (to regenerate it).
  const StrokeSet strokes = !strokesPath.empty() ? readStrokes(strokesPath, surface)
                            : rebuild            ? defaultStreamlines(domain)
                                                 : ws->defaultStrokes();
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
