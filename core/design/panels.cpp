#include "core/design/panels.h"

#include "core/util/error.h"

#include <algorithm>
#include <string>
#include <utility>

namespace stylevo {

int positiveComponents(const Body& body, const DesignField& field, Eigen::VectorXi& labels) {
  // Flood fill over the edges, read from the cotan Laplacian's sparsity: every mesh edge is a stored entry of it
  // (setFromTriplets keeps explicit zeros), and each vertex's neighbours are contiguous there, where a union-find over
  // the faces' half-edges visited every edge twice in face order (1-2 ms on the default body, three times per
  // regularisation). A component's label is the order of its lowest vertex, as before.
  const int nv = body.numVertices();
  const SparseMatrix& L = body.cotanLaplacian();
  labels = Eigen::VectorXi::Constant(nv, -1);
  std::vector<int> stack;
  int count = 0;
  for (int s = 0; s < nv; ++s) {
    if (labels[s] >= 0 || !(field[s] > 0.0)) continue;
    labels[s] = count;
    stack.push_back(s);
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (SparseMatrix::InnerIterator it(L, v); it; ++it) {
        const int u = static_cast<int>(it.index());
        if (labels[u] < 0 && field[u] > 0.0) {
          labels[u] = count;
          stack.push_back(u);
        }
      }
    }
    ++count;
  }
  return count;
}

namespace {

void checkField(const Body& body, const DesignField& field) {
  if (field.size() != body.numVertices())
    throw Error("design field: " + std::to_string(field.size()) + " values for a body with " +
                std::to_string(body.numVertices()) + " vertices");
  if (!field.allFinite()) throw Error("design field: contains NaN or infinity");
}

PanelSet panelsOfComponents(const Body& body, const DesignField& field, const Eigen::VectorXi& comp, int n,
                            const PanelOptions& options) {
  std::vector<double> area(n, 0.0), length(n, 0.0);
  const auto& F = body.faces();
  const auto& adj = body.faceAdjacency();
  const Eigen::VectorXd& faceArea = body.faceAreas();
  for (int f = 0; f < body.numFaces(); ++f) {
    // A face with all corners positive (most of them) adds its whole area, the same value the clipping below gives
    // (Body computes it with the same operations), and its boundary edges whole.
    if (field[F(f, 0)] > 0.0 && field[F(f, 1)] > 0.0 && field[F(f, 2)] > 0.0) {
      const int c = comp[F(f, 2)];
      area[c] += faceArea[f];
      for (int k = 0; k < 3; ++k)
        if (adj(f, k) < 0) length[c] += (body.corner(f, (k + 1) % 3) - body.corner(f, k)).norm();
      continue;
    }
    int c = -1;
    Eigen::Vector3d p[3];
    double d[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = body.corner(f, k);
      d[k] = field[F(f, k)];
      if (d[k] > 0.0) c = comp[F(f, k)];
    }
    if (c < 0) continue;
    // Clip the triangle to d > 0 (Sutherland-Hodgman against one linear function).
    Eigen::Vector3d poly[4];
    int m = 0;
    Eigen::Vector3d cross[2];
    int nc = 0;
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      const bool pk = d[k] > 0.0, pj = d[j] > 0.0;
      if (pk) poly[m++] = p[k];
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      if (pk != pj) {
        const double t = d[k] / (d[k] - d[j]);
        x = p[k] + t * (p[j] - p[k]);
        poly[m++] = x;
        if (nc < 2) cross[nc++] = x;
      }
      if (adj(f, k) < 0) { // domain boundary edge: its positive part bounds the panel
        if (pk && pj)
          length[c] += (p[j] - p[k]).norm();
        else if (pk)
          length[c] += (x - p[k]).norm();
        else if (pj)
          length[c] += (p[j] - x).norm();
      }
    }
    for (int k = 1; k + 1 < m; ++k) area[c] += 0.5 * (poly[k] - poly[0]).cross(poly[k + 1] - poly[0]).norm();
    if (nc == 2) length[c] += (cross[1] - cross[0]).norm();
  }
  PanelSet set;
  set.vertexPanel = Eigen::VectorXi::Constant(body.numVertices(), -1);
  std::vector<int> newIndex(n, -1);
  for (int c = 0; c < n; ++c) {
    if (area[c] < options.minArea) continue;
    newIndex[c] = set.count();
    Panel p;
    p.area = area[c];
    p.boundaryLength = length[c];
    p.compactness = length[c] * length[c] / area[c];
    set.panels.push_back(std::move(p));
  }
  for (int v = 0; v < body.numVertices(); ++v) {
    if (comp[v] < 0 || newIndex[comp[v]] < 0) continue;
    set.vertexPanel[v] = newIndex[comp[v]];
    set.panels[newIndex[comp[v]]].vertices.push_back(v);
  }
  return set;
}

} // namespace

PanelSet computePanels(const Body& body, const DesignField& field, const PanelOptions& options) {
  checkField(body, field);
  Eigen::VectorXi comp;
  const int n = positiveComponents(body, field, comp);
  return panelsOfComponents(body, field, comp, n, options);
}

PanelSet computePanels(const Body& body, const DesignField& field, const Eigen::VectorXi& components,
                       const PanelOptions& options) {
  checkField(body, field);
  if (components.size() != field.size())
    throw Error("panels: " + std::to_string(components.size()) + " component labels for a field of " +
                std::to_string(field.size()) + " values");
  const int n = components.size() > 0 ? components.maxCoeff() + 1 : 0;
  return panelsOfComponents(body, field, components, n, options);
}

int removeSmallPanels(const Body& body, DesignField& field, double minArea) {
  const PanelSet all = computePanels(body, field, PanelOptions{0.0});
  std::vector<int> small;
  for (int i = 0; i < all.count(); ++i)
    if (all.panels[i].area < minArea) small.push_back(i);
  if (small.empty()) return 0;
  // Band components (edges with both ends negative) and, for each, the panels it borders and whether it touches
  // the domain boundary.
  Eigen::VectorXi band;
  const int nb = positiveComponents(body, -field, band);
  std::vector<std::vector<int>> borders(nb);
  std::vector<bool> onBoundary(nb, false);
  const auto& F = body.faces();
  const auto& adj = body.faceAdjacency();
  for (int f = 0; f < body.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (adj(f, k) < 0) {
        if (band[a] >= 0) onBoundary[band[a]] = true;
        if (band[b] >= 0) onBoundary[band[b]] = true;
      }
      for (const auto& [u, w] : {std::pair{a, b}, std::pair{b, a}})
        if (band[u] >= 0 && all.vertexPanel[w] >= 0) borders[band[u]].push_back(all.vertexPanel[w]);
    }
  for (auto& list : borders) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  std::vector<bool> removeBand(nb, false);
  const double eps = 1e-3;
  for (const int i : small) {
    bool ring = true; // every band component around the panel borders only it and one other panel
    std::vector<int> around;
    for (int b = 0; b < nb; ++b)
      if (std::binary_search(borders[b].begin(), borders[b].end(), i)) {
        around.push_back(b);
        if (borders[b].size() > 2 || onBoundary[b]) ring = false;
      }
    if (ring && !around.empty()) {
      for (const int b : around) removeBand[b] = true;
    } else {
      for (const int v : all.panels[i].vertices) field[v] = -eps;
    }
  }
  for (int v = 0; v < body.numVertices(); ++v)
    if (band[v] >= 0 && removeBand[band[v]]) field[v] = eps;
  return static_cast<int>(small.size());
}

} // namespace stylevo
