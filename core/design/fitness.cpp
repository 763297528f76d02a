#include "core/design/fitness.h"

#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace stylevo {
namespace {

constexpr double kQuarterPi = M_PI / 4.0;

struct HistogramAccumulator {
  std::vector<double> h;
  double length = 0.0;
  explicit HistogramAccumulator(int m) : h(m, 0.0) {}
  void add(double score, double len, int m) {
    h[scoreBin(score, m)] += len;
    length += len;
  }
  std::vector<double> normalized() const {
    std::vector<double> out(h.size(), 0.0);
    if (length > 0.0)
      for (size_t i = 0; i < h.size(); ++i) out[i] = h[i] / length;
    return out;
  }
};

} // namespace

double segmentAngleScore(const Eigen::Vector3d& l, const Eigen::Vector3d& s) {
  const double denom = l.norm() * s.norm();
  if (!(denom > 0.0)) return 0.0;
  const double theta = std::asin(std::clamp(l.cross(s).norm() / denom, 0.0, 1.0));
  return kQuarterPi - std::abs(kQuarterPi - theta);
}

int scoreBin(double score, int bins) {
  const int i = static_cast<int>(std::floor(score / kQuarterPi * bins));
  return std::clamp(i, 0, bins - 1);
}

double fitnessFromHistogram(const std::vector<double>& h, double mean) {
  const int m = static_cast<int>(h.size());
  if (m < 2) return 0.0;
  const double sigma = (m - 1) / 6.0;
  const double norm = 2.0 / (sigma * std::sqrt(2.0 * M_PI));
  double f = 0.0;
  for (int i = 1; i <= m - 1; ++i) {
    const double x = ((i - 1) - mean) / sigma;
    f += norm * std::exp(-0.5 * x * x) * std::max(0.0, h[i - 1] - h[i]);
  }
  return m * f;
}

FitnessReport evaluateFitness(const Body& body, const DirectionField& field, const std::vector<SurfacePolyline>& curves,
                              const FitnessOptions& options) {
  if (options.bins < 2) throw Error("evaluateFitness: need at least 2 histogram bins");
  if (field.numFaces() != body.numFaces())
    throw Error("evaluateFitness: field has " + std::to_string(field.numFaces()) + " faces, body " + body.name() +
                " has " + std::to_string(body.numFaces()));
  // An empty stroke set gives a field of confidences 0 everywhere (DirectionFieldSolver::solve): there is nothing to
  // score against, and the frames' first edges it holds as directions would give an arbitrary number.
  if (field.magnitudes.size() == body.numFaces() && body.numFaces() > 0 && !(field.magnitudes.maxCoeff() > 0.0))
    throw Error("evaluateFitness: the direction field has no strokes (every confidence is 0)");
  const int m = options.bins;
  const Eigen::Vector4d plane = options.sagittalPlane.value_or(Eigen::Vector4d(1, 0, 0, 0));
  const Eigen::Vector3d pn = plane.head<3>();
  HistogramAccumulator all(m), left(m), right(m);
  FitnessReport report;
  report.curveScores.reserve(curves.size());
  for (size_t c = 0; c < curves.size(); ++c) {
    double lc = 0.0, ec = 0.0;
    for (const FaceSegment& seg : curves[c]) {
      if (seg.face < 0 || seg.face >= body.numFaces())
        throw Error("evaluateFitness: curve " + std::to_string(c) + " has face " + std::to_string(seg.face) +
                    " out of range");
      const Eigen::Vector3d a = body.position(seg.start()), b = body.position(seg.end());
      const Eigen::Vector3d l = b - a;
      const double len = l.norm();
      if (!(len > 0.0)) continue;
      const Eigen::Vector3d s = field.direction(seg.face);
      // A zero or NaN direction has no angle: refuse instead of scoring the segment as aligned (bin 0).
      if (!s.allFinite() || !(s.norm() > 0.0))
        throw Error("evaluateFitness: the direction field has no direction in face " + std::to_string(seg.face) +
                    " (curve " + std::to_string(c) + ")");
      const double e = segmentAngleScore(l, s);
      all.add(e, len, m);
      lc += len;
      ec += len * e;
      // Left/right halves: the segment is straight in 3D, so split it where it crosses the plane.
      const double sa = pn.dot(a) + plane(3), sb = pn.dot(b) + plane(3);
      if (sa >= 0.0 && sb >= 0.0) {
        left.add(e, len, m);
      } else if (sa <= 0.0 && sb <= 0.0) {
        right.add(e, len, m);
      } else {
        const double t = sa / (sa - sb); // fraction of the length on a's side
        (sa > 0.0 ? left : right).add(e, t * len, m);
        (sa > 0.0 ? right : left).add(e, (1.0 - t) * len, m);
      }
    }
    report.curveScores.push_back(lc > 0.0 ? ec / lc : 0.0);
  }
  report.totalLength = all.length;
  report.histogram = all.normalized();
  report.leftHistogram = left.normalized();
  report.rightHistogram = right.normalized();
  report.F = all.length > 0.0 ? fitnessFromHistogram(report.histogram, options.mean) : 0.0;
  report.leftF = left.length > 0.0 ? fitnessFromHistogram(report.leftHistogram, options.mean) : 0.0;
  report.rightF = right.length > 0.0 ? fitnessFromHistogram(report.rightHistogram, options.mean) : 0.0;
  return report;
}

} // namespace stylevo
