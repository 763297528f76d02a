#include "app/gui/evolution_state.h"

#include "core/design/exemplars.h"

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <thread>

namespace stylevo::gui {

EvolutionSettings::EvolutionSettings() {
  for (const ExemplarInfo& info : exemplarCatalogue()) exemplars.push_back(info.name);
  options.threads = defaultThreads();
}

int EvolutionSettings::defaultThreads() {
  const int hw = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, hw - 1);
}

bool EvolutionSettings::ticked(const std::string& exemplar) const {
  return std::find(exemplars.begin(), exemplars.end(), exemplar) != exemplars.end();
}

void EvolutionSettings::tick(const std::string& exemplar, bool on) {
  auto it = std::find(exemplars.begin(), exemplars.end(), exemplar);
  if (on && it == exemplars.end()) {
    // Keep catalogue order, so the same ticks make the same S^0.
    std::vector<std::string> ordered;
    for (const ExemplarInfo& info : exemplarCatalogue())
      if (info.name == exemplar || ticked(info.name)) ordered.push_back(info.name);
    exemplars = std::move(ordered);
  } else if (!on && it != exemplars.end()) {
    exemplars.erase(it);
  }
}

std::string defaultSessionDir() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[64];
  std::strftime(stamp, sizeof stamp, "session-%Y%m%d-%H%M%S", &local);
  const std::filesystem::path base = std::filesystem::path("stylevo-sessions") / stamp;
  std::filesystem::path dir = base;
  std::error_code ec;
  for (int k = 2; std::filesystem::exists(dir, ec); ++k) dir = base.string() + "-" + std::to_string(k);
  return dir.string();
}

std::shared_ptr<const Generation> EvolutionRun::generation(int g) const {
  for (const auto& gen : generations)
    if (gen->index == g) return gen;
  return nullptr;
}

} // namespace stylevo::gui
