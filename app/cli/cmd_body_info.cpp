// stylevo-cli body info FILE [--json] [--group NAME] [--remesh CM] [--units U]: loads a body mesh and prints what
// was found and fixed (counts, units, axes, bounding box, height, components, boundary loops, warnings).
#include "app/cli/commands.h"

#include "core/mesh/mesh_loader.h"
#include "core/util/error.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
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

int cmdBodyInfo(const stylevo::cli::Args& args) {
  using namespace stylevo::cli;
  if (hasFlag(args, "--help")) {
    std::cout << "usage: stylevo-cli body info FILE [--json] [--group NAME] [--remesh CM] [--units U]\n"
                 "  --json        print the report as JSON\n"
                 "  --group NAME  OBJ group to load (default: the largest sensible one)\n"
                 "  --remesh CM   remesh isotropically to this edge length in cm\n"
                 "  --units U     file unit: auto (default), none, m, dm, cm, mm, in\n";
    return 0;
  }
  const auto files = positionals(args, {"--group", "--remesh", "--units"});
  if (files.size() != 1) throw stylevo::Error("body info expects one FILE (see --help)");
  stylevo::LoadOptions opt;
  opt.group = option(args, "--group");
  opt.remeshEdge = optionDouble(args, "--remesh", 0.0);
  if (opt.remeshEdge < 0) throw stylevo::Error("option --remesh expects a positive edge length in cm");
  opt.units = stylevo::parseUnits(option(args, "--units", "auto"));
  const stylevo::LoadedBody loaded = stylevo::loadBody(files[0], opt);
  printBodyInfo(std::cout, loaded.body, loaded.report, hasFlag(args, "--json"));
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("body info", "load a body mesh and report counts, units, axes, height and what was fixed",
                    cmdBodyInfo);
