// stylevo-cli version: prints the program version.
#include "app/cli/commands.h"

#include <iostream>

namespace {

int cmdVersion(const stylevo::cli::Args& args) {
  auto app = stylevo::cli::makeParser("version", "Prints the program version.");
  if (const int rc = stylevo::cli::parse(*app, args); rc >= 0) return rc;
  std::cout << "stylevo 0.1\n";
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("version", "print the version", cmdVersion);
