#include "core/evolve/generation.h"

#include "core/evolve/diversity.h"
#include "core/util/error.h"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace stylevo {

std::string offspringId(int generation, int offspring) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "g%04d-k%03d", generation, offspring);
  return buf;
}

bool Steering::isFavourite(const std::string& id) const {
  return std::find(favourites.begin(), favourites.end(), id) != favourites.end();
}

bool Steering::isBanned(const std::string& id) const {
  return std::find(bans.begin(), bans.end(), id) != bans.end();
}

std::string originName(Origin o) {
  switch (o) {
  case Origin::Offspring:
    return "offspring";
  case Origin::Favourite:
    return "favourite";
  case Origin::Exemplar:
    return "exemplar";
  }
  return "offspring";
}

Origin parseOrigin(const std::string& text) {
  if (text == "offspring") return Origin::Offspring;
  if (text == "favourite") return Origin::Favourite;
  if (text == "exemplar") return Origin::Exemplar;
  throw Error("unknown origin '" + text + "'");
}

std::vector<std::string> Generation::ids() const {
  std::vector<std::string> out;
  for (const Design& d : designs) out.push_back(d.name);
  return out;
}

int Generation::find(const std::string& id) const {
  for (size_t i = 0; i < designs.size(); ++i)
    if (designs[i].name == id) return static_cast<int>(i);
  return -1;
}

int Generation::crossoverRejections() const {
  int r = 0;
  for (const Candidate& c : candidates) r += c.produced ? c.attempts - 1 : c.attempts;
  return r;
}

int Generation::exhausted() const {
  int r = 0;
  for (const Candidate& c : candidates) r += c.produced ? 0 : 1;
  return r;
}

void fillFitnessStats(GenerationStats& s, const std::vector<Design>& designs) {
  if (designs.empty()) return;
  s.bestF = -std::numeric_limits<double>::infinity();
  s.worstF = std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (const Design& d : designs) {
    const double f = d.fitness.value_or(0.0);
    s.bestF = std::max(s.bestF, f);
    s.worstF = std::min(s.worstF, f);
    sum += f;
  }
  s.meanF = sum / static_cast<double>(designs.size());
}

GenerationStats computeStats(const Body& surface, const std::vector<Design>& designs, const std::vector<int>& panels) {
  GenerationStats s;
  if (designs.empty()) return s;
  fillFitnessStats(s, designs);
  std::vector<const CurveNetwork*> curves;
  for (const Design& d : designs) curves.push_back(&d.curves);
  if (!panels.empty()) {
    s.minPanels = *std::min_element(panels.begin(), panels.end());
    s.maxPanels = *std::max_element(panels.begin(), panels.end());
  }
  s.distinctPanelCounts = distinctCount(panels);
  s.diversity = meanPairwiseDistance(surface, curves);
  return s;
}

} // namespace stylevo
