// Strokes files and the default streamlines (core/streamlines strokes file API).
#include "app/gui/viewer.h"

namespace stylevo::gui {

void Viewer::openStrokes(const std::string& path) {
  message(path + ": strokes files are not supported by this build yet", true);
}

void Viewer::saveStrokes(const std::string& path) {
  message(path + ": strokes files are not supported by this build yet", true);
}

void Viewer::loadDefaultStrokes() {}

} // namespace stylevo::gui
