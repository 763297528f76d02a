#pragma once
// The laid-out pattern as a display list in sheet coordinates (cm, y up from the sheet's start): what the SVG and
// PDF writers draw, so both show the same strokes.
#include "core/pattern/pattern.h"

#include <string>
#include <vector>

namespace stylevo {

enum class StrokeStyle { Cut, Sew, Notch, Grain };

struct DrawnStroke {
  StrokeStyle style = StrokeStyle::Cut;
  std::vector<Eigen::Vector2d> points;
  bool closed = false;
};

struct DrawnText {
  Eigen::Vector2d position = Eigen::Vector2d::Zero(); // left end of the baseline
  std::string text;
  double size = 1.2; // cm
};

struct DrawnPiece {
  std::string id; // "p03-front-left-chest": XML/DXF safe
  std::vector<DrawnStroke> strokes;
  std::vector<DrawnText> texts;
};

struct PatternDrawing {
  double width = 150.0, height = 0.0; // cm: the sheet's width and the marker length
  std::vector<DrawnPiece> pieces;
};

PatternDrawing drawPattern(const Pattern& pattern);
// Piece id: "p" + two-digit index + the name with anything but [a-z0-9] replaced by '-'.
std::string pieceId(const Pattern& pattern, int piece);
// The label lines of a piece: name, design (name, id), size, quantity.
std::vector<std::string> pieceLabel(const Pattern& pattern, int piece);
// Stroke colour (hex, "#rrggbb") and width (cm) per style, shared by the writers and their legends.
std::string strokeColour(StrokeStyle s);
double strokeWidth(StrokeStyle s);
std::string styleName(StrokeStyle s); // "cut line", "sew line", "notch", "grain line"

} // namespace stylevo
