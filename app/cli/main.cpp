// stylevo-cli: the headless front end of stylevo_core, for batch use and for tests.
#include "app/cli/commands.h"

#include "core/util/error.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>

namespace stylevo::cli {

std::map<std::string, Command>& commandRegistry() {
  static std::map<std::string, Command> registry;
  return registry;
}

bool hasFlag(const Args& args, const std::string& flag) {
  for (const auto& a : args)
    if (a == flag) return true;
  return false;
}

std::string option(const Args& args, const std::string& name, const std::string& fallback) {
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == name) {
      if (i + 1 >= args.size()) throw Error("option " + name + " needs a value");
      return args[i + 1];
    }
  }
  return fallback;
}

double optionDouble(const Args& args, const std::string& name, double fallback) {
  const std::string v = option(args, name);
  if (v.empty()) return fallback;
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !std::isfinite(d))
    throw Error("option " + name + " expects a number, got '" + v + "'");
  return d;
}

int optionInt(const Args& args, const std::string& name, int fallback) {
  const double d = optionDouble(args, name, fallback);
  if (d != static_cast<int>(d)) throw Error("option " + name + " expects an integer");
  return static_cast<int>(d);
}

std::vector<std::string> positionals(const Args& args, const std::vector<std::string>& valueFlags) {
  std::vector<std::string> out;
  for (size_t i = 0; i < args.size(); ++i) {
    bool takesValue = false;
    for (const auto& f : valueFlags) takesValue = takesValue || args[i] == f;
    if (takesValue) {
      ++i;
      continue;
    }
    if (args[i].size() > 1 && args[i][0] == '-' && args[i][1] == '-') continue;
    out.push_back(args[i]);
  }
  return out;
}

} // namespace stylevo::cli

namespace {

void usage(std::ostream& os) {
  os << "usage: stylevo-cli <command> [args]   (stylevo-cli <command> --help for its options)\n"
        "commands:\n";
  for (const auto& [name, cmd] : stylevo::cli::commandRegistry())
    os << "  " << name << "\n      " << cmd.summary << "\n";
}

} // namespace

int main(int argc, char** argv) {
  using namespace stylevo::cli;
  const auto& commands = commandRegistry();
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  int consumed = 1;
  auto it = commands.end();
  if (argc >= 3) {
    it = commands.find(std::string(argv[1]) + " " + argv[2]);
    if (it != commands.end()) consumed = 2;
  }
  if (it == commands.end()) it = commands.find(argv[1]);
  if (it == commands.end()) {
    std::cerr << "stylevo-cli: unknown command '" << argv[1] << (argc >= 3 ? std::string(" ") + argv[2] : "") << "'\n";
    usage(std::cerr);
    return 2;
  }
  try {
    return it->second.run(Args(argv + 1 + consumed, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "stylevo-cli " << it->first << ": error: " << e.what() << "\n";
    return 1;
  }
}
