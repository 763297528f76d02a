#include "app/cli/commands.h"

#include "core/util/error.h"

#include <iostream>

namespace stylevo::cli {

std::map<std::string, Command>& commandRegistry() {
  static std::map<std::string, Command> registry;
  return registry;
}

std::unique_ptr<CLI::App> makeParser(const std::string& name, const std::string& description) {
  auto app = std::make_unique<CLI::App>(description, "stylevo-cli " + name);
  app->allow_extras(false);
  app->positionals_at_end(false);
  app->get_formatter()->column_width(34);
  return app;
}

int parse(CLI::App& app, const Args& args) {
  try {
    // CLI11 consumes the arguments from the back of the vector.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
    return -1;
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n\n" << app.help();
    return 2;
  }
}

namespace {

struct MeasurementFlag {
  const char* flag;
  const char* name;
  double BodyMeasurements::*member;
};

const MeasurementFlag kMeasurementFlags[] = {
    {"--height", "height", &BodyMeasurements::height},
    {"--chest", "chest", &BodyMeasurements::chest},
    {"--waist", "waist", &BodyMeasurements::waist},
    {"--hip", "hip", &BodyMeasurements::hip},
    {"--thigh", "thigh", &BodyMeasurements::thigh},
    {"--neck", "neck", &BodyMeasurements::neck},
    {"--shoulder-width", "shoulder_width", &BodyMeasurements::shoulderWidth},
    {"--arm-length", "arm_length", &BodyMeasurements::armLength},
    {"--inseam", "inseam", &BodyMeasurements::inseam},
};

} // namespace

void addSurfaceOptions(CLI::App& app, SurfaceArgs& a) {
  const std::string group = "Body (default: the generated male body, full suit)";
  app.add_option("--body", a.body, "body mesh file (OBJ, PLY, STL, OFF, glTF, GLB) instead of a generated body")
      ->group(group);
  app.add_option("--units", a.units, "unit of the mesh file: auto, none, m, dm, cm, mm, in")
      ->group(group)
      ->capture_default_str();
  app.add_option("--group", a.group, "OBJ group to load (default: the largest sensible one)")->group(group);
  app.add_option("--remesh", a.remesh, "remesh the loaded mesh isotropically to this edge length (cm)")
      ->group(group)
      ->check(CLI::NonNegativeNumber);
  app.add_option("--landmarks", a.landmarks, "landmarks JSON for a loaded body, instead of detecting them")
      ->group(group);
  app.add_option("--preset", a.preset, "generated body preset: male or female")
      ->group(group)
      ->check(CLI::IsMember({"male", "female"}));
  for (const MeasurementFlag& m : kMeasurementFlags) {
    app.add_option_function<double>(
           m.flag, [&a, name = std::string(m.name)](double v) { a.measurements[name] = v; },
           std::string("generated body: ") + m.name + " (cm)")
        ->group(group)
        ->check(CLI::PositiveNumber);
  }
  app.add_option("--garment", a.garment, "garment domain: full_suit, shorty, rash_guard, leggings")
      ->group(group)
      ->check(CLI::IsMember({"full_suit", "shorty", "rash_guard", "leggings"}))
      ->capture_default_str();
}

BodySource bodySource(const SurfaceArgs& a) {
  BodySource s;
  s.garment = parseGarmentKind(a.garment);
  if (!a.body.empty()) {
    if (!a.preset.empty() || !a.measurements.empty())
      throw Error("--body cannot be combined with --preset or body measurements");
    s.kind = BodySource::Kind::File;
    s.path = a.body;
    s.load.units = parseUnits(a.units);
    s.load.group = a.group;
    s.load.remeshEdge = a.remesh;
    s.landmarksPath = a.landmarks;
    return s;
  }
  if (!a.group.empty() || a.remesh > 0.0 || !a.landmarks.empty() || a.units != "auto")
    throw Error("--units, --group, --remesh and --landmarks apply to a --body mesh file only");
  s.kind = BodySource::Kind::Generated;
  s.measurements = presetMeasurements(a.preset.empty() ? BodyPreset::Male : parsePreset(a.preset));
  for (const MeasurementFlag& m : kMeasurementFlags) {
    const auto it = a.measurements.find(m.name);
    if (it != a.measurements.end()) s.measurements.*(m.member) = it->second;
  }
  validateMeasurements(s.measurements);
  return s;
}

std::shared_ptr<const WorkSurface> buildSurface(const SurfaceArgs& a, bool requireDomain) {
  std::shared_ptr<const WorkSurface> ws = WorkSurface::build(bodySource(a));
  if (requireDomain) ws->requireDomain();
  return ws;
}

} // namespace stylevo::cli
