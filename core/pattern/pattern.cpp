#include "core/pattern/pattern.h"

#include "core/design/panels.h"
#include "core/pattern/pattern_layout.h"
#include "core/pattern/seam_allowance.h"
#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace stylevo {
namespace {

using EdgeKey = std::pair<int, int>;
EdgeKey edgeKey(int a, int b) {
  return a < b ? EdgeKey(a, b) : EdgeKey(b, a);
}

std::string words(std::string s) {
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

// "front left chest": the panel's main region (by area), front/back from its mean normal, left/right from its
// centroid when the region has no side of its own.
std::string panelName(const PanelMesh& m, const Anatomy& anatomy) {
  std::map<int, double> regionArea;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero(), centroid = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (int f = 0; f < m.faces.rows(); ++f) {
    const Eigen::Vector3d a = m.positions.row(m.faces(f, 0)), b = m.positions.row(m.faces(f, 1)),
                          c = m.positions.row(m.faces(f, 2));
    const Eigen::Vector3d n = 0.5 * (b - a).cross(c - a);
    const double af = n.norm();
    normal += n;
    centroid += af * (a + b + c) / 3.0;
    area += af;
    for (int k = 0; k < 3; ++k) {
      const int v = m.domainVertex[m.faces(f, k)];
      if (v >= 0 && v < static_cast<int>(anatomy.vertexRegion.size()))
        regionArea[static_cast<int>(anatomy.vertexRegion[v])] += af / 3.0;
    }
  }
  centroid /= std::max(area, 1e-12);
  std::string region = "panel";
  double best = -1.0;
  for (const auto& [r, a] : regionArea)
    if (a > best) {
      best = a;
      region = words(regionName(static_cast<Region>(r)));
    }
  std::string name;
  const double facing = normal.normalized().dot(anatomy.front);
  if (facing > 0.35) name += "front ";
  if (facing < -0.35) name += "back ";
  const bool sided = region.rfind("left", 0) == 0 || region.rfind("right", 0) == 0;
  const double side = anatomy.sagittalPlane.head<3>().dot(centroid) + anatomy.sagittalPlane[3];
  if (!sided && side > 3.0) name += "left ";
  if (!sided && side < -3.0) name += "right ";
  return name + region;
}

std::uint64_t fnv(std::uint64_t h, std::uint64_t x) {
  for (int i = 0; i < 8; ++i) {
    h ^= (x >> (8 * i)) & 0xff;
    h *= 1099511628211ull;
  }
  return h;
}

std::string designId(const Design& d, const DesignField& field) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& c : d.curves.curves)
    for (const auto& s : c.segments) h = fnv(h, static_cast<std::uint64_t>(s.face));
  for (int i = 0; i < field.size(); ++i) h = fnv(h, static_cast<std::uint64_t>(std::llround(field[i] * 1e4)));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%08llx", static_cast<unsigned long long>(h & 0xffffffffull));
  return buf;
}

// The body's up in the piece: per face, up projected on the face, mapped by the face's 3D -> 2D map; returns the
// area-weighted mean direction and the RMS angle (degrees) of the faces' directions about it.
Eigen::Vector2d grainDirection(const PanelMesh& m, const Eigen::MatrixX2d& uv, const Eigen::Vector3d& up,
                               double& spreadDeg) {
  std::vector<std::pair<Eigen::Vector2d, double>> dirs;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int f = 0; f < m.faces.rows(); ++f) {
    const Eigen::Vector3d a = m.positions.row(m.faces(f, 0)), b = m.positions.row(m.faces(f, 1)),
                          c = m.positions.row(m.faces(f, 2));
    const Eigen::Vector3d e1 = b - a, e2 = c - a, n = e1.cross(e2);
    const double area = 0.5 * n.norm();
    if (area < 1e-12) continue;
    const Eigen::Vector3d t = up - up.dot(n.normalized()) * n.normalized();
    if (t.norm() < 1e-6) continue; // face perpendicular to up (a shoulder top): no grain information
    // Solve t = alpha e1 + beta e2 (least squares in the face plane), map to alpha u1 + beta u2.
    Eigen::Matrix<double, 3, 2> E;
    E << e1, e2;
    const Eigen::Vector2d ab = (E.transpose() * E).ldlt().solve(E.transpose() * t);
    const Eigen::Vector2d u1 = (uv.row(m.faces(f, 1)) - uv.row(m.faces(f, 0))).transpose();
    const Eigen::Vector2d u2 = (uv.row(m.faces(f, 2)) - uv.row(m.faces(f, 0))).transpose();
    const Eigen::Vector2d g = ab.x() * u1 + ab.y() * u2;
    if (g.norm() < 1e-12) continue;
    const double w = area * t.norm();
    dirs.push_back({g.normalized(), w});
    sum += w * g.normalized();
  }
  if (sum.norm() < 1e-12) {
    spreadDeg = 0.0;
    return Eigen::Vector2d::UnitY();
  }
  const Eigen::Vector2d mean = sum.normalized();
  double acc = 0.0, total = 0.0;
  for (const auto& [d, w] : dirs) {
    const double angle = std::atan2(mean.x() * d.y() - mean.y() * d.x(), mean.dot(d));
    acc += w * angle * angle;
    total += w;
  }
  spreadDeg = std::sqrt(acc / std::max(total, 1e-12)) * 180.0 / M_PI;
  return mean;
}

Eigen::Vector2d outwardNormal(const std::vector<Eigen::Vector2d>& poly, int i) {
  const int n = static_cast<int>(poly.size());
  const Eigen::Vector2d a = poly[(i + n - 1) % n], b = poly[i], c = poly[(i + 1) % n];
  const Eigen::Vector2d d0 = (b - a).normalized(), d1 = (c - b).normalized();
  Eigen::Vector2d nrm = Eigen::Vector2d(d0.y(), -d0.x()) + Eigen::Vector2d(d1.y(), -d1.x());
  if (nrm.norm() < 1e-9) nrm = Eigen::Vector2d(d1.y(), -d1.x());
  return nrm.normalized();
}

struct PieceWork {
  const PanelMesh* mesh = nullptr;
  FlatPanel flat;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

} // namespace

std::string edgeKindName(EdgeKind k) {
  switch (k) {
  case EdgeKind::Seam:
    return "seam";
  case EdgeKind::Cut:
    return "cut";
  case EdgeKind::Garment:
    return "garment";
  }
  return "seam";
}

std::string measurementsLabel(const BodyMeasurements& m) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s, height %.0f cm, chest %.0f, waist %.0f, hip %.0f",
                m.preset == BodyPreset::Male ? "male" : "female", m.height, m.chest, m.waist, m.hip);
  return buf;
}

Pattern makePattern(const PatternInput& input, const PatternOptions& options) {
  if (!input.domain || !input.design || !input.field) throw Error("pattern: domain, design and field are required");
  const GarmentDomain& domain = *input.domain;
  const Body& surface = domain.surface;
  const DesignField& field = *input.field;
  const Anatomy& anatomy = domain.anatomy;
  if (options.sheetWidth <= 0.0) throw Error("pattern: sheet width must be positive");
  if (options.reductionAlong <= -100.0 || options.reductionAlong >= 100.0 || options.reductionAcross <= -100.0 ||
      options.reductionAcross >= 100.0)
    throw Error("pattern: stretch reduction must lie in (-100, 100) %");
  Pattern pattern;
  pattern.designName = input.design->name.empty() ? "design" : input.design->name;
  pattern.sizeLabel = input.sizeLabel;
  pattern.options = options;
  pattern.domainArea = surface.totalArea();
  const PanelSet panels = computePanels(surface, field);
  pattern.designId = designId(*input.design, field);
  PanelMeshes meshes = extractPanelMeshes(surface, field, panels);
  const int np = static_cast<int>(meshes.panels.size());

  // Names (unique) and flattening.
  std::vector<std::string> names(np);
  std::map<std::string, int> seen;
  for (int p = 0; p < np; ++p) names[p] = panelName(meshes.panels[p], anatomy);
  const std::vector<std::string> base = names;
  for (int p = 0; p < np; ++p) {
    int count = 0;
    for (int q = 0; q < np; ++q) count += base[q] == base[p];
    if (count > 1) names[p] += " " + std::to_string(++seen[base[p]]);
  }
  std::vector<PieceWork> work(np);
  pattern.pieces.resize(np);
  for (int p = 0; p < np; ++p) {
    const PanelMesh& m = meshes.panels[p];
    const std::string label = "panel " + std::to_string(p) + " (" + names[p] + ")";
    work[p].mesh = &m;
    work[p].flat = flattenPanel(m, label, options.flatten);
    double area = 0.0;
    for (int f = 0; f < m.faces.rows(); ++f) {
      const Eigen::Vector3d a = m.positions.row(m.faces(f, 0)), b = m.positions.row(m.faces(f, 1)),
                            c = m.positions.row(m.faces(f, 2));
      const double af = 0.5 * (b - a).cross(c - a).norm();
      work[p].centroid += af * (a + b + c) / 3.0;
      area += af;
    }
    work[p].centroid /= area;
    PatternPiece& piece = pattern.pieces[p];
    piece.name = names[p];
    piece.panel = m.panel;
    piece.area3d = m.area;
    piece.distortion = work[p].flat.distortion;
    piece.cuts = m.cuts;
    // Grain vertical, then the stretch reduction along (y) and across (x) the grain.
    const Eigen::Vector2d g = grainDirection(m, work[p].flat.uv, anatomy.up, piece.grainSpread);
    Eigen::Matrix2d R;
    R << g.y(), -g.x(), g.x(), g.y(); // rotates g onto +y
    const Eigen::Vector2d scale(1.0 - options.reductionAcross / 100.0, 1.0 - options.reductionAlong / 100.0);
    piece.meshUv.resize(work[p].flat.uv.rows(), 2);
    for (int v = 0; v < work[p].flat.uv.rows(); ++v) {
      const Eigen::Vector2d q = R * work[p].flat.uv.row(v).transpose();
      piece.meshUv.row(v) = q.cwiseProduct(scale).transpose();
    }
    const Eigen::RowVector2d lo = piece.meshUv.colwise().minCoeff();
    piece.meshUv.rowwise() -= lo;
    piece.meshFaces = m.faces;
    piece.meshDomainVertex = m.domainVertex;
    for (int v : m.boundary) piece.sewLine.push_back(piece.meshUv.row(v).transpose());
    piece.area2d = polygonArea(piece.sewLine);
  }

  // Junctions: global points where a boundary changes neighbour; a loop without any starts at its smallest point.
  std::set<int> breaks;
  for (const PanelMesh& m : meshes.panels) {
    const int n = static_cast<int>(m.boundary.size());
    for (int i = 0; i < n; ++i)
      if (m.boundaryNeighbour[(i + n - 1) % n] != m.boundaryNeighbour[i]) breaks.insert(m.pointId[m.boundary[i]]);
  }
  for (const PanelMesh& m : meshes.panels) {
    bool any = false;
    int smallest = m.pointId[m.boundary[0]];
    for (int v : m.boundary) {
      any = any || breaks.count(m.pointId[v]);
      smallest = std::min(smallest, m.pointId[v]);
    }
    if (!any) breaks.insert(smallest);
  }
  // Edges of every piece, and which (piece, edge) holds each global boundary segment.
  std::map<EdgeKey, std::vector<std::pair<int, int>>> segmentOwner;
  for (int p = 0; p < np; ++p) {
    const PanelMesh& m = meshes.panels[p];
    PatternPiece& piece = pattern.pieces[p];
    const int n = static_cast<int>(m.boundary.size());
    int start = 0;
    while (!breaks.count(m.pointId[m.boundary[start]])) ++start;
    for (int j = 0; j < n; ++j) {
      const int i = (start + j) % n;
      if (j == 0 || breaks.count(m.pointId[m.boundary[i]])) {
        PieceEdge e;
        e.first = i;
        const int nb = m.boundaryNeighbour[i];
        e.kind = nb >= 0 ? EdgeKind::Seam : nb == kCutEdge ? EdgeKind::Cut : EdgeKind::Garment;
        e.otherPiece = nb >= 0 ? nb : nb == kCutEdge ? p : -1;
        e.allowance = e.kind == EdgeKind::Garment ? options.hemAllowance : options.seamAllowance;
        piece.edges.push_back(e);
      }
      PieceEdge& e = piece.edges.back();
      ++e.count;
      const int a = m.boundary[i], b = m.boundary[(i + 1) % n];
      e.length3d += (m.positions.row(b) - m.positions.row(a)).norm();
      e.length2d += (piece.meshUv.row(b) - piece.meshUv.row(a)).norm();
      segmentOwner[edgeKey(m.pointId[a], m.pointId[b])].push_back({p, static_cast<int>(piece.edges.size()) - 1});
    }
  }
  // Seams: pair each sewn edge with the other owner of its first segment.
  for (int p = 0; p < np; ++p) {
    const PanelMesh& m = meshes.panels[p];
    const int n = static_cast<int>(m.boundary.size());
    for (int k = 0; k < static_cast<int>(pattern.pieces[p].edges.size()); ++k) {
      PieceEdge& e = pattern.pieces[p].edges[k];
      if (e.kind == EdgeKind::Garment || e.seam >= 0) continue;
      const auto key = edgeKey(m.pointId[m.boundary[e.first]], m.pointId[m.boundary[(e.first + 1) % n]]);
      int q = -1, j = -1;
      for (const auto& [pp, kk] : segmentOwner[key])
        if (pp != p || kk != k) std::tie(q, j) = std::make_pair(pp, kk);
      if (q < 0)
        throw Error("panel " + std::to_string(p) + " (" + names[p] + "): a seam has no matching edge on its neighbour");
      PieceEdge& o = pattern.pieces[q].edges[j];
      Seam s;
      s.pieceA = p;
      s.edgeA = k;
      s.pieceB = q;
      s.edgeB = j;
      s.length3d = e.length3d;
      e.seam = o.seam = static_cast<int>(pattern.seams.size());
      e.otherPiece = q;
      e.otherEdge = j;
      o.otherPiece = p;
      o.otherEdge = k;
      pattern.seams.push_back(s);
    }
  }
  for (auto& [id, a] : options.allowanceOverride) {
    if (id < 0 || id >= static_cast<int>(pattern.seams.size()))
      throw Error("pattern: allowance override for seam " + std::to_string(id) + ", which does not exist");
    const Seam& s = pattern.seams[id];
    pattern.pieces[s.pieceA].edges[s.edgeA].allowance = a;
    pattern.pieces[s.pieceB].edges[s.edgeB].allowance = a;
  }

  // Notches: at every junction, and every notchEvery cm of 3D arc length along each seam, on both sides.
  // A notch at 3D arc length s sits at the same fraction of the edge's 2D length on both pieces, so notches of a
  // seam pair are at equal 2D arc length (the two 2D lengths match) and meet when the seam is sewn.
  auto pointAt = [&](int p, const PieceEdge& e, double s, Eigen::Vector2d& pos, int& segment) {
    const PanelMesh& m = meshes.panels[p];
    const auto& uvp = pattern.pieces[p].meshUv;
    const int n = static_cast<int>(m.boundary.size());
    const double target = e.length3d > 0.0 ? s / e.length3d * e.length2d : 0.0;
    double acc = 0.0;
    for (int c = 0; c < e.count; ++c) {
      const int i = (e.first + c) % n;
      const int a = m.boundary[i], b = m.boundary[(i + 1) % n];
      const double len = (uvp.row(b) - uvp.row(a)).norm();
      if (acc + len >= target || c + 1 == e.count) {
        const double t = len > 0.0 ? std::clamp((target - acc) / len, 0.0, 1.0) : 0.0;
        pos = ((1.0 - t) * uvp.row(a) + t * uvp.row(b)).transpose();
        segment = i;
        return;
      }
      acc += len;
    }
  };
  auto notchDepth = [&](const PieceEdge& e) { return std::min(options.notchDepth, 0.8 * std::max(e.allowance, 0.1)); };
  for (Seam& s : pattern.seams) {
    const PieceEdge& ea = pattern.pieces[s.pieceA].edges[s.edgeA];
    const PieceEdge& eb = pattern.pieces[s.pieceB].edges[s.edgeB];
    if (options.notchEvery > 0.0)
      for (double at = options.notchEvery; at < s.length3d - 0.25 * options.notchEvery; at += options.notchEvery)
        s.notchArcLengths.push_back(at);
    for (int side = 0; side < 2; ++side) {
      const int p = side ? s.pieceB : s.pieceA;
      const PieceEdge& e = side ? eb : ea;
      for (double at : s.notchArcLengths) {
        Notch nt;
        int segment = 0;
        pointAt(p, e, side ? s.length3d - at : at, nt.position, segment);
        const auto& poly = pattern.pieces[p].sewLine;
        const Eigen::Vector2d d = (poly[(segment + 1) % poly.size()] - poly[segment]).normalized();
        nt.direction = Eigen::Vector2d(d.y(), -d.x());
        nt.depth = notchDepth(e);
        nt.edge = side ? s.edgeB : s.edgeA;
        nt.arcLength3d = at;
        pattern.pieces[p].notches.push_back(nt);
      }
    }
  }
  for (int p = 0; p < np; ++p) {
    PatternPiece& piece = pattern.pieces[p];
    for (int k = 0; k < static_cast<int>(piece.edges.size()); ++k) {
      Notch nt;
      nt.position = piece.sewLine[piece.edges[k].first];
      nt.direction = outwardNormal(piece.sewLine, piece.edges[k].first);
      const PieceEdge& prev = piece.edges[(k + piece.edges.size() - 1) % piece.edges.size()];
      nt.depth = std::min(notchDepth(piece.edges[k]), notchDepth(prev));
      nt.edge = k;
      nt.junction = true;
      piece.notches.push_back(nt);
    }
  }
  // Seam 2D lengths before reduction (the flattening's own match), from the flat maps.
  for (Seam& s : pattern.seams) {
    for (int side = 0; side < 2; ++side) {
      const int p = side ? s.pieceB : s.pieceA;
      const PieceEdge& e = pattern.pieces[p].edges[side ? s.edgeB : s.edgeA];
      const PanelMesh& m = meshes.panels[p];
      const int n = static_cast<int>(m.boundary.size());
      double len = 0.0;
      for (int c = 0; c < e.count; ++c) {
        const int i = (e.first + c) % n;
        len += (work[p].flat.uv.row(m.boundary[(i + 1) % n]) - work[p].flat.uv.row(m.boundary[i])).norm();
      }
      (side ? s.length2dB : s.length2dA) = len;
    }
  }

  // Cut lines, grain arrows, bounding boxes.
  for (int p = 0; p < np; ++p) {
    PatternPiece& piece = pattern.pieces[p];
    std::vector<AllowanceRun> runs;
    for (const PieceEdge& e : piece.edges) runs.push_back({e.first, e.count, e.allowance});
    piece.cutLine = offsetSewLine(piece.sewLine, runs, options.roundJoins);
    piece.cutArea = polygonArea(piece.cutLine);
    piece.cutMin = piece.cutMax = piece.cutLine[0];
    for (const auto& q : piece.cutLine) {
      piece.cutMin = piece.cutMin.cwiseMin(q);
      piece.cutMax = piece.cutMax.cwiseMax(q);
    }
    // Grain arrow through the sew polygon's area centroid, 60 % of the piece's height.
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    double a2 = 0.0;
    for (size_t i = 0; i < piece.sewLine.size(); ++i) {
      const Eigen::Vector2d& u = piece.sewLine[i];
      const Eigen::Vector2d& v = piece.sewLine[(i + 1) % piece.sewLine.size()];
      const double w = u.x() * v.y() - u.y() * v.x();
      c += w * (u + v);
      a2 += w;
    }
    c /= 3.0 * a2;
    Eigen::Vector2d lo = piece.sewLine[0], hi = piece.sewLine[0];
    for (const auto& q : piece.sewLine) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    const double h = hi.y() - lo.y();
    piece.grainFrom = Eigen::Vector2d(c.x(), c.y() - 0.3 * h);
    piece.grainTo = Eigen::Vector2d(c.x(), c.y() + 0.3 * h);
  }

  // Mirror pairs: the mirrored centroid lands on another piece of the same area.
  const Eigen::Vector3d sn = anatomy.sagittalPlane.head<3>();
  const double sd = anatomy.sagittalPlane[3];
  for (int p = 0; p < np; ++p) {
    if (pattern.pieces[p].mirrorPiece >= 0) continue;
    const Eigen::Vector3d mirrored = work[p].centroid - 2.0 * (sn.dot(work[p].centroid) + sd) * sn;
    for (int q = 0; q < np; ++q) {
      if (q == p || pattern.pieces[q].mirrorPiece >= 0) continue;
      const double areaDiff = std::abs(pattern.pieces[p].area3d - pattern.pieces[q].area3d);
      if ((mirrored - work[q].centroid).norm() < options.mirrorTolerance &&
          areaDiff < 0.03 * pattern.pieces[p].area3d) {
        pattern.pieces[p].mirrorPiece = q;
        pattern.pieces[q].mirrorPiece = p;
        pattern.pieces[p].quantity = pattern.pieces[q].quantity = "cut 1 pair";
      }
    }
  }

  LayoutOptions layout;
  layout.sheetWidth = options.sheetWidth;
  layout.gap = options.gap;
  pattern.layout = layoutPieces(pattern.pieces, layout);
  return pattern;
}

} // namespace stylevo
