#include "app/gui/app_options.h"

#include "core/anatomy/size_chart.h"
#include "core/util/error.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace stylevo::gui {

render::ViewPreset parseView(const std::string& text) {
  if (text == "front") return render::ViewPreset::Front;
  if (text == "back") return render::ViewPreset::Back;
  if (text == "side") return render::ViewPreset::Side;
  if (text == "top") return render::ViewPreset::Top;
  throw Error("--view: unknown view '" + text + "' (front, back, side, top)");
}

double BodyMeasurements::*measurementMember(const std::string& name) {
  for (const MeasurementName& n : measurementNames())
    if (name == n.name) return n.member;
  throw Error("--measure: unknown measurement '" + name +
              "' (height, chest, waist, hip, thigh, neck, shoulder_width, arm_length, inseam)");
}

std::string appUsage() {
  return "usage: stylevo [--body FILE | --sphere] [--preset male|female] [--garment full_suit|shorty|rash_guard|"
         "leggings]\n"
         "               [--streamlines FILE] [--design FILE | --exemplar NAME] [--no-default-streamlines]\n"
         "               [--no-default-design]\n"
         "               [--screenshot OUT.png [--view front|back|side|top] [--size WxH] [--with-ui] [--wireframe] "
         "[--crosses]\n"
         "                [--color domain|panels|field] [--sketch x,y,x,y,... (repeatable)]\n"
         "                [--draw x,y,x,y,... (repeatable: one curve each) [--draw-empty] [--save-drawn FILE]]\n"
         "                [--size-run]\n"
         "                [--measure name=value[,name=value...] (repeatable) [--measure-rebuild]]\n"
         "                [--click-cell N (repeatable)] [--operator mutate|symmetrise|crossover:EXEMPLAR "
         "(repeatable)]\n"
         "                [--seed N] [--star N (repeatable)] [--evolve-bench]] [--grid] [--design-space]\n"
         "                [--contact-sheet OUT.png] [--show-generation G] [--pin-cell N]\n"
         "               [--session DIR] [--evolve G [--population N] [--scheme optimal|general] [--threads T]]\n"
         "               [--pattern-view [--hover-piece N] [--hover-body X,Y]]\n"
         "               [--landmarks FILE] [--place-landmark NAME=X,Y,Z (repeatable)] [--detect-again]\n"
         "               [--save-landmarks OUT]\n";
}

namespace {

// "x,y,x,y,..." image pixels; throws Error naming the flag for anything else.
std::vector<float> pixelList(const std::string& flag, const std::string& text) {
  std::vector<float> xy;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    try {
      size_t used = 0;
      xy.push_back(std::stof(text.substr(start, end - start), &used));
      if (used != end - start) throw std::invalid_argument("tail");
    } catch (const std::exception&) {
      throw Error(flag + ": '" + text + "' is not a comma-separated list of pixel coordinates");
    }
    start = end + 1;
  }
  if (xy.empty() || xy.size() % 2 != 0) throw Error(flag + ": '" + text + "' is not a list of x,y points");
  return xy;
}

} // namespace

AppOptions parseAppOptions(const std::vector<std::string>& args) {
  AppOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto integer = [&a](const std::string& v, long lo, long hi, const char* what) {
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != 0 || n < lo || n > hi) throw Error(a + ": '" + v + "' is not " + what);
      return static_cast<int>(n);
    };
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw Error(a + ": missing value");
      return args[++i];
    };
    if (a == "--body")
      o.bodyPath = value();
    else if (a == "--landmarks")
      o.landmarksPath = value();
    else if (a == "--save-landmarks")
      o.saveLandmarksPath = value();
    else if (a == "--detect-again")
      o.detectAgain = true;
    else if (a == "--place-landmark") {
      const std::string& text = value();
      const size_t eq = text.find('=');
      Eigen::Vector3d p;
      const bool ok = eq != std::string::npos && eq > 0 &&
                      std::sscanf(text.c_str() + eq + 1, "%lf,%lf,%lf", &p.x(), &p.y(), &p.z()) == 3;
      if (!ok) throw Error("--place-landmark: '" + text + "' is not NAME=X,Y,Z (body cm)");
      const std::string name = text.substr(0, eq);
      landmarkIndex(name); // throws Error naming an unknown landmark
      o.placeLandmarks.emplace_back(name, p);
    } else if (a == "--sphere")
      o.sphere = true;
    else if (a == "--preset")
      o.preset = value();
    else if (a == "--garment")
      o.garment = value();
    else if (a == "--streamlines")
      o.streamlinesPath = value();
    else if (a == "--design")
      o.designPath = value();
    else if (a == "--exemplar")
      o.exemplar = value();
    else if (a == "--no-default-streamlines")
      o.defaultStreamlines = false;
    else if (a == "--no-default-design")
      o.defaultDesign = false;
    else if (a == "--screenshot")
      o.screenshotPath = value();
    else if (a == "--view")
      o.view = parseView(value());
    else if (a == "--with-ui")
      o.withUi = true;
    else if (a == "--grid")
      o.grid = true;
    else if (a == "--operator") {
      const std::string& v = value();
      if (v != "mutate" && v != "symmetrise" && v.rfind("crossover:", 0) != 0)
        throw Error("--operator: '" + v + "' is not mutate, symmetrise or crossover:EXEMPLAR");
      o.operators.push_back(v);
    } else if (a == "--seed") {
      const std::string& v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != 0 || n < 0 || n > 2147483647L) throw Error("--seed: '" + v + "' is not a seed");
      o.seed = static_cast<int>(n);
    } else if (a == "--click-cell") {
      o.clickCells.push_back(integer(value(), 0, 100000, "a cell index (0, 1, ...)"));
    } else if (a == "--pin-cell") {
      o.pinCell = integer(value(), 0, 100000, "a cell index (0, 1, ...)");
    } else if (a == "--star") {
      o.starCells.push_back(integer(value(), 0, 100000, "a cell index (0, 1, ...)"));
    } else if (a == "--session") {
      o.sessionPath = value();
    } else if (a == "--evolve") {
      o.evolveGenerations = integer(value(), 0, 100000, "a generation count");
    } else if (a == "--population") {
      o.population = integer(value(), 2, 1000, "a population size (2..1000)");
    } else if (a == "--threads") {
      o.threads = integer(value(), 0, 1024, "a thread count (0 = all hardware threads)");
    } else if (a == "--scheme") {
      o.scheme = value();
      if (o.scheme != "optimal" && o.scheme != "general")
        throw Error("--scheme: '" + o.scheme + "' is not optimal or general");
    } else if (a == "--show-generation") {
      o.showGeneration = integer(value(), 0, 100000, "a generation index");
    } else if (a == "--contact-sheet") {
      o.contactSheetPath = value();
    } else if (a == "--design-space") {
      o.designSpace = true;
    } else if (a == "--pattern-view") {
      o.patternView = true;
    } else if (a == "--hover-piece") {
      o.hoverPiece = integer(value(), 0, 100000, "a piece index (0, 1, ...)");
    } else if (a == "--hover-body") {
      const std::string& v = value();
      float x = 0, y = 0;
      char tail = 0;
      if (std::sscanf(v.c_str(), "%f,%f%c", &x, &y, &tail) != 2) throw Error("--hover-body: '" + v + "' is not X,Y");
      o.hoverBody = {x, y};
    } else if (a == "--evolve-bench") {
      o.evolveBench = true;
    } else if (a == "--wireframe")
      o.wireframe = true;
    else if (a == "--crosses")
      o.crosses = true;
    else if (a == "--color") {
      const std::string& c = value();
      if (c == "domain")
        o.coloring = SurfaceColoring::Domain;
      else if (c == "panels")
        o.coloring = SurfaceColoring::Panels;
      else if (c == "field")
        o.coloring = SurfaceColoring::DesignField;
      else
        throw Error("--color: unknown colouring '" + c + "' (domain, panels, field)");
    } else if (a == "--size") {
      const std::string& s = value();
      int w = 0, h = 0;
      char tail = 0;
      if (std::sscanf(s.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 64 || h < 64 || w > 8192 || h > 8192)
        throw Error("--size: '" + s + "' is not WIDTHxHEIGHT with sides in 64..8192");
      o.width = w;
      o.height = h;
    } else if (a == "--sketch") {
      const std::string& text = value();
      std::vector<float> xy = pixelList("--sketch", text);
      if (xy.size() < 4) throw Error("--sketch: '" + text + "' needs at least two x,y points");
      o.sketches.push_back(std::move(xy));
    } else if (a == "--draw") {
      o.drawClicks.push_back(pixelList("--draw", value()));
    } else if (a == "--draw-empty") {
      o.drawEmpty = true;
    } else if (a == "--save-drawn") {
      o.saveDrawnPath = value();
    } else if (a == "--size-run") {
      o.sizeRun = true;
    } else if (a == "--measure") {
      const std::string& text = value();
      o.measures.emplace_back();
      size_t start = 0;
      while (start <= text.size()) {
        size_t end = text.find(',', start);
        if (end == std::string::npos) end = text.size();
        const std::string item = text.substr(start, end - start);
        const size_t eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
          throw Error("--measure: '" + item + "' is not name=value (e.g. chest=120)");
        const std::string name = item.substr(0, eq);
        measurementMember(name); // throws for an unknown name
        double v = 0.0;
        try {
          size_t used = 0;
          v = std::stod(item.substr(eq + 1), &used);
          if (used != item.size() - eq - 1) throw std::invalid_argument("tail");
        } catch (const std::exception&) {
          throw Error("--measure: '" + item + "' does not give a number of centimetres");
        }
        o.measures.back().emplace_back(name, v);
        start = end + 1;
      }
    } else if (a == "--measure-rebuild")
      o.measureRebuild = true;
    else if (a == "--help" || a == "-h")
      o.help = true;
    else
      throw Error("unknown argument '" + a + "'");
  }
  if (o.evolveBench && (o.evolveGenerations <= 0 || o.screenshotPath.empty()))
    throw Error("--evolve-bench: needs --evolve G and --screenshot (it measures the frames of a headless run)");
  if (!o.contactSheetPath.empty() && o.screenshotPath.empty())
    throw Error("--contact-sheet: written with a --screenshot (of the grid shown then)");
  if (!o.starCells.empty() && o.screenshotPath.empty()) throw Error("--star: replays clicks for a --screenshot");
  if ((o.hoverPiece >= 0 || !o.hoverBody.empty()) && (o.screenshotPath.empty() || !o.patternView))
    throw Error("--hover-piece / --hover-body: hover for a --screenshot with --pattern-view");
  if ((!o.drawClicks.empty() || o.drawEmpty || !o.saveDrawnPath.empty()) && o.screenshotPath.empty())
    throw Error("--draw / --draw-empty / --save-drawn: replay the drawing tool for a --screenshot");
  if (o.sizeRun && o.screenshotPath.empty()) throw Error("--size-run: shown in a --screenshot (with --with-ui)");
  if (!o.saveDrawnPath.empty() && o.drawClicks.empty()) throw Error("--save-drawn: needs the --draw clicks to save");
  return o;
}

} // namespace stylevo::gui
