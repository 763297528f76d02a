// stylevo-cli: the headless front end of stylevo_core, for batch use and for tests.
#include "app/cli/commands.h"

#include "core/util/error.h"

#include <cstring>
#include <functional>
#include <iostream>
#include <map>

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
