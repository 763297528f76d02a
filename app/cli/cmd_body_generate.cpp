// stylevo-cli body generate: a measured body from a preset and measurements, written as OBJ (atomically), with
// the requested and measured values printed.
#include "app/cli/commands.h"
#include "core/anatomy/anatomy.h"
#include "core/anatomy/anatomy_report.h"
#include "core/anatomy/body_generator.h"
#include "core/anatomy/garment_domain.h"
#include "core/mesh/mesh_loader.h"
#include "core/util/error.h"

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

namespace {

using stylevo::cli::Args;

void usage() {
  std::cout << "usage: stylevo-cli body generate [--preset female|male] [--height CM] [--chest CM] [--waist CM]\n"
               "         [--hip CM] [--thigh CM] [--neck CM] [--shoulder-width CM] [--arm-length CM] [--inseam CM]\n"
               "         [-o body.obj] [--domain full_suit|shorty|rash_guard|leggings --domain-out domain.obj]\n"
               "         [--landmarks landmarks.json] [--json]\n"
               "Measurements default to the preset's (male: 175 cm, female: 165 cm). Girths are tape girths (cm);\n"
               "see core/anatomy/body_measurements.h for where each is measured.\n";
}

int cmdBodyGenerate(const Args& args) {
  if (stylevo::cli::hasFlag(args, "--help") || stylevo::cli::hasFlag(args, "-h")) {
    usage();
    return 0;
  }
  using namespace stylevo;
  BodyMeasurements m = presetMeasurements(parsePreset(cli::option(args, "--preset", "male")));
  m.height = cli::optionDouble(args, "--height", m.height);
  m.chest = cli::optionDouble(args, "--chest", m.chest);
  m.waist = cli::optionDouble(args, "--waist", m.waist);
  m.hip = cli::optionDouble(args, "--hip", m.hip);
  m.thigh = cli::optionDouble(args, "--thigh", m.thigh);
  m.neck = cli::optionDouble(args, "--neck", m.neck);
  m.shoulderWidth = cli::optionDouble(args, "--shoulder-width", m.shoulderWidth);
  m.armLength = cli::optionDouble(args, "--arm-length", m.armLength);
  m.inseam = cli::optionDouble(args, "--inseam", m.inseam);
  const std::string out = cli::option(args, "-o", cli::option(args, "--output", ""));
  const std::string domainOut = cli::option(args, "--domain-out", "");
  const GarmentKind kind = parseGarmentKind(cli::option(args, "--domain", "full_suit"));
  const std::string landmarksOut = cli::option(args, "--landmarks", "");

  GeneratedBody g = BodyGenerator::shared().generate(m);
  if (!out.empty()) saveObj(g.body, out);
  if (!domainOut.empty()) saveObj(makeGarmentDomain(g.body, g.anatomy, kind).surface, domainOut);
  if (!landmarksOut.empty()) writeLandmarksJson(landmarksOut, g.anatomy.landmarks);

  const BodyMeasurements& r = g.measured;
  struct Row {
    const char* name;
    double want, got;
  };
  const Row rows[] = {{"height", m.height, r.height},
                      {"chest", m.chest, r.chest},
                      {"waist", m.waist, r.waist},
                      {"hip", m.hip, r.hip},
                      {"thigh", m.thigh, r.thigh},
                      {"neck", m.neck, r.neck},
                      {"shoulder_width", m.shoulderWidth, r.shoulderWidth},
                      {"arm_length", m.armLength, r.armLength},
                      {"inseam", m.inseam, r.inseam}};
  if (cli::hasFlag(args, "--json")) {
    nlohmann::json j;
    j["preset"] = presetName(m.preset);
    j["vertices"] = g.body.numVertices();
    j["faces"] = g.body.numFaces();
    j["fingerprint"] = g.body.fingerprint().hex();
    for (const Row& row : rows) j["requested"][row.name] = row.want, j["measured"][row.name] = row.got;
    if (!out.empty()) j["output"] = out;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << presetName(m.preset) << " body: " << g.body.numVertices() << " vertices, " << g.body.numFaces()
            << " faces, mean edge " << std::fixed << std::setprecision(2) << g.body.meanEdgeLength() << " cm\n";
  std::cout << std::left << std::setw(16) << "measurement" << std::right << std::setw(11) << "requested"
            << std::setw(11) << "measured" << std::setw(9) << "error"
            << "\n";
  for (const Row& row : rows)
    std::cout << std::left << std::setw(16) << row.name << std::right << std::setprecision(1) << std::setw(11)
              << row.want << std::setw(11) << row.got << std::setw(8) << 100.0 * (row.got - row.want) / row.want
              << "%\n";
  if (!out.empty()) std::cout << "wrote " << out << "\n";
  if (!domainOut.empty()) std::cout << "wrote " << domainOut << " (" << garmentKindName(kind) << ")\n";
  if (!landmarksOut.empty()) std::cout << "wrote " << landmarksOut << "\n";
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("body generate", "generate a measured body (OBJ) from a preset and measurements", cmdBodyGenerate);
