// A pattern on a small synthetic garment: an open cylinder (r 10 cm, h 40 cm) with one seam around its middle, so
// two tube panels that are cut open into rectangles. Its files are read back by independent tools: ezdxf (DXF),
// an XML parser and rsvg-convert (SVG), pdftoppm (PDF); bad input fails with a clear error and writes nothing.
#include "core/pattern/pattern_export.h"

#include "core/mesh/primitives.h"
#include "core/util/error.h"
#include "support/meshes.h"
#include "support/png_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <queue>

namespace stylevo {
namespace {

constexpr double kR = 10.0, kH = 40.0;

struct Fixture {
  GarmentDomain domain{makeCylinder(kR, kH, 0.8)};
  Design design;
  DesignField field;
  Pattern pattern;
  Fixture() {
    design.name = "ring";
    const DesignFieldOptions o;
    field.resize(domain.surface.numVertices());
    for (int v = 0; v < domain.surface.numVertices(); ++v) {
      const double g = std::abs(domain.surface.positions()(v, 1) - 0.5 * kH); // distance to the seam
      field[v] = g < o.deltaD ? (g - o.deltaD) * o.dMin / o.deltaD : g - o.deltaD;
    }
    PatternOptions options;
    options.sheetWidth = 100.0;
    pattern = makePattern({&domain, &design, &field, "test size"}, options);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

int run(const std::string& command) {
  return std::system(command.c_str());
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(PatternExport, TwoTubesCutOpenIntoRectangles) {
  const Pattern& p = fixture().pattern;
  ASSERT_EQ(p.pieces.size(), 2u);
  int cuts = 0, garmentEdges = 0;
  double area = 0.0;
  for (const PatternPiece& piece : p.pieces) {
    area += piece.area2d;
    EXPECT_EQ(piece.cuts.size(), 1u) << piece.name; // a tube has two boundary loops
    EXPECT_EQ(piece.distortion.flippedTriangles, 0);
    // Half the tube each, to the seam's placement (within a mesh edge of y = h / 2: measured 1.7 %).
    EXPECT_NEAR(piece.area2d, M_PI * kR * kH, 0.025 * M_PI * kR * kH);
    EXPECT_NEAR(piece.distortion.areaRatio, 1.0, 0.005);
    for (const PieceEdge& e : piece.edges) {
      cuts += e.kind == EdgeKind::Cut;
      garmentEdges += e.kind == EdgeKind::Garment;
    }
    // Grain vertical: the cylinder's axis is up, so the piece is 2 pi r wide, h / 2 tall (+ allowances).
    EXPECT_NEAR(piece.cutMax.y() - piece.cutMin.y(), 0.5 * kH + 2.0, 0.02 * kH);
  }
  EXPECT_EQ(cuts, 4);         // two sides of each piece's cut
  EXPECT_EQ(garmentEdges, 2); // the rims
  EXPECT_NEAR(area, 2.0 * M_PI * kR * kH, 0.005 * 2.0 * M_PI * kR * kH);
  // The ring seam pairs the two pieces with equal lengths (split in two where the pieces' cuts meet it); each cut
  // pairs a piece with itself.
  double ring = 0.0;
  size_t notches = 0;
  for (const Seam& s : p.seams) {
    EXPECT_NEAR(s.length2dA, s.length2dB, 0.005 * s.length3d);
    if (s.pieceA != s.pieceB) {
      ring += s.length3d;
      notches += s.notchArcLengths.size();
    } else {
      EXPECT_NEAR(s.length3d, 0.5 * kH, 0.2 * kH); // a cut runs from rim to seam (edge path)
    }
  }
  EXPECT_NEAR(ring, 2.0 * M_PI * kR, 0.01 * 2.0 * M_PI * kR);
  EXPECT_GE(notches, 4u); // every 10 cm along each part of the ring
  EXPECT_LE(notches, 6u);
  // Layout: inside the sheet, no overlap of the cut lines' boxes.
  const PatternPiece &a = p.pieces[0], &b = p.pieces[1];
  const Eigen::Vector2d a0 = a.cutMin + a.offset, a1 = a.cutMax + a.offset;
  const Eigen::Vector2d b0 = b.cutMin + b.offset, b1 = b.cutMax + b.offset;
  EXPECT_TRUE(a1.x() <= b0.x() || b1.x() <= a0.x() || a1.y() <= b0.y() || b1.y() <= a0.y());
  for (const auto& q : {a0, b0}) EXPECT_GE(q.minCoeff(), -1e-9);
  for (const auto& q : {a1, b1}) EXPECT_LE(q.x(), 100.0 + 1e-9);
}

TEST(PatternExport, FilesReadBackWithIndependentTools) {
  const std::string dir = test::outputPath("pattern_ring");
  std::filesystem::remove_all(dir);
  const ExportResult r = exportPattern(fixture().pattern, dir);
  EXPECT_EQ(r.files.size(), 6u);
  // DXF: ezdxf (Debian python3-ezdxf, the system interpreter).
  const std::string script = dir + "/check_dxf.py";
  std::ofstream(script) << "import sys, ezdxf\n"
                           "d = ezdxf.readfile(sys.argv[1])\n"
                           "blocks = [b for b in d.blocks if not b.name.startswith('*')]\n"
                           "assert len(blocks) == 2, len(blocks)\n"
                           "layers = {e.dxf.layer for b in blocks for e in b}\n"
                           "assert {'1', '14', '4', '7', '15'} <= layers, layers\n"
                           "for b in blocks:\n"
                           "    polys = list(b.query('POLYLINE'))\n"
                           "    assert len(polys) == 2 and all(p.is_closed for p in polys), b.name\n"
                           "    assert any(t.dxf.text.startswith('Piece Name:') for t in b.query('TEXT')), b.name\n"
                           "assert len(d.modelspace().query('INSERT')) == 2\n";
  EXPECT_EQ(run("/usr/bin/python3 " + script + " " + dir + "/pieces.dxf"), 0);
  const std::string dxf = readText(dir + "/pieces.dxf");
  for (char c : dxf) ASSERT_LT(static_cast<unsigned char>(c), 128u) << "DXF must be 7-bit ASCII";
  EXPECT_EQ(dxf.find("TABLES"), std::string::npos);
  // SVG: well-formed XML, true size, renders to a PNG with one region per piece below the legend.
  EXPECT_EQ(run("/usr/bin/python3 -c \"import xml.etree.ElementTree as E; r = E.parse('" + dir +
                "/pieces.svg').getroot(); assert r.get('width').endswith('cm')\""),
            0);
  ASSERT_EQ(run("rsvg-convert -z 0.25 -b white " + dir + "/pieces.svg -o " + dir + "/svg.png"), 0);
  const test::Image img = test::loadPng(dir + "/svg.png");
  ASSERT_GT(img.width, 0);
  // 0.25 zoom of 96 dpi: ~9.45 px per cm; skip the 8 cm legend strip.
  const double pxPerCm = img.width / fixture().pattern.layout.sheetWidth;
  const int top = static_cast<int>(std::ceil(8.5 * pxPerCm));
  std::vector<int> label(static_cast<size_t>(img.width) * img.height, -1);
  int regions = 0;
  for (int y = top; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      auto ink = [&](int px, int py) {
        const unsigned char* c = img.at(px, py);
        return c[0] + c[1] + c[2] < 3 * 250;
      };
      if (!ink(x, y) || label[static_cast<size_t>(y) * img.width + x] >= 0) continue;
      int size = 0;
      std::queue<std::pair<int, int>> q;
      q.push({x, y});
      label[static_cast<size_t>(y) * img.width + x] = regions;
      while (!q.empty()) {
        auto [cx, cy] = q.front();
        q.pop();
        ++size;
        for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int nx = cx + dx, ny = cy + dy;
          if (nx < 0 || ny < top || nx >= img.width || ny >= img.height) continue;
          auto& l = label[static_cast<size_t>(ny) * img.width + nx];
          if (l >= 0 || !ink(nx, ny)) continue;
          l = regions;
          q.push({nx, ny});
        }
      }
      if (size > 100) ++regions; // a piece, not a stray antialiased pixel
    }
  EXPECT_EQ(regions, 2);
  // PDF: every page renders.
  EXPECT_EQ(run("pdftoppm -r 10 -png " + dir + "/pieces.pdf " + dir + "/pdf"), 0);
  EXPECT_EQ(run("pdftoppm -r 10 -png -f 1 -l 2 " + dir + "/pieces-tiled-a4.pdf " + dir + "/tile"), 0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/pdf-1.png"));
  const std::string json = readText(dir + "/sewing.json");
  EXPECT_NE(json.find("\"sewsTo\""), std::string::npos);
}

TEST(PatternExport, NoPanelsIsAClearErrorAndWritesNothing) {
  const Fixture& f = fixture();
  const DesignField negative = DesignField::Constant(f.domain.surface.numVertices(), -1.0);
  try {
    makePattern({&f.domain, &f.design, &negative, ""});
    FAIL() << "no panels accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no panels"), std::string::npos) << e.what();
  }
}

TEST(PatternExport, ClosedPanelIsRefusedNamingIt) {
  GarmentDomain sphere(makeSphere(10.0, 2.0));
  Design d;
  const DesignField positive = DesignField::Constant(sphere.surface.numVertices(), 1.0);
  try {
    makePattern({&sphere, &d, &positive, ""});
    FAIL() << "a closed panel was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("panel 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot be cut to a disc"), std::string::npos) << e.what();
  }
}

TEST(PatternExport, FailedExportLeavesNoHalfWrittenFiles) {
  // The target directory is a file: nothing can be written, and nothing is.
  const std::string blocker = test::outputPath("pattern_blocker");
  std::filesystem::remove_all(blocker);
  std::ofstream(blocker) << "not a directory";
  EXPECT_THROW(exportPattern(fixture().pattern, blocker + "/out"), Error);
  EXPECT_FALSE(std::filesystem::exists(blocker + "/out"));
  // An empty pattern: refused before any file.
  const std::string dir = test::outputPath("pattern_empty");
  std::filesystem::remove_all(dir);
  EXPECT_THROW(exportPattern(Pattern{}, dir), Error);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

} // namespace
} // namespace stylevo
