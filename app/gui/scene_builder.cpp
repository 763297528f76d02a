#include "app/gui/scene_builder.h"

#include "app/gui/anatomy_panel.h"
#include "app/gui/design_export.h"
#include "render/body_geometry.h"

#include <algorithm>
#include <cmath>

namespace stylevo::gui {

namespace {

constexpr glm::vec4 kStrokeColor{1.00f, 0.48f, 0.05f, 1.0f};
constexpr glm::vec4 kSelectedStrokeColor{1.00f, 0.90f, 0.15f, 1.0f};
constexpr glm::vec4 kSketchColor{1.00f, 0.75f, 0.30f, 0.9f};
constexpr glm::vec4 kStreamlineColor{0.16f, 0.20f, 0.30f, 1.0f};
constexpr glm::vec4 kBoundaryColor{0.96f, 0.97f, 1.00f, 0.95f};
constexpr glm::vec4 kCrossColor{0.12f, 0.16f, 0.26f, 0.55f};
constexpr glm::vec4 kDrawingColor{0.20f, 0.85f, 0.95f, 1.0f};
constexpr glm::vec4 kDrawingActiveColor{1.00f, 0.90f, 0.15f, 1.0f};
constexpr glm::vec4 kSnapCurveColor{0.25f, 1.00f, 0.35f, 1.0f};
constexpr glm::vec4 kSnapBoundaryColor{0.40f, 0.55f, 1.00f, 1.0f};
constexpr glm::vec4 kSnapNoneColor{1.00f, 1.00f, 1.00f, 1.0f};

glm::vec3 toGlm(const Eigen::Vector3d& v) {
  return glm::vec3(float(v.x()), float(v.y()), float(v.z()));
}

// Boundary loops of a surface (connectivity from `s`, positions from `pose`) as lifted 3D polylines (one
// polyline per boundary edge).
std::vector<render::Polyline> boundaryLines(const Body& s, const render::MeshPose& pose, float lift,
                                            const glm::vec4& color, float width) {
  std::vector<render::Polyline> out;
  const auto& adj = s.faceAdjacency();
  for (int f = 0; f < s.numFaces() && f < pose.numFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (adj(f, k) >= 0) continue;
      const Eigen::Vector3d n = pose.faceNormals.row(f).transpose() * lift;
      render::Polyline p{{toGlm(pose.corner(f, k) + n), toGlm(pose.corner(f, (k + 1) % 3) + n)}, color, width};
      out.push_back(std::move(p));
    }
  }
  return out;
}

// A ring of `radius` around a surface point, in its face's tangent plane, lifted off the surface.
render::Polyline pointMarker(const render::MeshPose& pose, const SurfacePoint& p, double radius, float lift,
                             const glm::vec4& color, float width) {
  const Eigen::Vector3d n = pose.faceNormals.row(p.face).transpose();
  const Eigen::Vector3d c = p.bary[0] * pose.corner(p.face, 0) + p.bary[1] * pose.corner(p.face, 1) +
                            p.bary[2] * pose.corner(p.face, 2) + n * (2.0 * lift);
  Eigen::Vector3d u = (pose.corner(p.face, 1) - pose.corner(p.face, 0)).normalized();
  const Eigen::Vector3d v = n.cross(u).normalized();
  u = v.cross(n);
  render::Polyline ring{{}, color, width};
  for (int k = 0; k <= 12; ++k) {
    const double a = 2.0 * M_PI * k / 12.0;
    ring.points.push_back(toGlm(c + radius * (std::cos(a) * u + std::sin(a) * v)));
  }
  return ring;
}

// The drawing tool's sketch: its spans, control points (the curve being drawn in yellow, the selected point large)
// and the snap marker under the mouse.
std::vector<render::Polyline> drawingLines(const CurveDrawing& d, const render::MeshPose& pose, float lift,
                                           double markerRadius) {
  std::vector<render::Polyline> out;
  const auto& curves = d.sketch().curves;
  for (int c = 0; c < static_cast<int>(curves.size()); ++c) {
    const bool drawn = c == d.activeCurve();
    for (const SurfacePolyline& span : curves[c].spans)
      for (auto& p :
           render::polylinesOnSurface(pose, span, drawn ? kDrawingActiveColor : kDrawingColor, 2.5f, lift * 1.8f))
        out.push_back(p);
    for (int i = 0; i < static_cast<int>(curves[c].points.size()); ++i) {
      const bool selected = c == d.selectedCurve() && i == d.selectedPoint();
      out.push_back(pointMarker(pose, curves[c].points[i], selected ? 2.0 * markerRadius : markerRadius, lift,
                                selected || drawn ? kDrawingActiveColor : kDrawingColor, selected ? 3.5f : 2.5f));
    }
  }
  if (d.hover) {
    const glm::vec4 color = d.hover->kind == SnapKind::None       ? kSnapNoneColor
                            : d.hover->kind == SnapKind::Boundary ? kSnapBoundaryColor
                                                                  : kSnapCurveColor;
    out.push_back(pointMarker(pose, d.hover->point, 1.4 * markerRadius, lift, color, 3.0f));
  }
  return out;
}

} // namespace

float overlayLift(const Body& surface) {
  return float(0.08 * surface.meanEdgeLength());
}

std::vector<glm::vec4> panelVertexColors(const Body& surface, const DesignView& design, int highlight) {
  std::vector<glm::vec4> colors(static_cast<size_t>(surface.numVertices()), kBandColor);
  const std::vector<int> labels = spreadPanelLabels(surface, design.panels.vertexPanel);
  for (int v = 0; v < surface.numVertices(); ++v)
    if (labels[v] >= 0) colors[v] = render::panelColor(labels[v]);
  if (highlight >= 0) {
    const glm::vec4 grey(0.30f, 0.31f, 0.34f, 1.0f);
    for (int v = 0; v < surface.numVertices(); ++v)
      colors[v] = labels[v] == highlight ? colors[v] + (glm::vec4(1.0f) - colors[v]) * 0.35f
                                         : colors[v] + (grey - colors[v]) * 0.75f;
  }
  return colors;
}

std::vector<render::Polyline> designCurveLines(const render::MeshPose& pose, const Design& design, float lift,
                                               float width) {
  std::vector<render::Polyline> lines;
  for (const Curve& c : design.curves.curves)
    for (auto& p : render::polylinesOnSurface(pose, c.segments, kCurveColor, width, lift)) lines.push_back(p);
  return lines;
}

bool syncScene(AppState& app, const ViewSettings& view, const std::vector<Eigen::Vector3d>& sketch,
               render::SceneRenderer& renderer, render::RenderOptions& options) {
  if (!app.workspace) return false;
  const Body& surface = app.workspace->surface();
  const render::MeshPose& pose = app.shownSurface();
  const float lift = overlayLift(surface);
  SceneDirty& dirty = app.dirty;
  bool fit = false;
  if (dirty.surface) {
    renderer.setSurface(app.displayMesh.geometry);
    renderer.setSurfaceOcclusion(app.displayMesh.occlusion);
    fit = !dirty.keepCamera;
    dirty.keepCamera = false;
    dirty.surface = false;
    dirty.colors = true;
    dirty.pose = app.shownPreview.has_value();
  }
  if (dirty.pose) {
    // Same connectivity: only positions and normals change; colours, scalars and occlusion stay.
    if (app.shownPreview && app.shownPreview->pose)
      renderer.setSurfacePositions(app.shownPreview->pose->positions, app.shownPreview->pose->normals);
    else
      renderer.setSurfacePositions(app.displayMesh.geometry.positions, app.displayMesh.geometry.normals);
    dirty.pose = false;
    dirty.overlays = true;
  }
  const DesignView* design = app.design ? &*app.design : nullptr;
  if (dirty.colors) {
    std::vector<glm::vec4> colors;
    Eigen::VectorXd scalars;
    if (design && view.coloring == SurfaceColoring::Panels) {
      colors = panelVertexColors(surface, *design, view.highlightPanel);
    } else if (design && view.coloring == SurfaceColoring::DesignField) {
      colors.resize(static_cast<size_t>(surface.numVertices()));
      const double dMax = std::max(1e-9, design->field.maxCoeff());
      const double dMin = std::max(1e-9, -design->field.minCoeff());
      for (int v = 0; v < surface.numVertices(); ++v) {
        const double d = design->field(v);
        colors[v] = render::divergingColor(float(d > 0 ? d / dMax : d / dMin));
      }
      scalars = design->field;
    }
    renderer.setSurfaceColors(displayCornerColors(app.displayMesh, colors));
    options.contour = scalars.size() > 0;
    renderer.setSurfaceScalars(scalars.size() > 0 ? displayScalars(app.displayMesh, scalars, 1.0f)
                                                  : std::vector<float>{});
    dirty.colors = false;
  }
  if (dirty.overlays) {
    renderer.clearLineLayers();
    // While a stroke is drawn, the field of the partial stroke.
    const std::optional<FieldResult>& field = app.strokePreview ? app.strokePreview : app.field;
    if (view.showBoundary && app.workspace->domain())
      renderer.setLineLayer("10_boundary", boundaryLines(surface, pose, lift, kBoundaryColor, 2.5f));
    if (view.showStreamlines && field) {
      std::vector<render::Polyline> lines;
      for (const SurfacePolyline& s : field->streamlines)
        for (auto& p : render::polylinesOnSurface(pose, s, kStreamlineColor, 1.6f, lift)) lines.push_back(p);
      renderer.setLineLayer("20_streamlines", lines);
    }
    if (view.showCrosses && field && (!app.strokes.strokes().strokes.empty() || app.strokePreview)) {
      std::vector<render::Polyline> crosses;
      const double h = 0.6 * surface.meanEdgeLength();
      const int step = std::max(1, surface.numFaces() / 3000);
      for (int f = 0; f < surface.numFaces() && f < pose.numFaces(); f += step) {
        if (field->field.magnitudes(f) < 0.05) continue;
        const Eigen::Vector3d nrm = pose.faceNormals.row(f).transpose();
        const Eigen::Vector3d c = (pose.corner(f, 0) + pose.corner(f, 1) + pose.corner(f, 2)) / 3.0 + nrm * lift;
        // The direction in the (possibly moved) face's plane.
        Eigen::Vector3d d = field->field.direction(f);
        d -= nrm * nrm.dot(d);
        if (d.norm() < 1e-9) continue;
        d *= h / d.norm();
        const Eigen::Vector3d e = nrm.cross(d);
        crosses.push_back({{toGlm(c - d), toGlm(c + d)}, kCrossColor, 1.2f});
        if (field->field.symmetry == 4) crosses.push_back({{toGlm(c - e), toGlm(c + e)}, kCrossColor, 1.2f});
      }
      renderer.setLineLayer("15_crosses", crosses);
    }
    if (view.showCurves && design) renderer.setLineLayer("30_curves", designCurveLines(pose, design->design, lift));
    if (view.showStrokes) {
      std::vector<render::Polyline> lines;
      const auto& set = app.strokes.strokes().strokes;
      for (int i = 0; i < static_cast<int>(set.size()); ++i) {
        const bool sel = i == app.strokes.selected();
        for (auto& p : render::polylinesOnSurface(pose, set[i].segments, sel ? kSelectedStrokeColor : kStrokeColor,
                                                  sel ? 5.5f : 3.5f, lift * 1.5f))
          lines.push_back(p);
      }
      renderer.setLineLayer("40_strokes", lines);
    }
    if (auto marks = landmarkMarkers(app); !marks.empty()) renderer.setLineLayer("45_landmarks", marks);
    if (app.drawing.started() && app.drawing.workspace() == app.workspace)
      renderer.setLineLayer("60_drawing", drawingLines(app.drawing, pose, lift, 0.5));
    if (!sketch.empty()) {
      render::Polyline p{{}, kSketchColor, 5.0f};
      for (const Eigen::Vector3d& x : sketch) p.points.push_back(toGlm(x));
      renderer.setLineLayer("50_sketch", {p});
    }
    dirty.overlays = false;
  }
  return fit;
}

} // namespace stylevo::gui
