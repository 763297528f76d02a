// SVG in physical units: width/height in cm with a viewBox in cm, so one user unit is 1 cm and the file opens at
// true size. Sheet y (up) becomes SVG y (down) below a legend strip.
#include "core/pattern/pattern_drawing.h"
#include "core/pattern/pattern_export.h"

#include <cstdio>
#include <sstream>

namespace stylevo {
namespace {

constexpr double kLegend = 8.0; // cm strip above the marker

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

} // namespace

std::string patternSvg(const Pattern& pattern) {
  const PatternDrawing d = drawPattern(pattern);
  const double H = d.height + kLegend;
  auto Y = [&](double y) { return num(H - y); };
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(d.width) << "cm\" height=\"" << num(H)
    << "cm\" viewBox=\"0 0 " << num(d.width) << " " << num(H) << "\">\n"
    << "<title>" << xmlEscape(pattern.designName) << " pattern (" << xmlEscape(pattern.designId) << ")</title>\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << num(d.width) << "\" height=\"" << num(H) << "\" fill=\"#ffffff\"/>\n";
  // Legend: one sample stroke per style, and the marker summary.
  o << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"1\">\n";
  const StrokeStyle styles[] = {StrokeStyle::Cut, StrokeStyle::Sew, StrokeStyle::Notch, StrokeStyle::Grain};
  for (int k = 0; k < 4; ++k) {
    const double x = 2.0 + 22.0 * k;
    o << "<line x1=\"" << num(x) << "\" y1=\"2\" x2=\"" << num(x + 6.0) << "\" y2=\"2\" stroke=\""
      << strokeColour(styles[k]) << "\" stroke-width=\"" << num(2 * strokeWidth(styles[k])) << "\""
      << (styles[k] == StrokeStyle::Sew ? " stroke-dasharray=\"0.6 0.3\"" : "") << "/>\n"
      << "<text x=\"" << num(x + 7.0) << "\" y=\"2.35\">" << styleName(styles[k]) << "</text>\n";
  }
  char summary[200];
  std::snprintf(summary, sizeof summary, "%zu pieces, sheet %.0f cm wide, marker %.1f cm, utilisation %.1f %%",
                pattern.pieces.size(), d.width, d.height, 100.0 * pattern.layout.utilisation);
  o << "<text x=\"2\" y=\"5\">" << xmlEscape(pattern.designName) << " (" << xmlEscape(pattern.designId) << "), "
    << xmlEscape(pattern.sizeLabel) << "; " << summary << "</text>\n</g>\n";
  for (const DrawnPiece& p : d.pieces) {
    o << "<g id=\"" << p.id << "\">\n";
    for (const DrawnStroke& s : p.strokes) {
      o << "<path d=\"";
      for (size_t i = 0; i < s.points.size(); ++i)
        o << (i ? " L" : "M") << num(s.points[i].x()) << " " << Y(s.points[i].y());
      if (s.closed) o << " Z";
      o << "\" fill=\"" << (s.style == StrokeStyle::Cut ? "#f3ede2" : "none") << "\" stroke=\"" << strokeColour(s.style)
        << "\" stroke-width=\"" << num(strokeWidth(s.style)) << "\""
        << (s.style == StrokeStyle::Sew ? " stroke-dasharray=\"0.6 0.3\"" : "") << "/>\n";
    }
    for (const DrawnText& t : p.texts)
      o << "<text x=\"" << num(t.position.x()) << "\" y=\"" << Y(t.position.y()) << "\" font-family=\"sans-serif\" "
        << "font-size=\"" << num(t.size) << "\">" << xmlEscape(t.text) << "</text>\n";
    o << "</g>\n";
  }
  o << "</svg>\n";
  return o.str();
}

} // namespace stylevo
