#pragma once
// A contact sheet of a generation (issue: "a contact-sheet PNG of a generation, thumbnails with F"): the thumbnails
// the population grid shows, laid out in a grid on one image with a label under each (id, F, panels) and a title
// line. GL-free: the viewer reads the thumbnails back from their textures and hands them over as pixels; text is
// drawn with stb_easy_font's bitmap glyphs, scaled.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace stylevo::gui {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba; // rows top to bottom
};

struct SheetCell {
  RgbaImage image;
  std::string label; // e.g. "g0003-k012\nF 4.12  6 panels" ('\n' starts a line)
};

struct ContactSheetLayout {
  int columns = 0;      // 0: up to 5, fewer for a small generation
  int margin = 12;      // px around and between cells
  int labelHeight = 72; // three lines of text (stb_easy_font: 12 units a line)
  int titleHeight = 36;
  int textScale = 2; // stb_easy_font glyphs (~6 px tall) scaled by this
};

struct ContactSheet {
  RgbaImage image;
  int columns = 0, rows = 0;
  // Where each cell's thumbnail is (x0, y0, x1, y1, image pixels), in cell order.
  std::vector<std::array<int, 4>> cells;
};

// Throws stylevo::Error for no cells or cells of different sizes.
ContactSheet composeContactSheet(const std::vector<SheetCell>& cells, const std::string& title,
                                 const ContactSheetLayout& layout = {});

// Draws `text` at (x, y) (top-left) in `color` (RGB) into the image, glyph pixels scaled by `scale`.
void drawText(RgbaImage& image, int x, int y, const std::string& text, const std::uint8_t color[3], int scale);

// Writes the image as an opaque PNG through a temporary file renamed into place (never a half-written file).
// Throws InputError(path, ...) when it cannot be written.
void writePng(const std::string& path, const RgbaImage& image);

} // namespace stylevo::gui
