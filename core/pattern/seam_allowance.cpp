#include "core/pattern/seam_allowance.h"

#include "core/util/error.h"

#include <polyclipping/clipper.hpp>

#include <cmath>

namespace stylevo {
namespace {

constexpr double kScale = 1e4; // Clipper works on integers: 0.1 micrometre per unit

ClipperLib::IntPoint toInt(const Eigen::Vector2d& p) {
  return ClipperLib::IntPoint(static_cast<ClipperLib::cInt>(std::llround(p.x() * kScale)),
                              static_cast<ClipperLib::cInt>(std::llround(p.y() * kScale)));
}

} // namespace

double polygonArea(const std::vector<Eigen::Vector2d>& polygon) {
  double a = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& p = polygon[i];
    const Eigen::Vector2d& q = polygon[(i + 1) % polygon.size()];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * a;
}

std::vector<Eigen::Vector2d> offsetSewLine(const std::vector<Eigen::Vector2d>& sewLine,
                                           const std::vector<AllowanceRun>& runs, bool roundJoins) {
  const int n = static_cast<int>(sewLine.size());
  if (n < 3) throw Error("seam allowance: sew line has fewer than 3 points");
  ClipperLib::Path sew;
  for (const auto& p : sewLine) sew.push_back(toInt(p));
  ClipperLib::Paths pieces{sew};
  const ClipperLib::JoinType join = roundJoins ? ClipperLib::jtRound : ClipperLib::jtMiter;
  const ClipperLib::EndType end = roundJoins ? ClipperLib::etOpenRound : ClipperLib::etOpenSquare;
  for (const AllowanceRun& run : runs) {
    if (run.allowance <= 0.0) continue;
    ClipperLib::Path path;
    for (int k = 0; k <= run.count; ++k) path.push_back(sew[(run.first + k) % n]);
    ClipperLib::ClipperOffset offset(2.0, 0.01 * kScale); // arcs within 0.1 mm
    offset.AddPath(path, join, end);
    ClipperLib::Paths out;
    offset.Execute(out, run.allowance * kScale);
    pieces.insert(pieces.end(), out.begin(), out.end());
  }
  ClipperLib::Clipper clipper;
  clipper.AddPaths(pieces, ClipperLib::ptSubject, true);
  ClipperLib::Paths united;
  clipper.Execute(ClipperLib::ctUnion, united, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  // The outer boundary: the polygon of largest area (holes, if any, are inside the sew line and irrelevant).
  int best = -1;
  double bestArea = 0.0;
  for (size_t i = 0; i < united.size(); ++i) {
    const double a = std::abs(ClipperLib::Area(united[i]));
    if (a > bestArea) {
      bestArea = a;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) throw Error("seam allowance: the offset is empty");
  std::vector<Eigen::Vector2d> outline;
  for (const auto& p : united[best]) outline.emplace_back(p.X / kScale, p.Y / kScale);
  if (polygonArea(outline) < 0.0) std::reverse(outline.begin(), outline.end());
  return outline;
}

} // namespace stylevo
