#include "core/anatomy/landmark_check.h"

#include "core/anatomy/anatomy_internal.h"
#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <map>

namespace stylevo {

using namespace anatomy_detail;

namespace {

std::string format(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

// Per-landmark accumulation of faults and the smallest margin.
struct Tally {
  std::map<std::string, std::string> fault;
  std::map<std::string, double> score;
  void margin(const std::string& n, double s) {
    auto it = score.find(n);
    const double v = std::clamp(s, 0.0, 1.0);
    if (it == score.end() || v < it->second) score[n] = v;
  }
  void fail(const std::string& n, const std::string& why) {
    std::string& f = fault[n];
    f += (f.empty() ? "" : "; ") + why;
    margin(n, 0.0);
  }
};

// Margin of v in [lo, hi]: 1 in the central half, 0 at the bounds.
double rangeMargin(double v, double lo, double hi) {
  const double half = 0.5 * (hi - lo);
  return std::min(v - lo, hi - v) / (0.5 * half);
}

} // namespace

std::vector<LandmarkCheck> checkLandmarks(const Body& body, const Anatomy& frame, const PartialLandmarks& landmarks,
                                          const LandmarkRanges& r) {
  const Frame f = frameOf(frame);
  const Eigen::MatrixX3d Q = canonicalPositions(body.positions(), f);
  const double H = Q.col(1).maxCoeff() - Q.col(1).minCoeff();
  const double floorY = Q.col(1).minCoeff();
  // canonical positions of the known landmarks
  std::map<std::string, Eigen::Vector3d> L;
  for (const auto& n : landmarkNames())
    if (const auto& x = landmarks[n]) L[n] = f.toCanonical(x->position);
  auto has = [&](std::initializer_list<const char*> names) {
    for (const char* n : names)
      if (!L.count(n)) return false;
    return true;
  };
  auto up = [&](const std::string& n) { return (L.at(n).y() - floorY) / H; };
  Tally t;
  // a height range
  auto range = [&](const std::string& n, const char* what, double v, double lo, double hi) {
    if (v < lo || v > hi)
      t.fail(n, std::string(what) + format(" %.3f x the height %.1f cm (expected %.2f-%.2f)", v, H, lo, hi));
    else
      t.margin(n, rangeMargin(v, lo, hi));
  };
  // an ordering: a above b by `by` (cm; negative when it may not be)
  auto above = [&](const std::string& n, const std::string& what, double a, double b) {
    if (a <= b)
      t.fail(n, what + format(" (%.1f cm against %.1f cm)", a, b));
    else
      t.margin(n, (a - b) / (0.02 * H));
  };
  // the midline: crotch and neck points lie on the sagittal section by construction when detected; without them, the
  // middle of the known pairs
  double sagX = 0;
  {
    int k = 0;
    for (const char* n : {"crotch", "neck_base", "neck_back"})
      if (L.count(n)) sagX += L[n].x(), ++k;
    if (k == 0)
      for (const char* kind : {"armpit", "shoulder", "wrist", "ankle"}) {
        const std::string a = std::string("left_") + kind, b = std::string("right_") + kind;
        if (L.count(a) && L.count(b)) sagX += 0.5 * (L[a].x() + L[b].x()), ++k;
      }
    sagX = k > 0 ? sagX / k : 0.0;
  }
  auto onSide = [&](const std::string& n, double sx) {
    if (!L.count(n)) return;
    if (sx * (L[n].x() - sagX) <= 0)
      t.fail(n, format("on the wrong side of the midline (%.1f cm from it)", sx * (L[n].x() - sagX)));
  };
  if (has({"crotch"})) range("crotch", "crotch height", up("crotch"), r.crotchMin, r.crotchMax);
  if (has({"neck_base"})) range("neck_base", "neck base height", up("neck_base"), r.neckMin, r.neckMax);
  if (has({"neck_back"})) range("neck_back", "neck back height", up("neck_back"), r.neckMin, r.neckMax);
  for (const char* n : {"crotch", "neck_base", "neck_back"})
    if (L.count(n)) t.margin(n, 1.0 - std::abs(L[n].x() - sagX) / (0.03 * H));
  if (has({"left_shoulder", "right_shoulder"})) {
    const double ds = (L["left_shoulder"] - L["right_shoulder"]).norm() / H;
    for (const char* n : {"left_shoulder", "right_shoulder"})
      range(n, format("shoulder width %.1f cm is", ds * H).c_str(), ds, r.shoulderWidthMin, r.shoulderWidthMax);
  }
  for (int side = 0; side < 2; ++side) {
    const double sx = side == 0 ? 1.0 : -1.0;
    const std::string pre = side == 0 ? "left_" : "right_";
    const std::string sp = pre + "shoulder", ap = pre + "armpit", wr = pre + "wrist", an = pre + "ankle";
    if (L.count(sp)) range(sp, "shoulder point height", up(sp), r.shoulderMin, r.shoulderMax);
    if (L.count(sp) && L.count(ap)) above(ap, "armpit not below the shoulder point", L[sp].y(), L[ap].y());
    if (L.count(ap))
      above(ap, format("armpit not above the chest line (%.2f x the height)", r.chestLine), L[ap].y() - floorY,
            r.chestLine * H);
    // the wrist at the end of the arm: its distance from the shoulder point, and how far the body reaches beyond
    // it along the arm (vertices within 0.08 H of the shoulder -> wrist line)
    if (L.count(sp) && L.count(wr)) {
      const Eigen::Vector3d axis = L[wr] - L[sp];
      const double arm = axis.norm() / H;
      range(wr, "shoulder point to wrist", arm, r.armMin, r.armMax);
      if (arm > 0) {
        const Eigen::Vector3d d = axis.normalized();
        double beyond = 0;
        for (int v = 0; v < Q.rows(); ++v) {
          const Eigen::Vector3d p = Q.row(v).transpose() - L[wr];
          const double s = p.dot(d);
          if (s > beyond && (p - s * d).norm() < 0.08 * H) beyond = s;
        }
        if (beyond > r.beyondWristMax * H)
          t.fail(wr, format("not at the end of the arm: the body reaches %.1f cm beyond it (at most %.2f x "
                            "the height)",
                            beyond, r.beyondWristMax));
      }
    }
    if (L.count(an)) {
      const double ah = up(an);
      if (ah > r.ankleMax)
        t.fail(an, format("not at the end of the leg: %.3f x the height up (at most %.2f)", ah, r.ankleMax));
      else
        t.margin(an, (r.ankleMax - ah) / 0.02);
    }
    for (const std::string& n : {sp, ap, wr, an}) onSide(n, sx);
  }
  // symmetry: one of a pair against the mirror image of the other
  for (const char* kind : {"armpit", "shoulder", "wrist", "ankle"}) {
    const std::string na = std::string("left_") + kind, nb = std::string("right_") + kind;
    if (!L.count(na) || !L.count(nb)) continue;
    const Eigen::Vector3d a = L[na], b = L[nb];
    const Eigen::Vector3d bm(2.0 * sagX - b.x(), b.y(), b.z());
    const double s = 1.0 - (a - bm).norm() / (0.05 * H);
    t.margin(na, s);
    t.margin(nb, s);
  }
  std::vector<LandmarkCheck> out;
  for (const auto& n : landmarkNames()) {
    LandmarkCheck c;
    c.name = n;
    auto it = t.fault.find(n);
    if (it != t.fault.end()) {
      c.plausible = false;
      c.fault = it->second;
    }
    auto s = t.score.find(n);
    c.confidence = !L.count(n) ? 0.0 : c.plausible ? (s == t.score.end() ? 1.0 : s->second) : 0.0;
    out.push_back(c);
  }
  return out;
}

std::vector<LandmarkCheck> checkLandmarks(const Body& body, const Anatomy& frame, const Landmarks& landmarks,
                                          const LandmarkRanges& ranges) {
  return checkLandmarks(body, frame, PartialLandmarks::of(landmarks), ranges);
}

std::vector<LandmarkCheck> checkLandmarks(const Body& body, const Anatomy& anatomy) {
  return checkLandmarks(body, anatomy, anatomy.landmarks);
}

void requirePlausible(const std::vector<LandmarkCheck>& checks) {
  std::string msg;
  for (const auto& c : checks)
    if (!c.plausible) msg += (msg.empty() ? "" : "; ") + c.name + ": " + c.fault;
  if (!msg.empty())
    throw Error("implausible landmarks, not used: " + msg +
                " (place them by hand: a landmarks JSON, or the app's Anatomy panel)");
}

nlohmann::json landmarkChecksJson(const std::vector<LandmarkCheck>& checks) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& c : checks) {
    nlohmann::json e = {{"confidence", c.confidence}, {"plausible", c.plausible}};
    if (!c.plausible) e["fault"] = c.fault;
    j[c.name] = e;
  }
  return j;
}

} // namespace stylevo
