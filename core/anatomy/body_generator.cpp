#include "core/anatomy/body_generator.h"

#include "core/anatomy/anatomy_internal.h"
#include "core/anatomy/body_shape.h"
#include "core/anatomy/cut_loops.h"
#include "core/anatomy/mesh_slice.h"
#include "core/anatomy/template_quality.h"
#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <unordered_map>

namespace stylevo {

using namespace anatomy_detail;

namespace {

struct Attachment {
  int prim = 0;
  bool far = false; // the right-side copy of a left limb
  SegmentCoords coords;
  double weight = 0;
};

Eigen::Vector3d mirrorX(const Eigen::Vector3d& p) {
  return Eigen::Vector3d(-p.x(), p.y(), p.z());
}

constexpr int kSymmetricPrims[] = {PTorso, PNeck, PHead};
bool symmetricPrim(int p) {
  for (int s : kSymmetricPrims)
    if (s == p) return true;
  return false;
}

} // namespace

struct BodyGenerator::Impl {
  Eigen::MatrixX3d templatePositions;
  Eigen::MatrixX3i faces;
  Eigen::MatrixX3i adjacency;
  VertexGraph graph;
  std::vector<int> mirror;
  std::vector<Region> regions;
  std::vector<std::vector<int>> cutLoops; // per CutName
  std::vector<int> canonical;             // vertices with x >= 0 (computed; the rest are mirrored)
  std::vector<std::vector<Attachment>> attach;
  ShapeParams reference;
  std::unique_ptr<Body> body; // the template as a Body: generate() reuses its connectivity
  // Landmarks found on the template, as surface points: every generated body carries them by their barycentric
  // coordinates (like the regions and cut loops), so its measurements change smoothly with the request.
  Landmarks landmarks;
  // Where a request without a usable start begins: the converged fit of its preset's own measurements.
  std::array<BodyFitState, 2> presetStart;

  std::vector<char> onCutLoop; // per vertex

  Eigen::MatrixX3d mapPositions(const ShapeParams& s) const;
  // Spreads out the triangles the mapping squeezed (in deep creases like the armpit of a large body).
  void repairSlivers(Eigen::MatrixX3d& P, const ShapeParams& s) const;
};

namespace {

// ---------------------------------------------------------------------------------------------------------------
// Mirror-symmetric surface nets of the implicit body.
struct Polygonised {
  Eigen::MatrixX3d P;
  Eigen::MatrixX3i F;
  std::vector<int> mirror;
};

Polygonised surfaceNets(const ShapeParams& s, double h, double oy, double oz) {
  double X = 0, z0 = 1e9, z1 = -1e9;
  for (const auto& g : s.seg) {
    X = std::max(X, std::abs(g.centre.x()) + g.bound);
    z0 = std::min(z0, g.centre.z() - g.bound);
    z1 = std::max(z1, g.centre.z() + g.bound);
  }
  X += 2.0;
  const int nx2 = static_cast<int>(std::ceil(X / h));
  const int nx = 2 * nx2;
  const double y0 = -2.0 + oy * h;
  const int ny = static_cast<int>(std::ceil((s.height + 4.0) / h)) + 1;
  const double zs = z0 - 2.0 + oz * h;
  const int nz = static_cast<int>(std::ceil((z1 - z0 + 4.0) / h)) + 1;
  auto xAt = [&](int i) { return (i - nx2 + 0.5) * h; };
  auto at = [&](int i, int j, int k) { return Eigen::Vector3d(xAt(i), y0 + j * h, zs + k * h); };
  auto idx = [&](int i, int j, int k) { return (static_cast<size_t>(i) * ny + j) * nz + k; };
  std::vector<float> val(static_cast<size_t>(nx) * ny * nz);
  for (int i = nx2; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        double f = bodyField(s, at(i, j, k));
        if (f == 0.0) f = 1e-7;
        val[idx(i, j, k)] = static_cast<float>(f);
        val[idx(nx - 1 - i, j, k)] = static_cast<float>(f);
      }
  auto inside = [&](int i, int j, int k) { return val[idx(i, j, k)] < 0.0f; };
  // cell vertices
  std::vector<int> cellVertex(static_cast<size_t>(nx - 1) * (ny - 1) * (nz - 1), -1);
  auto cidx = [&](int i, int j, int k) { return (static_cast<size_t>(i) * (ny - 1) + j) * (nz - 1) + k; };
  std::vector<Eigen::Vector3d> pos;
  std::vector<std::array<int, 3>> cellOf;
  for (int i = nx2 - 1; i < nx - 1; ++i)
    for (int j = 0; j < ny - 1; ++j)
      for (int k = 0; k < nz - 1; ++k) {
        int cnt = 0;
        for (int c = 0; c < 8; ++c) cnt += inside(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        if (cnt == 0 || cnt == 8) continue;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int ne = 0;
        static const int E[12][6] = {{0, 0, 0, 1, 0, 0}, {0, 1, 0, 1, 1, 0}, {0, 0, 1, 1, 0, 1}, {0, 1, 1, 1, 1, 1},
                                     {0, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0}, {0, 0, 1, 0, 1, 1}, {1, 0, 1, 1, 1, 1},
                                     {0, 0, 0, 0, 0, 1}, {1, 0, 0, 1, 0, 1}, {0, 1, 0, 0, 1, 1}, {1, 1, 0, 1, 1, 1}};
        for (const auto& e : E) {
          int ia = i + e[0], ja = j + e[1], ka = k + e[2], ib = i + e[3], jb = j + e[4], kb = k + e[5];
          double fa = val[idx(ia, ja, ka)], fb = val[idx(ib, jb, kb)];
          if ((fa < 0) == (fb < 0)) continue;
          double t = fa / (fa - fb);
          sum += at(ia, ja, ka) + t * (at(ib, jb, kb) - at(ia, ja, ka));
          ++ne;
        }
        Eigen::Vector3d p = sum / ne;
        p = projectToSurface(s, p, 4);
        if (i == nx2 - 1) p.x() = 0.0;
        cellVertex[cidx(i, j, k)] = static_cast<int>(pos.size());
        pos.push_back(p);
        cellOf.push_back({i, j, k});
      }
  // mirrored cells
  const size_t nHalf = pos.size();
  std::vector<int> mirror(nHalf, -1);
  for (size_t v = 0; v < nHalf; ++v) {
    auto [i, j, k] = cellOf[v];
    if (i == nx2 - 1) {
      mirror[v] = static_cast<int>(v);
      continue;
    }
    int mi = nx - 2 - i;
    int id = static_cast<int>(pos.size());
    cellVertex[cidx(mi, j, k)] = id;
    pos.push_back(mirrorX(pos[v]));
    mirror[v] = id;
    mirror.push_back(static_cast<int>(v));
  }
  // quads around sign-changing grid edges
  std::vector<std::array<int, 3>> tris;
  auto emit = [&](int a, int b, int c, int d) {
    if (a < 0 || b < 0 || c < 0 || d < 0) throw Error("body generator: surface nets found a hole in the grid");
    if ((pos[static_cast<size_t>(a)] - pos[static_cast<size_t>(c)]).squaredNorm() <=
        (pos[static_cast<size_t>(b)] - pos[static_cast<size_t>(d)]).squaredNorm()) {
      tris.push_back({a, b, c});
      tris.push_back({a, c, d});
    } else {
      tris.push_back({a, b, d});
      tris.push_back({b, c, d});
    }
  };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        bool in0 = inside(i, j, k);
        // x edge: cells (i, j-1..j, k-1..k), order in (y, z)
        if (i + 1 < nx && j >= 1 && k >= 1 && j <= ny - 2 && k <= nz - 2 && in0 != inside(i + 1, j, k)) {
          int a = cellVertex[cidx(i, j - 1, k - 1)], b = cellVertex[cidx(i, j, k - 1)], c = cellVertex[cidx(i, j, k)],
              d = cellVertex[cidx(i, j - 1, k)];
          if (in0)
            emit(a, b, c, d);
          else
            emit(a, d, c, b);
        }
        // y edge: cells (i-1..i, j, k-1..k), order in (z, x)
        if (j + 1 < ny && i >= 1 && k >= 1 && i <= nx - 2 && k <= nz - 2 && in0 != inside(i, j + 1, k)) {
          int a = cellVertex[cidx(i - 1, j, k - 1)], b = cellVertex[cidx(i - 1, j, k)], c = cellVertex[cidx(i, j, k)],
              d = cellVertex[cidx(i, j, k - 1)];
          if (in0)
            emit(a, b, c, d);
          else
            emit(a, d, c, b);
        }
        // z edge: cells (i-1..i, j-1..j, k), order in (x, y)
        if (k + 1 < nz && i >= 1 && j >= 1 && i <= nx - 2 && j <= ny - 2 && in0 != inside(i, j, k + 1)) {
          int a = cellVertex[cidx(i - 1, j - 1, k)], b = cellVertex[cidx(i, j - 1, k)], c = cellVertex[cidx(i, j, k)],
              d = cellVertex[cidx(i - 1, j, k)];
          if (in0)
            emit(a, b, c, d);
          else
            emit(a, d, c, b);
        }
      }
  Polygonised out;
  out.P.resize(static_cast<int>(pos.size()), 3);
  for (size_t v = 0; v < pos.size(); ++v) out.P.row(static_cast<int>(v)) = pos[v].transpose();
  out.F.resize(static_cast<int>(tris.size()), 3);
  for (size_t f = 0; f < tris.size(); ++f) out.F.row(static_cast<int>(f)) << tris[f][0], tris[f][1], tris[f][2];
  out.mirror = mirror;
  return out;
}

// Exact mirror of each vertex by position (after cuts); throws when one has none.
std::vector<int> mirrorByPosition(const Eigen::MatrixX3d& P) {
  auto key = [](const Eigen::Vector3d& p) {
    auto q = [](double x) { return static_cast<long long>(std::llround(x * 1e6)); };
    return std::to_string(q(p.x())) + "," + std::to_string(q(p.y())) + "," + std::to_string(q(p.z()));
  };
  std::unordered_map<std::string, int> byPos;
  for (int i = 0; i < P.rows(); ++i) byPos[key(P.row(i).transpose())] = i;
  std::vector<int> m(static_cast<size_t>(P.rows()), -1);
  for (int i = 0; i < P.rows(); ++i) {
    auto it = byPos.find(key(mirrorX(P.row(i).transpose())));
    if (it == byPos.end())
      throw Error("body generator: template vertex " + std::to_string(i) + " has no mirror vertex");
    m[static_cast<size_t>(i)] = it->second;
  }
  return m;
}

void relax(Eigen::MatrixX3d& P, const VertexGraph& g, const std::vector<int>& mirror, const ShapeParams& s,
           int iterations) {
  const int nv = static_cast<int>(P.rows());
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixX3d Q = P;
    for (int v = 0; v < nv; ++v) {
      if (P(v, 0) < 0) continue;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      int n = 0;
      for (int e = g.start[static_cast<size_t>(v)]; e < g.start[static_cast<size_t>(v) + 1]; ++e) {
        c += P.row(g.adj[static_cast<size_t>(e)]).transpose();
        ++n;
      }
      Eigen::Vector3d p = P.row(v).transpose();
      Eigen::Vector3d nrm = fieldGradient(s, p).normalized();
      Eigen::Vector3d d = c / n - p;
      d -= d.dot(nrm) * nrm;
      p = projectToSurface(s, p + 0.5 * d, 2);
      if (mirror[static_cast<size_t>(v)] == v) p.x() = 0.0;
      Q.row(v) = p.transpose();
    }
    for (int v = 0; v < nv; ++v)
      if (P(v, 0) < 0) Q.row(v) = mirrorX(Q.row(mirror[static_cast<size_t>(v)]).transpose()).transpose();
    P = Q;
  }
}

std::vector<Attachment> attachmentsOf(const ShapeParams& s, const Eigen::Vector3d& p) {
  struct C {
    int prim;
    bool far;
    double d;
  };
  std::vector<C> cs;
  for (int q = 0; q < PCount; ++q) {
    cs.push_back({q, false, primField(s, q, p)});
    if (!symmetricPrim(q)) cs.push_back({q, true, primField(s, q, mirrorX(p))});
  }
  double dmin = 1e9;
  for (auto& c : cs) dmin = std::min(dmin, c.d);
  const double sigma = 1.5;
  std::sort(cs.begin(), cs.end(), [](const C& a, const C& b) { return a.d < b.d; });
  std::vector<Attachment> out;
  double wsum = 0;
  for (auto& c : cs) {
    if (c.d > dmin + 4 * sigma || out.size() >= 4) break;
    Attachment a;
    a.prim = c.prim;
    a.far = c.far;
    a.coords = segmentCoords(s.seg[static_cast<size_t>(c.prim)], c.far ? mirrorX(p) : p);
    a.weight = std::exp(-(c.d - dmin) / sigma);
    wsum += a.weight;
    out.push_back(a);
  }
  for (auto& a : out) a.weight /= wsum;
  return out;
}

// Head/neck, hands and feet are exactly what lies beyond the neck, wrist and ankle loops.
void fitRegionsToLoops(BodyGenerator::Impl& I, const Skeleton& sk) {
  const auto& P = I.templatePositions;
  const int nv = static_cast<int>(P.rows());
  struct Part {
    CutName cut;
    Eigen::Vector3d seed;
    Region outside;
  };
  const Part parts[] = {{CutName::Neck, sk.head + Eigen::Vector3d(0, 30, 0), Region::Neck},
                        {CutName::LeftWrist, sk.leftHandTip, Region::LeftHand},
                        {CutName::RightWrist, sk.rightHandTip, Region::RightHand},
                        {CutName::LeftAnkle, sk.leftToe, Region::LeftFoot},
                        {CutName::RightAnkle, sk.rightToe, Region::RightFoot}};
  std::vector<char> outsideAll(static_cast<size_t>(nv), 0);
  for (const Part& part : parts) {
    const auto& loop = I.cutLoops[static_cast<size_t>(part.cut)];
    std::vector<char> onLoop(static_cast<size_t>(nv), 0);
    for (int v : loop) onLoop[static_cast<size_t>(v)] = 1;
    int seed = nearestVertex(P, part.seed, [&](int v) { return !onLoop[static_cast<size_t>(v)]; });
    std::vector<int> beyond = floodFill(I.graph, seed, [&](int v) { return !onLoop[static_cast<size_t>(v)]; });
    if (beyond.size() > static_cast<size_t>(nv) / 3)
      throw Error("body generator: the " + cutName(part.cut) + " loop does not separate its part");
    for (int v : beyond) {
      outsideAll[static_cast<size_t>(v)] = 1;
      Region& r = I.regions[static_cast<size_t>(v)];
      if (part.outside == Region::Neck) {
        if (r != Region::Head) r = Region::Neck;
      } else {
        r = part.outside;
      }
    }
  }
  // vertices labelled outside but not beyond a loop take their neighbours' garment region
  bool changed = true;
  while (changed) {
    changed = false;
    for (int v = 0; v < nv; ++v) {
      Region& r = I.regions[static_cast<size_t>(v)];
      if (outsideAll[static_cast<size_t>(v)] || !outsideGarment(r)) continue;
      std::map<Region, int> votes;
      for (int e = I.graph.start[static_cast<size_t>(v)]; e < I.graph.start[static_cast<size_t>(v) + 1]; ++e) {
        Region q = I.regions[static_cast<size_t>(I.graph.adj[static_cast<size_t>(e)])];
        if (!outsideGarment(q)) votes[q]++;
      }
      if (votes.empty()) continue;
      Region best = votes.begin()->first;
      for (auto& [q, c] : votes)
        if (c > votes[best]) best = q;
      r = best;
      changed = true;
    }
  }
}

} // namespace

Eigen::MatrixX3d BodyGenerator::Impl::mapPositions(const ShapeParams& s) const {
  Eigen::MatrixX3d P(templatePositions.rows(), 3);
  for (size_t ci = 0; ci < canonical.size(); ++ci) {
    const int v = canonical[ci];
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (const auto& a : attach[ci]) {
      Eigen::Vector3d q = segmentPoint(s.seg[static_cast<size_t>(a.prim)], a.coords);
      p += a.weight * (a.far ? mirrorX(q) : q);
    }
    p = projectToSurfaceFast(s, p, 1e-4);
    if (mirror[static_cast<size_t>(v)] == v) p.x() = 0.0;
    P.row(v) = p.transpose();
  }
  for (int v = 0; v < P.rows(); ++v)
    if (templatePositions(v, 0) < 0) P.row(v) = mirrorX(P.row(mirror[static_cast<size_t>(v)]).transpose()).transpose();
  repairSlivers(P, s);
  return P;
}

void BodyGenerator::Impl::repairSlivers(Eigen::MatrixX3d& P, const ShapeParams& s) const {
  const int nv = static_cast<int>(P.rows());
  constexpr double kMinAngle = 20.0, kMaxAngle = 120.0;
  const double cosMin = std::cos(kMinAngle * M_PI / 180.0), cosMax = std::cos(kMaxAngle * M_PI / 180.0);
  auto poorFaces = [&](std::vector<char>& mark) {
    int n = 0;
    for (int f = 0; f < faces.rows(); ++f) {
      bool poor = false;
      for (int k = 0; k < 3 && !poor; ++k) {
        const Eigen::Vector3d o = P.row(faces(f, k)).transpose();
        const Eigen::Vector3d u = (P.row(faces(f, (k + 1) % 3)).transpose() - o).normalized();
        const Eigen::Vector3d w = (P.row(faces(f, (k + 2) % 3)).transpose() - o).normalized();
        const double c = u.dot(w);
        poor = !(c < cosMin) || c < cosMax;
      }
      if (!poor) continue;
      ++n;
      for (int k = 0; k < 3; ++k) mark[static_cast<size_t>(faces(f, k))] = 1;
    }
    return n;
  };
  std::vector<char> mark(static_cast<size_t>(nv), 0);
  if (poorFaces(mark) == 0) return;
  // the canonical vertices of poor faces and two rings around them, off the cut loops (those stay as mapped)
  std::vector<char> grown = mark;
  for (int ring = 0; ring < 2; ++ring) {
    const std::vector<char> seed = grown;
    for (int v = 0; v < nv; ++v)
      if (seed[static_cast<size_t>(v)])
        for (int e = graph.start[static_cast<size_t>(v)]; e < graph.start[static_cast<size_t>(v) + 1]; ++e)
          grown[static_cast<size_t>(graph.adj[static_cast<size_t>(e)])] = 1;
  }
  std::vector<int> active;
  for (int v = 0; v < nv; ++v)
    if (grown[static_cast<size_t>(v)] && templatePositions(v, 0) >= 0 && !onCutLoop[static_cast<size_t>(v)])
      active.push_back(v);
  // Jacobi rounds of umbrella smoothing, projected back onto the implicit surface
  std::vector<Eigen::Vector3d> next(active.size());
  for (int it = 0; it < 12; ++it) {
    for (size_t i = 0; i < active.size(); ++i) {
      const int v = active[i];
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      int n = 0;
      for (int e = graph.start[static_cast<size_t>(v)]; e < graph.start[static_cast<size_t>(v) + 1]; ++e, ++n)
        c += P.row(graph.adj[static_cast<size_t>(e)]).transpose();
      const Eigen::Vector3d p = P.row(v).transpose();
      // the projection takes out the normal part of the move
      Eigen::Vector3d q = projectToSurfaceFast(s, p + 0.5 * (c / std::max(n, 1) - p), 1e-4);
      if (mirror[static_cast<size_t>(v)] == v) q.x() = 0.0;
      next[i] = q;
    }
    for (size_t i = 0; i < active.size(); ++i) {
      const int v = active[i];
      P.row(v) = next[i].transpose();
      const int w = mirror[static_cast<size_t>(v)];
      if (w != v) P.row(w) = mirrorX(next[i]).transpose();
    }
  }
}

namespace {
void fitPresets(BodyGenerator::Impl& I, int passes);
} // namespace

BodyGenerator::BodyGenerator(BodyGeneratorOptions options) : options_(options), impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.reference = makeShape(presetMeasurements(BodyPreset::Male), ShapeCorrection{});
  const ShapeParams& s = I.reference;
  // Surface nets can make a non-manifold edge where a grid face is ambiguous; shift the grid until none is.
  Polygonised pg;
  const double offsets[][2] = {{0.21, 0.37}, {0.31, 0.17}, {0.43, 0.29}, {0.12, 0.61}, {0.77, 0.41}, {0.55, 0.83}};
  bool manifold = false;
  for (const auto& o : offsets) {
    pg = surfaceNets(s, 0.85 * options_.edgeLength, o[0], o[1]);
    std::map<std::pair<int, int>, int> edgeFaces;
    for (int f = 0; f < pg.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) edgeFaces[std::minmax(pg.F(f, k), pg.F(f, (k + 1) % 3))]++;
    manifold = true;
    for (auto& [e, c] : edgeFaces)
      if (c != 2) manifold = false;
    if (manifold) break;
  }
  if (!manifold) throw Error("body generator: the template polygonisation is not manifold for any grid offset");
  VertexGraph g0 = vertexGraph(static_cast<int>(pg.P.rows()), pg.F);
  relax(pg.P, g0, pg.mirror, s, options_.relaxIterations);
  // landmarks and cut planes on the relaxed template, then the cut loops as edge loops
  Eigen::MatrixX3i A0 = faceAdjacency(pg.F);
  MeshArrays m0{&pg.P, &pg.F, &A0};
  Landmarks L0 = findLandmarks(m0, s.skeleton);
  std::vector<CutLoop> cuts = makeCutPlanes(L0, s.skeleton, s.height);
  CutMesh cm = CutMesh::fromArrays(pg.P, pg.F);
  I.cutLoops.resize(kCutCount);
  for (const auto& c : cuts)
    I.cutLoops[static_cast<size_t>(c.name)] =
        insertCutLoop(cm, c.plane, c.anchor, 0.3 * options_.edgeLength, true, cutName(c.name));
  if (options_.improveTemplate) { // slivers of the loop insertion and the surface nets (template_quality.h)
    TemplateMesh tm{cm.positions, cm.faces, I.cutLoops, std::vector<Eigen::Vector4d>(kCutCount)};
    for (const auto& c : cuts) tm.planes[static_cast<size_t>(c.name)] = c.plane;
    improveTemplateQuality(tm, s, TemplateQualityOptions{options_.edgeLength});
    cm.positions = std::move(tm.positions);
    cm.faces = std::move(tm.faces);
    I.cutLoops = std::move(tm.loops);
  }
  I.templatePositions = cm.positionMatrix();
  I.faces = cm.faceMatrix();
  I.mirror = mirrorByPosition(I.templatePositions);
  for (int v = 0; v < I.templatePositions.rows(); ++v)
    if (I.mirror[static_cast<size_t>(v)] == v) I.templatePositions(v, 0) = 0.0;
  I.adjacency = faceAdjacency(I.faces);
  I.graph = vertexGraph(static_cast<int>(I.templatePositions.rows()), I.faces);
  MeshArrays m1{&I.templatePositions, &I.faces, &I.adjacency};
  Landmarks L1 = findLandmarks(m1, s.skeleton);
  I.landmarks = L1;
  I.regions = labelRegions(m1, I.graph, L1, s.skeleton, s.height);
  fitRegionsToLoops(I, s.skeleton);
  makeRegionsConnected(I.graph, I.regions);
  for (int v = 0; v < I.templatePositions.rows(); ++v)
    if (I.templatePositions(v, 0) < 0)
      I.regions[static_cast<size_t>(v)] =
          mirrorRegion(I.regions[static_cast<size_t>(I.mirror[static_cast<size_t>(v)])]);
  for (int v = 0; v < I.templatePositions.rows(); ++v)
    if (I.templatePositions(v, 0) >= 0) {
      I.canonical.push_back(v);
      I.attach.push_back(attachmentsOf(s, I.templatePositions.row(v).transpose()));
    }
  I.onCutLoop.assign(static_cast<size_t>(I.templatePositions.rows()), 0);
  for (const auto& loop : I.cutLoops)
    for (int v : loop) I.onCutLoop[static_cast<size_t>(v)] = 1;
  I.body = std::make_unique<Body>(I.templatePositions, I.faces, "template");
  fitPresets(I, options_.girthPasses);
}

BodyGenerator::~BodyGenerator() = default;

const BodyGenerator& BodyGenerator::shared() {
  static const BodyGenerator generator;
  return generator;
}

const Eigen::MatrixX3i& BodyGenerator::faces() const {
  return impl_->faces;
}
const Eigen::MatrixX3d& BodyGenerator::templatePositions() const {
  return impl_->templatePositions;
}
int BodyGenerator::numVertices() const {
  return static_cast<int>(impl_->templatePositions.rows());
}
const std::vector<Region>& BodyGenerator::vertexRegion() const {
  return impl_->regions;
}
const std::vector<int>& BodyGenerator::mirrorVertex() const {
  return impl_->mirror;
}

namespace {

struct Fit {
  ShapeParams shape;
  Eigen::MatrixX3d positions;
  Landmarks landmarks;
  BodyMeasurements measured;
  BodyFitState state;
};

// The fit's unknowns: the shape correction and the girth gains.
struct FitUnknowns {
  ShapeCorrection corr;
  std::array<double, 7> gainTorso{{1, 1, 1, 1, 1, 1, 1}};
  double gainThigh = 1, gainNeck = 1;
  // Per control, from the last pass of the request this state comes from: the secant slope (0: none yet), and the
  // unknown, the measured value and the target of that pass (logarithms for log-scale controls).
  std::array<double, 8> slope{}, lastX{}, lastY{}, lastWant{};
  double hasLast = 0; // 1 once a pass has run (a double so the state is one array of numbers)
};

// The one layout of the unknowns in BodyFitState::values: fn(double&) on each, in order.
template <class Unknowns, class Fn>
void forEachUnknown(Unknowns& u, Fn fn) {
  for (auto& v : u.corr.torso) fn(v);
  for (auto* v : {&u.corr.thigh, &u.corr.neck, &u.corr.shoulderX, &u.corr.armScale, &u.corr.crotchShift}) fn(*v);
  for (auto& v : u.gainTorso) fn(v);
  fn(u.gainThigh);
  fn(u.gainNeck);
  for (auto* a : {&u.slope, &u.lastX, &u.lastY, &u.lastWant})
    for (auto& v : *a) fn(v);
  fn(u.hasLast);
}

BodyFitState pack(FitUnknowns u, BodyPreset preset) {
  BodyFitState s;
  s.valid = true;
  s.preset = preset;
  size_t i = 0;
  forEachUnknown(u, [&](double& v) { s.values.at(i++) = v; });
  if (i != s.values.size()) throw Error("body generator: the fit state layout has " + std::to_string(i) + " values");
  return s;
}

// Whether a state can start a fit of this preset.
bool usable(const BodyFitState* s, BodyPreset preset) {
  if (!s || !s->valid || s->preset != preset) return false;
  for (double v : s->values)
    if (!std::isfinite(v)) return false;
  return true;
}

// The unknowns to start from: the given state when it is usable for this preset, else the neutral start.
FitUnknowns unpack(const BodyFitState* s, BodyPreset preset) {
  FitUnknowns u;
  if (!usable(s, preset)) return u;
  size_t i = 0;
  forEachUnknown(u, [&](double& v) { v = s->values.at(i++); });
  return u;
}

Landmarks carryLandmarks(const Landmarks& templateLandmarks, const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F) {
  Landmarks out = templateLandmarks;
  for (const std::string& name : landmarkNames()) {
    Landmark& l = landmarkByName(out, name);
    l.position = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) l.position += l.point.bary(k) * P.row(F(l.point.face, k)).transpose();
  }
  return out;
}

// Stage A: correct the implicit shape until its girths at the key levels hit the targets times the gains (each
// within kImplicitTolerance, or `iterations` corrections).
constexpr double kImplicitTolerance = 2e-4;
constexpr int kGirthRays = 90; // the implicit girths only steer the fit (the mesh is measured), so 90 rays do
ShapeParams calibrateImplicit(const BodyMeasurements& m, ShapeCorrection& c, const std::array<double, 7>& gainTorso,
                              double gainThigh, double gainNeck, int iterations) {
  ShapeParams s = makeShape(m, c);
  for (int it = 0; it < iterations; ++it) {
    double worst = 0;
    // factor that brings girth g to `want`, remembering the worst relative miss
    auto factor = [&worst](double want, double g) {
      if (!(g > 0)) return 1.0;
      worst = std::max(worst, std::abs(want / g - 1.0));
      return want / g;
    };
    std::array<double, 7> ky = torsoKeyHeights(s);
    ShapeCorrection next = c;
    for (size_t i = 0; i < 7; ++i) {
      const auto& key = s.seg[PTorso].keys[i];
      next.torso[i] *= factor(s.torsoTargets[i] * gainTorso[i],
                              implicitGirth(s, Eigen::Vector3d(0, ky[i], key.off), kGirthRays, kTorsoOnly));
    }
    {
      const Segment& th = s.seg[PThigh];
      double y = m.inseam + c.crotchShift - 4.0;
      double t = (th.A.y() - y) / (th.A.y() - th.B.y());
      next.thigh *= factor(m.thigh * gainThigh, implicitGirth(s, th.A + t * (th.B - th.A), kGirthRays, kLegs));
    }
    {
      const Segment& nk = s.seg[PNeck];
      double y = 0.855 * m.height;
      double t = (y - nk.A.y()) / (nk.B.y() - nk.A.y());
      next.neck *= factor(m.neck * gainNeck, implicitGirth(s, nk.A + t * (nk.B - nk.A), kGirthRays, kTrunk));
    }
    if (worst < kImplicitTolerance) break; // s (made from c) is already there
    c = next;
    s = makeShape(m, c);
  }
  return s;
}

// Stages A and B: the shape whose measured body hits the request.
Fit fitMeasurements(const BodyGenerator::Impl& I, const BodyMeasurements& m, int passes, const BodyFitState* start) {
  const BodyFitState& fallback = I.presetStart[static_cast<size_t>(m.preset)];
  FitUnknowns u = unpack(usable(start, m.preset) ? start : &fallback, m.preset);
  ShapeCorrection& corr = u.corr;
  std::array<double, 7>& gt = u.gainTorso;
  double& gThigh = u.gainThigh;
  double& gNeck = u.gainNeck;
  // The measurements the fit controls, each by one unknown (logarithm of a gain or scale, or a shift in cm).
  struct Control {
    double BodyMeasurements::*field;
    bool logScale;
    double nominalSlope, tolerance, maxStep; // tolerance: relative for log-scale ones, cm for the others
    std::function<double()> unknown;
    std::function<void(double)> apply;
    double step = 0;
    double target(const BodyMeasurements& want) const { return logScale ? std::log(want.*field) : want.*field; }
    bool plausible(double slope) const { return slope > nominalSlope / 3 && slope < 3 * nominalSlope; }
  };
  auto logGain = [](double& g) {
    return std::pair<std::function<double()>, std::function<void(double)>>([&g] { return std::log(g); },
                                                                           [&g](double d) { g *= std::exp(d); });
  };
  const double kGirthTol = 0.005, kLengthTol = 0.5, kMaxLog = std::log(1.25), kMaxShift = 6.0;
  std::vector<Control> controls;
  {
    // chest: the three upper torso keys together
    controls.push_back({&BodyMeasurements::chest, true, 1.0, kGirthTol, kMaxLog, [&gt] { return std::log(gt[4]); },
                        [&gt](double d) {
                          for (int i : {3, 4, 5}) gt[static_cast<size_t>(i)] *= std::exp(d);
                        }});
    auto add = [&](double BodyMeasurements::*f, double& g) {
      auto [get, set] = logGain(g);
      controls.push_back({f, true, 1.0, kGirthTol, kMaxLog, get, set});
    };
    add(&BodyMeasurements::waist, gt[2]);
    add(&BodyMeasurements::hip, gt[1]);
    add(&BodyMeasurements::thigh, gThigh);
    add(&BodyMeasurements::neck, gNeck);
    auto [ga, sa] = logGain(corr.armScale);
    controls.push_back({&BodyMeasurements::armLength, true, 1.0, kLengthTol / m.armLength, kMaxLog, ga, sa});
    controls.push_back({&BodyMeasurements::shoulderWidth, false, 2.0, kLengthTol, kMaxShift,
                        [&corr] { return corr.shoulderX; }, [&corr](double d) { corr.shoulderX += d; }});
    controls.push_back({&BodyMeasurements::inseam, false, 1.0, kLengthTol, kMaxShift,
                        [&corr] { return corr.crotchShift; }, [&corr](double d) { corr.crotchShift += d; }});
  }
  // A start that was centred on other targets: the measured value goes as got ~ slope (unknown + want / nominal),
  // so a target moved by dw needs the unknown moved by dw (1 / slope - 1 / nominal) besides what the targets
  // themselves do.
  if (u.hasLast != 0)
    for (size_t ki = 0; ki < controls.size(); ++ki) {
      const Control& k = controls[ki];
      const double sl = u.slope[ki];
      if (k.plausible(sl))
        k.apply(std::clamp((k.target(m) - u.lastWant[ki]) * (1.0 / sl - 1.0 / k.nominalSlope), -k.maxStep, k.maxStep));
    }
  Fit fit;
  for (int pass = 0; pass <= passes; ++pass) {
    ShapeCorrection c = corr;
    fit.shape = calibrateImplicit(m, c, gt, gThigh, gNeck, 5);
    corr = c;
    fit.positions = I.mapPositions(fit.shape);
    const HeightIndex heights = heightIndex(fit.positions, I.faces);
    MeshArrays arr{&fit.positions, &I.faces, &I.adjacency, &heights};
    fit.landmarks = carryLandmarks(I.landmarks, fit.positions, I.faces);
    fit.measured = measureCanonical(arr, fit.landmarks, fit.shape.skeleton);
    const BodyMeasurements& r = fit.measured;
    // Each measurement has one unknown; update it by a secant step (slope from the last two passes, or the last
    // one the start's fit found, within a factor 3 of the nominal slope, else the nominal one). Girths and the
    // arm length work in logarithms.
    bool good = true;
    for (size_t ki = 0; ki < controls.size(); ++ki) {
      Control& k = controls[ki];
      const double want = k.target(m);
      const double gotRaw = r.*(k.field);
      if (k.logScale && !(gotRaw > 0)) {
        good = false;
        continue;
      }
      const double got = k.logScale ? std::log(gotRaw) : gotRaw;
      const double miss = k.logScale ? std::abs(gotRaw / m.*(k.field) - 1.0) : std::abs(gotRaw - m.*(k.field));
      if (miss > k.tolerance) good = false;
      double& slope = u.slope[ki]; // carried over from the request the start came from, if any
      if (!k.plausible(slope)) slope = k.nominalSlope;
      if (u.hasLast != 0) {
        // secant through the last pass (of this request or of the one the start came from)
        const double dx = (k.unknown() - u.lastX[ki]) + (want - u.lastWant[ki]) / k.nominalSlope;
        if (std::abs(dx) > 1e-6) {
          // averaged with the slope so far: single secants of nearby requests carry the measurement's noise
          const double sec = (got - u.lastY[ki]) / dx;
          if (k.plausible(sec)) slope = 0.5 * (slope + sec);
        }
      }
      u.lastX[ki] = k.unknown();
      u.lastY[ki] = got;
      u.lastWant[ki] = want;
      k.step = std::clamp((want - got) / slope, -k.maxStep, k.maxStep);
    }
    // Take the step even when done: the state handed back is where the fit of a nearby request (the next
    // slider position) should start, centred on the target rather than at the edge of the tolerance.
    u.hasLast = 1;
    for (Control& k : controls) k.apply(k.step);
    fit.state = pack(u, m.preset);
    if (good || pass == passes) break;
  }
  return fit;
}

void fitPresets(BodyGenerator::Impl& I, int passes) {
  for (BodyPreset p : {BodyPreset::Female, BodyPreset::Male})
    I.presetStart[static_cast<size_t>(p)] = fitMeasurements(I, presetMeasurements(p), 2 * passes, nullptr).state;
}

} // namespace

BodyPreview BodyGenerator::preview(const BodyMeasurements& m, const BodyFitState* start) const {
  validateMeasurements(m);
  Fit fit = fitMeasurements(*impl_, m, options_.girthPasses, start);
  return BodyPreview{std::move(fit.positions), fit.measured, fit.state};
}

Eigen::MatrixX3d BodyGenerator::positions(const BodyMeasurements& m) const {
  return preview(m).positions;
}

GeneratedBody BodyGenerator::generate(const BodyMeasurements& m, const BodyFitState* start) const {
  validateMeasurements(m);
  const Impl& I = *impl_;
  Fit fit = fitMeasurements(I, m, options_.girthPasses, start);
  std::string name = presetName(m.preset) + "_" + std::to_string(static_cast<int>(std::lround(m.height)));
  GeneratedBody out{I.body->withPositions(fit.positions, name), Anatomy{}, m, fit.measured, fit.state};
  Anatomy& a = out.anatomy;
  a.up = Eigen::Vector3d::UnitY();
  a.front = Eigen::Vector3d::UnitZ();
  a.left = Eigen::Vector3d::UnitX();
  a.floor = fit.positions.col(1).minCoeff();
  a.landmarks = fit.landmarks;
  a.skeleton = fit.shape.skeleton;
  a.vertexRegion = I.regions;
  a.sagittalPlane = Eigen::Vector4d(1, 0, 0, 0);
  MeshArrays arr{&fit.positions, &I.faces, &I.adjacency};
  findMidlines(arr, a.landmarks, a.skeleton, 1e-7, a.frontMidline, a.backMidline);
  a.shoulderWidth = (a.landmarks.leftShoulder.position - a.landmarks.rightShoulder.position).norm();
  a.mirrorVertex = I.mirror;
  a.mirror.resize(I.mirror.size());
  for (size_t v = 0; v < I.mirror.size(); ++v) a.mirror[v] = out.body.vertexPoint(I.mirror[v]);
  a.cuts = makeCutPlanes(a.landmarks, a.skeleton, m.height);
  for (auto& c : a.cuts) c.edgeLoop = I.cutLoops[static_cast<size_t>(c.name)];
  return out;
}

DefaultBody makeBody(const BodyMeasurements& m, GarmentKind kind) {
  GeneratedBody g = BodyGenerator::shared().generate(m);
  GarmentDomain d = makeGarmentDomain(g.body, g.anatomy, kind);
  return DefaultBody{std::move(g.body), std::move(g.anatomy), std::move(d), m};
}

DefaultBody makeDefaultBody() {
  return makeBody(presetMeasurements(BodyPreset::Male));
}

} // namespace stylevo
