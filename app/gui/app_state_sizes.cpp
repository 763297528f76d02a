// AppState's size run: the open design on the generated body at every size of the size chart, side by side.
#include "app/gui/app_state.h"

#include "core/util/error.h"
#include "core/work/size_run.h"

#include <chrono>

namespace stylevo::gui {

void AppState::runSizes() {
  if (!workspace || !design || design->workspace != workspace) {
    message("size run: open a design on this body first", true);
    return;
  }
  if (workspace->source().kind != BodySource::Kind::Generated) {
    message("size run: sizes are generated bodies; this body was loaded from a file", true);
    return;
  }
  if (sizeChart.sizes.empty()) {
    message("size run: the size chart has no sizes", true);
    return;
  }
  jobs_.submit(
      "size-run", "Making the sizes ...",
      [this]() -> JobScheduler::Work {
        if (!workspace || !design || design->workspace != workspace) return {};
        return [this, ws = workspace, d = design->design,
                label = design->design.name.empty() ? design->path : design->design.name, strokeSet = strokes.strokes(),
                chart = sizeChart](const CancelToken& cancel) -> JobScheduler::Apply {
          auto run = std::make_shared<SizeRun>();
          run->base = ws;
          run->design = label;
          for (const SizeChart::Size& size : chart.sizes) {
            if (cancel.cancelled()) return {};
            const auto t0 = std::chrono::steady_clock::now();
            SizeRunEntry e;
            e.size = size;
            // Ambient occlusion is reused from the base body (same connectivity).
            BodySource source = sizedSource(ws->work(), size);
            e.workspace = Workspace::build(source, ws, true);
            const SizedDesign sized = carryToSize(ws->work(), e.workspace->workPtr(), d, strokeSet, size.name);
            e.fitness = sized.fitness;
            // The field and panels carryToSize made: not computed again.
            auto view = std::make_shared<DesignView>();
            view->workspace = e.workspace;
            view->path = size.name;
            view->design = sized.design;
            view->field = *sized.design.field;
            view->panels = sized.panels;
            e.view = std::move(view);
            e.pose = poseDisplayMesh(*ws, e.workspace->body().positions());
            e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            run->entries.push_back(std::move(e));
          }
          return [this, run] {
            if (run->base != workspace) return; // the body changed meanwhile
            sizeRun = std::move(*run);
            message("size run of " + sizeRun->design + ": " + std::to_string(sizeRun->entries.size()) + " sizes",
                    false);
          };
        };
      },
      JobScheduler::Running::Cancel, {"body"});
}

bool AppState::openSizeChart(const std::string& path) {
  try {
    sizeChart = readSizeChart(path);
  } catch (const std::exception& e) {
    message(e.what(), true);
    return false;
  }
  message("size chart " + path + ": " + std::to_string(sizeChart.sizes.size()) + " sizes", false);
  return true;
}

bool AppState::saveSizeChart(const std::string& path) {
  try {
    writeSizeChart(path, sizeChart);
  } catch (const std::exception& e) {
    message(e.what(), true);
    return false;
  }
  message("size chart saved to " + path, false);
  return true;
}

} // namespace stylevo::gui
