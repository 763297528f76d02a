#pragma once
// Sub-commands of stylevo-cli. Each takes the arguments after its name and returns the exit code; errors from
// core propagate as exceptions and main prints them to stderr.
#include <string>
#include <vector>

namespace stylevo::cli {

using Args = std::vector<std::string>;

int cmdBody(const Args& args);  // body info | body generate      (cmd_body.cpp)

// Small argument helpers shared by the commands.
bool hasFlag(const Args& args, const std::string& flag);
// Value after `--name`, or fallback when absent; throws when the flag is last.
std::string option(const Args& args, const std::string& name, const std::string& fallback = "");
double optionDouble(const Args& args, const std::string& name, double fallback);
// Arguments that are neither flags nor flag values. `valueFlags` lists the flags that take a value.
std::vector<std::string> positionals(const Args& args, const std::vector<std::string>& valueFlags);

} // namespace stylevo::cli
