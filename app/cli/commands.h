#pragma once
// Sub-commands of stylevo-cli. Each command lives in its own app/cli/cmd_*.cpp and registers itself with
// STYLEVO_CLI_COMMAND(name, summary, function). A name may be two words ("body info"): main matches
// "argv[1] argv[2]" first, then "argv[1]". A command takes the arguments after its name and returns the exit
// code; errors from core propagate as exceptions and main prints them to stderr with exit code 1.
#include <functional>
#include <map>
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

#define STYLEVO_CLI_CONCAT_(a, b) a##b
#define STYLEVO_CLI_CONCAT(a, b) STYLEVO_CLI_CONCAT_(a, b)
#define STYLEVO_CLI_COMMAND(name, summary, fn)                                                                         \
  static const ::stylevo::cli::CommandRegistration STYLEVO_CLI_CONCAT(stylevoCliCommand_, __LINE__)(name, summary, fn)

// Small argument helpers shared by the commands.
bool hasFlag(const Args& args, const std::string& flag);
// Value after `--name`, or fallback when absent; throws when the flag is last.
std::string option(const Args& args, const std::string& name, const std::string& fallback = "");
double optionDouble(const Args& args, const std::string& name, double fallback);
int optionInt(const Args& args, const std::string& name, int fallback);
// Arguments that are neither flags nor flag values. `valueFlags` lists the flags that take a value.
std::vector<std::string> positionals(const Args& args, const std::vector<std::string>& valueFlags);

} // namespace stylevo::cli
