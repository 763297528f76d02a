// stylevo-cli body info FILE|--default [--json] [--group NAME] [--remesh CM] [--units U] [--landmarks FILE]
// [--no-anatomy]: loads a body mesh (or generates the default body) and prints what was found and fixed (counts,
// units, axes, bounding box, height, components, boundary loops, warnings), then its anatomy (measurements,
// landmarks with their confidence, region areas, D_s), detected by slicing or built from a landmarks file; landmarks
// implausible for the body's height (landmark_check.h) are reported as a failure with each landmark's status.
#include "app/cli/commands.h"

#include "core/anatomy/anatomy_report.h"
#include "core/anatomy/body_generator.h"
#include "core/anatomy/garment_domain.h"
#include "core/anatomy/landmark_check.h"
#include "core/mesh/mesh_loader.h"
#include "core/util/error.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Everything `body info` prints, from the body and its load report; --json gives the same fields.
void printBodyInfo(std::ostream& os, const stylevo::Body& body, const stylevo::LoadReport& r, bool json) {
  if (json) {
    nlohmann::json j = r.toJson();
    j["name"] = body.name();
    j["fingerprint"] = body.fingerprint().hex();
    os << j.dump(2) << "\n";
    return;
  }
  const auto& c = r.cleanup;
  const auto& n = r.normalization;
  os << "file: " << r.path << " (" << r.format << ")\n";
  if (!r.groups.empty()) {
    os << "groups:";
    for (size_t i = 0; i < r.groups.size(); ++i)
      os << (i ? ", " : " ") << r.groups[i] << " (" << r.groupFaces[i] << ")";
    os << "\nchosen groups:";
    for (const auto& g : r.chosenGroups) os << " " << g;
    os << "\n";
  }
  os << "read: " << r.fileVertices << " vertices, " << r.fileFaces << " faces\n";
  os << "vertices: " << r.vertices << "\n";
  os << "faces: " << r.faces << "\n";
  os << "units: " << stylevo::unitsName(n.unit) << (n.unitDetected ? " (detected)" : "") << ", scale "
     << fmt("%g", n.scale) << " cm per unit\n";
  os << "up axis: " << n.upAxis << (n.upConfident ? "" : " (uncertain)")
     << ", front axis: " << (n.frontAxis.empty() ? "unknown" : n.frontAxis) << "\n";
  os << "bounding box: [" << fmt("%.1f", r.bboxMin.x()) << ", " << fmt("%.1f", r.bboxMin.y()) << ", "
     << fmt("%.1f", r.bboxMin.z()) << "] - [" << fmt("%.1f", r.bboxMax.x()) << ", " << fmt("%.1f", r.bboxMax.y())
     << ", " << fmt("%.1f", r.bboxMax.z()) << "] cm\n";
  os << "height: " << fmt("%.1f", r.heightCm) << " cm\n";
  os << "surface area: " << fmt("%.1f", r.surfaceAreaCm2) << " cm2\n";
  os << "mean edge: " << fmt("%.3f", r.meanEdgeCm) << " cm"
     << (r.remeshed ? " (remeshed to " + fmt("%g", r.remeshEdge) + " cm)" : "") << "\n";
  os << "components: " << c.components << (c.components > 1 ? " (kept the largest)" : "") << "\n";
  os << "boundary loops: " << r.boundaryLoops << "\n";
  std::ostringstream fixed;
  auto item = [&](int count, const char* what) {
    if (count > 0) fixed << "\n  " << count << " " << what;
  };
  item(c.polygonsTriangulated, "polygons triangulated");
  item(c.verticesWelded, "vertices welded");
  item(r.importerDuplicatedVertices, "vertices duplicated by the importer at non-manifold faces");
  item(c.repeatedVertexFaces, "repeated-vertex faces dropped");
  item(c.degenerateFaces, "degenerate faces dropped");
  item(c.duplicateFaces, "duplicate faces dropped");
  item(c.nonManifoldEdgeFaces, "non-manifold-edge faces dropped");
  item(c.nonManifoldVertices, "non-manifold vertices split");
  item(c.nonOrientableFaces, "non-orientable faces dropped");
  item(c.facesReoriented, "faces reoriented");
  item(c.unreferencedVertices, "unreferenced vertices removed");
  item(c.componentFacesDropped, "faces of smaller components dropped");
  os << "fixed:" << (fixed.str().empty() ? " nothing" : fixed.str()) << "\n";
  for (const auto& w : r.warnings) os << "warning: " << w << "\n";
}

// The anatomy of a body, or why it could not be found: detection failure is reported, not fatal, since a body
// without anatomy still loads (it just cannot run crossover, symmetrisation or the default streamlines). Every
// landmark's status is reported (given by --landmarks, detected, missing with the reason, implausible for the body's
// height with the check's fault, each with its confidence), and with an anatomy the full-suit domain's loops.
struct AnatomyResult {
  stylevo::LandmarkSearch search;
  std::optional<stylevo::Anatomy> anatomy;
  std::string error;
  int domainVertices = 0, domainLoops = -1; // -1: no domain
  std::string domainError;
};

AnatomyResult findAnatomy(const stylevo::Body& body, const std::string& landmarksFile) {
  AnatomyResult out;
  stylevo::AnatomyOptions opt;
  // a bad landmarks file is the user's fault: it throws (fail loudly)
  if (!landmarksFile.empty()) opt.landmarks = stylevo::readPartialLandmarksJson(landmarksFile, body);
  out.search = stylevo::searchLandmarks(body, opt);
  try {
    out.anatomy = stylevo::completeSearch(body, out.search, opt.icpIterations);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  if (out.anatomy) {
    try {
      const stylevo::GarmentDomain d = stylevo::makeGarmentDomain(body, *out.anatomy, stylevo::GarmentKind::FullSuit);
      out.domainVertices = d.surface.numVertices();
      out.domainLoops = stylevo::countBoundaryLoops(d.surface);
    } catch (const std::exception& e) {
      out.domainError = e.what();
    }
  }
  return out;
}

void printAnatomy(std::ostream& os, const stylevo::Body& body, const AnatomyResult& a, nlohmann::json* j) {
  if (j) {
    nlohmann::json st = nlohmann::json::object();
    for (const auto& s : a.search.status) {
      nlohmann::json e = {{"source", stylevo::landmarkSourceName(s.source)}, {"confidence", s.confidence}};
      if (s.landmark) e["position"] = {s.landmark->position.x(), s.landmark->position.y(), s.landmark->position.z()};
      if (!s.fault.empty()) e["fault"] = s.fault;
      st[s.name] = e;
    }
    (*j)["landmark_status"] = st;
    if (a.anatomy) {
      (*j)["anatomy"] = stylevo::anatomyReportJson(body, *a.anatomy);
      if (a.domainLoops >= 0)
        (*j)["domain"] = {{"kind", "full suit"}, {"vertices", a.domainVertices}, {"boundary_loops", a.domainLoops}};
      else
        (*j)["domain_error"] = a.domainError;
    } else {
      (*j)["anatomy_error"] = a.error;
    }
    return;
  }
  if (a.anatomy) {
    stylevo::printAnatomyReport(os, body, *a.anatomy);
    if (a.domainLoops >= 0)
      os << "garment domain: full suit, " << a.domainVertices << " vertices, " << a.domainLoops << " boundary loops\n";
    else
      os << "garment domain: not made: " << a.domainError << "\n";
    return;
  }
  os << "anatomy: not detected: " << a.error << "\n";
  os << "landmarks (cm, confidence, status):\n";
  for (const auto& s : a.search.status) {
    char line[200];
    if (s.landmark) {
      const Eigen::Vector3d p = s.landmark->position;
      std::snprintf(line, sizeof line, "  %-16s%8.1f%8.1f%8.1f%7.2f  ", s.name.c_str(), p.x(), p.y(), p.z(),
                    s.confidence);
    } else {
      std::snprintf(line, sizeof line, "  %-16s%8s%8s%8s%7s  ", s.name.c_str(), "-", "-", "-", "-");
    }
    os << line << stylevo::landmarkSourceName(s.source) << (s.fault.empty() ? "" : ": " + s.fault) << "\n";
  }
}

int defaultBodyInfo(bool json) {
  const stylevo::DefaultBody d = stylevo::makeDefaultBody();
  const stylevo::Body& b = d.body;
  const Eigen::Vector3d lo = b.bboxMin(), hi = b.bboxMax();
  const int loops = stylevo::countBoundaryLoops(d.domain.surface);
  if (json) {
    nlohmann::json j;
    j["source"] = "default";
    j["preset"] = stylevo::presetName(d.measurements.preset);
    j["vertices"] = b.numVertices();
    j["faces"] = b.numFaces();
    j["units"] = "cm";
    j["bbox_min"] = {lo.x(), lo.y(), lo.z()};
    j["bbox_max"] = {hi.x(), hi.y(), hi.z()};
    j["height_cm"] = hi.y() - lo.y();
    j["mean_edge_cm"] = b.meanEdgeLength();
    j["components"] = 1;
    j["boundary_loops"] = stylevo::countBoundaryLoops(b);
    j["fingerprint"] = b.fingerprint().hex();
    j["domain"] = {{"kind", "full suit"},
                   {"vertices", d.domain.surface.numVertices()},
                   {"faces", d.domain.surface.numFaces()},
                   {"boundary_loops", loops},
                   {"fingerprint", d.domain.surface.fingerprint().hex()}};
    j["anatomy"] = stylevo::anatomyReportJson(b, d.anatomy);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "body: default (generated, " << stylevo::presetName(d.measurements.preset) << " preset)\n";
  std::cout << "vertices: " << b.numVertices() << "\nfaces: " << b.numFaces() << "\nunits: cm\n";
  std::cout << "bounding box: [" << fmt("%.1f", lo.x()) << ", " << fmt("%.1f", lo.y()) << ", " << fmt("%.1f", lo.z())
            << "] - [" << fmt("%.1f", hi.x()) << ", " << fmt("%.1f", hi.y()) << ", " << fmt("%.1f", hi.z()) << "] cm\n";
  std::cout << "height: " << fmt("%.1f", hi.y() - lo.y()) << " cm\n";
  std::cout << "mean edge: " << fmt("%.3f", b.meanEdgeLength()) << " cm\n";
  std::cout << "components: 1\nboundary loops: " << stylevo::countBoundaryLoops(b) << "\n";
  std::cout << "garment domain: full suit, " << d.domain.surface.numVertices() << " vertices, "
            << d.domain.surface.numFaces() << " faces, " << loops << " boundary loops\n";
  stylevo::printAnatomyReport(std::cout, b, d.anatomy);
  return 0;
}

int cmdBodyInfo(const stylevo::cli::Args& args) {
  using namespace stylevo::cli;
  auto app = makeParser("body info", "Loads a body mesh (or generates the default body) and reports counts, units, "
                                     "axes, bounding box, height, components, boundary loops and what was fixed, then "
                                     "its anatomy (landmarks, region areas, D_s).");
  std::string file, group, units = "auto", landmarks;
  double remesh = 0.0;
  bool useDefault = false, json = false, noAnatomy = false;
  app->add_option("FILE", file, "body mesh (OBJ, PLY, STL, OFF, glTF, GLB)");
  app->add_flag("--default", useDefault, "the built-in default body (generated from the male preset)");
  app->add_flag("--json", json, "print the report as JSON");
  app->add_option("--group", group, "OBJ group to load (default: the largest sensible one)");
  app->add_option("--remesh", remesh, "remesh isotropically to this edge length in cm")->check(CLI::NonNegativeNumber);
  app->add_option("--units", units, "file unit: auto, none, m, dm, cm, mm, in")->capture_default_str();
  app->add_option("--landmarks", landmarks, "landmarks JSON to use instead of detecting them");
  app->add_flag("--no-anatomy", noAnatomy, "skip landmark detection");
  if (const int rc = parse(*app, args); rc >= 0) return rc;
  if (useDefault) {
    if (!file.empty()) throw stylevo::Error("body info takes either FILE or --default, not both");
    return defaultBodyInfo(json);
  }
  if (file.empty()) throw stylevo::Error("body info expects one FILE or --default (see --help)");
  stylevo::LoadOptions opt;
  opt.group = group;
  opt.remeshEdge = remesh;
  opt.units = stylevo::parseUnits(units);
  const std::vector<std::string> files{file};
  const stylevo::LoadedBody loaded = stylevo::loadBody(files[0], opt);
  if (noAnatomy) {
    printBodyInfo(std::cout, loaded.body, loaded.report, json);
    return 0;
  }
  const AnatomyResult anatomy = findAnatomy(loaded.body, landmarks);
  if (json) {
    nlohmann::json j = loaded.report.toJson();
    j["name"] = loaded.body.name();
    j["fingerprint"] = loaded.body.fingerprint().hex();
    printAnatomy(std::cout, loaded.body, anatomy, &j);
    std::cout << j.dump(2) << "\n";
  } else {
    printBodyInfo(std::cout, loaded.body, loaded.report, false);
    printAnatomy(std::cout, loaded.body, anatomy, nullptr);
  }
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("body info", "load a body mesh and report counts, units, axes, height and what was fixed",
                    cmdBodyInfo);
