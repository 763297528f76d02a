// stylevo-cli crossover A B --seed S -o C.json [--parts A_LIST/B_LIST] [--buffer CM] [--split-arms] [--fine]:
// the crossover operator (paper §4.1) of two designs on the default body's garment domain. Prints what was chosen,
// F (Eq. 2, against the default streamlines) and panels of A, B and the child, and the time of each stage; writes
// the child to -o. A rejected child (no buffers, empty, more than 50 panels) is reported with exit code 3 and no
// file. Unknown options are errors (exit code 2).
//
// --parts fixes the selection instead of drawing it: the parts or regions from A, a slash, those from B, each list
// joined by '+' (parts: upper_body, arms, legs, left_arm, right_arm, left_leg, right_leg; regions: chest,
// left_thigh, ...); regions in neither list get w = 0.5. --buffer fixes the buffer width (cm, default random
// 5-15 cm per part). --fine solves the bounded biharmonic problem on the full domain instead of its coarse copy.
#include "app/cli/commands.h"

#include "core/design/design_io.h"
#include "core/evolve/crossover.h"
#include "core/util/error.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>

namespace {

using namespace stylevo;

// "upper_body+left_thigh" -> its level-3 regions.
std::vector<Region> parseRegionList(const std::string& list) {
  std::vector<Region> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t end = std::min(list.find('+', start), list.size());
    const std::string name = list.substr(start, end - start);
    start = end + 1;
    if (name.empty()) continue;
    std::vector<RegionGroup> groups;
    if (name == "upper_body")
      groups = {RegionGroup::UpperBody};
    else if (name == "arms")
      groups = {RegionGroup::LeftArm, RegionGroup::RightArm};
    else if (name == "legs")
      groups = {RegionGroup::LeftLeg, RegionGroup::RightLeg};
    else if (name == "left_arm")
      groups = {RegionGroup::LeftArm};
    else if (name == "right_arm")
      groups = {RegionGroup::RightArm};
    else if (name == "left_leg")
      groups = {RegionGroup::LeftLeg};
    else if (name == "right_leg")
      groups = {RegionGroup::RightLeg};
    if (groups.empty()) {
      out.push_back(regionFromName(name)); // throws Error for an unknown name
      continue;
    }
    for (int r = 0; r < kRegionCount; ++r)
      if (std::find(groups.begin(), groups.end(), level2(Region(r))) != groups.end()) out.push_back(Region(r));
  }
  return out;
}

int cmdCrossover(const cli::Args& args) {
  CLI::App app("the crossover operator (paper §4.1) of two designs on the default body's garment domain",
               "stylevo-cli crossover");
  std::string fileA, fileB, out, parts;
  std::uint64_t seed = 0;
  double buffer = 0.0;
  bool splitArms = false, fine = false;
  app.add_option("A", fileA, "first parent design (w = 0)")->required();
  app.add_option("B", fileB, "second parent design (w = 1)")->required();
  app.add_option("--seed", seed, "random seed (default 0)");
  app.add_option("-o,--output", out, "write the child design here");
  app.add_option("--parts", parts, "fixed selection A_LIST/B_LIST, e.g. upper_body/legs or chest+arms/legs");
  app.add_option("--buffer", buffer, "buffer width in cm (default: random in [5, 15] per part)");
  app.add_flag("--split-arms", splitArms, "level 2 with each arm and leg its own part");
  app.add_flag("--fine", fine, "solve the bounded biharmonic problem on the full domain (slower)");
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "crossover: " << e.what() << " (see stylevo-cli crossover --help)\n";
    return 2;
  }
  if (buffer < 0.0) {
    std::cerr << "crossover: --buffer must be positive\n";
    return 2;
  }

  // A fixed selection is checked before the body is built.
  std::optional<CrossoverSelection> selection;
  if (!parts.empty()) {
    const size_t slash = parts.find('/');
    if (slash == std::string::npos) {
      std::cerr << "crossover: --parts expects A_LIST/B_LIST, got '" << parts << "'\n";
      return 2;
    }
    selection.emplace();
    selection->fromA = parseRegionList(parts.substr(0, slash));
    selection->fromB = parseRegionList(parts.substr(slash + 1));
    selection->bufferWidth = buffer;
  }

  const std::shared_ptr<const WorkSurface> ws = WorkSurface::build(BodySource::defaultBody());
  const Body& surface = ws->surface();
  const Design a = readDesign(fileA, surface), b = readDesign(fileB, surface);
  CrossoverOptions options;
  options.splitArms = splitArms;
  if (!fine) options.support = std::make_shared<const CrossoverSupport>(*ws);
  Rng rng(seed);
  OperatorResult r;
  if (!selection) {
    if (buffer > 0.0) options.bufferMin = options.bufferMax = buffer;
    r = crossover(*ws, a, b, rng, options);
  } else {
    r = crossover(*ws, a, b, *selection, rng, options);
  }

  const DirectionField field = ws->solveField(ws->defaultStrokes());
  auto report = [&](const char* label, const std::string& file, const CurveNetwork& curves, int panels) {
    std::printf("%s %s: F %.4f, %d panels, %d curves, %.1f cm of curves\n", label, file.c_str(),
                ws->score(field, curves).F, panels, curves.numCurves(), curves.totalLength(surface));
  };
  report("A", fileA, a.curves, computePanels(surface, ws->fieldOf(a)).count());
  report("B", fileB, b.curves, computePanels(surface, ws->fieldOf(b)).count());
  std::printf("chosen: %s (seed %llu, %s blend)\n", r.description.c_str(), static_cast<unsigned long long>(seed),
              fine ? "fine" : "coarse");
  std::string stages;
  for (const OperatorStage& s : r.stages) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%s %.1f ms", stages.empty() ? "" : ", ", s.name.c_str(), 1000.0 * s.seconds);
    stages += buf;
  }
  std::printf("stages: %s; %d active-set iterations\n", stages.c_str(), r.activeSetIterations);
  if (!r.ok()) {
    std::printf("rejected: %s\n", r.rejection.c_str());
    return 3;
  }
  report("child", out.empty() ? "(not written)" : out, r.design->curves, r.panels);
  if (!out.empty()) {
    Design c = *r.design;
    const size_t s = out.find_last_of('/');
    std::string stem = out.substr(s == std::string::npos ? 0 : s + 1);
    if (stem.size() > 5 && stem.compare(stem.size() - 5, 5, ".json") == 0) stem.resize(stem.size() - 5);
    c.name = stem;
    writeDesign(out, c, surface);
  }
  return 0;
}

} // namespace

STYLEVO_CLI_COMMAND("crossover", "crossover of two designs (paper §4.1): prints the choices, F and panels",
                    cmdCrossover);
