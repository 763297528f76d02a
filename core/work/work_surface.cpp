#include "core/work/work_surface.h"

#include "core/mesh/bvh.h"
#include "core/mesh/primitives.h"
#include "core/mesh/surface_path.h"
#include "core/streamlines/default_streamlines.h"
#include "core/util/error.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

namespace stylevo {

BodySource BodySource::file(const std::string& path, GarmentKind garment) {
  BodySource s;
  s.kind = Kind::File;
  s.path = path;
  s.garment = garment;
  return s;
}

BodySource BodySource::generated(const BodyMeasurements& m, GarmentKind garment) {
  BodySource s;
  s.kind = Kind::Generated;
  s.measurements = m;
  s.garment = garment;
  return s;
}

std::string BodySource::describe() const {
  std::ostringstream s;
  switch (kind) {
  case Kind::Generated:
    s << "generated " << presetName(measurements.preset) << ", " << measurements.height << " cm";
    break;
  case Kind::File:
    s << path;
    break;
  case Kind::Sphere:
    return "sphere";
  }
  s << ", " << garmentKindName(garment);
  return s.str();
}

PartialLandmarks givenLandmarks(const BodySource& source, const Body& body) {
  PartialLandmarks given;
  if (!source.landmarksPath.empty()) given = readPartialLandmarksJson(source.landmarksPath, body);
  if (!source.placedLandmarks.empty()) given.update(projectLandmarks(source.placedLandmarks, body, "placed landmarks"));
  return given;
}

WorkSurface::~WorkSurface() = default;

std::shared_ptr<const WorkSurface> WorkSurface::build(const BodySource& source) {
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  std::shared_ptr<WorkSurface> ws(new WorkSurface());
  auto lap = [&](const char* what) {
    const auto t1 = Clock::now();
    char text[96];
    std::snprintf(text, sizeof(text), "%s %.2f s", what, std::chrono::duration<double>(t1 - t0).count());
    t0 = t1;
    ws->timings_.emplace_back(text);
  };
  ws->source_ = source;
  switch (source.kind) {
  case BodySource::Kind::Generated: {
    GeneratedBody g = BodyGenerator::shared().generate(source.measurements, source.fit.valid ? &source.fit : nullptr);
    ws->body_ = std::make_unique<Body>(std::move(g.body));
    ws->bodyAnatomy_.emplace(std::move(g.anatomy));
    ws->measured_ = g.measured;
    ws->fit_ = g.fit;
    // A generated body always has its domain: a failure here is a bug or unsupported measurements, so it throws.
    ws->domain_ = std::make_unique<GarmentDomain>(makeGarmentDomain(*ws->body_, *ws->bodyAnatomy_, source.garment));
    lap("body + domain");
    break;
  }
  case BodySource::Kind::File: {
    LoadOptions load = source.load;
    load.remeshToWorkScale = !source.keepMesh;
    LoadedBody loaded = loadBody(source.path, load);
    ws->body_ = std::make_unique<Body>(std::move(loaded.body));
    for (const std::string& w : loaded.report.warnings) ws->notes_.push_back(w);
    ws->loadReport_ = std::move(loaded.report);
    // A bad landmarks file is the user's fault: it throws (naming the file) rather than falling back.
    AnatomyOptions options;
    options.landmarks = givenLandmarks(source, *ws->body_);
    ws->landmarkSearch_ = searchLandmarks(*ws->body_, options);
    try {
      ws->bodyAnatomy_.emplace(completeSearch(*ws->body_, *ws->landmarkSearch_, options.icpIterations));
      ws->domain_ = std::make_unique<GarmentDomain>(makeGarmentDomain(*ws->body_, *ws->bodyAnatomy_, source.garment));
    } catch (const Error& e) {
      ws->bodyAnatomy_.reset();
      ws->domain_.reset();
      ws->domainError_ = e.what();
    }
    lap("load + anatomy + domain");
    break;
  }
  case BodySource::Kind::Sphere:
    ws->body_ = std::make_unique<Body>(makeSphere(30.0, 1.2));
    ws->domainError_ = "a sphere has no garment domain";
    lap("sphere");
    break;
  }
  const Body& surface = ws->surface();
  ws->bvh_ = std::make_unique<FaceBvh>(surface);
  ws->tracer_ = std::make_unique<SurfacePathTracer>(surface);
  ws->converter_ = std::make_unique<DesignConverter>(surface);
  lap("bvh + paths + design converter");
  return ws;
}

const GarmentDomain& WorkSurface::requireDomain() const {
  if (!domain_) throw Error(body_->name() + ": no garment domain (" + domainError_ + ")");
  return *domain_;
}

const DirectionFieldSolver& WorkSurface::fieldSolver() const {
  std::call_once(fieldSolverOnce_, [&] { fieldSolver_ = std::make_unique<DirectionFieldSolver>(surface()); });
  return *fieldSolver_;
}

DirectionField WorkSurface::solveField(const StrokeSet& strokes) const {
  return fieldSolver().solve(strokes);
}

StrokeSet WorkSurface::defaultStrokes() const {
  return loadDefaultStreamlines(requireDomain());
}

FitnessOptions WorkSurface::fitnessOptions() const {
  FitnessOptions o;
  if (domain_) o.sagittalPlane = domain_->anatomy.sagittalPlane;
  return o;
}

FitnessReport WorkSurface::score(const DirectionField& field, const CurveNetwork& curves) const {
  return evaluateFitness(surface(), field, curves.polylines(), fitnessOptions());
}

DesignField WorkSurface::fieldOf(const Design& design) const {
  if (design.field && design.field->size() == surface().numVertices()) return *design.field;
  if (design.curves.empty()) throw Error((design.name.empty() ? "design" : design.name) + ": no curves and no field");
  return converter_->toField(design.curves);
}

const SparseMatrix& WorkSurface::biLaplacian() const {
  buildOperatorData();
  return biLaplacian_;
}

const Eigen::VectorXd& WorkSurface::trunkDistance() const {
  buildOperatorData();
  return trunkDistance_;
}

const std::vector<RegionInterface>& WorkSurface::regionInterfaces() const {
  buildOperatorData();
  return interfaces_;
}

Eigen::VectorXd WorkSurface::distanceToSelectionBoundary(const std::vector<bool>& selected) const {
  if (static_cast<int>(selected.size()) != kRegionCount)
    throw Error("distanceToSelectionBoundary: expected one flag per level-3 region");
  Eigen::VectorXd d = Eigen::VectorXd::Constant(surface().numVertices(), std::numeric_limits<double>::infinity());
  for (const RegionInterface& i : regionInterfaces())
    if (selected[static_cast<size_t>(i.a)] != selected[static_cast<size_t>(i.b)]) d = d.cwiseMin(i.distance);
  return d;
}

void WorkSurface::buildOperatorData() const {
  const GarmentDomain& domain = requireDomain();
  std::call_once(operatorDataOnce_, [&] {
    const Body& s = domain.surface;
    const Anatomy& a = domain.anatomy;
    // Q = L M^-1 L: lumped mass, so M^-1 is the inverse of the vertex areas.
    const Eigen::VectorXd invMass = s.vertexAreas().cwiseInverse();
    biLaplacian_ = SparseMatrix(s.cotanLaplacian() * invMass.asDiagonal() * s.cotanLaplacian());
    biLaplacian_.makeCompressed();

    SurfacePolyline trunk = a.frontMidline;
    trunk.insert(trunk.end(), a.backMidline.begin(), a.backMidline.end());
    if (trunk.empty()) throw Error(s.name() + ": the anatomy has no central trunk line (front/back midlines)");
    trunkDistance_ = heatSolver().distance(trunk);

    // Interfaces: for every edge whose ends lie in two different regions, a point source at its midpoint, grouped by
    // the region pair.
    std::map<std::pair<int, int>, std::vector<SurfacePoint>> sources;
    std::map<std::pair<int, int>, int> edgeCount;
    const auto& F = s.faces();
    const auto& adj = s.faceAdjacency();
    for (int f = 0; f < s.numFaces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int g = adj(f, k);
        if (g >= 0 && g < f) continue; // each interior edge once
        const int u = F(f, k), v = F(f, (k + 1) % 3);
        int ru = static_cast<int>(a.vertexRegion[static_cast<size_t>(u)]);
        int rv = static_cast<int>(a.vertexRegion[static_cast<size_t>(v)]);
        if (ru == rv) continue;
        if (ru > rv) std::swap(ru, rv);
        SurfacePoint p;
        p.face = f;
        p.bary = Eigen::Vector3d::Zero();
        p.bary[k] = 0.5;
        p.bary[(k + 1) % 3] = 0.5;
        sources[{ru, rv}].push_back(p);
        ++edgeCount[{ru, rv}];
      }
    for (const auto& [pair, points] : sources) {
      RegionInterface i;
      i.a = static_cast<Region>(pair.first);
      i.b = static_cast<Region>(pair.second);
      i.edges = edgeCount[pair];
      i.distance = heatSolver().distance(points);
      interfaces_.push_back(std::move(i));
    }
  });
}

} // namespace stylevo
