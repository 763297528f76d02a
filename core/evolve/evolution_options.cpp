#include "core/evolve/evolution_options.h"

#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <thread>

namespace stylevo {

using nlohmann::json;

std::string schemeName(SelectionScheme s) {
  return s == SelectionScheme::Optimal ? "optimal" : "general";
}

SelectionScheme parseScheme(const std::string& text) {
  if (text == "optimal") return SelectionScheme::Optimal;
  if (text == "general") return SelectionScheme::General;
  throw Error("unknown selection scheme '" + text + "' (optimal or general)");
}

int EvolutionOptions::workerThreads() const {
  if (threads > 0) return threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

namespace {

void checkRange(const std::string& name, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    throw Error("evolution option " + name + " = " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]");
}

} // namespace

void validateOptions(const EvolutionOptions& o) {
  checkRange("population", o.population, 2, 1000);
  checkRange("offspring_factor", o.offspringFactor, 1, 100);
  checkRange("mutation_rate", o.mutationRate, 0.0, 1.0);
  checkRange("symmetrize_rate", o.symmetrizeRate, 0.0, 1.0);
  checkRange("best_fraction", o.bestFraction, 0.0, 1.0);
  // The general scheme keeps exemplarsKept of S^0 and fills at least one bin.
  checkRange("exemplars_kept", o.exemplarsKept, 0, o.scheme == SelectionScheme::General ? o.population - 1 : 1000);
  checkRange("crossover_attempts", o.crossoverAttempts, 1, 1000);
  checkRange("favourite_weight", o.favouriteWeight, 0.0, 1e6);
  checkRange("threads", o.threads, 0, 1024);
  checkRange("crossover.buffer_min", o.crossover.bufferMin, 0.0, 1000.0);
  checkRange("crossover.buffer_max", o.crossover.bufferMax, o.crossover.bufferMin, 1000.0);
  checkRange("crossover.max_panels", o.crossover.maxPanels, 1, 100000);
  checkRange("crossover.unselected_weight", o.crossover.unselectedWeight, 0.0, 1.0);
  checkRange("mutation.alpha_min", o.mutation.alphaMin, 0.0, 10.0);
  checkRange("mutation.alpha_max", o.mutation.alphaMax, o.mutation.alphaMin, 10.0);
  checkRange("mutation.two_panels_probability", o.mutation.twoPanelsProbability, 0.0, 1.0);
  checkRange("mutation.compactness_ratio", o.mutation.compactnessRatio, 1.0, 1000.0);
  checkRange("mutation.removal_fraction", o.mutation.removalFraction, 0.0, 1.0);
  checkRange("mutation.straighten_radius", o.mutation.straightenRadius, 0.0, 100.0);
}

json optionsToJson(const EvolutionOptions& o, bool includeThreads) {
  json j;
  j["population"] = o.population;
  j["offspring_factor"] = o.offspringFactor;
  j["mutation_rate"] = o.mutationRate;
  j["symmetrize_rate"] = o.symmetrizeRate;
  j["scheme"] = schemeName(o.scheme);
  j["best_fraction"] = o.bestFraction;
  j["exemplars_kept"] = o.exemplarsKept;
  j["crossover_attempts"] = o.crossoverAttempts;
  j["favourite_weight"] = o.favouriteWeight;
  if (includeThreads) j["threads"] = o.threads;
  j["crossover"] = {{"buffer_min", o.crossover.bufferMin},
                    {"buffer_max", o.crossover.bufferMax},
                    {"max_panels", o.crossover.maxPanels},
                    {"unselected_weight", o.crossover.unselectedWeight},
                    {"split_arms", o.crossover.splitArms}};
  j["mutation"] = {{"alpha_min", o.mutation.alphaMin},
                   {"alpha_max", o.mutation.alphaMax},
                   {"two_panels_probability", o.mutation.twoPanelsProbability},
                   {"compactness_ratio", o.mutation.compactnessRatio},
                   {"removal_fraction", o.mutation.removalFraction},
                   {"straighten_radius", o.mutation.straightenRadius},
                   {"erosion", o.mutation.erosion},
                   {"curve_removal", o.mutation.curveRemoval}};
  return j;
}

namespace {

// Reads the keys of one JSON object into fields; unknown keys and wrong types are InputErrors.
class ObjectReader {
public:
  ObjectReader(const json& j, std::string source, std::string prefix)
      : j_(j), source_(std::move(source)), prefix_(std::move(prefix)) {
    if (!j.is_object()) throw InputError(source_, (prefix_.empty() ? "options" : prefix_) + " must be an object");
  }
  void number(const char* key, double& out) {
    known_.push_back(key);
    if (!j_.contains(key)) return;
    const json& v = j_.at(key);
    if (!v.is_number()) throw InputError(source_, name(key) + " must be a number");
    out = v.get<double>();
    if (!std::isfinite(out)) throw InputError(source_, name(key) + " must be finite");
  }
  void integer(const char* key, int& out) {
    known_.push_back(key);
    if (!j_.contains(key)) return;
    const json& v = j_.at(key);
    if (!v.is_number_integer()) throw InputError(source_, name(key) + " must be an integer");
    const long long x = v.get<long long>();
    if (x < -1000000000LL || x > 1000000000LL) throw InputError(source_, name(key) + " is out of range");
    out = static_cast<int>(x);
  }
  void boolean(const char* key, bool& out) {
    known_.push_back(key);
    if (!j_.contains(key)) return;
    const json& v = j_.at(key);
    if (!v.is_boolean()) throw InputError(source_, name(key) + " must be true or false");
    out = v.get<bool>();
  }
  void text(const char* key, const std::function<void(const std::string&)>& set) {
    known_.push_back(key);
    if (!j_.contains(key)) return;
    const json& v = j_.at(key);
    if (!v.is_string()) throw InputError(source_, name(key) + " must be a string");
    try {
      set(v.get<std::string>());
    } catch (const Error& e) {
      throw InputError(source_, name(key) + ": " + e.what());
    }
  }
  const json* object(const char* key) {
    known_.push_back(key);
    return j_.contains(key) ? &j_.at(key) : nullptr;
  }
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (std::find(known_.begin(), known_.end(), it.key()) == known_.end())
        throw InputError(source_, "unknown option '" + name(it.key().c_str()) + "'");
  }

private:
  std::string name(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  const json& j_;
  std::string source_, prefix_;
  std::vector<std::string> known_;
};

} // namespace

EvolutionOptions optionsFromJson(const json& j, const std::string& source) {
  EvolutionOptions o;
  ObjectReader r(j, source, "");
  r.integer("population", o.population);
  r.integer("offspring_factor", o.offspringFactor);
  r.number("mutation_rate", o.mutationRate);
  r.number("symmetrize_rate", o.symmetrizeRate);
  r.text("scheme", [&](const std::string& s) { o.scheme = parseScheme(s); });
  r.number("best_fraction", o.bestFraction);
  r.integer("exemplars_kept", o.exemplarsKept);
  r.integer("crossover_attempts", o.crossoverAttempts);
  r.number("favourite_weight", o.favouriteWeight);
  r.integer("threads", o.threads);
  if (const json* c = r.object("crossover")) {
    ObjectReader rc(*c, source, "crossover");
    rc.number("buffer_min", o.crossover.bufferMin);
    rc.number("buffer_max", o.crossover.bufferMax);
    rc.integer("max_panels", o.crossover.maxPanels);
    rc.number("unselected_weight", o.crossover.unselectedWeight);
    rc.boolean("split_arms", o.crossover.splitArms);
    rc.finish();
  }
  if (const json* m = r.object("mutation")) {
    ObjectReader rm(*m, source, "mutation");
    rm.number("alpha_min", o.mutation.alphaMin);
    rm.number("alpha_max", o.mutation.alphaMax);
    rm.number("two_panels_probability", o.mutation.twoPanelsProbability);
    rm.number("compactness_ratio", o.mutation.compactnessRatio);
    rm.number("removal_fraction", o.mutation.removalFraction);
    rm.number("straighten_radius", o.mutation.straightenRadius);
    rm.boolean("erosion", o.mutation.erosion);
    rm.boolean("curve_removal", o.mutation.curveRemoval);
    rm.finish();
  }
  r.finish();
  try {
    validateOptions(o);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(source, e.what());
  }
  return o;
}

} // namespace stylevo
