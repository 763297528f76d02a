#include "core/anatomy/garment_domain.h"

#include "core/anatomy/anatomy_internal.h"
#include "core/anatomy/cut_loops.h"
#include "core/anatomy/mesh_slice.h"
#include "core/mesh/bvh.h"
#include "core/util/error.h"

#include <map>
#include <set>

namespace stylevo {

using namespace anatomy_detail;

std::string garmentKindName(GarmentKind k) {
  switch (k) {
  case GarmentKind::FullSuit:
    return "full_suit";
  case GarmentKind::Shorty:
    return "shorty";
  case GarmentKind::RashGuard:
    return "rash_guard";
  case GarmentKind::Leggings:
    return "leggings";
  }
  return "full_suit";
}

GarmentKind parseGarmentKind(const std::string& text) {
  for (GarmentKind k : {GarmentKind::FullSuit, GarmentKind::Shorty, GarmentKind::RashGuard, GarmentKind::Leggings})
    if (text == garmentKindName(k)) return k;
  throw Error("garment kind '" + text + "': expected full_suit, shorty, rash_guard or leggings");
}

std::vector<CutName> garmentCuts(GarmentKind k) {
  switch (k) {
  case GarmentKind::FullSuit:
    return {CutName::Neck, CutName::LeftWrist, CutName::RightWrist, CutName::LeftAnkle, CutName::RightAnkle};
  case GarmentKind::Shorty:
    return {CutName::Neck, CutName::LeftShortSleeve, CutName::RightShortSleeve, CutName::LeftShortLeg,
            CutName::RightShortLeg};
  case GarmentKind::RashGuard:
    return {CutName::Neck, CutName::LeftWrist, CutName::RightWrist, CutName::HipBottom};
  case GarmentKind::Leggings:
    return {CutName::Waist, CutName::LeftAnkle, CutName::RightAnkle};
  }
  return {};
}

SurfacePoint GarmentDomain::toBody(const Body& body, const SurfacePoint& p) const {
  (void)body;
  if (!p.valid()) return p;
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  const int bf = faceToBody[static_cast<size_t>(p.face)];
  // each corner of the domain face as a point of the body face bf
  for (int k = 0; k < 3; ++k) {
    const SurfacePoint& c = vertexToBodyPoint[static_cast<size_t>(surface.faces()(p.face, k))];
    Eigen::Vector3d cb = Eigen::Vector3d::Zero();
    if (c.face == bf) {
      cb = c.bary;
    } else {
      // the corner is a body vertex of bf; find which
      const int bv = vertexToBody[static_cast<size_t>(surface.faces()(p.face, k))];
      for (int kk = 0; kk < 3; ++kk)
        if (body.faces()(bf, kk) == bv) cb[kk] = 1.0;
      if (cb.sum() == 0.0) {
        // a split vertex recorded in the neighbouring face: locate it by position
        Eigen::Vector3d x = body.position(c);
        Eigen::Vector3d a0 = body.corner(bf, 0), a1 = body.corner(bf, 1), a2 = body.corner(bf, 2);
        Eigen::Vector3d v0 = a1 - a0, v1 = a2 - a0, v2 = x - a0;
        double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
        double den = d00 * d11 - d01 * d01;
        double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
        cb = Eigen::Vector3d(1 - v - w, v, w);
      }
    }
    b += p.bary[k] * cb;
  }
  b = b.cwiseMax(0.0);
  b /= b.sum();
  return SurfacePoint(bf, b);
}

SurfacePoint GarmentDomain::toDomain(const Body& body, const SurfacePoint& p) const {
  FaceBvh bvh(surface);
  return bvh.closestPoint(body.position(p)).point;
}

GarmentDomain makeGarmentDomain(const Body& body, const Anatomy& anatomy, GarmentKind kind) {
  const std::vector<CutName> names = garmentCuts(kind);
  CutMesh cm = CutMesh::fromArrays(body.positions(), body.faces());
  std::set<std::pair<int, int>> barrier;
  for (CutName n : names) {
    const CutLoop& c = anatomy.cut(n);
    std::vector<int> loop = c.edgeLoop;
    if (loop.empty())
      loop = insertCutLoop(cm, c.plane, c.anchor, 1e-9 * std::max(1.0, body.meanEdgeLength()), false, cutName(n));
    for (size_t i = 0; i < loop.size(); ++i) barrier.insert(std::minmax(loop[i], loop[(i + 1) % loop.size()]));
  }
  Eigen::MatrixX3i F = cm.faceMatrix();
  Eigen::MatrixX3d P = cm.positionMatrix();
  Eigen::MatrixX3i A = faceAdjacency(F);
  // seed: a face on the garment side of every cut, near the chest (or the thigh for leggings)
  Eigen::Vector3d seedAt = kind == GarmentKind::Leggings
                               ? anatomy.skeleton.leftHip + 0.4 * (anatomy.skeleton.leftKnee - anatomy.skeleton.leftHip)
                               : anatomy.skeleton.chest;
  int seed = -1;
  double bd = 1e300;
  for (int f = 0; f < F.rows(); ++f) {
    Eigen::Vector3d c = (P.row(F(f, 0)) + P.row(F(f, 1)) + P.row(F(f, 2))).transpose() / 3.0;
    bool ok = true;
    for (CutName n : names) {
      const CutLoop& cut = anatomy.cut(n);
      if (n == CutName::Waist || n == CutName::HipBottom || n == CutName::Neck) {
        if (cut.plane.head<3>().dot(c) + cut.plane[3] < 0) ok = false;
      }
    }
    if (!ok) continue;
    double d = (c - seedAt).squaredNorm();
    if (d < bd) {
      bd = d;
      seed = f;
    }
  }
  if (seed < 0) throw Error("garment domain " + garmentKindName(kind) + ": no seed face on the garment side");
  std::vector<char> in(static_cast<size_t>(F.rows()), 0);
  std::vector<int> queue{seed};
  in[static_cast<size_t>(seed)] = 1;
  for (size_t h = 0; h < queue.size(); ++h) {
    int f = queue[h];
    for (int k = 0; k < 3; ++k) {
      int g = A(f, k);
      if (g < 0 || in[static_cast<size_t>(g)]) continue;
      if (barrier.count(std::minmax(F(f, k), F(f, (k + 1) % 3)))) continue;
      in[static_cast<size_t>(g)] = 1;
      queue.push_back(g);
    }
  }
  std::vector<int> newIndex(P.rows(), -1);
  std::vector<int> vtx;
  std::vector<int> faceList;
  for (int f = 0; f < F.rows(); ++f)
    if (in[static_cast<size_t>(f)]) {
      faceList.push_back(f);
      for (int k = 0; k < 3; ++k)
        if (newIndex[static_cast<size_t>(F(f, k))] < 0) {
          newIndex[static_cast<size_t>(F(f, k))] = static_cast<int>(vtx.size());
          vtx.push_back(F(f, k));
        }
    }
  Eigen::MatrixX3d DP(static_cast<int>(vtx.size()), 3);
  for (size_t i = 0; i < vtx.size(); ++i) DP.row(static_cast<int>(i)) = P.row(vtx[i]);
  Eigen::MatrixX3i DF(static_cast<int>(faceList.size()), 3);
  for (size_t i = 0; i < faceList.size(); ++i)
    for (int k = 0; k < 3; ++k) DF(static_cast<int>(i), k) = newIndex[static_cast<size_t>(F(faceList[i], k))];
  GarmentDomain d(Body(DP, DF, body.name() + ":" + garmentKindName(kind)));
  d.kind = kind;
  const int nbv = body.numVertices();
  d.bodyToVertex.assign(static_cast<size_t>(nbv), -1);
  d.vertexToBody.resize(vtx.size());
  d.vertexToBodyPoint.resize(vtx.size());
  for (size_t i = 0; i < vtx.size(); ++i) {
    int v = vtx[i];
    int o = cm.vertexOrigin[static_cast<size_t>(v)];
    d.vertexToBody[i] = o;
    if (o >= 0) {
      d.bodyToVertex[static_cast<size_t>(o)] = static_cast<int>(i);
      d.vertexToBodyPoint[i] = body.vertexPoint(o);
    } else {
      int pf = cm.vertexParentFace[static_cast<size_t>(v)];
      Eigen::Vector3d x = cm.positions[static_cast<size_t>(v)];
      Eigen::Vector3d a0 = body.corner(pf, 0), a1 = body.corner(pf, 1), a2 = body.corner(pf, 2);
      Eigen::Vector3d v0 = a1 - a0, v1 = a2 - a0, v2 = x - a0;
      double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
      double den = d00 * d11 - d01 * d01;
      double bv = (d11 * d20 - d01 * d21) / den, bw = (d00 * d21 - d01 * d20) / den;
      Eigen::Vector3d b = Eigen::Vector3d(1 - bv - bw, bv, bw).cwiseMax(0.0);
      d.vertexToBodyPoint[i] = SurfacePoint(pf, b / b.sum());
    }
  }
  d.faceToBody.resize(faceList.size());
  for (size_t i = 0; i < faceList.size(); ++i) d.faceToBody[i] = cm.faceParent[static_cast<size_t>(faceList[i])];
  const int loops = countBoundaryLoops(d.surface);
  if (loops != static_cast<int>(names.size()))
    throw Error("garment domain " + garmentKindName(kind) + ": expected " + std::to_string(names.size()) +
                " boundary loops, found " + std::to_string(loops));
  // restricted anatomy
  Anatomy& a = d.anatomy;
  a.up = anatomy.up;
  a.front = anatomy.front;
  a.left = anatomy.left;
  a.floor = anatomy.floor;
  a.stature = anatomy.stature;
  a.skeleton = anatomy.skeleton;
  a.sagittalPlane = anatomy.sagittalPlane;
  a.shoulderWidth = anatomy.shoulderWidth;
  a.vertexRegion.resize(vtx.size());
  for (size_t i = 0; i < vtx.size(); ++i) {
    int o = d.vertexToBody[i];
    if (o < 0) o = body.faces()(d.faceToBody[0], 0), o = -1;
    if (d.vertexToBody[i] >= 0) {
      a.vertexRegion[i] = anatomy.vertexRegion[static_cast<size_t>(d.vertexToBody[i])];
    } else {
      // a split vertex: the region of the garment-side corner of its parent face
      const SurfacePoint& sp = d.vertexToBodyPoint[i];
      Region r = anatomy.vertexRegion[static_cast<size_t>(body.faces()(sp.face, 0))];
      for (int k = 0; k < 3; ++k) {
        Region rk = anatomy.vertexRegion[static_cast<size_t>(body.faces()(sp.face, k))];
        if (!outsideGarment(rk)) r = rk;
      }
      a.vertexRegion[i] = r;
    }
  }
  makeRegionsConnected(vertexGraph(d.surface.numVertices(), d.surface.faces()), a.vertexRegion);
  FaceBvh bvh(d.surface);
  auto project = [&](const Landmark& l) {
    Landmark r;
    ClosestPoint c = bvh.closestPoint(l.position);
    r.point = c.point;
    r.position = c.position;
    return r;
  };
  for (const auto& n : landmarkNames()) landmarkByName(a.landmarks, n) = project(landmarkByName(anatomy.landmarks, n));
  auto mapLine = [&](const SurfacePolyline& line) {
    SurfacePolyline out;
    for (const auto& s : line) {
      Eigen::Vector3d pa = body.position(s.start()), pb = body.position(s.end());
      // keep segments whose body face is (entirely) in the domain
      (void)pa;
      (void)pb;
      std::vector<int> cands;
      for (size_t i = 0; i < d.faceToBody.size(); ++i)
        if (d.faceToBody[i] == s.face) cands.push_back(static_cast<int>(i));
      if (cands.size() != 1) continue;
      const int df = cands[0];
      bool whole = true;
      for (int k = 0; k < 3; ++k)
        if (d.vertexToBody[static_cast<size_t>(d.surface.faces()(df, k))] != body.faces()(s.face, k)) whole = false;
      if (!whole) continue;
      out.push_back(FaceSegment{df, s.a, s.b});
    }
    return out;
  };
  a.frontMidline = mapLine(anatomy.frontMidline);
  a.backMidline = mapLine(anatomy.backMidline);
  if (!anatomy.mirrorVertex.empty()) {
    a.mirrorVertex.assign(vtx.size(), -1);
    for (size_t i = 0; i < vtx.size(); ++i)
      if (d.vertexToBody[i] >= 0) {
        int mb = anatomy.mirrorVertex[static_cast<size_t>(d.vertexToBody[i])];
        a.mirrorVertex[i] = d.bodyToVertex[static_cast<size_t>(mb)];
      }
  }
  a.mirror.resize(vtx.size());
  for (size_t i = 0; i < vtx.size(); ++i) {
    if (!a.mirrorVertex.empty() && a.mirrorVertex[i] >= 0) {
      a.mirror[i] = d.surface.vertexPoint(a.mirrorVertex[i]);
      continue;
    }
    Eigen::Vector3d x = d.surface.positions().row(static_cast<int>(i)).transpose();
    Eigen::Vector3d n = anatomy.sagittalPlane.head<3>();
    Eigen::Vector3d mx = x - 2.0 * (n.dot(x) + anatomy.sagittalPlane[3]) * n;
    a.mirror[i] = bvh.closestPoint(mx).point;
  }
  a.cuts = anatomy.cuts;
  for (auto& c : a.cuts) {
    std::vector<int> mapped;
    for (int v : c.edgeLoop) {
      int dv = d.bodyToVertex[static_cast<size_t>(v)];
      if (dv < 0) {
        mapped.clear();
        break;
      }
      mapped.push_back(dv);
    }
    c.edgeLoop = mapped;
  }
  return d;
}

} // namespace stylevo
