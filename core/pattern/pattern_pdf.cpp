// PDF through cairo: the drawing at true size (1 cm = 72 / 2.54 pt), on one page or tiled on home-printer paper.
#include "core/pattern/pattern_drawing.h"
#include "core/pattern/pattern_export.h"
#include "core/util/error.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <cmath>
#include <cstdio>

namespace stylevo {
namespace {

constexpr double kPt = 72.0 / 2.54; // points per cm

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void setColour(cairo_t* cr, const std::string& hex) {
  const unsigned v = static_cast<unsigned>(std::stoul(hex.substr(1), nullptr, 16));
  cairo_set_source_rgb(cr, ((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0, (v & 0xff) / 255.0);
}

// Draws the sheet region in cm with the current transform mapping sheet cm (y up) to the page.
void drawSheet(cairo_t* cr, const PatternDrawing& d) {
  for (const DrawnPiece& p : d.pieces) {
    for (const DrawnStroke& s : p.strokes) {
      if (s.points.empty()) continue;
      cairo_new_path(cr);
      cairo_move_to(cr, s.points[0].x(), s.points[0].y());
      for (size_t i = 1; i < s.points.size(); ++i) cairo_line_to(cr, s.points[i].x(), s.points[i].y());
      if (s.closed) cairo_close_path(cr);
      if (s.style == StrokeStyle::Cut) {
        cairo_set_source_rgb(cr, 0.953, 0.929, 0.886);
        cairo_fill_preserve(cr);
      }
      setColour(cr, strokeColour(s.style));
      cairo_set_line_width(cr, strokeWidth(s.style));
      if (s.style == StrokeStyle::Sew) {
        const double dash[] = {0.6, 0.3};
        cairo_set_dash(cr, dash, 2, 0.0);
      } else {
        cairo_set_dash(cr, nullptr, 0, 0.0);
      }
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    for (const DrawnText& t : p.texts) {
      cairo_save(cr);
      cairo_move_to(cr, t.position.x(), t.position.y());
      cairo_scale(cr, 1.0, -1.0); // text upright in a y-up frame
      cairo_set_font_size(cr, t.size);
      cairo_show_text(cr, t.text.c_str());
      cairo_restore(cr);
    }
  }
}

void text(cairo_t* cr, double xPt, double yPt, double sizePt, const std::string& s) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, sizePt);
  cairo_move_to(cr, xPt, yPt);
  cairo_show_text(cr, s.c_str());
}

std::string finish(cairo_surface_t* surface, cairo_t* cr, std::string& out, const std::string& what) {
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw Error(what + ": cairo: " + cairo_status_to_string(status));
  return out;
}

} // namespace

std::string patternPdf(const Pattern& pattern) {
  const PatternDrawing d = drawPattern(pattern);
  const double margin = 2.0; // cm around the sheet, for the title
  const double w = d.width + 2 * margin, h = d.height + 3 * margin;
  if (w * kPt > 14400.0 || h * kPt > 14400.0)
    throw Error("pattern PDF: the marker (" + std::to_string(static_cast<int>(d.height)) +
                " cm) exceeds PDF's 508 cm page limit; use the tiled PDF");
  std::string out;
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(appendToString, &out, w * kPt, h * kPt);
  cairo_t* cr = cairo_create(surface);
  char title[200];
  std::snprintf(title, sizeof title, "%s (%s), %s: marker %.1f cm x %.0f cm, utilisation %.1f %%",
                pattern.designName.c_str(), pattern.designId.c_str(), pattern.sizeLabel.c_str(), d.height, d.width,
                100.0 * pattern.layout.utilisation);
  text(cr, margin * kPt, 1.5 * kPt, 14, title);
  cairo_save(cr);
  // Sheet cm (y up) -> page points (y down), the sheet's start at the bottom.
  cairo_translate(cr, margin * kPt, (h - margin) * kPt);
  cairo_scale(cr, kPt, -kPt);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 0.05);
  cairo_rectangle(cr, 0, 0, d.width, d.height);
  cairo_stroke(cr);
  drawSheet(cr, d);
  cairo_restore(cr);
  cairo_show_page(cr);
  return finish(surface, cr, out, "pattern PDF");
}

std::string patternTiledPdf(const Pattern& pattern, PaperSize paper) {
  const PatternDrawing d = drawPattern(pattern);
  const double pw = paper == PaperSize::A4 ? 21.0 : 21.59, ph = paper == PaperSize::A4 ? 29.7 : 27.94;
  const double margin = 1.0, overlap = 1.0;
  const double aw = pw - 2 * margin, ah = ph - 2 * margin; // printable area
  const double sx = aw - overlap, sy = ah - overlap;       // sheet advance per tile
  const int cols = std::max(1, static_cast<int>(std::ceil((d.width - overlap) / sx)));
  const int rows = std::max(1, static_cast<int>(std::ceil((d.height - overlap) / sy)));
  std::string out;
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(appendToString, &out, pw * kPt, ph * kPt);
  cairo_t* cr = cairo_create(surface);
  // Cover page: the 10 cm test square and how to assemble.
  {
    char line[200];
    text(cr, margin * kPt, 2.0 * kPt, 14, pattern.designName + " (" + pattern.designId + "), " + pattern.sizeLabel);
    std::snprintf(line, sizeof line, "%d x %d pages (rows x columns), %.0f cm overlap: align the grey marks.", rows,
                  cols, overlap);
    text(cr, margin * kPt, 3.0 * kPt, 11, line);
    text(cr, margin * kPt, 4.0 * kPt, 11, "Print at 100 % (no scaling); the square below must measure 10 cm.");
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.03 * kPt);
    cairo_rectangle(cr, (pw - 10.0) / 2.0 * kPt, 6.0 * kPt, 10.0 * kPt, 10.0 * kPt);
    cairo_stroke(cr);
    text(cr, (pw - 10.0) / 2.0 * kPt + 3.0 * kPt, 11.2 * kPt, 12, "10 cm x 10 cm");
    cairo_show_page(cr);
  }
  for (int r = rows - 1; r >= 0; --r) // top of the marker first, as it is laid out on the table
    for (int c = 0; c < cols; ++c) {
      const double x0 = c * sx, y0 = r * sy; // sheet cm at the tile's lower left
      cairo_save(cr);
      cairo_rectangle(cr, margin * kPt, margin * kPt, aw * kPt, ah * kPt);
      cairo_clip(cr);
      cairo_translate(cr, margin * kPt, (ph - margin) * kPt);
      cairo_scale(cr, kPt, -kPt);
      cairo_translate(cr, -x0, -y0);
      drawSheet(cr, d);
      cairo_restore(cr);
      // Overlap marks: the overlap strips' inner edges, dashed grey, and crosses at the tile's corners.
      cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
      cairo_set_line_width(cr, 0.02 * kPt);
      const double dash[] = {0.3 * kPt, 0.2 * kPt};
      cairo_set_dash(cr, dash, 2, 0.0);
      const double left = margin, right = margin + aw, top = margin, bottom = margin + ah;
      if (c > 0)
        cairo_move_to(cr, (left + overlap) * kPt, top * kPt), cairo_line_to(cr, (left + overlap) * kPt, bottom * kPt);
      if (c + 1 < cols)
        cairo_move_to(cr, (right - overlap) * kPt, top * kPt), cairo_line_to(cr, (right - overlap) * kPt, bottom * kPt);
      if (r > 0)
        cairo_move_to(cr, left * kPt, (bottom - overlap) * kPt),
            cairo_line_to(cr, right * kPt, (bottom - overlap) * kPt);
      if (r + 1 < rows)
        cairo_move_to(cr, left * kPt, (top + overlap) * kPt), cairo_line_to(cr, right * kPt, (top + overlap) * kPt);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
      for (double x : {left, right})
        for (double y : {top, bottom}) {
          cairo_move_to(cr, (x - 0.4) * kPt, y * kPt);
          cairo_line_to(cr, (x + 0.4) * kPt, y * kPt);
          cairo_move_to(cr, x * kPt, (y - 0.4) * kPt);
          cairo_line_to(cr, x * kPt, (y + 0.4) * kPt);
        }
      cairo_stroke(cr);
      char label[64];
      std::snprintf(label, sizeof label, "row %d / %d, column %d / %d", rows - r, rows, c + 1, cols);
      text(cr, (margin + 0.2) * kPt, (ph - 0.35) * kPt, 8, label);
      cairo_show_page(cr);
    }
  return finish(surface, cr, out, "tiled pattern PDF");
}

} // namespace stylevo
