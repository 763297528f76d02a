// The contact sheet of a generation (app/gui/contact_sheet.h), GL-free: cells laid out in rows of at most five with
// each thumbnail copied pixel for pixel, a label drawn under each and a title on top; bad input is an error; the PNG
// is written whole (read back with the tests' PNG reader) and an unwritable path names the file.
#include "app/gui/contact_sheet.h"
#include "core/util/error.h"
#include "support/meshes.h"
#include "support/png_image.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using namespace stylevo::gui;

SheetCell solidCell(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, const std::string& label) {
  SheetCell c;
  c.image.width = w;
  c.image.height = h;
  c.image.rgba.resize(static_cast<size_t>(w) * h * 4);
  for (size_t i = 0; i < c.image.rgba.size(); i += 4) {
    c.image.rgba[i] = r;
    c.image.rgba[i + 1] = g;
    c.image.rgba[i + 2] = b;
    c.image.rgba[i + 3] = 255;
  }
  c.label = label;
  return c;
}

int litPixels(const RgbaImage& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += img.rgba[(static_cast<size_t>(y) * img.width + x) * 4] > 150;
  return n;
}

TEST(GuiContactSheet, SevenCellsInTwoRowsWithLabelsAndTitle) {
  std::vector<SheetCell> cells;
  for (int i = 0; i < 7; ++i)
    cells.push_back(solidCell(40, 30, static_cast<std::uint8_t>(20 + 10 * i), 90, 60, "d" + std::to_string(i)));
  const ContactSheetLayout layout;
  const ContactSheet s = composeContactSheet(cells, "generation 3: best F 4.12", layout);
  EXPECT_EQ(s.columns, 5);
  EXPECT_EQ(s.rows, 2);
  ASSERT_EQ(s.cells.size(), 7u);
  EXPECT_EQ(s.image.width, layout.margin + 5 * (40 + layout.margin));
  EXPECT_EQ(s.image.height, layout.titleHeight + layout.margin + 2 * (30 + layout.labelHeight + layout.margin));
  for (int i = 0; i < 7; ++i) {
    const auto& r = s.cells[static_cast<size_t>(i)];
    EXPECT_EQ(r[2] - r[0], 40);
    EXPECT_EQ(r[3] - r[1], 30);
    // Every pixel of the thumbnail is the cell's own colour.
    for (int y = r[1]; y < r[3]; ++y)
      for (int x = r[0]; x < r[2]; ++x) {
        const std::uint8_t* p = &s.image.rgba[(static_cast<size_t>(y) * s.image.width + x) * 4];
        ASSERT_EQ(p[0], 20 + 10 * i);
        ASSERT_EQ(p[1], 90);
      }
    // The label under it has bright glyph pixels; the gap beside it has none.
    EXPECT_GT(litPixels(s.image, r[0], r[3] + 2, r[2], r[3] + layout.labelHeight), 10) << "label of cell " << i;
  }
  EXPECT_GT(litPixels(s.image, 0, 0, s.image.width, layout.titleHeight), 40) << "title";
  const auto& last = s.cells.back();
  EXPECT_EQ(litPixels(s.image, last[2] + 1, last[1], s.image.width, last[3]), 0) << "nothing right of the last cell";
}

TEST(GuiContactSheet, BadInputIsAnErrorAndThePngIsWrittenWhole) {
  EXPECT_THROW(composeContactSheet({}, "t"), stylevo::Error);
  EXPECT_THROW(composeContactSheet({solidCell(10, 10, 1, 1, 1, "a"), solidCell(12, 10, 1, 1, 1, "b")}, "t"),
               stylevo::Error);
  const ContactSheet s = composeContactSheet({solidCell(20, 16, 200, 40, 40, "a")}, "one");
  const std::string png = stylevo::test::outputPath("contact_sheet_unit.png");
  writePng(png, s.image);
  const stylevo::test::Image back = stylevo::test::loadPng(png);
  ASSERT_EQ(back.width, s.image.width);
  ASSERT_EQ(back.height, s.image.height);
  EXPECT_EQ(back.at(s.cells[0][0] + 3, s.cells[0][1] + 3)[0], 200);
  EXPECT_FALSE(std::filesystem::exists(png + ".tmp"));
  try {
    writePng("/nonexistent-folder/sheet.png", s.image);
    FAIL() << "wrote into a missing folder";
  } catch (const stylevo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/sheet.png"), std::string::npos) << e.what();
  }
}

} // namespace
