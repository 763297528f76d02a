#include "app/gui/contact_sheet.h"

#include "core/util/error.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stb_easy_font.h>
#include <stb_image_write.h>

namespace stylevo::gui {

void drawText(RgbaImage& image, int x, int y, const std::string& text, const std::uint8_t color[3], int scale) {
  // stb_easy_font emits axis-aligned quads (4 vertices of 16 bytes: x, y, z floats and a colour) in glyph units.
  std::vector<char> buffer(text.size() * 300 + 64);
  unsigned char white[4] = {255, 255, 255, 255};
  const int quads = stb_easy_font_print(0.0f, 0.0f, const_cast<char*>(text.c_str()), white, buffer.data(),
                                        static_cast<int>(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    const float* v0 = reinterpret_cast<const float*>(buffer.data() + q * 64);
    const float* v2 = reinterpret_cast<const float*>(buffer.data() + q * 64 + 32);
    const int x0 = x + static_cast<int>(v0[0] * scale), y0 = y + static_cast<int>(v0[1] * scale);
    const int x1 = x + static_cast<int>(v2[0] * scale), y1 = y + static_cast<int>(v2[1] * scale);
    for (int py = std::max(0, y0); py < std::min(image.height, y1); ++py)
      for (int px = std::max(0, x0); px < std::min(image.width, x1); ++px) {
        std::uint8_t* p = &image.rgba[(static_cast<size_t>(py) * image.width + px) * 4];
        p[0] = color[0];
        p[1] = color[1];
        p[2] = color[2];
        p[3] = 255;
      }
  }
}

ContactSheet composeContactSheet(const std::vector<SheetCell>& cells, const std::string& title,
                                 const ContactSheetLayout& layout) {
  if (cells.empty()) throw Error("contact sheet: no designs to show");
  const int cw = cells.front().image.width, ch = cells.front().image.height;
  for (const SheetCell& c : cells)
    if (c.image.width != cw || c.image.height != ch ||
        c.image.rgba.size() != static_cast<size_t>(cw) * static_cast<size_t>(ch) * 4)
      throw Error("contact sheet: the thumbnails differ in size");
  ContactSheet sheet;
  const int n = static_cast<int>(cells.size());
  sheet.columns = layout.columns > 0 ? std::min(layout.columns, n) : std::min(5, n);
  sheet.rows = (n + sheet.columns - 1) / sheet.columns;
  const int m = layout.margin;
  RgbaImage& img = sheet.image;
  img.width = m + sheet.columns * (cw + m);
  img.height = layout.titleHeight + m + sheet.rows * (ch + layout.labelHeight + m);
  img.rgba.assign(static_cast<size_t>(img.width) * img.height * 4, 0);
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i] = 27;
    img.rgba[i + 1] = 28;
    img.rgba[i + 2] = 32;
    img.rgba[i + 3] = 255;
  }
  const std::uint8_t titleColor[3] = {235, 238, 245}, labelColor[3] = {200, 204, 212};
  drawText(img, m, (layout.titleHeight - 6 * layout.textScale) / 2 + 2, title, titleColor, layout.textScale);
  for (int i = 0; i < n; ++i) {
    const int col = i % sheet.columns, row = i / sheet.columns;
    const int x0 = m + col * (cw + m), y0 = layout.titleHeight + m + row * (ch + layout.labelHeight + m);
    for (int y = 0; y < ch; ++y)
      std::copy_n(cells[static_cast<size_t>(i)].image.rgba.data() + static_cast<size_t>(y) * cw * 4,
                  static_cast<size_t>(cw) * 4, img.rgba.data() + (static_cast<size_t>(y0 + y) * img.width + x0) * 4);
    sheet.cells.push_back({x0, y0, x0 + cw, y0 + ch});
    drawText(img, x0 + 2, y0 + ch + 5, cells[static_cast<size_t>(i)].label, labelColor, layout.textScale);
  }
  return sheet;
}

void writePng(const std::string& path, const RgbaImage& image) {
  std::vector<std::uint8_t> rgb(static_cast<size_t>(image.width) * image.height * 3);
  for (size_t i = 0, n = rgb.size() / 3; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = image.rgba[4 * i + c];
  const std::string tmp = path + ".tmp";
  if (!stbi_write_png(tmp.c_str(), image.width, image.height, 3, rgb.data(), image.width * 3)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError(path, "cannot write the PNG (folder missing or not writable?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(path, "cannot move the PNG into place: " + ec.message());
  }
}

} // namespace stylevo::gui
