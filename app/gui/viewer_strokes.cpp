// Strokes files and the default streamlines.
#include "app/gui/viewer.h"

#include "core/streamlines/strokes_io.h"

#include <algorithm>
#include <filesystem>

namespace stylevo::gui {

namespace fs = std::filesystem;

namespace {

// assets/streamlines/default.json, else the first .json there; "" when there is none.
std::string defaultStrokesPath() {
  const fs::path dir = fs::path(STYLEVO_ASSET_DIR) / "streamlines";
  std::error_code ec;
  if (fs::is_regular_file(dir / "default.json", ec)) return (dir / "default.json").string();
  std::vector<std::string> files;
  if (fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files.empty() ? "" : files.front();
}

} // namespace

void Viewer::openStrokes(const std::string& path) {
  if (!workspace_) return;
  try {
    StrokeSet set = readStrokes(path, workspace_->surface());
    const size_t n = set.strokes.size();
    strokes_.replace(std::move(set));
    requestField();
    overlaysDirty_ = true;
    message(path + ": " + std::to_string(n) + " strokes", false);
  } catch (const std::exception& e) {
    message(e.what(), true);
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
  const std::string path = defaultStrokesPath();
  if (path.empty()) {
    message("no default streamlines in " + std::string(STYLEVO_ASSET_DIR) + "/streamlines", true);
    return;
  }
  openStrokes(path);
}

} // namespace stylevo::gui
