// Strokes files and the default streamlines.
#include "app/gui/viewer.h"

#include "core/streamlines/default_streamlines.h"
#include "core/streamlines/strokes_io.h"

namespace stylevo::gui {

bool Viewer::openStrokes(const std::string& path) {
  if (!workspace_) return false;
  try {
    StrokeSet set = readStrokes(path, workspace_->surface());
    const size_t n = set.strokes.size();
    strokes_.replace(std::move(set));
    requestField();
    overlaysDirty_ = true;
    message(path + ": " + std::to_string(n) + " strokes", false);
    return true;
  } catch (const std::exception& e) {
    message(e.what(), true);
    return false;
  }
}

void Viewer::saveStrokes(const std::string& path) {
  if (!workspace_) return;
  try {
    writeStrokes(path, workspace_->surface(), strokes_.strokes());
    message("saved " + std::to_string(strokes_.count()) + " strokes to " + path, false);
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

void Viewer::loadDefaultStrokes() {
  if (!workspace_) return;
  if (!workspace_->domain()) {
    message("default streamlines need a garment domain: " + workspace_->domainError(), true);
    return;
  }
  try {
    // The stored assets/streamlines/default.json when it matches the domain, else rebuilt from the anatomy.
    StrokeSet set = loadDefaultStreamlines(*workspace_->domain());
    const size_t n = set.strokes.size();
    strokes_.replace(std::move(set));
    requestField();
    overlaysDirty_ = true;
    message("default streamlines: " + std::to_string(n) + " strokes", false);
  } catch (const std::exception& e) {
    message(std::string("default streamlines: ") + e.what(), true);
  }
}

} // namespace stylevo::gui
