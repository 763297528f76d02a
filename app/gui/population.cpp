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
