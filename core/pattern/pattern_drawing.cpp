#include "core/pattern/pattern_drawing.h"

#include <cctype>
#include <cstdio>

namespace stylevo {

std::string pieceId(const Pattern& pattern, int piece) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "p%02d-", piece);
  std::string id = buf;
  for (char c : pattern.pieces[piece].name) {
    const unsigned char u = static_cast<unsigned char>(c);
    id += std::isalnum(u) && u < 128 ? static_cast<char>(std::tolower(u)) : '-';
  }
  return id;
}

std::vector<std::string> pieceLabel(const Pattern& pattern, int piece) {
  const PatternPiece& p = pattern.pieces[piece];
  return {p.name, pattern.designName + " (" + pattern.designId + ")", pattern.sizeLabel, p.quantity};
}

std::string strokeColour(StrokeStyle s) {
  switch (s) {
  case StrokeStyle::Cut:
    return "#000000";
  case StrokeStyle::Sew:
    return "#1f5fbf";
  case StrokeStyle::Notch:
    return "#d62728";
  case StrokeStyle::Grain:
    return "#2ca02c";
  }
  return "#000000";
}

double strokeWidth(StrokeStyle s) {
  return s == StrokeStyle::Cut ? 0.08 : 0.05;
}

std::string styleName(StrokeStyle s) {
  switch (s) {
  case StrokeStyle::Cut:
    return "cut line";
  case StrokeStyle::Sew:
    return "sew line";
  case StrokeStyle::Notch:
    return "notch";
  case StrokeStyle::Grain:
    return "grain line";
  }
  return "";
}

PatternDrawing drawPattern(const Pattern& pattern) {
  PatternDrawing d;
  d.width = pattern.layout.sheetWidth;
  d.height = pattern.layout.length;
  for (int i = 0; i < static_cast<int>(pattern.pieces.size()); ++i) {
    const PatternPiece& p = pattern.pieces[i];
    DrawnPiece out;
    out.id = pieceId(pattern, i);
    auto place = [&](const Eigen::Vector2d& q) { return Eigen::Vector2d(q + p.offset); };
    DrawnStroke cut{StrokeStyle::Cut, {}, true}, sew{StrokeStyle::Sew, {}, true};
    for (const auto& q : p.cutLine) cut.points.push_back(place(q));
    for (const auto& q : p.sewLine) sew.points.push_back(place(q));
    out.strokes.push_back(std::move(cut));
    out.strokes.push_back(std::move(sew));
    for (const Notch& n : p.notches)
      out.strokes.push_back(
          {StrokeStyle::Notch, {place(n.position), place(n.position + n.depth * n.direction)}, false});
    // Grain arrow: the line and a head at its top.
    const Eigen::Vector2d a = place(p.grainFrom), b = place(p.grainTo);
    const double head = std::min(1.5, 0.25 * (b - a).norm());
    out.strokes.push_back({StrokeStyle::Grain, {a, b}, false});
    out.strokes.push_back({StrokeStyle::Grain,
                           {b + Eigen::Vector2d(-0.5 * head, -head), b, b + Eigen::Vector2d(0.5 * head, -head)},
                           false});
    // Label beside the grain line's middle, sized to the piece.
    const double w = p.cutMax.x() - p.cutMin.x();
    const double size = std::clamp(w / 14.0, 0.5, 1.2);
    const auto lines = pieceLabel(pattern, i);
    const Eigen::Vector2d mid = 0.5 * (a + b);
    for (size_t k = 0; k < lines.size(); ++k)
      out.texts.push_back({mid + Eigen::Vector2d(0.6, 0.5 * size - static_cast<double>(k) * 1.4 * size), lines[k],
                           k == 0 ? size : 0.8 * size});
    d.pieces.push_back(std::move(out));
  }
  return d;
}

} // namespace stylevo
