#pragma once
// What the GUI tests share: running the app under Xvfb with its output in a log, reading the log, and the colour
// classes they count in screenshots (panel pastels, the design curves' crimson).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace stylevo::test {

// The shell command `stylevo ARGS > LOG 2>&1` under xvfb-run on a SCREEN (WxHxD) display. In ASan builds the app runs
// with tests/sanitizer/keep_loaded.cpp preloaded (STYLEVO_APP_PRELOAD; see there why).
inline std::string appCommand(const std::string& args, const std::string& log, const char* screen = "1280x800x24") {
  std::string app = STYLEVO_APP_PATH;
#ifdef STYLEVO_APP_PRELOAD
  // The preloaded object comes before the ASan runtime: verify_asan_link_order=0, added to the caller's options.
  const char* asan = std::getenv("ASAN_OPTIONS");
  app = std::string("env LD_PRELOAD=") + STYLEVO_APP_PRELOAD +
        " ASAN_OPTIONS=" + (asan && *asan ? std::string(asan) + ":" : "") + "verify_asan_link_order=0 " + app;
#endif
  return std::string("xvfb-run -a -s \"-screen 0 ") + screen + "\" " + app + " " + args + " > " + log + " 2>&1";
}

// appCommand run; the app's exit code (-1 when it did not exit).
inline int runApp(const std::string& args, const std::string& log, const char* screen = "1920x1200x24") {
  const int rc = std::system(appCommand(args, log, screen).c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// The app's log lines "cell K: x0 y0 x1 y1 NAME F=F panels=P [origin=O]" (a grid cell in screen pixels), in order.
struct GridCell {
  int x0, y0, x1, y1;
  std::string name;
  double F;
  int panels;
  std::string origin; // empty when the log gives none
};

inline std::vector<GridCell> parseGridCells(const std::string& log) {
  std::vector<GridCell> cells;
  const std::regex re(R"(cell \d+: (\d+) (\d+) (\d+) (\d+) (\S+) F=(-?[0-9.]+) panels=(\d+)(?: origin=(\S+))?)");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), re); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    cells.push_back({std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]), m[5], std::stod(m[6]),
                     std::stoi(m[7]), m[8].matched ? m[8].str() : std::string()});
  }
  return cells;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A soft panel colour: saturated enough and not the skin's orange hue (skin is ~23 degrees).
inline bool isPanelColor(const unsigned char* p) {
  const int mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
  if (mx < 70 || mx - mn < 0.18 * mx) return false;
  double h = 0;
  const double d = mx - mn;
  if (mx == p[0])
    h = 60.0 * std::fmod((p[1] - p[2]) / d + 6.0, 6.0);
  else if (mx == p[1])
    h = 60.0 * ((p[2] - p[0]) / d + 2.0);
  else
    h = 60.0 * ((p[0] - p[1]) / d + 4.0);
  return h < 5.0 || h > 40.0;
}

// The design curves' crimson (204, 13, 41), drawn thin in thumbnails (anti-aliased).
inline bool isCurveColor(const unsigned char* p) {
  return p[0] > 140 && p[1] < 80 && p[2] < 100 && p[0] - p[1] > 90;
}

} // namespace stylevo::test
