#pragma once
// Sub-commands of stylevo-cli. Each command lives in its own app/cli/cmd_*.cpp and registers itself with
// STYLEVO_CLI_COMMAND(name, summary, function). A name may be two words ("body info"): main matches
// "argv[1] argv[2]" first, then "argv[1]". A command takes the arguments after its name and returns the exit
// code; errors from core propagate as exceptions and main prints them to stderr with exit code 1.
//
// Every command parses its arguments with CLI11 through cli::parse: an unknown or misspelt flag, a missing value or a
// value of the wrong type prints the error and the command's usage to stderr and exits 2; --help prints the usage and
// exits 0. Commands that work on a body take the same body options (addSurfaceOptions): the default body, a preset
// with measurements, or a mesh file, and the garment domain, all built through one WorkSurface.
#include "core/work/work_surface.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace stylevo::cli {

using Args = std::vector<std::string>;
using CommandFn = std::function<int(const Args&)>;

struct Command {
  std::string summary;
  CommandFn run;
};

// Filled during static initialisation by STYLEVO_CLI_COMMAND, read-only afterwards.
std::map<std::string, Command>& commandRegistry();

struct CommandRegistration {
  CommandRegistration(const std::string& name, const std::string& summary, CommandFn fn) {
    commandRegistry()[name] = Command{summary, std::move(fn)};
  }
};

// __COUNTER__, not __LINE__: stylevo-cli is a unity build, and two commands registered on the same line of their
// files would collide.
#define STYLEVO_CLI_CONCAT_(a, b) a##b
#define STYLEVO_CLI_CONCAT(a, b) STYLEVO_CLI_CONCAT_(a, b)
#define STYLEVO_CLI_COMMAND(name, summary, fn)                                                                         \
  static const ::stylevo::cli::CommandRegistration STYLEVO_CLI_CONCAT(stylevoCliCommand_, __COUNTER__)(name, summary,  \
                                                                                                       fn)

// A CLI11 parser for the command `name` ("convert", "body info").
std::unique_ptr<CLI::App> makeParser(const std::string& name, const std::string& description);
// Parses args into app. Returns -1 when the command should go on, else its exit code: 0 after printing --help to
// stdout, 2 after printing the parse error and the usage to stderr.
int parse(CLI::App& app, const Args& args);

// The body a command works on: --body FILE (with --units, --group, --remesh, --landmarks) or --preset male|female with
// measurement overrides (--height, --chest, ...), and --garment. Nothing given: the default body, full suit.
struct SurfaceArgs {
  std::string body; // mesh file
  std::string units = "auto";
  std::string group;
  double remesh = 0.0;                        // cm; 0: remesh to 1 cm only when the mean edge is outside 0.7-1.4 cm
  bool keepMesh = false;                      // keep the loaded mesh as it is
  std::string landmarks;                      // landmarks JSON for a loaded body
  std::string preset;                         // "" = male
  std::map<std::string, double> measurements; // name -> cm, only those given
  std::string garment = "full_suit";
};
void addSurfaceOptions(CLI::App& app, SurfaceArgs& args);
// Throws Error for contradictory options (--body with --preset or measurements) or bad values.
BodySource bodySource(const SurfaceArgs& args);
// The work surface of the options; with requireDomain (the default) a body without a garment domain is an error
// naming the body and why.
std::shared_ptr<const WorkSurface> buildSurface(const SurfaceArgs& args, bool requireDomain = true);

} // namespace stylevo::cli
