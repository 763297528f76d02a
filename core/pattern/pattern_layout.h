#pragma once
// Marker layout: pattern pieces packed on a fabric sheet of fixed width, grain vertical (pieces are not rotated),
// without overlap. Bottom-left skyline packing of the cut lines' bounding boxes, tallest first: each piece goes
// where its bottom is lowest over the skyline (leftmost on ties).
#include "core/pattern/pattern.h"

namespace stylevo {

// Sets every piece's offset and the layout (marker length, utilisation). Throws Error naming a piece wider than
// the sheet.
PatternLayout layoutPieces(std::vector<PatternPiece>& pieces, double sheetWidth, double gap);

} // namespace stylevo
