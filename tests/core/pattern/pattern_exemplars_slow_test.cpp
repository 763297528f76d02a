// Patterns of every exemplar design on the default body (assets/designs): flattening without flips, seams whose
// two sides have equal length, notches at equal arc length, a layout without overlap, the pieces' area summing to
// the garment domain's. The patterns are built once per process.
#include "core/pattern/pattern.h"

#include "core/design/curves_to_field.h"
#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/pattern/pattern_layout.h"
#include "core/pattern/seam_allowance.h"
#include "support/bodies.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>

namespace stylevo {
namespace {

struct Built {
  Design design;
  DesignField field;
  Pattern pattern;
  PatternLayout boxLayout; // the same pieces packed by their bounding boxes
};

const std::vector<std::unique_ptr<Built>>& patterns() {
  static const std::vector<std::unique_ptr<Built>> all = [] {
    const DefaultBody& body = test::defaultBody();
    const GarmentDomain& domain = body.domain;
    const HeatGeodesicSolver solver(domain.surface, designFieldHeatOptions());
    std::vector<std::unique_ptr<Built>> out;
    for (const auto& info : exemplarCatalogue()) {
      auto b = std::make_unique<Built>();
      b->design = readDesign(std::string(STYLEVO_ASSET_DIR) + "/designs/" + info.name + ".json", domain.surface);
      b->field = curvesToField(solver, b->design.curves, CurvesToFieldOptions{});
      const auto t0 = std::chrono::steady_clock::now();
      b->pattern = makePattern({&domain, &b->design, &b->field, measurementsLabel(body.measurements)});
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      double worstArea = 0.0;
      for (const auto& p : b->pattern.pieces) worstArea = std::max(worstArea, std::abs(p.distortion.areaRatio - 1.0));
      for (const auto& p : b->pattern.pieces)
        std::printf("  %-28s area %.4f (free %.4f, seam error %.4f) max %.3f p95 %.3f flips %d (free %d) defect %.3f "
                    "spread %.1f\n",
                    p.name.c_str(), p.distortion.areaRatio, p.distortion.freeAreaRatio, p.distortion.freeSeamError,
                    p.distortion.maxStretch, p.distortion.p95Stretch, p.distortion.flippedTriangles,
                    p.distortion.freeFlipped, p.distortion.angleDefect, p.grainSpread);
      int flips = 0, flagged = 0;
      double a2 = 0.0;
      for (const auto& p : b->pattern.pieces) {
        flips += p.distortion.flippedTriangles;
        flagged += p.distortion.flagged;
        a2 += p.area2d;
      }
      std::printf("%-16s flips %d flagged %d area sum %.4f\n", info.name.c_str(), flips, flagged,
                  a2 / domain.surface.totalArea());
      double p95 = 0.0, seamError = 0.0;
      int lscm = 0;
      for (const auto& p : b->pattern.pieces) {
        p95 = std::max(p95, p.distortion.p95Stretch);
        lscm += p.distortion.freeFlipped;
      }
      for (const Seam& s : b->pattern.seams)
        seamError =
            std::max({seamError, std::abs(s.length2dA / s.length3d - 1.0), std::abs(s.length2dB / s.length3d - 1.0)});
      std::vector<PatternPiece> copy = b->pattern.pieces;
      b->boxLayout = layoutPiecesByBox(copy, b->pattern.layout.sheetWidth, b->pattern.options.gap);
      std::printf("| %-16s | %2zu | %6d | %4d | %.4f | %.3f | %.5f | %6.1f | %.3f | box %6.1f | %.3f | %.2f |\n",
                  info.name.c_str(), b->pattern.pieces.size(), flips, lscm, worstArea, p95, seamError,
                  b->pattern.layout.length, b->pattern.layout.utilisation, b->boxLayout.length,
                  b->boxLayout.utilisation, sec);
      out.push_back(std::move(b));
    }
    return out;
  }();
  return all;
}

// Every piece of every exemplar flattens without a folded triangle, within the 3 % area bound (measured: worst
// 1.3 %; fitting the free ARAP map's boundary alone, before the seam-constrained solve, grew saddle-shaped pieces by
// up to +5.7 %), so none is flagged. Where the free ARAP map was measured (the constrained solve's fallback) it keeps
// the area.
TEST(PatternExemplars, PiecesFlattenWithoutFoldsWithinTheAreaBound) {
  for (const auto& b : patterns())
    for (const auto& p : b->pattern.pieces) {
      SCOPED_TRACE(b->pattern.designName + " " + p.name);
      EXPECT_EQ(p.distortion.flippedTriangles, 0);
      if (p.distortion.freeMeasured) {
        EXPECT_NEAR(p.distortion.freeAreaRatio, 1.0, 0.01);
      }
      EXPECT_LE(std::abs(p.distortion.areaRatio - 1.0), 0.03);
      EXPECT_FALSE(p.distortion.flagged) << p.distortion.flagReason;
      EXPECT_LT(p.distortion.p95Stretch, 0.25);
    }
}

// The pieces' flat areas sum to the garment domain's area within 3 % (measured -0.5 ... +0.6 %; +3.4 % on
// spiral_legs before the seam-constrained solve).
TEST(PatternExemplars, AreaSumWithinThreePercentOfTheDomain) {
  for (const auto& b : patterns()) {
    double area2d = 0.0;
    for (const auto& p : b->pattern.pieces) area2d += p.area2d;
    EXPECT_NEAR(area2d / b->pattern.domainArea, 1.0, 0.03) << b->pattern.designName;
  }
}

TEST(PatternExemplars, SeamSidesHaveEqualLengths) {
  for (const auto& b : patterns())
    for (const Seam& s : b->pattern.seams) {
      SCOPED_TRACE(b->pattern.designName);
      EXPECT_NEAR(s.length2dA, s.length3d, 0.005 * s.length3d);
      EXPECT_NEAR(s.length2dB, s.length3d, 0.005 * s.length3d);
      const PieceEdge& ea = b->pattern.pieces[s.pieceA].edges[s.edgeA];
      const PieceEdge& eb = b->pattern.pieces[s.pieceB].edges[s.edgeB];
      EXPECT_NEAR(ea.length3d, eb.length3d, 1e-9 * s.length3d); // one 3D polyline for both sides
      EXPECT_NEAR(ea.length2d, eb.length2d, 0.005 * s.length3d);
    }
}

// 2D arc length along a piece's edge from its start to the point nearest `q` on it.
double arcLengthTo(const PatternPiece& p, const PieceEdge& e, const Eigen::Vector2d& q) {
  const int n = static_cast<int>(p.sewLine.size());
  double acc = 0.0, best = 1e300, at = 0.0;
  for (int c = 0; c < e.count; ++c) {
    const Eigen::Vector2d a = p.sewLine[(e.first + c) % n], b = p.sewLine[(e.first + c + 1) % n];
    const double len = (b - a).norm();
    const double t = len > 0.0 ? std::clamp((q - a).dot(b - a) / (len * len), 0.0, 1.0) : 0.0;
    const double d = (a + t * (b - a) - q).norm();
    if (d < best) {
      best = d;
      at = acc + t * len;
    }
    acc += len;
  }
  return at;
}

TEST(PatternExemplars, NotchesOfASeamSitAtEqualArcLength) {
  for (const auto& b : patterns()) {
    const Pattern& pat = b->pattern;
    for (int si = 0; si < static_cast<int>(pat.seams.size()); ++si) {
      const Seam& s = pat.seams[si];
      const PatternPiece &pa = pat.pieces[s.pieceA], &pb = pat.pieces[s.pieceB];
      std::vector<const Notch*> na, nb;
      for (const Notch& n : pa.notches)
        if (!n.junction && n.edge == s.edgeA) na.push_back(&n);
      for (const Notch& n : pb.notches)
        if (!n.junction && n.edge == s.edgeB) nb.push_back(&n);
      if (s.pieceA == s.pieceB) continue; // a cut: both sides on one piece, checked through lengths
      ASSERT_EQ(na.size(), s.notchArcLengths.size()) << pat.designName;
      ASSERT_EQ(nb.size(), s.notchArcLengths.size()) << pat.designName;
      const double ra = pa.edges[s.edgeA].length2d / s.length3d, rb = pb.edges[s.edgeB].length2d / s.length3d;
      for (size_t k = 0; k < na.size(); ++k) {
        // A measures from its start, B from its end (it runs the other way); both at the same 3D arc length.
        const double sa = arcLengthTo(pa, pa.edges[s.edgeA], na[k]->position) / ra;
        const double sb = s.length3d - arcLengthTo(pb, pb.edges[s.edgeB], nb[k]->position) / rb;
        EXPECT_NEAR(sa, na[k]->arcLength3d, 0.005 * s.length3d) << pat.designName;
        EXPECT_NEAR(sb, nb[k]->arcLength3d, 0.005 * s.length3d) << pat.designName;
        EXPECT_NEAR(na[k]->arcLength3d, nb[k]->arcLength3d, 1e-9);
      }
    }
  }
}

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    const double v = (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
    return (v > 0.0) - (v < 0.0);
  };
  return orient(a, b, c) * orient(a, b, d) <= 0 && orient(c, d, a) * orient(c, d, b) <= 0;
}

bool inside(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y() > q.y()) != (poly[j].y() > q.y()) &&
        q.x() < poly[j].x() + (q.y() - poly[j].y()) / (poly[i].y() - poly[j].y()) * (poly[i].x() - poly[j].x()))
      in = !in;
  return in;
}

// Sheet outline of a piece's cut line.
std::vector<Eigen::Vector2d> placed(const PatternPiece& p) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& q : p.cutLine) out.push_back(q + p.offset);
  return out;
}

// The layout packs the pieces by their shapes: cut lines inside the sheet, no two crossing or nested, grain
// vertical (turned pieces by 180 degrees only), a marker no longer than the bounding-box packing's and a fabric
// utilisation above what the box packing reached on any exemplar (0.43; measured with the shape packing: 0.29-0.55).
TEST(PatternExemplars, LayoutPacksShapesWithoutOverlap) {
  for (const auto& b : patterns()) {
    const Pattern& pat = b->pattern;
    std::vector<std::vector<Eigen::Vector2d>> outline;
    std::vector<Eigen::Vector2d> lo, hi;
    for (const PatternPiece& p : pat.pieces) {
      outline.push_back(placed(p));
      lo.push_back(outline.back()[0]);
      hi.push_back(outline.back()[0]);
      for (const auto& q : outline.back()) {
        lo.back() = lo.back().cwiseMin(q);
        hi.back() = hi.back().cwiseMax(q);
      }
      EXPECT_GE(lo.back().x(), -1e-9);
      EXPECT_GE(lo.back().y(), -1e-9);
      EXPECT_LE(hi.back().x(), pat.layout.sheetWidth + 1e-9);
      EXPECT_LE(hi.back().y(), pat.layout.length + 1e-9);
      // Grain vertical: up, or down on a turned piece.
      const Eigen::Vector2d g = (p.grainTo - p.grainFrom).normalized();
      EXPECT_NEAR(g.x(), 0.0, 1e-9);
      EXPECT_NEAR(g.y(), p.turned ? -1.0 : 1.0, 1e-9);
    }
    for (size_t i = 0; i < outline.size(); ++i)
      for (size_t j = i + 1; j < outline.size(); ++j) {
        if (hi[i].x() < lo[j].x() || hi[j].x() < lo[i].x() || hi[i].y() < lo[j].y() || hi[j].y() < lo[i].y()) continue;
        bool cross = inside(outline[i], outline[j][0]) || inside(outline[j], outline[i][0]);
        const auto &A = outline[i], &B = outline[j];
        for (size_t a = 0; a < A.size() && !cross; ++a) {
          const Eigen::Vector2d a0 = A[a], a1 = A[(a + 1) % A.size()];
          if (std::max(a0.x(), a1.x()) < lo[j].x() || std::min(a0.x(), a1.x()) > hi[j].x() ||
              std::max(a0.y(), a1.y()) < lo[j].y() || std::min(a0.y(), a1.y()) > hi[j].y())
            continue;
          for (size_t c = 0; c < B.size() && !cross; ++c) cross = segmentsCross(a0, a1, B[c], B[(c + 1) % B.size()]);
        }
        EXPECT_FALSE(cross) << pat.designName << ": " << pat.pieces[i].name << " overlaps " << pat.pieces[j].name;
      }
    EXPECT_LE(pat.layout.length, b->boxLayout.length + 1e-9) << pat.designName;
    EXPECT_GT(pat.layout.utilisation, 0.28) << pat.designName;
    EXPECT_GT(pat.layout.utilisation, b->boxLayout.utilisation) << pat.designName;
    EXPECT_LT(pat.layout.utilisation, 1.0);
  }
}

// The panels tile the garment domain exactly in 3D (no band left out, nothing counted twice).
TEST(PatternExemplars, PanelsTileTheGarmentDomain) {
  for (const auto& b : patterns()) {
    double area3d = 0.0;
    for (const auto& p : b->pattern.pieces) area3d += p.area3d;
    EXPECT_NEAR(area3d, b->pattern.domainArea, 1e-6 * b->pattern.domainArea) << b->pattern.designName;
  }
}

TEST(PatternExemplars, SymmetricDesignsComeInPairs) {
  for (size_t i = 0; i < patterns().size(); ++i) {
    const Pattern& pat = patterns()[i]->pattern;
    if (!exemplarCatalogue()[i].symmetric) continue;
    for (const auto& p : pat.pieces)
      if (p.mirrorPiece >= 0) {
        EXPECT_EQ(pat.pieces[p.mirrorPiece].mirrorPiece, &p - pat.pieces.data());
        EXPECT_EQ(p.quantity, "cut 1 pair");
        EXPECT_NEAR(p.area3d, pat.pieces[p.mirrorPiece].area3d, 0.03 * p.area3d) << pat.designName << " " << p.name;
      }
  }
}

} // namespace
} // namespace stylevo
