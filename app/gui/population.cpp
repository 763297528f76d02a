#include "app/gui/population.h"

#include "core/design/exemplars.h"

namespace stylevo::gui {

Population exemplarPopulation(std::shared_ptr<const Workspace> ws, const DirectionField* field,
                              std::vector<std::string>* errors) {
  Population p;
  p.workspace = ws;
  p.title = "exemplars (S^0)";
  for (const ExemplarInfo& info : exemplarCatalogue()) {
    try {
      auto view = std::make_shared<DesignView>(prepareExemplar(ws, info.name));
      PopulationEntry e;
      e.label = info.name;
      if (field) e.fitness = ws->work().score(*field, view->design.curves);
      e.view = std::move(view);
      p.entries.push_back(std::move(e));
    } catch (const std::exception& ex) {
      if (errors) errors->push_back(info.name + ": " + ex.what());
    }
  }
  return p;
}

Population generationPopulation(std::shared_ptr<const Workspace> ws, std::shared_ptr<const Generation> generation,
                                const DirectionField& field, const std::atomic<bool>* cancel) {
  Population p;
  p.workspace = ws;
  p.generation = generation->index;
  p.title = generation->index == 0 ? "exemplars (S^0)" : "generation " + std::to_string(generation->index);
  p.source = generation;
  for (size_t i = 0; i < generation->designs.size(); ++i) {
    if (cancel && cancel->load(std::memory_order_relaxed)) break;
    p.entries.push_back(generationEntry(ws, *generation, static_cast<int>(i), field));
  }
  return p;
}

PopulationEntry generationEntry(std::shared_ptr<const Workspace> ws, const Generation& generation, int k,
                                const DirectionField& field) {
  const Design& d = generation.designs.at(k);
  PopulationEntry e;
  e.label = d.name;
  e.origin = k < static_cast<int>(generation.origins.size()) ? generation.origins[k] : Origin::Offspring;
  e.view = std::make_shared<DesignView>(finishDesign(ws, d, d.name));
  e.fitness = ws->work().score(field, d.curves);
  return e;
}

int Population::find(const std::string& label) const {
  for (size_t i = 0; i < entries.size(); ++i)
    if (entries[i].label == label) return static_cast<int>(i);
  return -1;
}

void rescore(Population& population, const DirectionField& field) {
  for (PopulationEntry& e : population.entries) {
    try {
      e.fitness = population.workspace->work().score(field, e.view->design.curves);
    } catch (const std::exception&) {
      e.fitness.reset();
    }
  }
}

} // namespace stylevo::gui
