#include "core/anatomy/anatomy_internal.h"

#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>

namespace stylevo::anatomy_detail {
namespace {

const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();

Landmark landmarkAt(const SliceLoop& loop, size_t i) {
  Landmark l;
  l.position = loop.points[i];
  l.point = loop.where[i];
  return l;
}

// Point on the polyline a-b-c... at height y (linear), for skeleton chains.
Eigen::Vector3d chainAt(const std::vector<Eigen::Vector3d>& c, double y) {
  if (y <= c.front().y()) return c.front() + Eigen::Vector3d(0, y - c.front().y(), 0);
  for (size_t i = 1; i < c.size(); ++i)
    if (y <= c[i].y()) {
      double t = (y - c[i - 1].y()) / std::max(c[i].y() - c[i - 1].y(), 1e-9);
      return c[i - 1] + t * (c[i] - c[i - 1]);
    }
  return c.back() + Eigen::Vector3d(0, y - c.back().y(), 0);
}

std::vector<Eigen::Vector3d> spine(const Skeleton& sk) {
  return {sk.pelvis, sk.chest, sk.neck, sk.head};
}

// Loop of the horizontal slice at y around the point c (x,z); nullptr when the slice is empty.
const SliceLoop* horizontalLoop(const MeshArrays& m, double y, const Eigen::Vector3d& c,
                                std::vector<SliceLoop>& store) {
  store = slice(m, Y, y);
  int i = loopAround(store, Y, Eigen::Vector3d(c.x(), y, c.z()));
  return i < 0 ? nullptr : &store[static_cast<size_t>(i)];
}

double loopWidthX(const SliceLoop& l) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (auto& p : l.points) {
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
  }
  return hi - lo;
}

} // namespace

Frame frameOf(const Anatomy& a) {
  Frame f;
  f.R.row(0) = a.left.transpose();
  f.R.row(1) = a.up.transpose();
  f.R.row(2) = a.front.transpose();
  f.origin = a.floor * a.up; // x and z origin stay at the body origin
  return f;
}

Eigen::MatrixX3d canonicalPositions(const Eigen::MatrixX3d& P, const Frame& f) {
  Eigen::MatrixX3d Q(P.rows(), 3);
  for (int i = 0; i < P.rows(); ++i) Q.row(i) = f.toCanonical(P.row(i).transpose()).transpose();
  return Q;
}

Skeleton transformSkeleton(const Skeleton& s, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& fn) {
  Skeleton r;
  r.pelvis = fn(s.pelvis);
  r.chest = fn(s.chest);
  r.neck = fn(s.neck);
  r.head = fn(s.head);
  r.leftShoulder = fn(s.leftShoulder);
  r.leftElbow = fn(s.leftElbow);
  r.leftWrist = fn(s.leftWrist);
  r.leftHandTip = fn(s.leftHandTip);
  r.rightShoulder = fn(s.rightShoulder);
  r.rightElbow = fn(s.rightElbow);
  r.rightWrist = fn(s.rightWrist);
  r.rightHandTip = fn(s.rightHandTip);
  r.leftHip = fn(s.leftHip);
  r.leftKnee = fn(s.leftKnee);
  r.leftAnkle = fn(s.leftAnkle);
  r.leftToe = fn(s.leftToe);
  r.rightHip = fn(s.rightHip);
  r.rightKnee = fn(s.rightKnee);
  r.rightAnkle = fn(s.rightAnkle);
  r.rightToe = fn(s.rightToe);
  return r;
}

Landmarks transformLandmarks(const Landmarks& l, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& fn) {
  Landmarks r = l;
  for (const auto& name : landmarkNames()) {
    Landmark& x = landmarkByName(r, name);
    x.position = fn(x.position);
  }
  return r;
}

PartialLandmarks transformLandmarks(const PartialLandmarks& l,
                                    const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& fn) {
  PartialLandmarks r = l;
  for (auto& x : r.at)
    if (x) x->position = fn(x->position);
  return r;
}

void findLandmarks(const MeshArrays& m, const Skeleton& sk, PartialLandmarks& L, LandmarkFaults& faults) {
  // Runs `find` when one of `names` is unknown; an Error it throws is the fault of each of them still unknown.
  auto attempt = [&](std::initializer_list<const char*> names, const std::function<void()>& find) {
    bool needed = false; // unknown, and no earlier stage (the skeleton's) said why already
    for (const char* n : names) needed = needed || (!L[n] && faults[static_cast<size_t>(landmarkIndex(n))].empty());
    if (!needed) return;
    try {
      find();
    } catch (const Error& e) {
      for (const char* n : names)
        if (!L[n]) faults[static_cast<size_t>(landmarkIndex(n))] = e.what();
    }
  };
  auto set = [&](const char* n, const Landmark& l) {
    if (!L[n]) L[n] = l;
  };
  const double sagX = 0.5 * (sk.leftHip.x() + sk.rightHip.x());
  // ---- sagittal section: crotch, neck base, neck back
  std::vector<SliceLoop> sag = slice(m, X, sagX);
  const int si = loopAround(sag, X, Eigen::Vector3d(sagX, sk.chest.y(), sk.chest.z()));
  const SliceLoop* S = si < 0 ? nullptr : &sag[static_cast<size_t>(si)];
  attempt({"crotch"}, [&] {
    if (!S) throw Error("crotch: the sagittal plane does not cut the body");
    size_t best = 0;
    double by = std::numeric_limits<double>::infinity();
    const double yMin = sk.leftKnee.y();
    for (size_t i = 0; i < S->points.size(); ++i) {
      const auto& p = S->points[i];
      if (p.y() < yMin || p.y() > sk.chest.y()) continue;
      if (p.y() < by) {
        by = p.y();
        best = i;
      }
    }
    if (!std::isfinite(by))
      throw Error("crotch: the sagittal section has no point between the knees and the chest (legs not apart?)");
    if (by < sk.leftKnee.y() + 0.3 * (sk.pelvis.y() - sk.leftKnee.y()))
      throw Error("crotch: the sagittal section reaches down to the knees; the legs are not apart");
    set("crotch", landmarkAt(*S, best));
  });
  // ---- neck: narrowest horizontal section above the shoulders; neck base where it widens by 30 %
  attempt({"neck_base", "neck_back"}, [&] {
    if (!S) throw Error("neck_base: the sagittal plane does not cut the body");
    std::vector<Eigen::Vector3d> sp = spine(sk);
    const double y0 = std::max(sk.leftShoulder.y(), sk.rightShoulder.y());
    const double y1 = sk.head.y();
    std::vector<std::pair<double, double>> widths;
    std::vector<SliceLoop> store;
    for (double y = y0; y <= y1; y += 0.5) {
      const SliceLoop* l = horizontalLoop(m, y, chainAt(sp, y), store);
      if (l) widths.emplace_back(y, loopWidthX(*l));
    }
    if (widths.size() < 4) throw Error("neck_base: no horizontal sections between the shoulders and the head");
    size_t imin = 0;
    for (size_t i = 0; i < widths.size(); ++i)
      if (widths[i].second < widths[imin].second) imin = i;
    double yNb = widths.front().first;
    for (size_t i = imin; i-- > 0;)
      if (widths[i].second >= 1.3 * widths[imin].second) {
        yNb = widths[i].first;
        break;
      }
    Eigen::Vector3d nc = chainAt(sp, yNb);
    size_t bf = 0, bb = 0;
    double df = std::numeric_limits<double>::infinity(), db = df;
    for (size_t i = 0; i < S->points.size(); ++i) {
      const auto& p = S->points[i];
      double dy = std::abs(p.y() - yNb), dyb = std::abs(p.y() - (yNb + 2.0));
      if (p.z() > nc.z() && dy < df) {
        df = dy;
        bf = i;
      }
      if (p.z() < nc.z() && dyb < db) {
        db = dyb;
        bb = i;
      }
    }
    if (df > 2.0 || db > 2.0) throw Error("neck_base: the sagittal section does not pass the neck base height");
    set("neck_base", landmarkAt(*S, bf));
    set("neck_back", landmarkAt(*S, bb));
  });
  // the shoulder contour ends below the neck base (the skeleton's neck when it is unknown)
  const double neckBaseY = L["neck_base"] ? L["neck_base"]->position.y() : sk.neck.y();
  // ---- coronal section through the shoulder joints: armpits and shoulder points
  const double Happrox = (sk.head.y() - std::min(sk.leftAnkle.y(), sk.rightAnkle.y())) / 0.89;
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d js = side == 0 ? sk.leftShoulder : sk.rightShoulder;
    const Eigen::Vector3d el = side == 0 ? sk.leftElbow : sk.rightElbow;
    const double sx = side == 0 ? 1.0 : -1.0;
    const char* apName = side == 0 ? "left_armpit" : "right_armpit";
    const char* spName = side == 0 ? "left_shoulder" : "right_shoulder";
    std::vector<SliceLoop> cor = slice(m, Z, js.z());
    const int ci = loopAround(cor, Z, Eigen::Vector3d(sagX, sk.chest.y(), js.z()));
    const SliceLoop* C = ci < 0 ? nullptr : &cor[static_cast<size_t>(ci)];
    const double jx = sx * (js.x() - sagX);
    attempt({apName}, [&] {
      if (!C) throw Error(std::string(apName) + ": the coronal plane through the shoulders does not cut the body");
      Eigen::Vector3d ad = el - js;
      ad.z() = 0;
      ad.normalize();
      Eigen::Vector3d medial(sx * ad.y(), -sx * ad.x(), 0); // the arm axis turned towards the torso and down
      if (medial.y() > 0) medial = -medial;
      size_t best = 0;
      double by = -std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < C->points.size(); ++i) {
        const auto& p = C->points[i];
        double x = sx * (p.x() - sagX);
        if (x < 0.3 * jx) continue;
        if (p.y() < sk.chest.y() - 15.0 || p.y() > std::min(js.y() - 2.0, sk.chest.y() + 0.065 * Happrox)) continue;
        // on the medial-down side of the arm axis (not the outer arm contour)
        if ((p - js).dot(medial) < 0.5) continue;
        if (p.y() > by) {
          by = p.y();
          best = i;
        }
      }
      if (!std::isfinite(by))
        throw Error(std::string(apName) + ": no arm-torso gap under the shoulder (arms not apart from the torso?)");
      set(apName, landmarkAt(*C, best));
    });
    attempt({spName}, [&] {
      if (!C) throw Error(std::string(spName) + ": the coronal plane through the shoulders does not cut the body");
      if (!L[apName]) throw Error(std::string(spName) + ": found from the " + apName + ", which is missing");
      const Landmark ap = *L[apName];
      // shoulder point: on the top contour outward from the neck, where it turns down steeper than 40 degrees
      std::map<int, double> top; // x bin (0.5 cm) -> max y
      for (auto& p : C->points) {
        double x = sx * (p.x() - sagX);
        if (p.y() < ap.position.y() + 2.0 || p.y() > neckBaseY + 1.0 || x < 0.25 * jx || x > jx + 15.0) continue;
        int b = static_cast<int>(std::floor(x / 0.5));
        auto it = top.find(b);
        if (it == top.end() || p.y() > it->second) top[b] = p.y();
      }
      double spX = sx * (ap.position.x() - sagX) + 3.0;
      std::vector<std::pair<double, double>> tv(top.begin(), top.end());
      double prevSlope = 0;
      bool havePrev = false;
      for (size_t i = 2; i + 2 < tv.size(); ++i) {
        double x0 = tv[i - 2].first * 0.5, x1 = tv[i + 2].first * 0.5;
        double slope = (tv[i + 2].second - tv[i - 2].second) / std::max(x1 - x0, 1e-6);
        const double thr = -0.84;
        if (tv[i].first * 0.5 > 0.5 * jx) {
          if (slope < thr) {
            double xi = (tv[i].first + 0.5) * 0.5;
            if (havePrev && prevSlope >= thr) xi -= 0.5 * (thr - slope) / (prevSlope - slope);
            spX = xi;
            break;
          }
          prevSlope = slope;
          havePrev = true;
        }
      }
      // the top contour point at x = spX: interpolate along the loop segment crossing it (highest such crossing)
      Landmark shp;
      double bestY = -std::numeric_limits<double>::infinity();
      const size_t nC = C->points.size();
      for (size_t i = 0; i < nC; ++i) {
        const Eigen::Vector3d& a0 = C->points[i];
        const Eigen::Vector3d& a1 = C->points[(i + 1) % nC];
        double xa = sx * (a0.x() - sagX), xb = sx * (a1.x() - sagX);
        if ((xa - spX) * (xb - spX) > 0 || xa == xb) continue;
        double t = (spX - xa) / (xb - xa);
        Eigen::Vector3d p = a0 + t * (a1 - a0);
        if (p.y() < ap.position.y() + 2.0 || p.y() > neckBaseY + 1.0 || p.y() <= bestY) continue;
        bestY = p.y();
        shp.position = p;
        const int face = C->faces[i];
        shp.point = SurfacePoint(face, baryOf(*m.positions, *m.faces, face, p));
      }
      if (!std::isfinite(bestY))
        throw Error(std::string(spName) + ": no shoulder contour between the armpit (height " +
                    std::to_string(ap.position.y()) + ") and the neck base (height " + std::to_string(neckBaseY) +
                    ") at " + std::to_string(spX) + " cm from the midline");
      set(spName, shp);
    });
  }
  // ---- wrists and ankles: loops of the cut planes
  auto loopPoint = [&](const Eigen::Vector3d& n, const Eigen::Vector3d& anchor, const Eigen::Vector3d& dir,
                       const char* name) {
    std::vector<SliceLoop> loops = slice(m, n, n.dot(anchor));
    int i = loopAround(loops, n, anchor);
    if (i < 0) throw Error(std::string(name) + ": the cut plane does not meet the body");
    const SliceLoop& l = loops[static_cast<size_t>(i)];
    double far = 0;
    for (auto& p : l.points) far = std::max(far, (p - anchor).norm());
    if (far > 20.0) throw Error(std::string(name) + ": the section there is not a limb (too wide)");
    size_t best = 0;
    double bv = -std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < l.points.size(); ++k) {
      double v = (l.points[k] - anchor).dot(dir);
      if (v > bv) {
        bv = v;
        best = k;
      }
    }
    return landmarkAt(l, best);
  };
  for (int side = 0; side < 2; ++side) {
    const char* wName = side == 0 ? "left_wrist" : "right_wrist";
    const char* aName = side == 0 ? "left_ankle" : "right_ankle";
    attempt({wName}, [&] {
      const Eigen::Vector3d el = side == 0 ? sk.leftElbow : sk.rightElbow;
      const Eigen::Vector3d wr = side == 0 ? sk.leftWrist : sk.rightWrist;
      Eigen::Vector3d ax = (wr - el).normalized();
      Eigen::Vector3d upd = (Y - Y.dot(ax) * ax).normalized();
      set(wName, loopPoint(ax, wr, upd, wName));
    });
    attempt({aName}, [&] {
      const Eigen::Vector3d kn = side == 0 ? sk.leftKnee : sk.rightKnee;
      const Eigen::Vector3d an = side == 0 ? sk.leftAnkle : sk.rightAnkle;
      Eigen::Vector3d lx = (an - kn).normalized();
      Eigen::Vector3d at = an - 3.0 * lx;
      Eigen::Vector3d lat = (side == 0 ? X : Eigen::Vector3d(-X));
      lat = (lat - lat.dot(lx) * lx).normalized();
      set(aName, loopPoint(lx, at, lat, aName));
    });
  }
}

Landmarks findLandmarks(const MeshArrays& m, const Skeleton& sk) {
  PartialLandmarks L;
  LandmarkFaults faults;
  findLandmarks(m, sk, L, faults);
  for (const std::string& f : faults)
    if (!f.empty()) throw Error(f);
  return L.full();
}

TrunkLevels trunkLevels(const Landmarks& l, double height) {
  TrunkLevels t;
  const double ap = 0.5 * (l.leftArmpit.position.y() + l.rightArmpit.position.y());
  const double cr = l.crotch.position.y();
  const double sp = 0.5 * (l.leftShoulder.position.y() + l.rightShoulder.position.y());
  t.waist = cr + 0.55 * (ap - cr);
  t.hipBottom = cr + 0.3 * (ap - cr);
  t.underbust = cr + 0.75 * (ap - cr);
  t.chin = l.neckBase.position.y() + 0.3 * (height - l.neckBase.position.y());
  t.shoulderCap = 0.5 * (ap + sp);
  return t;
}

std::vector<CutLoop> makeCutPlanes(const Landmarks& l, const Skeleton& sk, double height) {
  std::vector<CutLoop> cuts(kCutCount);
  const TrunkLevels tl = trunkLevels(l, height);
  auto set = [&](CutName name, const Eigen::Vector3d& n, const Eigen::Vector3d& at) {
    CutLoop& c = cuts[static_cast<size_t>(name)];
    c.name = name;
    c.plane.head<3>() = n.normalized();
    c.plane[3] = -c.plane.head<3>().dot(at);
    c.anchor = at;
  };
  // neck: through the front and back neck points, containing the left axis; garment side below
  {
    Eigen::Vector3d a = l.neckBase.position, b = l.neckBack.position;
    Eigen::Vector3d d = b - a;
    d.x() = 0;
    Eigen::Vector3d n = X.cross(d).normalized(); // perpendicular to x and the front-back line
    if (n.y() > 0) n = -n;
    Eigen::Vector3d at = 0.5 * (a + b);
    at.x() = 0.5 * (sk.leftHip.x() + sk.rightHip.x());
    set(CutName::Neck, n, at);
  }
  for (int side = 0; side < 2; ++side) {
    const bool L = side == 0;
    const Eigen::Vector3d js = L ? sk.leftShoulder : sk.rightShoulder, el = L ? sk.leftElbow : sk.rightElbow,
                          wr = L ? sk.leftWrist : sk.rightWrist, hp = L ? sk.leftHip : sk.rightHip,
                          kn = L ? sk.leftKnee : sk.rightKnee, an = L ? sk.leftAnkle : sk.rightAnkle;
    Eigen::Vector3d fa = (wr - el).normalized();
    set(L ? CutName::LeftWrist : CutName::RightWrist, -fa, wr);
    Eigen::Vector3d sh = (an - kn).normalized();
    set(L ? CutName::LeftAnkle : CutName::RightAnkle, -sh, an - 3.0 * sh);
    Eigen::Vector3d ua = (el - js).normalized();
    set(L ? CutName::LeftShortSleeve : CutName::RightShortSleeve, -ua, js + 0.55 * (el - js));
    Eigen::Vector3d th = (kn - hp).normalized();
    set(L ? CutName::LeftShortLeg : CutName::RightShortLeg, -th, hp + 0.45 * (kn - hp));
  }
  const Eigen::Vector3d sp0 = sk.pelvis, sp1 = sk.chest;
  auto spineAt = [&](double y) {
    double t = (y - sp0.y()) / std::max(sp1.y() - sp0.y(), 1e-9);
    return Eigen::Vector3d(sp0 + t * (sp1 - sp0));
  };
  set(CutName::Waist, -Y, spineAt(tl.waist));
  set(CutName::HipBottom, Y, spineAt(tl.hipBottom));
  return cuts;
}

std::vector<Region> labelRegions(const MeshArrays& m, const VertexGraph& g, const Landmarks& l, const Skeleton& sk,
                                 double height) {
  const auto& P = *m.positions;
  const int nv = static_cast<int>(P.rows());
  std::vector<Region> reg(static_cast<size_t>(nv), Region::Chest);
  std::vector<char> done(static_cast<size_t>(nv), 0);
  const TrunkLevels tl = trunkLevels(l, height);
  const std::vector<CutLoop> cuts = makeCutPlanes(l, sk, height);
  auto pos = [&](int v) { return Eigen::Vector3d(P.row(v).transpose()); };
  auto planeSide = [&](const Eigen::Vector3d& n, const Eigen::Vector3d& at, int v) { return n.dot(pos(v) - at); };
  auto assign = [&](const std::vector<int>& vs, Region r) {
    for (int v : vs) {
      reg[static_cast<size_t>(v)] = r;
      done[static_cast<size_t>(v)] = 1;
    }
  };
  auto fill = [&](const Eigen::Vector3d& seedAt, const std::function<bool(int)>& keep) {
    int seed = nearestVertex(P, seedAt, [&](int v) { return keep(v); });
    return floodFill(g, seed, keep);
  };
  const double sagX = 0.5 * (sk.leftHip.x() + sk.rightHip.x());
  for (int side = 0; side < 2; ++side) {
    const bool L = side == 0;
    const double sx = L ? 1.0 : -1.0;
    const Eigen::Vector3d js = L ? sk.leftShoulder : sk.rightShoulder, el = L ? sk.leftElbow : sk.rightElbow,
                          wr = L ? sk.leftWrist : sk.rightWrist, ht = L ? sk.leftHandTip : sk.rightHandTip;
    const Eigen::Vector3d ap = (L ? l.leftArmpit : l.rightArmpit).position;
    const Eigen::Vector3d shp = (L ? l.leftShoulder : l.rightShoulder).position;
    // arm wedge: beyond the shoulder line (armpit -> shoulder point) and beyond the bisector of "down" and the
    // arm direction at the armpit
    Eigen::Vector3d sline = shp - ap;
    sline.z() = 0;
    Eigen::Vector3d n2 = Z.cross(sline).normalized();
    if (n2.x() * sx < 0) n2 = -n2;
    Eigen::Vector3d adir = el - js;
    adir.z() = 0;
    adir.normalize();
    Eigen::Vector3d bis = (adir - Y).normalized();
    Eigen::Vector3d n1 = Z.cross(bis).normalized();
    if (n1.dot(adir) < 0) n1 = -n1;
    auto inArm = [&](int v) { return planeSide(n1, ap, v) > 0 && planeSide(n2, ap, v) > 0; };
    std::vector<int> arm = fill(el, inArm);
    const CutLoop& wc = cuts[static_cast<size_t>(L ? CutName::LeftWrist : CutName::RightWrist)];
    Eigen::Vector3d fa = (wr - el).normalized();
    std::vector<char> inA(static_cast<size_t>(nv), 0);
    for (int v : arm) inA[static_cast<size_t>(v)] = 1;
    auto handSide = [&](int v) {
      return inA[static_cast<size_t>(v)] && wc.plane.head<3>().dot(pos(v)) + wc.plane[3] < 0;
    };
    std::vector<int> hand = fill(ht, handSide);
    assign(arm, L ? Region::LeftUpperArm : Region::RightUpperArm);
    for (int v : arm)
      if (fa.dot(pos(v) - el) > 0) reg[static_cast<size_t>(v)] = L ? Region::LeftForearm : Region::RightForearm;
    assign(hand, L ? Region::LeftHand : Region::RightHand);
    // legs: below the line rising 30 degrees outward from the crotch
    const Eigen::Vector3d hp = L ? sk.leftHip : sk.rightHip, kn = L ? sk.leftKnee : sk.rightKnee,
                          toe = L ? sk.leftToe : sk.rightToe;
    const Eigen::Vector3d cr = l.crotch.position;
    Eigen::Vector3d nl(sx * 0.5, -0.866, 0);
    auto inLeg = [&](int v) {
      return !done[static_cast<size_t>(v)] && planeSide(nl, cr, v) > 0 && sx * (P(v, 0) - sagX) > 0;
    };
    std::vector<int> leg = fill(kn, inLeg);
    const CutLoop& ac = cuts[static_cast<size_t>(L ? CutName::LeftAnkle : CutName::RightAnkle)];
    std::vector<char> inL(static_cast<size_t>(nv), 0);
    for (int v : leg) inL[static_cast<size_t>(v)] = 1;
    auto footSide = [&](int v) {
      return inL[static_cast<size_t>(v)] && ac.plane.head<3>().dot(pos(v)) + ac.plane[3] < 0;
    };
    std::vector<int> foot = fill(toe, footSide);
    Eigen::Vector3d lx = (L ? sk.leftAnkle : sk.rightAnkle) - kn;
    lx.normalize();
    assign(leg, L ? Region::LeftThigh : Region::RightThigh);
    for (int v : leg)
      if (lx.dot(pos(v) - kn) > 0) reg[static_cast<size_t>(v)] = L ? Region::LeftLowerLeg : Region::RightLowerLeg;
    assign(foot, L ? Region::LeftFoot : Region::RightFoot);
    (void)hp;
  }
  // head and neck: above the neck cut plane, connected to the head top
  const CutLoop& nc = cuts[static_cast<size_t>(CutName::Neck)];
  auto aboveNeck = [&](int v) {
    return !done[static_cast<size_t>(v)] && nc.plane.head<3>().dot(pos(v)) + nc.plane[3] < 0;
  };
  std::vector<int> headNeck = fill(sk.head + Eigen::Vector3d(0, 30, 0), aboveNeck);
  assign(headNeck, Region::Neck);
  for (int v : headNeck)
    if (P(v, 1) > tl.chin) reg[static_cast<size_t>(v)] = Region::Head;
  // trunk
  const double zc = sk.chest.z();
  const double capX = 0.45 * 0.5 * std::abs(l.leftShoulder.position.x() - l.rightShoulder.position.x());
  for (int v = 0; v < nv; ++v) {
    if (done[static_cast<size_t>(v)]) continue;
    const Eigen::Vector3d p = pos(v);
    const bool front = p.z() > zc;
    if (p.y() > tl.shoulderCap && std::abs(p.x() - sagX) > capX)
      reg[static_cast<size_t>(v)] = p.x() > sagX ? Region::LeftShoulderCap : Region::RightShoulderCap;
    else if (p.y() >= tl.underbust)
      reg[static_cast<size_t>(v)] = front ? Region::Chest : Region::UpperBack;
    else
      reg[static_cast<size_t>(v)] = front ? Region::Abdomen : Region::LowerBack;
  }
  makeRegionsConnected(g, reg);
  return reg;
}

void makeRegionsConnected(const VertexGraph& g, std::vector<Region>& reg) {
  const int nv = static_cast<int>(reg.size());
  for (int round = 0; round < 8; ++round) {
    // components of equal labels
    std::vector<int> comp(static_cast<size_t>(nv), -1);
    std::vector<int> size;
    std::vector<Region> label;
    for (int v0 = 0; v0 < nv; ++v0) {
      if (comp[static_cast<size_t>(v0)] >= 0) continue;
      const int id = static_cast<int>(size.size());
      const Region r = reg[static_cast<size_t>(v0)];
      std::vector<int> q{v0};
      comp[static_cast<size_t>(v0)] = id;
      for (size_t h = 0; h < q.size(); ++h)
        for (int e = g.start[static_cast<size_t>(q[h])]; e < g.start[static_cast<size_t>(q[h]) + 1]; ++e) {
          int w = g.adj[static_cast<size_t>(e)];
          if (comp[static_cast<size_t>(w)] < 0 && reg[static_cast<size_t>(w)] == r) {
            comp[static_cast<size_t>(w)] = id;
            q.push_back(w);
          }
        }
      size.push_back(static_cast<int>(q.size()));
      label.push_back(r);
    }
    std::map<Region, int> largest; // region -> component id of its largest piece
    for (size_t c = 0; c < size.size(); ++c) {
      auto it = largest.find(label[c]);
      if (it == largest.end() || size[c] > size[static_cast<size_t>(it->second)])
        largest[label[c]] = static_cast<int>(c);
    }
    bool changed = false;
    std::vector<Region> next = reg;
    for (int v = 0; v < nv; ++v) {
      const int c = comp[static_cast<size_t>(v)];
      if (largest[label[static_cast<size_t>(c)]] == c) continue;
      std::map<Region, int> votes;
      for (int e = g.start[static_cast<size_t>(v)]; e < g.start[static_cast<size_t>(v) + 1]; ++e) {
        int w = g.adj[static_cast<size_t>(e)];
        if (comp[static_cast<size_t>(w)] != c) votes[reg[static_cast<size_t>(w)]]++;
      }
      if (votes.empty()) continue;
      Region best = votes.begin()->first;
      for (auto& [r, n] : votes)
        if (n > votes[best]) best = r;
      next[static_cast<size_t>(v)] = best;
      changed = true;
    }
    reg = next;
    if (!changed) break;
  }
}

void findMidlines(const MeshArrays& m, const Landmarks& l, const Skeleton& sk, double sagX, SurfacePolyline& front,
                  SurfacePolyline& back) {
  std::vector<SliceLoop> sag = slice(m, X, sagX);
  int si = loopAround(sag, X, Eigen::Vector3d(sagX, sk.chest.y(), sk.chest.z()));
  front.clear();
  back.clear();
  if (si < 0) return;
  const SliceLoop& S = sag[static_cast<size_t>(si)];
  auto nearest = [&](const Eigen::Vector3d& p) {
    size_t b = 0;
    double bd = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < S.points.size(); ++i) {
      double d = (S.points[i] - p).squaredNorm();
      if (d < bd) {
        bd = d;
        b = i;
      }
    }
    return static_cast<int>(b);
  };
  const int ic = nearest(l.crotch.position), inb = nearest(l.neckBase.position), ink = nearest(l.neckBack.position);
  const int n = static_cast<int>(S.points.size());
  // The forward walk from the crotch goes up either the front or the back. Pick by the z of the next points.
  auto walkLen = [&](int a, int b) { return ((b - a) % n + n) % n; };
  int mid = (ic + std::max(1, n / 8)) % n;
  bool forwardIsFront = S.points[static_cast<size_t>(mid)].z() > sk.chest.z();
  if (forwardIsFront) {
    // crotch -> neck base forward (front), neck back -> crotch forward (back)
    SurfacePolyline f = loopPolyline(m, S, ic, inb);
    // reverse so that it runs neck base -> crotch
    for (auto it = f.rbegin(); it != f.rend(); ++it) front.push_back(FaceSegment{it->face, it->b, it->a});
    back = loopPolyline(m, S, ink, ic);
    std::reverse(back.begin(), back.end());
    for (auto& s : back) std::swap(s.a, s.b);
    // back now runs crotch -> neck back; flip to neck back -> crotch
    std::reverse(back.begin(), back.end());
    for (auto& s : back) std::swap(s.a, s.b);
  } else {
    front = loopPolyline(m, S, inb, ic); // neck base -> crotch forward (down the front)
    SurfacePolyline b = loopPolyline(m, S, ic, ink);
    for (auto it = b.rbegin(); it != b.rend(); ++it) back.push_back(FaceSegment{it->face, it->b, it->a});
  }
  (void)walkLen;
}

BodyMeasurements measureCanonical(const MeshArrays& m, const Landmarks& l, const Skeleton& sk) {
  BodyMeasurements r;
  const auto& P = *m.positions;
  double ymin = P.col(1).minCoeff(), ymax = P.col(1).maxCoeff();
  r.height = ymax - ymin;
  std::vector<Eigen::Vector3d> sp = spine(sk);
  std::vector<SliceLoop> store;
  auto torsoGirth = [&](double y) {
    const SliceLoop* loop = horizontalLoop(m, y, chainAt(sp, y), store);
    return loop ? hullPerimeter(loop->points, Y) : 0.0;
  };
  const double ap = std::min(l.leftArmpit.position.y(), l.rightArmpit.position.y());
  const double cr = l.crotch.position.y();
  double best = 0;
  for (double y = ap - 12.0; y <= ap - 3.0; y += 0.5) best = std::max(best, torsoGirth(y));
  r.chest = best;
  double wmin = std::numeric_limits<double>::infinity(), wy = cr + 0.5 * (ap - cr);
  for (double y = cr + 0.3 * (ap - cr); y <= ap - 8.0; y += 0.5) {
    double g = torsoGirth(y);
    if (g > 0 && g < wmin) {
      wmin = g;
      wy = y;
    }
  }
  if (!std::isfinite(wmin)) throw Error("waist: no torso section between the hips and the chest");
  r.waist = wmin;
  best = 0;
  for (double y = cr + 2.0; y <= wy; y += 0.5) best = std::max(best, torsoGirth(y));
  r.hip = best;
  {
    double y = cr - 4.0;
    Eigen::Vector3d a = sk.leftHip, b = sk.leftKnee;
    double t = (y - a.y()) / (b.y() - a.y());
    Eigen::Vector3d c = a + t * (b - a);
    const SliceLoop* loop = horizontalLoop(m, y, c, store);
    r.thigh = loop ? hullPerimeter(loop->points, Y) : 0.0;
  }
  r.neck = torsoGirth(l.neckBase.position.y() + 2.0);
  r.shoulderWidth = (l.leftShoulder.position - l.rightShoulder.position).norm();
  r.armLength = 0.5 * ((l.leftShoulder.position - l.leftWrist.position).norm() +
                       (l.rightShoulder.position - l.rightWrist.position).norm());
  r.inseam = cr - ymin;
  return r;
}

} // namespace stylevo::anatomy_detail
