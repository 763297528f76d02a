#include "core/mesh/normalize.h"

#include "core/util/error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace stylevo {
namespace {

std::string axisName(const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(v[k]) > 0.5) return std::string(v[k] > 0 ? "+" : "-") + "XYZ"[k];
  return "";
}

std::string format(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Horizontal bounding-box area of the vertices whose height along `up` lies in [lo, hi].
double slabSpread(const Eigen::MatrixX3d& p, int up, double lo, double hi) {
  const int a = (up + 1) % 3, b = (up + 2) % 3;
  double minA = INFINITY, maxA = -INFINITY, minB = INFINITY, maxB = -INFINITY;
  bool any = false;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const double h = p(i, up);
    if (h < lo || h > hi) continue;
    any = true;
    minA = std::min(minA, p(i, a));
    maxA = std::max(maxA, p(i, a));
    minB = std::min(minB, p(i, b));
    maxB = std::max(maxB, p(i, b));
  }
  return any ? (maxA - minA) * (maxB - minB) : 0.0;
}

// Mean of coordinate `axis` over vertices whose height along `up` lies in [lo, hi]; NaN when none.
double slabMean(const Eigen::MatrixX3d& p, int up, int axis, double lo, double hi) {
  double sum = 0;
  int n = 0;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const double h = p(i, up);
    if (h < lo || h > hi) continue;
    sum += p(i, axis);
    ++n;
  }
  return n ? sum / n : NAN;
}

// Connected pieces of the surface crossing the band [lo, hi] along `axis`: the faces with a corner in the band,
// joined through shared corners.
int bandPieces(const Eigen::MatrixX3d& p, const Eigen::MatrixX3i& faces, int axis, double lo, double hi) {
  std::vector<int> parent(static_cast<size_t>(p.rows()), -1); // -1: not in the band
  auto find = [&](int v) {
    while (parent[static_cast<size_t>(v)] != v) {
      parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
      v = parent[static_cast<size_t>(v)];
    }
    return v;
  };
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    bool in = false;
    for (int k = 0; k < 3; ++k) {
      const double h = p(faces(f, k), axis);
      in = in || (h >= lo && h <= hi);
    }
    if (!in) continue;
    for (int k = 0; k < 3; ++k)
      if (parent[static_cast<size_t>(faces(f, k))] < 0) parent[static_cast<size_t>(faces(f, k))] = faces(f, k);
    const int a = find(faces(f, 0));
    for (int k = 1; k < 3; ++k) {
      const int b = find(faces(f, k));
      if (b != a) parent[static_cast<size_t>(b)] = a;
    }
  }
  int n = 0;
  for (size_t v = 0; v < parent.size(); ++v) n += parent[v] == static_cast<int>(v);
  return n;
}

// At how many of six levels (6 to 30 % of the extent from either end) the pieces crossing thin bands differ
// between the two ends along `axis`: two legs against the head, neck or trunk along the height; an arm against an
// arm along a T-pose span. Ears, fingers or a raised arm change a count at a level or two.
int levelsDiffering(const Eigen::MatrixX3d& p, const Eigen::MatrixX3i& faces, int axis, double lo, double hi) {
  const double E = hi - lo;
  int n = 0;
  for (double f : {0.06, 0.10, 0.14, 0.20, 0.25, 0.30})
    n += bandPieces(p, faces, axis, lo + (f - 0.01) * E, lo + (f + 0.01) * E) !=
         bandPieces(p, faces, axis, hi - (f + 0.01) * E, hi - (f - 0.01) * E);
  return n;
}

struct UnitRange {
  Units unit;
  double lo, hi; // adult height in this unit
};

} // namespace

Units parseUnits(const std::string& name) {
  std::string s;
  for (char c : name) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "auto") return Units::Auto;
  if (s == "none") return Units::None;
  if (s == "m" || s == "metre" || s == "meter" || s == "metres" || s == "meters") return Units::Metre;
  if (s == "dm" || s == "decimetre" || s == "decimeter") return Units::Decimetre;
  if (s == "cm" || s == "centimetre" || s == "centimeter" || s == "centimetres" || s == "centimeters")
    return Units::Centimetre;
  if (s == "mm" || s == "millimetre" || s == "millimeter" || s == "millimetres" || s == "millimeters")
    return Units::Millimetre;
  if (s == "in" || s == "inch" || s == "inches") return Units::Inch;
  throw Error("unknown unit '" + name + "' (expected auto, none, m, dm, cm, mm or in)");
}

std::string unitsName(Units units) {
  switch (units) {
  case Units::Auto:
    return "auto";
  case Units::None:
    return "none";
  case Units::Metre:
    return "m";
  case Units::Decimetre:
    return "dm";
  case Units::Centimetre:
    return "cm";
  case Units::Millimetre:
    return "mm";
  case Units::Inch:
    return "in";
  }
  return "none";
}

double centimetresPer(Units units) {
  switch (units) {
  case Units::Metre:
    return 100.0;
  case Units::Decimetre:
    return 10.0;
  case Units::Centimetre:
    return 1.0;
  case Units::Millimetre:
    return 0.1;
  case Units::Inch:
    return 2.54;
  case Units::Auto:
  case Units::None:
    return 1.0;
  }
  return 1.0;
}

UpAxisChoice chooseUpAxis(const Eigen::MatrixX3d& p, const Eigen::MatrixX3i& faces) {
  UpAxisChoice c;
  if (p.rows() == 0) return c;
  const Eigen::Vector3d lo = p.colwise().minCoeff(), hi = p.colwise().maxCoeff();
  const Eigen::Vector3d ext = hi - lo;
  ext.maxCoeff(&c.axis);
  if (faces.rows() == 0) return c;
  for (int k = 0; k < 3; ++k)
    if (k != c.axis && ext[k] >= kUpRivalRatio * ext[c.axis]) c.rivals += "XYZ"[k];
  if (!c.rivals.empty() && levelsDiffering(p, faces, c.axis, lo[c.axis], hi[c.axis]) < 3) {
    int pick = -1, best = 2;
    for (char r : c.rivals) {
      const int k = r - 'X', n = levelsDiffering(p, faces, k, lo[k], hi[k]);
      if (n > best) {
        best = n;
        pick = k;
      }
    }
    if (pick >= 0)
      c.axis = pick;
    else
      c.ambiguous = true;
  }
  const int k = c.axis;
  const double E = ext[k];
  for (double f : {0.06, 0.10, 0.14, 0.20, 0.25, 0.30}) {
    const int low = bandPieces(p, faces, k, lo[k] + (f - 0.01) * E, lo[k] + (f + 0.01) * E);
    const int high = bandPieces(p, faces, k, hi[k] - (f + 0.01) * E, hi[k] - (f - 0.01) * E);
    c.lowTwo += low == 2;
    c.highTwo += high == 2;
    if (f < 0.15) {
      c.lowPieces += low;
      c.highPieces += high;
    }
  }
  return c;
}

NormalizeResult normalizeBody(Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces,
                              const NormalizeOptions& options) {
  NormalizeResult res;
  if (positions.rows() == 0) return res;
  const Eigen::Vector3d lo = positions.colwise().minCoeff();
  const Eigen::Vector3d hi = positions.colwise().maxCoeff();
  const Eigen::Vector3d ext = hi - lo;

  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (options.detectUp) {
    const UpAxisChoice choice = chooseUpAxis(positions, faces);
    const int up = choice.axis;
    if (choice.ambiguous)
      res.warnings.push_back(std::string("up axis: the ") + "XYZ"[up] + " and " + choice.rivals +
                             " extents are within 40 % and none has distinct ends (legs, head); took the longest, " +
                             "XYZ"[up]);
    const double H = ext[up];
    // Sign: the legs, two pieces at 6 to 30 % from the bottom (the top has the head, neck and trunk, arms apart
    // from it), when that is clear (three levels more); else the feet spread wider than the head (which raised
    // hands defeat).
    double sign = 0;
    if (choice.lowTwo >= choice.highTwo + 3) sign = 1;
    if (choice.highTwo >= choice.lowTwo + 3) sign = -1;
    const double bottom = slabSpread(positions, up, lo[up], lo[up] + 0.08 * H);
    const double top = slabSpread(positions, up, hi[up] - 0.08 * H, hi[up]);
    if (sign == 0 && bottom > 1.25 * top) sign = 1;
    if (sign == 0 && top > 1.25 * bottom) sign = -1;
    if (sign == 0 && faces.rows() > 0) {
      // Area centroid above mid-height.
      double area = 0, moment = 0;
      for (Eigen::Index f = 0; f < faces.rows(); ++f) {
        const Eigen::Vector3d a = positions.row(faces(f, 0)), b = positions.row(faces(f, 1)),
                              c = positions.row(faces(f, 2));
        const double A = 0.5 * (b - a).cross(c - a).norm();
        area += A;
        moment += A * (a[up] + b[up] + c[up]) / 3.0;
      }
      if (area > 0) {
        const double t = (moment / area - lo[up]) / H;
        if (t > 0.52) sign = 1;
        if (t < 0.48) sign = -1;
      }
    }
    res.upConfident = sign != 0;
    if (sign == 0) sign = 1;
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    u[up] = sign;

    // Front: the toes point ahead of the shins, along the shorter horizontal extent.
    const int a = (up + 1) % 3, b = (up + 2) % 3;
    const int frontAxis = ext[a] < ext[b] ? a : b;
    const double footLo = sign > 0 ? lo[up] : hi[up] - 0.03 * H;
    const double footHi = sign > 0 ? lo[up] + 0.03 * H : hi[up];
    const double shinLo = sign > 0 ? lo[up] + 0.10 * H : hi[up] - 0.20 * H;
    const double shinHi = sign > 0 ? lo[up] + 0.20 * H : hi[up] - 0.10 * H;
    const double offset =
        slabMean(positions, up, frontAxis, footLo, footHi) - slabMean(positions, up, frontAxis, shinLo, shinHi);
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    if (res.upConfident && std::isfinite(offset) && std::abs(offset) > 0.01 * H) {
      f[frontAxis] = offset > 0 ? 1 : -1;
      res.frontAxis = axisName(f);
    } else {
      // Unknown: the candidate giving the smallest rotation (largest trace).
      double bestTrace = -INFINITY;
      for (int k : {a, b})
        for (double s : {1.0, -1.0}) {
          Eigen::Vector3d cand = Eigen::Vector3d::Zero();
          cand[k] = s;
          const double trace = u.cross(cand)[0] + u[1] + cand[2];
          if (trace > bestTrace + 1e-9) {
            bestTrace = trace;
            f = cand;
          }
        }
    }
    R.row(0) = u.cross(f).transpose();
    R.row(1) = u.transpose();
    R.row(2) = f.transpose();
    res.upAxis = axisName(u);
  }
  res.rotation = R;

  // Height along the new up axis, in file units.
  const Eigen::Vector3d newExt = (R * ext).cwiseAbs();
  const double H = newExt[1];
  if (options.units == Units::Auto) {
    static constexpr UnitRange ranges[] = {{Units::Metre, 1.4, 2.1},
                                           {Units::Decimetre, 14.0, 21.0},
                                           {Units::Centimetre, 140.0, 210.0},
                                           {Units::Millimetre, 1400.0, 2100.0},
                                           {Units::Inch, 140.0 / 2.54, 210.0 / 2.54}};
    res.unit = Units::None;
    for (const auto& r : ranges)
      if (H >= r.lo && H <= r.hi) {
        res.unit = r.unit;
        res.unitDetected = true;
      }
    if (!res.unitDetected)
      res.warnings.push_back("height " + format(H) +
                             " (file units) fits no unit for an adult of 1.4-2.1 m; coordinates kept as centimetres");
  } else {
    res.unit = options.units;
  }
  res.scale = centimetresPer(res.unit);
  res.heightCm = H * res.scale;
  if (options.units != Units::Auto && options.units != Units::None && (res.heightCm < 140 || res.heightCm > 210))
    res.warnings.push_back("height " + format(res.heightCm) + " cm in the given unit is not an adult's (140-210 cm)");
  if (options.detectUp && !res.upConfident)
    res.warnings.push_back("up direction along " + res.upAxis.substr(1) + " could not be told; kept the file's sign");

  const Eigen::Matrix3d T = res.scale * R;
  positions = (positions * T.transpose()).eval();
  return res;
}

} // namespace stylevo
