#include "app/gui/workspace.h"

#include "core/mesh/bvh.h"
#include "core/util/error.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <thread>

namespace stylevo::gui {

std::shared_ptr<const Workspace> Workspace::build(const BodySource& source, std::shared_ptr<const Workspace> previous,
                                                  bool computeOcclusion) {
  std::shared_ptr<Workspace> ws(new Workspace());
  ws->work_ = WorkSurface::build(source);
  ws->timings_ = ws->work_->timings();
  const auto t0 = std::chrono::steady_clock::now();
  auto lap = [&t0](const char* what) {
    char text[96];
    std::snprintf(text, sizeof(text), "%s %.2f s", what,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return std::string(text);
  };
  const Body& body = ws->body();
  if (computeOcclusion && previous && !previous->occlusion_.empty() &&
      previous->body().fingerprint().sameConnectivity(body.fingerprint())) {
    ws->occlusion_ = previous->occlusion_;
    ws->timings_.push_back(lap("ambient occlusion (kept from the previous body)"));
  } else if (computeOcclusion) {
    if (ws->domain()) {
      FaceBvh bodyBvh(body);
      ws->occlusion_ = vertexOcclusion(body, bodyBvh);
    } else {
      ws->occlusion_ = vertexOcclusion(body, ws->surfaceBvh());
    }
    ws->timings_.push_back(lap("ambient occlusion"));
  }
  return ws;
}

std::string Workspace::description() const {
  std::ostringstream s;
  const BodySource& src = source();
  switch (src.kind) {
  case BodySource::Kind::Generated:
    s << "generated " << presetName(src.measurements.preset) << ", " << src.measurements.height << " cm";
    break;
  case BodySource::Kind::File:
    s << src.path;
    break;
  case BodySource::Kind::Sphere:
    s << "sphere";
    break;
  }
  s << " | " << body().numVertices() << " vertices, " << body().numFaces() << " faces";
  return s.str();
}

std::vector<float> vertexOcclusion(const Body& body, const FaceBvh& bvh, int rays, double radius) {
  const int n = body.numVertices();
  std::vector<Eigen::Vector3d> normals(static_cast<size_t>(n), Eigen::Vector3d::Zero());
  const auto& F = body.faces();
  for (int f = 0; f < body.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) normals[F(f, k)] += body.faceNormals().row(f).transpose() * body.faceAreas()(f);
  std::vector<float> out(static_cast<size_t>(n), 1.0f);
  const double lift = 0.05 * body.meanEdgeLength();
  auto work = [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      Eigen::Vector3d nrm = normals[v].normalized();
      if (!nrm.allFinite()) continue;
      Eigen::Vector3d t =
          std::abs(nrm.x()) < 0.9 ? nrm.cross(Eigen::Vector3d::UnitX()) : nrm.cross(Eigen::Vector3d::UnitY());
      t.normalize();
      const Eigen::Vector3d b = nrm.cross(t);
      std::mt19937 rng(static_cast<unsigned>(v) * 2654435761u + 17u);
      std::uniform_real_distribution<double> uni(0.0, 1.0);
      const Eigen::Vector3d origin = body.positions().row(v).transpose() + nrm * lift;
      double open = 0.0;
      for (int r = 0; r < rays; ++r) {
        // Cosine-weighted hemisphere sample; a hit at distance t occludes by (1 - t / radius).
        const double u1 = uni(rng), u2 = uni(rng);
        const double rr = std::sqrt(u1), phi = 2.0 * M_PI * u2;
        const Eigen::Vector3d dir = t * (rr * std::cos(phi)) + b * (rr * std::sin(phi)) + nrm * std::sqrt(1.0 - u1);
        auto hit = bvh.intersect(origin, dir, radius);
        open += hit ? std::min(1.0, hit->t / radius) : 1.0;
      }
      out[v] = static_cast<float>(open / rays);
    }
  };
  const int threads = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  const int chunk = (n + threads - 1) / threads;
  for (int i = 0; i < threads; ++i) pool.emplace_back(work, i * chunk, std::min(n, (i + 1) * chunk));
  for (auto& th : pool) th.join();
  // Two passes of neighbour averaging remove the sampling noise of a few dozen rays per vertex.
  std::vector<std::vector<int>> nbr(static_cast<size_t>(n));
  for (int f = 0; f < body.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) nbr[F(f, k)].push_back(F(f, (k + 1) % 3)), nbr[F(f, (k + 1) % 3)].push_back(F(f, k));
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<float> next(out.size());
    for (int v = 0; v < n; ++v) {
      float sum = out[v];
      for (int w : nbr[v]) sum += out[w];
      next[v] = sum / float(1 + nbr[v].size());
    }
    out.swap(next);
  }
  return out;
}

} // namespace stylevo::gui
