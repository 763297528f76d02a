// stylevo-cli: the headless front end of stylevo_core, for batch use and for tests.
#include "app/cli/commands.h"

#include "core/util/error.h"

#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>

namespace stylevo::cli {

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
  os << "usage: stylevo-cli <command> [args]\n"
        "commands:\n"
        "  body info [FILE|--default] [--json] [--group NAME] [--remesh CM]   what a body file holds\n";
}

} // namespace

int main(int argc, char** argv) {
  using namespace stylevo::cli;
  const std::map<std::string, std::function<int(const Args&)>> commands = {
      {"body", cmdBody},
  };
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  const auto it = commands.find(argv[1]);
  if (it == commands.end()) {
    std::cerr << "stylevo-cli: unknown command '" << argv[1] << "'\n";
    usage(std::cerr);
    return 2;
  }
  try {
    return it->second(Args(argv + 2, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "stylevo-cli " << argv[1] << ": error: " << e.what() << "\n";
    return 1;
  }
}
