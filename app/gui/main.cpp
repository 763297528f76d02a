// stylevo: the desktop viewer (see app/gui/viewer.h). `stylevo --help` prints the command line.
#include "app/gui/app_options.h"
#include "app/gui/viewer.h"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  try {
    stylevo::gui::AppOptions options = stylevo::gui::parseAppOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (options.help) {
      std::cout << stylevo::gui::appUsage();
      return 0;
    }
    stylevo::gui::Viewer viewer(std::move(options));
    return viewer.run();
  } catch (const std::exception& e) {
    std::cerr << "stylevo: " << e.what() << "\n" << stylevo::gui::appUsage();
    return 1;
  }
}
