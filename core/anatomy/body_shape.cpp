#include "core/anatomy/body_shape.h"

#include <algorithm>
#include <cmath>

namespace stylevo::anatomy_detail {
namespace {

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// Polynomial smooth minimum with blend radius k (cm).
double smin(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

double ellipsePerimeter(double a, double b) {
  return M_PI * (3.0 * (a + b) - std::sqrt((3.0 * a + b) * (a + 3.0 * b)));
}

double deg(double d) {
  return d * M_PI / 180.0;
}

} // namespace

void Segment::finish() {
  Eigen::Vector3d d = B - A;
  length = std::max(d.norm(), 1e-6);
  axis = d / length;
  e2 = (e2hint - e2hint.dot(axis) * axis);
  if (e2.norm() < 1e-9) e2 = axis.unitOrthogonal();
  e2.normalize();
  e1 = e2.cross(axis);
  std::sort(keys.begin(), keys.end(), [](const ProfileKey& x, const ProfileKey& y) { return x.t < y.t; });
  double r = std::max(capA, capB);
  for (const auto& k : keys) r = std::max({r, k.a, k.bPos + std::abs(k.off), k.bNeg + std::abs(k.off)});
  centre = 0.5 * (A + B);
  bound = 0.5 * length + r;
}

ProfileKey Segment::profile(double t) const {
  if (keys.size() == 1 || t <= keys.front().t) return keys.front();
  if (t >= keys.back().t) return keys.back();
  size_t i = 1;
  while (i < keys.size() && keys[i].t < t) ++i;
  const ProfileKey& k0 = keys[i - 1];
  const ProfileKey& k1 = keys[i];
  double s = smoothstep((t - k0.t) / std::max(k1.t - k0.t, 1e-9));
  ProfileKey r;
  r.t = t;
  r.a = k0.a + s * (k1.a - k0.a);
  r.bPos = k0.bPos + s * (k1.bPos - k0.bPos);
  r.bNeg = k0.bNeg + s * (k1.bNeg - k0.bNeg);
  r.off = k0.off + s * (k1.off - k0.off);
  r.p = k0.p + s * (k1.p - k0.p);
  return r;
}

SegmentCoords segmentCoords(const Segment& g, const Eigen::Vector3d& p) {
  Eigen::Vector3d ap = p - g.A;
  double tr = ap.dot(g.axis) / g.length;
  double tc = std::clamp(tr, 0.0, 1.0);
  ProfileKey k = g.profile(tc);
  Eigen::Vector3d q = ap - tc * g.length * g.axis;
  double u = q.dot(g.e1), v = q.dot(g.e2) - k.off, w = q.dot(g.axis);
  SegmentCoords c;
  c.t = tr;
  c.su = u / k.a;
  c.sv = v / (v >= 0 ? k.bPos : k.bNeg);
  c.sw = w / (tr < 0 ? g.capA : g.capB);
  return c;
}

Eigen::Vector3d segmentPoint(const Segment& g, const SegmentCoords& c) {
  double tc = std::clamp(c.t, 0.0, 1.0);
  ProfileKey k = g.profile(tc);
  double v = c.sv * (c.sv >= 0 ? k.bPos : k.bNeg) + k.off;
  double w = c.sw * (c.t < 0 ? g.capA : g.capB);
  return g.A + (tc * g.length + w) * g.axis + c.su * k.a * g.e1 + v * g.e2;
}

namespace {

double segField(const Segment& g, const Eigen::Vector3d& p) {
  double far = (p - g.centre).norm() - g.bound;
  if (far > 6.0) return far; // a lower bound, far outside every blend radius
  Eigen::Vector3d ap = p - g.A;
  double tr = ap.dot(g.axis) / g.length;
  double tc = std::clamp(tr, 0.0, 1.0);
  ProfileKey k = g.profile(tc);
  Eigen::Vector3d q = ap - tc * g.length * g.axis;
  double u = q.dot(g.e1), v = q.dot(g.e2) - k.off, w = q.dot(g.axis);
  double b = v >= 0 ? k.bPos : k.bNeg;
  double c = tr < 0 ? g.capA : g.capB;
  double ru = std::abs(u) / k.a, rv = std::abs(v) / b;
  double rxy;
  if (k.p == 2.0) {
    rxy = std::sqrt(ru * ru + rv * rv);
  } else {
    // (ru^p + rv^p)^(1/p) = hi (1 + (lo/hi)^p)^(1/p): one exp/log pair less than three pows
    const double hi = std::max(ru, rv), lo = std::min(ru, rv);
    rxy = hi > 0 ? hi * std::pow(1.0 + std::pow(lo / hi, k.p), 1.0 / k.p) : 0.0;
  }
  double rho = std::sqrt(rxy * rxy + (w / c) * (w / c));
  double r = std::sqrt(u * u + v * v + w * w);
  double rmin = std::min({k.a, b, c});
  if (rho < 1e-9) return -rmin;
  return r * (1.0 - 1.0 / rho);
}

} // namespace

double primField(const ShapeParams& s, int prim, const Eigen::Vector3d& p) {
  return segField(s.seg[static_cast<size_t>(prim)], p);
}

double bodyField(const ShapeParams& s, const Eigen::Vector3d& p0, int parts) {
  Eigen::Vector3d pn(std::abs(p0.x()), p0.y(), p0.z()); // near (left) side
  Eigen::Vector3d pf(-pn.x(), pn.y(), pn.z());          // the far (right) limbs seen as left ones
  auto F = [&](int prim, const Eigen::Vector3d& p) { return segField(s.seg[static_cast<size_t>(prim)], p); };
  auto arm = [&](const Eigen::Vector3d& p) {
    double a = smin(F(PDeltoid, p), F(PUpperArm, p), 3.0);
    a = smin(a, F(PForearm, p), 2.5);
    return smin(a, F(PHand, p), 2.5);
  };
  auto leg = [&](const Eigen::Vector3d& p) {
    double l = smin(F(PThigh, p), F(PShin, p), 3.0);
    return smin(l, F(PFoot, p), 2.0);
  };
  if (parts == kLegs) return smin(leg(pn), leg(pf), 3.0);
  double trunk = F(PTorso, pn);
  trunk = smin(trunk, F(PBust, pn), 3.0);
  trunk = smin(trunk, F(PBust, pf), 3.0);
  if (parts & kTorsoOnly) return trunk;
  trunk = smin(trunk, F(PGirdle, pn), 4.0);
  trunk = smin(trunk, F(PGirdle, pf), 4.0);
  trunk = smin(trunk, F(PNeck, pn), 4.0);
  trunk = smin(trunk, F(PHead, pn), 3.0);
  double f = trunk;
  if (parts & kArms) {
    f = smin(f, arm(pn), 3.0);
    f = smin(f, arm(pf), 3.0);
  }
  if (parts & kLegs) {
    f = smin(f, leg(pn), 3.0);
    f = smin(f, leg(pf), 3.0);
  }
  return f;
}

Eigen::Vector3d fieldGradient(const ShapeParams& s, const Eigen::Vector3d& p, double h) {
  Eigen::Vector3d g;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d a = p, b = p;
    a[i] += h;
    b[i] -= h;
    g[i] = (bodyField(s, a) - bodyField(s, b)) / (2 * h);
  }
  return g;
}

namespace {

// Newton steps onto the zero set (each at most 2 cm) until |field| < tolerance. The gradient by central
// differences (h = 0.02), or by forward ones (h = 0.01) reusing the field value: 4 evaluations a step, not 7.
Eigen::Vector3d newtonProject(const ShapeParams& s, Eigen::Vector3d p, double tolerance, int iterations,
                              bool forwardDifferences) {
  for (int it = 0; it < iterations; ++it) {
    const double f = bodyField(s, p);
    if (std::abs(f) < tolerance) break;
    Eigen::Vector3d g;
    if (forwardDifferences) {
      const double h = 0.01;
      for (int i = 0; i < 3; ++i) {
        Eigen::Vector3d a = p;
        a[i] += h;
        g[i] = (bodyField(s, a) - f) / h;
      }
    } else {
      g = fieldGradient(s, p);
    }
    const double g2 = g.squaredNorm();
    if (g2 < 1e-12) break;
    Eigen::Vector3d step = f * g / g2;
    const double n = step.norm();
    if (n > 2.0) step *= 2.0 / n;
    p -= step;
  }
  return p;
}

} // namespace

Eigen::Vector3d projectToSurface(const ShapeParams& s, Eigen::Vector3d p, int iterations) {
  return newtonProject(s, p, 1e-6, iterations, false);
}

Eigen::Vector3d projectToSurfaceFast(const ShapeParams& s, Eigen::Vector3d p, double tolerance, int iterations) {
  return newtonProject(s, p, tolerance, iterations, true);
}

std::array<double, 7> torsoKeyHeights(const ShapeParams& s) {
  const Segment& t = s.seg[PTorso];
  std::array<double, 7> y{};
  for (size_t i = 0; i < 7; ++i) y[i] = t.A.y() + t.keys[i].t * t.length;
  return y;
}

ShapeParams makeShape(const BodyMeasurements& m, const ShapeCorrection& c) {
  ShapeParams s;
  const double H = m.height;
  s.height = H;
  const bool female = m.preset == BodyPreset::Female;
  Skeleton& k = s.skeleton;

  // ---- torso: vertical segment, keys at crotch base, hip, waist, underbust, chest, armpit, top
  const double yCrotch = m.inseam + c.crotchShift;
  const double yBottom = yCrotch + 0.027 * H; // the bottom dome (cap 0.03 H) reaches down to the crotch
  const double yTop = 0.785 * H;
  std::array<double, 7> ky = {yBottom, yCrotch + 0.05 * H, (female ? 0.625 : 0.61) * H, 0.68 * H, 0.72 * H, 0.75 * H,
                              yTop};
  const double underbust = female ? 0.55 * m.waist + 0.45 * m.chest - 1.0 : 0.35 * m.waist + 0.65 * m.chest;
  std::array<double, 7> kg = {
      0.90 * m.hip,  m.hip, m.waist, underbust, (female ? 0.93 : 1.0) * m.chest, (female ? 0.92 : 0.97) * m.chest,
      0.86 * m.chest};
  // ratios a : front : back, centre offset (front +), exponent
  struct R {
    double a, f, b, off, p;
  };
  std::array<R, 7> kr = female ? std::array<R, 7>{{{1, 0.62, 0.70, 0, 2.2},
                                                   {1, 0.58, 0.80, 0, 2.3},
                                                   {1, 0.64, 0.62, 0, 2.1},
                                                   {1, 0.64, 0.62, 0, 2.1},
                                                   {1, 0.62, 0.62, 0, 2.2},
                                                   {1, 0.64, 0.66, -0.5, 2.2},
                                                   {1, 0.55, 0.62, -1.0, 2.2}}}
                               : std::array<R, 7>{{{1, 0.62, 0.66, 0, 2.2},
                                                   {1, 0.60, 0.76, 0, 2.3},
                                                   {1, 0.70, 0.60, 0, 2.1},
                                                   {1, 0.68, 0.62, 0, 2.1},
                                                   {1, 0.68, 0.64, 0, 2.2},
                                                   {1, 0.66, 0.66, -0.5, 2.2},
                                                   {1, 0.55, 0.62, -1.0, 2.2}}};
  Segment& torso = s.seg[PTorso];
  torso.A = Eigen::Vector3d(0, yBottom, 0);
  torso.B = Eigen::Vector3d(0, yTop, 0);
  torso.e2hint = Eigen::Vector3d::UnitZ();
  torso.capA = 0.03 * H;
  torso.capB = 0.035 * H;
  torso.keys.clear();
  for (size_t i = 0; i < 7; ++i) {
    const R& r = kr[i];
    double unit = 0.5 * (ellipsePerimeter(r.a, r.f) + ellipsePerimeter(r.a, r.b));
    double sc = kg[i] * c.torso[i] / unit;
    ProfileKey pk;
    pk.t = (ky[i] - yBottom) / (yTop - yBottom);
    pk.a = r.a * sc;
    pk.bPos = r.f * sc;
    pk.bNeg = r.b * sc;
    pk.off = r.off;
    pk.p = r.p;
    torso.keys.push_back(pk);
  }
  torso.finish();
  s.torsoTargets = kg;
  const ProfileKey chestKey = torso.keys[4];

  // ---- neck and head
  const double rn = m.neck * c.neck / (2 * M_PI);
  Segment& neck = s.seg[PNeck];
  neck.A = Eigen::Vector3d(0, 0.80 * H, -1.8);
  neck.B = Eigen::Vector3d(0, 0.875 * H, -0.6);
  neck.e2hint = Eigen::Vector3d::UnitZ();
  neck.keys = {{0, rn * 1.08, rn * 1.0, rn * 1.1, 0, 2}, {1, rn * 1.0, rn * 0.95, rn * 1.05, 0, 2}};
  neck.capA = neck.capB = 2.0;
  neck.finish();
  const double ry = 0.0655 * H;
  const double yHead = H - ry;
  Segment& head = s.seg[PHead];
  head.A = Eigen::Vector3d(0, yHead - 0.35 * ry, 0.8);
  head.B = Eigen::Vector3d(0, yHead + 0.35 * ry, 0.8);
  head.e2hint = Eigen::Vector3d::UnitZ();
  double hw = (female ? 0.043 : 0.044) * H, hd = (female ? 0.051 : 0.052) * H;
  head.keys = {{0, hw * 0.92, hd * 0.95, hd * 0.9, 0, 2}, {1, hw, hd, hd, 0, 2}};
  head.capA = head.capB = 0.65 * ry;
  head.finish();

  // ---- bust / pectoral
  Segment& bust = s.seg[PBust];
  {
    double rx = (female ? 0.038 : 0.045) * H, rY = (female ? 0.034 : 0.03) * H, rz = (female ? 0.03 : 0.018) * H;
    double bx = (female ? 0.05 : 0.055) * H;
    double zf = chestKey.bPos - rz * (female ? 0.55 : 0.9);
    Eigen::Vector3d ctr(bx, ky[4] + (female ? -1.0 : 1.5), zf);
    bust.A = ctr - Eigen::Vector3d(0, 0.2 * rY, 0);
    bust.B = ctr + Eigen::Vector3d(0, 0.2 * rY, 0);
    bust.e2hint = Eigen::Vector3d::UnitZ();
    bust.keys = {{0, rx, rz, rz, 0, 2}};
    bust.capA = bust.capB = 0.8 * rY;
    bust.finish();
  }

  // ---- shoulders and arms (left; x > 0)
  const Eigen::Vector3d js(0.5 * m.shoulderWidth - 3.0 + c.shoulderX, 0.79 * H, -0.5);
  Eigen::Vector3d dir(std::sin(deg(40)), -std::cos(deg(40)), 0.06);
  dir.normalize();
  const double lu = 0.54 * m.armLength * c.armScale, lf = 0.44 * m.armLength * c.armScale;
  const Eigen::Vector3d elbow = js + lu * dir, wrist = elbow + lf * dir;
  const double hl = (female ? 0.105 : 0.108) * H;
  const Eigen::Vector3d handTip = wrist + hl * dir;
  const double ra = (female ? 0.30 : 0.31) * m.chest / (2 * M_PI);
  Segment& girdle = s.seg[PGirdle];
  girdle.A = Eigen::Vector3d(0, 0.80 * H, -1.8);
  girdle.B = js + Eigen::Vector3d(0, 1.0, -0.5);
  girdle.e2hint = Eigen::Vector3d::UnitZ();
  girdle.keys = {{0, 5.5, 5.0, 5.5, 0, 2}, {1, 4.8, 4.8, 4.8, 0, 2}};
  girdle.capA = girdle.capB = 4.0;
  girdle.finish();
  Segment& delt = s.seg[PDeltoid];
  delt.A = js - 1.0 * dir;
  delt.B = js + 7.0 * dir;
  delt.e2hint = Eigen::Vector3d::UnitZ();
  delt.keys = {{0, ra * 1.05, ra * 1.1, ra * 1.1, 0, 2},
               {0.5, ra * 1.08, ra * 1.12, ra * 1.12, 0, 2},
               {1, ra * 0.92, ra * 0.95, ra * 0.95, 0, 2}};
  delt.capA = delt.capB = 3.0;
  delt.finish();
  Segment& ua = s.seg[PUpperArm];
  ua.A = js;
  ua.B = elbow;
  ua.e2hint = Eigen::Vector3d::UnitZ();
  ua.keys = {{0, ra * 0.95, ra * 1.02, ra * 1.02, 0, 2},
             {0.4, ra * 0.95, ra, ra * 1.05, 0, 2},
             {1, ra * 0.72, ra * 0.76, ra * 0.76, 0, 2}};
  ua.capA = ua.capB = ra * 0.75;
  ua.finish();
  Segment& fa = s.seg[PForearm];
  fa.A = elbow;
  fa.B = wrist;
  fa.e2hint = Eigen::Vector3d::UnitZ();
  fa.keys = {{0, ra * 0.74, ra * 0.76, ra * 0.76, 0, 2},
             {0.3, ra * 0.76, ra * 0.84, ra * 0.84, 0, 2},
             {1, ra * 0.45, ra * 0.58, ra * 0.58, 0, 2}};
  fa.capA = fa.capB = ra * 0.5;
  fa.finish();
  Segment& hand = s.seg[PHand];
  hand.A = wrist + 0.5 * dir;
  hand.B = handTip - 2.5 * dir;
  hand.e2hint = Eigen::Vector3d::UnitZ();
  double hs = hl / 18.9;
  hand.keys = {{0, 2.0 * hs, 3.3 * hs, 3.3 * hs, 0, 2.6},
               {0.45, 1.8 * hs, 4.0 * hs, 4.0 * hs, 0, 2.6},
               {1, 1.5 * hs, 3.0 * hs, 3.0 * hs, 0, 2.6}};
  hand.capA = 2.5;
  hand.capB = 2.5;
  hand.finish();

  // ---- legs (left)
  const double hx = 0.095 * m.hip;
  const Eigen::Vector3d hipJ(hx, yCrotch + 0.045 * H, 0.5);
  const double yKnee = 0.285 * H, yAnkle = 0.045 * H;
  const double spread = std::tan(deg(4.5));
  const Eigen::Vector3d knee(hx + spread * (hipJ.y() - yKnee), yKnee, 0.8);
  const Eigen::Vector3d ankle(hx + spread * (hipJ.y() - yAnkle), yAnkle, -0.5);
  const double rt = m.thigh * c.thigh / (2 * M_PI);
  // thigh girth measured 4 cm below the crotch: express that level as t on the thigh segment
  Segment& th = s.seg[PThigh];
  th.A = hipJ;
  th.B = knee;
  th.e2hint = Eigen::Vector3d::UnitZ();
  double tT = std::clamp((hipJ.y() - (yCrotch - 4.0)) / (hipJ.y() - yKnee), 0.05, 0.5);
  th.keys = {{0, rt * 0.98, rt * 1.05, rt * 1.12, 0, 2},
             {tT, rt * 0.94, rt * 1.02, rt * 1.06, 0, 2},
             {0.6, rt * 0.78, rt * 0.84, rt * 0.84, 0, 2},
             {1, rt * 0.60, rt * 0.64, rt * 0.66, 0, 2}};
  th.capA = rt;
  th.capB = rt * 0.6;
  th.finish();
  Segment& sh = s.seg[PShin];
  sh.A = knee;
  sh.B = ankle;
  sh.e2hint = Eigen::Vector3d::UnitZ();
  sh.keys = {{0, rt * 0.60, rt * 0.64, rt * 0.66, 0, 2},
             {0.3, rt * 0.62, rt * 0.6, rt * 0.82, 0, 2},
             {1, rt * 0.38, rt * 0.4, rt * 0.42, 0, 2}};
  sh.capA = rt * 0.6;
  sh.capB = rt * 0.4;
  sh.finish();
  Segment& ft = s.seg[PFoot];
  const double fl = (female ? 0.148 : 0.152) * H, fs = fl / 26.0;
  ft.A = Eigen::Vector3d(ankle.x(), 3.2 * fs, ankle.z() - 5.0 * fs + 3.0 * fs);
  ft.B = Eigen::Vector3d(ankle.x() + 1.5 * fs, 2.4 * fs, ankle.z() - 5.0 * fs + fl - 3.5 * fs);
  ft.e2hint = Eigen::Vector3d::UnitY();
  ft.keys = {{0, 3.2 * fs, 3.4 * fs, 3.2 * fs, 0, 2.4},
             {0.25, 3.6 * fs, 3.6 * fs, 3.05 * fs, 0, 2.4},
             {0.7, 4.6 * fs, 2.2 * fs, 2.64 * fs, 0, 2.4},
             {1, 4.0 * fs, 1.4 * fs, 2.4 * fs, 0, 2.4}};
  ft.capA = 3.0 * fs;
  ft.capB = 3.5 * fs;
  ft.finish();
  // make the sole flat at y = 0: bNeg = height of the axis above the floor (e2 ~ up)
  for (auto& key : ft.keys) {
    Eigen::Vector3d ctr = ft.A + key.t * ft.length * ft.axis;
    key.bNeg = ctr.y() / std::max(ft.e2.y(), 0.5);
  }
  ft.finish();

  // ---- skeleton
  k.pelvis = Eigen::Vector3d(0, hipJ.y(), 0);
  k.chest = Eigen::Vector3d(0, ky[4], 0);
  k.neck = Eigen::Vector3d(0, 0.82 * H, -1.5);
  k.head = Eigen::Vector3d(0, yHead, 0.8);
  k.leftShoulder = js;
  k.leftElbow = elbow;
  k.leftWrist = wrist;
  k.leftHandTip = handTip;
  k.leftHip = hipJ;
  k.leftKnee = knee;
  k.leftAnkle = ankle;
  k.leftToe = ft.B + ft.capB * ft.axis;
  auto mir = [](const Eigen::Vector3d& p) { return Eigen::Vector3d(-p.x(), p.y(), p.z()); };
  k.rightShoulder = mir(js);
  k.rightElbow = mir(elbow);
  k.rightWrist = mir(wrist);
  k.rightHandTip = mir(handTip);
  k.rightHip = mir(hipJ);
  k.rightKnee = mir(knee);
  k.rightAnkle = mir(ankle);
  k.rightToe = mir(k.leftToe);
  return s;
}

double implicitGirth(const ShapeParams& s, const Eigen::Vector3d& centre, int rays, int parts) {
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(static_cast<size_t>(rays));
  for (int i = 0; i < rays; ++i) {
    double a = 2 * M_PI * i / rays;
    Eigen::Vector3d d(std::cos(a), 0, std::sin(a));
    // March out to the first exit. Inside, -field is about the distance to the boundary along a ray from the
    // section centre, so the step follows it (90 %, at least 2.5 mm so gaps wider than that are not jumped).
    double lo = 0, flo = bodyField(s, centre, parts), hi = 0, fhi = 0;
    bool found = false;
    for (double r = 0; r < 80;) {
      const double f = r == 0 ? flo : bodyField(s, centre + r * d, parts);
      if (f > 0) {
        hi = r;
        fhi = f;
        found = true;
        break;
      }
      lo = r;
      flo = f;
      r += std::clamp(-0.9 * f, 0.25, 4.0);
    }
    if (!found || flo > 0) continue;
    // Illinois regula falsi on [lo, hi] (field < 0 at lo, > 0 at hi) to 1e-5 cm.
    int side = 0;
    for (int it = 0; it < 30 && hi - lo > 1e-5; ++it) {
      const double r = (lo * fhi - hi * flo) / (fhi - flo);
      const double f = bodyField(s, centre + r * d, parts);
      if (f > 0) {
        hi = r;
        fhi = f;
        if (side == 1) flo *= 0.5;
        side = 1;
      } else {
        lo = r;
        flo = f;
        if (side == -1) fhi *= 0.5;
        side = -1;
      }
      if (f == 0) lo = hi = r;
    }
    pts.push_back(centre + 0.5 * (lo + hi) * d);
  }
  // convex hull perimeter in the xz plane
  std::vector<Eigen::Vector2d> q;
  for (auto& p : pts) q.emplace_back(p.x(), p.z());
  if (q.size() < 3) return 0;
  std::sort(q.begin(), q.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cr = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * q.size());
  size_t kk = 0;
  for (size_t i = 0; i < q.size(); ++i) {
    while (kk >= 2 && cr(h[kk - 2], h[kk - 1], q[i]) <= 0) --kk;
    h[kk++] = q[i];
  }
  for (size_t i = q.size() - 1, t = kk + 1; i > 0; --i) {
    while (kk >= t && cr(h[kk - 2], h[kk - 1], q[i - 1]) <= 0) --kk;
    h[kk++] = q[i - 1];
  }
  h.resize(kk - 1);
  double len = 0;
  for (size_t i = 0; i < h.size(); ++i) len += (h[(i + 1) % h.size()] - h[i]).norm();
  return len;
}

} // namespace stylevo::anatomy_detail
