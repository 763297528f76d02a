#pragma once
// Pattern files (issue 15): the laid-out pieces as SVG (true size), DXF-AAMA (ASTM D6673 layers, R12 ASCII), PDF
// (true size on one page, and tiled on A4 / Letter with overlap marks and a 10 cm test square), and the sewing
// correspondences as JSON. Every text is built in memory first; exportPattern writes nothing unless all of them
// were made, and each file is written atomically (core/util/atomic_file.h).
//
// The app's "Export pattern..." calls makePattern (pattern.h) then exportPattern; its 2D view can draw
// PatternPiece::meshUv / meshFaces (piece coordinates + offset = sheet position) and map a hovered piece to its
// panel's domain vertices through meshDomainVertex.
#include "core/pattern/pattern.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace stylevo {

std::string patternSvg(const Pattern& pattern);
// DXF R12 ASCII: HEADER ($ACADVER AC1009, extents; units cm, stated in a 999 comment: R12 has no unit variable),
// BLOCKS (one per piece: layer 1 cut line and the AAMA piece text "Piece Name:", "Size:", "Quantity:", 14 sew line,
// 4 notches, 7 grain line, 15 annotation; layer 8, internal lines, stays empty: pieces have none), ENTITIES (one
// INSERT per piece at its marker position). 7-bit ASCII.
std::string patternDxf(const Pattern& pattern);
nlohmann::json sewingJson(const Pattern& pattern);

enum class PaperSize { A4, Letter };
// The whole layout on one page of the sheet's size (true size). Throws Error when the sheet exceeds PDF's
// 200 inch page limit.
std::string patternPdf(const Pattern& pattern);
// Tiled on pages of `paper` (1 cm margin, 1 cm overlap): overlap marks and row/column labels on every page, a
// 10 cm test square on the first page.
std::string patternTiledPdf(const Pattern& pattern, PaperSize paper);

struct ExportResult {
  std::vector<std::string> files; // written paths
};

// Writes DIR/pieces.svg, pieces.dxf, pieces.pdf, pieces-tiled-a4.pdf, pieces-tiled-letter.pdf, sewing.json.
// Creates DIR when missing. On error (nothing to write, a file that cannot be written) throws Error / InputError;
// no file is left half-written.
ExportResult exportPattern(const Pattern& pattern, const std::string& directory);

// One line per piece: name, area 3D -> 2D, distortion, seams; and the marker (for the CLI).
std::string patternSummary(const Pattern& pattern);

} // namespace stylevo
