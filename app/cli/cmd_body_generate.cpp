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
#include <map>
#include <nlohmann/json.hpp>

namespace {

using stylevo::cli::Args;

int cmdBodyGenerate(const Args& args) {
  using namespace stylevo;
  auto app = cli::makeParser("body generate", "Generates a measured body from a preset and measurements. "
                                              "Measurements default to the preset's (male: 175 cm, female: 165 cm); "
                                              "girths are tape girths (cm), see core/anatomy/body_measurements.h.");
  std::string preset = "male", out, domainOut, domainName = "full_suit", landmarksOut;
  bool json = false;
  struct Flag {
    const char* name;
    double BodyMeasurements::*member;
  };
  const Flag flags[] = {{"--height", &BodyMeasurements::height},
                        {"--chest", &BodyMeasurements::chest},
                        {"--waist", &BodyMeasurements::waist},
                        {"--hip", &BodyMeasurements::hip},
                        {"--thigh", &BodyMeasurements::thigh},
                        {"--neck", &BodyMeasurements::neck},
                        {"--shoulder-width", &BodyMeasurements::shoulderWidth},
                        {"--arm-length", &BodyMeasurements::armLength},
                        {"--inseam", &BodyMeasurements::inseam}};
  std::vector<std::pair<double BodyMeasurements::*, double>> overrides;
  app->add_option("--preset", preset, "female or male")
      ->check(CLI::IsMember({"male", "female"}))
      ->capture_default_str();
  for (const Flag& f : flags)
    app->add_option_function<double>(
           f.name, [&overrides, m = f.member](double v) { overrides.emplace_back(m, v); }, "cm")
        ->check(CLI::PositiveNumber);
  app->add_option("-o,--output", out, "write the body as OBJ");
  app->add_option("--domain", domainName, "garment domain for --domain-out: full_suit, shorty, rash_guard, leggings")
      ->check(CLI::IsMember({"full_suit", "shorty", "rash_guard", "leggings"}))
      ->capture_default_str();
  app->add_option("--domain-out", domainOut, "write the garment domain as OBJ");
  app->add_option("--landmarks", landmarksOut, "write the landmarks JSON");
  app->add_flag("--json", json, "print JSON");
  if (const int rc = cli::parse(*app, args); rc >= 0) return rc;
  BodyMeasurements m = presetMeasurements(parsePreset(preset));
  for (const auto& [member, value] : overrides) m.*member = value;
  const GarmentKind kind = parseGarmentKind(domainName);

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
  if (json) {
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
