#pragma once
// Conversions from core types to what the renderer draws: a Body's triangles with smooth normals, surface
// polylines lifted slightly off the surface along the face normals, and colour helpers (panel palette,
// diverging colour map).
#include "core/mesh/body.h"
#include "core/mesh/face_segment.h"
#include "render/scene_renderer.h"

#include <vector>

namespace stylevo::render {

// Positions, area-weighted vertex normals and faces of the body.
SurfaceGeometry surfaceGeometry(const Body& body);

// One rendered polyline per run of joined segments (a new polyline starts where consecutive segments do not
// meet). Points are lifted by `lift` (scene units) along the face normal.
std::vector<Polyline> polylinesOnSurface(const Body& body, const SurfacePolyline& segments, const glm::vec4& color,
                                         float width, float lift);

// Distinct soft colours for panel i (a fixed list of twelve, then a golden-ratio hue walk), sRGB.
glm::vec4 panelColor(int index);
// Diverging map for t in [-1, 1]: blue (negative) - near white (0) - orange/red (positive), sRGB.
glm::vec4 divergingColor(float t);

// Per-corner colours (3 per face) from per-face or per-vertex colours.
std::vector<glm::vec4> cornerColorsFromFaces(const Body& body, const std::vector<glm::vec4>& faceColors);
std::vector<glm::vec4> cornerColorsFromVertices(const Body& body, const std::vector<glm::vec4>& vertexColors);

} // namespace stylevo::render
