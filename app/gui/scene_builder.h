#pragma once
// From what the app works on (AppState) to what the renderer draws: the display mesh, the panel colours or design
// field of the open design, and the line layers (domain boundary, streamlines, field crosses, design curves,
// strokes, the stroke being drawn), uploaded only when AppState::dirty says they changed. The per-design pieces
// (panel colours, curve lines) are free functions so thumbnails paint other designs the same way.
#include "app/gui/app_options.h"
#include "app/gui/app_state.h"
#include "render/scene_renderer.h"

#include <Eigen/Core>
#include <vector>

namespace stylevo::gui {

// What the viewport shows (the View panel edits it).
struct ViewSettings {
  SurfaceColoring coloring = SurfaceColoring::Panels;
  bool showStrokes = true, showStreamlines = true, showCurves = true, showBoundary = true, showCrosses = false;
  int highlightPanel = -1; // panel colouring: this panel brightened, the others dimmed (the pattern view's hover)
};

// Uploads what is dirty. `sketch`: the stroke being drawn (3D points, already lifted). Returns true when a new
// surface was uploaded and the camera should frame it.
bool syncScene(AppState& app, const ViewSettings& view, const std::vector<Eigen::Vector3d>& sketch,
               render::SceneRenderer& renderer, render::RenderOptions& options);

// Per work-surface-vertex panel colours of a design (the band between panels takes the nearest panel's colour).
// With `highlight` >= 0 that panel is brightened and the others dimmed towards grey.
std::vector<glm::vec4> panelVertexColors(const Body& surface, const DesignView& design, int highlight = -1);
// The design's curves as lifted polylines on `pose`.
std::vector<render::Polyline> designCurveLines(const render::MeshPose& pose, const Design& design, float lift,
                                               float width = 5.0f);
// Lift of overlays off the surface (scene units).
float overlayLift(const Body& surface);

constexpr glm::vec4 kCurveColor{0.80f, 0.05f, 0.16f, 1.0f};
constexpr glm::vec4 kBandColor{0.30f, 0.31f, 0.34f, 1.0f};

} // namespace stylevo::gui
