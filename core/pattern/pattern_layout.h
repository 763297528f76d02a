#pragma once
// Marker layout: pattern pieces packed on a fabric sheet of fixed width without overlap, grain vertical (a piece
// may be turned by 180 degrees, which keeps its grain line on the fabric's), packed by their shapes: each cut line
// is rasterised on a grid (cells the outline touches or encloses, grown by the gap between pieces), and pieces are
// dropped from the top of the marker onto the sheet's column profile (the "skyline" of every grid column), so a
// piece's hollow bottom settles over its neighbour's tops. Each piece goes where its top ends lowest (then its
// bottom, then leftmost) over both orientations; several piece orders (by height, by area, by width) are tried
// and the shortest marker is kept.
#include "core/pattern/pattern.h"

namespace stylevo {

struct LayoutOptions {
  double sheetWidth = 150.0; // cm
  double gap = 1.0;          // cm between pieces (at least, up to one grid cell more)
  double cell = 0.5;         // cm: the grid's resolution
  bool allowTurn = true;     // 180 degree turns
};

// Sets every piece's offset (turning a piece by 180 degrees about its cut line's box centre rewrites its
// coordinates and sets turned) and returns the layout (marker length, utilisation). Throws Error naming a piece
// wider than the sheet.
PatternLayout layoutPieces(std::vector<PatternPiece>& pieces, const LayoutOptions& options);

// The bounding-box skyline packing used before the shape packing (for comparison): tallest first, each box where
// its bottom is lowest. Same contract.
PatternLayout layoutPiecesByBox(std::vector<PatternPiece>& pieces, double sheetWidth, double gap);

// Turns a piece by 180 degrees about the centre of its cut line's bounding box (every coordinate, notch
// direction, grain arrow and the flattened mesh), toggling turned.
void turnPiece(PatternPiece& piece);

} // namespace stylevo
