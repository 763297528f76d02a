#include "core/anatomy/landmark_check.h"

#include "core/anatomy/anatomy_internal.h"
#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

std::vector<LandmarkCheck> checkLandmarks(const Body& body, const Anatomy& frame, const Landmarks& landmarks,
                                          const LandmarkRanges& r) {
  const Frame f = frameOf(frame);
  const Eigen::MatrixX3d Q = canonicalPositions(body.positions(), f);
  const double H = Q.col(1).maxCoeff() - Q.col(1).minCoeff();
  const double floorY = Q.col(1).minCoeff();
  const Landmarks L = transformLandmarks(landmarks, [&](const Eigen::Vector3d& p) { return f.toCanonical(p); });
  auto up = [&](const Landmark& l) { return (l.position.y() - floorY) / H; };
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
  // the midline: crotch and neck points lie on the sagittal section by construction when detected
  const double sagX = (L.crotch.position.x() + L.neckBase.position.x() + L.neckBack.position.x()) / 3.0;
  auto onSide = [&](const std::string& n, const Landmark& l, double sx) {
    if (sx * (l.position.x() - sagX) <= 0)
      t.fail(n, format("on the wrong side of the midline (%.1f cm from it)", sx * (l.position.x() - sagX)));
  };
  range("crotch", "crotch height", up(L.crotch), r.crotchMin, r.crotchMax);
  range("neck_base", "neck base height", up(L.neckBase), r.neckMin, r.neckMax);
  range("neck_back", "neck back height", up(L.neckBack), r.neckMin, r.neckMax);
  for (const char* n : {"crotch", "neck_base", "neck_back"})
    t.margin(n, 1.0 - std::abs(landmarkByName(L, n).position.x() - sagX) / (0.03 * H));
  const double ds = (L.leftShoulder.position - L.rightShoulder.position).norm() / H;
  for (const char* n : {"left_shoulder", "right_shoulder"})
    range(n, format("shoulder width %.1f cm is", ds * H).c_str(), ds, r.shoulderWidthMin, r.shoulderWidthMax);
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const double sx = left ? 1.0 : -1.0;
    const std::string pre = left ? "left_" : "right_";
    const Landmark& sp = left ? L.leftShoulder : L.rightShoulder;
    const Landmark& ap = left ? L.leftArmpit : L.rightArmpit;
    const Landmark& wr = left ? L.leftWrist : L.rightWrist;
    const Landmark& an = left ? L.leftAnkle : L.rightAnkle;
    range(pre + "shoulder", "shoulder point height", up(sp), r.shoulderMin, r.shoulderMax);
    above(pre + "armpit", "armpit not below the shoulder point", sp.position.y(), ap.position.y());
    above(pre + "armpit", format("armpit not above the chest line (%.2f x the height)", r.chestLine),
          ap.position.y() - floorY, r.chestLine * H);
    // the wrist at the end of the arm: its distance from the shoulder point, and how far the body reaches beyond
    // it along the arm (vertices within 0.08 H of the shoulder -> wrist line)
    const Eigen::Vector3d axis = wr.position - sp.position;
    const double arm = axis.norm() / H;
    range(pre + "wrist", "shoulder point to wrist", arm, r.armMin, r.armMax);
    if (arm > 0) {
      const Eigen::Vector3d d = axis.normalized();
      double beyond = 0;
      for (int v = 0; v < Q.rows(); ++v) {
        const Eigen::Vector3d p = Q.row(v).transpose() - wr.position;
        const double s = p.dot(d);
        if (s > beyond && (p - s * d).norm() < 0.08 * H) beyond = s;
      }
      if (beyond > r.beyondWristMax * H)
        t.fail(pre + "wrist", format("not at the end of the arm: the body reaches %.1f cm beyond it (at most %.2f x "
                                     "the height)",
                                     beyond, r.beyondWristMax));
    }
    const double ah = up(an);
    if (ah > r.ankleMax)
      t.fail(pre + "ankle", format("not at the end of the leg: %.3f x the height up (at most %.2f)", ah, r.ankleMax));
    else
      t.margin(pre + "ankle", (r.ankleMax - ah) / 0.02);
    for (const Landmark* l : {&sp, &ap, &wr, &an}) {
      const char* kind = l == &sp ? "shoulder" : l == &ap ? "armpit" : l == &wr ? "wrist" : "ankle";
      onSide(pre + kind, *l, sx);
    }
  }
  // symmetry: one of a pair against the mirror image of the other
  for (const char* kind : {"armpit", "shoulder", "wrist", "ankle"}) {
    const Eigen::Vector3d a = landmarkByName(L, std::string("left_") + kind).position;
    const Eigen::Vector3d b = landmarkByName(L, std::string("right_") + kind).position;
    const Eigen::Vector3d bm(2.0 * sagX - b.x(), b.y(), b.z());
    const double s = 1.0 - (a - bm).norm() / (0.05 * H);
    t.margin(std::string("left_") + kind, s);
    t.margin(std::string("right_") + kind, s);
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
    c.confidence = c.plausible ? (s == t.score.end() ? 1.0 : s->second) : 0.0;
    out.push_back(c);
  }
  return out;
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
