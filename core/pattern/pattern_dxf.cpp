// DXF-AAMA (ASTM D6673 layer convention) as AutoCAD R12 ASCII without a TABLES section, which cutting-room
// software reads: one BLOCK per piece in piece coordinates (cm), one INSERT per piece at its marker position.
// Layers: 1 boundary (cut line) and the piece text, 14 sew line, 4 notches, 7 grain line, 8 internal lines,
// 15 annotation.
#include "core/pattern/pattern_drawing.h"
#include "core/pattern/pattern_export.h"

#include <cstdio>
#include <sstream>

namespace stylevo {
namespace {

class DxfWriter {
public:
  void pair(int code, const std::string& value) { o_ << code << "\n" << ascii(value) << "\n"; }
  void pair(int code, double value) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.4f", value);
    o_ << code << "\n" << buf << "\n";
  }
  void pairInt(int code, int value) { o_ << code << "\n" << value << "\n"; }
  void polyline(const std::string& layer, const std::vector<Eigen::Vector2d>& points, bool closed) {
    pair(0, "POLYLINE");
    pair(8, layer);
    pairInt(66, 1);
    pairInt(70, closed ? 1 : 0);
    pair(10, 0.0);
    pair(20, 0.0);
    pair(30, 0.0);
    for (const auto& p : points) {
      pair(0, "VERTEX");
      pair(8, layer);
      pair(10, p.x());
      pair(20, p.y());
      pair(30, 0.0);
    }
    pair(0, "SEQEND");
    pair(8, layer);
  }
  void line(const std::string& layer, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    pair(0, "LINE");
    pair(8, layer);
    pair(10, a.x());
    pair(20, a.y());
    pair(30, 0.0);
    pair(11, b.x());
    pair(21, b.y());
    pair(31, 0.0);
  }
  void text(const std::string& layer, const Eigen::Vector2d& at, double height, const std::string& s) {
    pair(0, "TEXT");
    pair(8, layer);
    pair(10, at.x());
    pair(20, at.y());
    pair(30, 0.0);
    pair(40, height);
    pair(1, s);
  }
  std::string str() const { return o_.str(); }

private:
  // 7-bit ASCII only: anything else becomes '?'.
  static std::string ascii(const std::string& s) {
    std::string out;
    for (char c : s) out += (static_cast<unsigned char>(c) < 128 && c != '\n') ? c : '?';
    return out;
  }
  std::ostringstream o_;
};

} // namespace

std::string patternDxf(const Pattern& pattern) {
  DxfWriter w;
  w.pair(999, "stylevo pattern " + pattern.designName + " (" + pattern.designId + "), units cm, DXF-AAMA layers");
  w.pair(0, "SECTION");
  w.pair(2, "HEADER");
  w.pair(9, "$ACADVER");
  w.pair(1, "AC1009");
  w.pair(9, "$INSBASE");
  w.pair(10, 0.0);
  w.pair(20, 0.0);
  w.pair(30, 0.0);
  w.pair(9, "$EXTMIN");
  w.pair(10, 0.0);
  w.pair(20, 0.0);
  w.pair(30, 0.0);
  w.pair(9, "$EXTMAX");
  w.pair(10, pattern.layout.sheetWidth);
  w.pair(20, pattern.layout.length);
  w.pair(30, 0.0);
  w.pair(0, "ENDSEC");
  w.pair(0, "SECTION");
  w.pair(2, "BLOCKS");
  for (int i = 0; i < static_cast<int>(pattern.pieces.size()); ++i) {
    const PatternPiece& p = pattern.pieces[i];
    const std::string name = pieceId(pattern, i);
    w.pair(0, "BLOCK");
    w.pair(8, "1");
    w.pair(2, name);
    w.pairInt(70, 0);
    w.pair(10, 0.0);
    w.pair(20, 0.0);
    w.pair(30, 0.0);
    w.pair(3, name);
    w.polyline("1", p.cutLine, true);
    w.polyline("14", p.sewLine, true);
    for (const Notch& n : p.notches) w.line("4", n.position, n.position + n.depth * n.direction);
    w.line("7", p.grainFrom, p.grainTo);
    // Layer 8: the lines along which a tube was cut open are boundary edges here, so they are marked as internal
    // reference lines only through the sewing JSON; a piece has no other internal lines.
    const Eigen::Vector2d at = 0.5 * (p.grainFrom + p.grainTo) + Eigen::Vector2d(0.6, 0.0);
    w.text("1", at, 0.8, "Piece Name: " + p.name);
    w.text("1", at - Eigen::Vector2d(0.0, 1.2), 0.6, "Size: " + pattern.sizeLabel);
    w.text("1", at - Eigen::Vector2d(0.0, 2.2), 0.6, std::string("Quantity: ") + (p.mirrorPiece >= 0 ? "1 pair" : "1"));
    w.text("15", at - Eigen::Vector2d(0.0, 3.2), 0.6, "Design: " + pattern.designName + " (" + pattern.designId + ")");
    w.text("15", at - Eigen::Vector2d(0.0, 4.2), 0.6, p.quantity);
    w.pair(0, "ENDBLK");
    w.pair(8, "1");
  }
  w.pair(0, "ENDSEC");
  w.pair(0, "SECTION");
  w.pair(2, "ENTITIES");
  for (int i = 0; i < static_cast<int>(pattern.pieces.size()); ++i) {
    w.pair(0, "INSERT");
    w.pair(8, "1");
    w.pair(2, pieceId(pattern, i));
    w.pair(10, pattern.pieces[i].offset.x());
    w.pair(20, pattern.pieces[i].offset.y());
    w.pair(30, 0.0);
  }
  w.pair(0, "ENDSEC");
  w.pair(0, "EOF");
  return w.str();
}

} // namespace stylevo
