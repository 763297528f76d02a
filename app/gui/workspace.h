#pragma once
// The body the viewer works on, built once (off the UI thread) and then immutable: the full body, its anatomy
// and garment domain when they could be made, and the per-surface machinery sketching needs (BVH for picking,
// surface path tracer, direction-field solver with its factorisation, per-vertex ambient occlusion for display).
//
// Strokes, the field and designs live on `surface()`: the garment domain when there is one, else the body.
#include "core/anatomy/anatomy.h"
#include "core/anatomy/body_generator.h"
#include "core/anatomy/body_measurements.h"
#include "core/anatomy/garment_domain.h"
#include "core/mesh/body.h"
#include "core/mesh/bvh.h"
#include "core/mesh/surface_path.h"
#include "core/streamlines/direction_field.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace stylevo::gui {

// Where the body comes from.
struct BodySource {
  enum class Kind { Generated, File, Sphere } kind = Kind::Generated;
  BodyMeasurements measurements;               // Generated
  BodyFitState fit;                            // Generated: warm start (the last live preview's fit), may be invalid
  std::string path;                            // File
  GarmentKind garment = GarmentKind::FullSuit; // domain to cut (Generated and File)
  bool computeOcclusion = true;                // per-vertex ambient occlusion for display (~1 s)
};

class Workspace {
public:
  // Builds everything; throws stylevo::Error (InputError for files) when the body itself cannot be made. A
  // failure to make the anatomy or domain is not fatal: the work surface is then the whole body and
  // domainError() says why.
  // `previous` (may be null): the workspace this one replaces; when its body has the same connectivity (a
  // generated body at other measurements) its ambient occlusion is reused instead of recomputed (~1 s): the
  // occlusion of a body changes little with its measurements.
  static std::shared_ptr<const Workspace> build(const BodySource& source,
                                                std::shared_ptr<const Workspace> previous = nullptr);

  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  const BodySource& source() const { return source_; }
  std::string description() const; // one line for the UI
  const Body& body() const { return *body_; }
  const GarmentDomain* domain() const { return domain_ ? &*domain_ : nullptr; }
  const Anatomy* anatomy() const { return anatomy_ ? &*anatomy_ : nullptr; }
  const std::string& domainError() const { return domainError_; }
  // Generated bodies: the measurements measured on the result and where the fit ended.
  const std::optional<BodyMeasurements>& measured() const { return measured_; }
  const BodyFitState& fit() const { return fit_; }
  const std::vector<std::string>& notes() const { return notes_; }
  // How long each build step took ("body + domain 3.10 s", ...).
  const std::vector<std::string>& timings() const { return timings_; }

  const Body& surface() const { return domain_ ? domain_->surface : *body_; }
  const FaceBvh& surfaceBvh() const { return *surfaceBvh_; }
  const SurfacePathTracer& tracer() const { return *tracer_; }
  const DirectionFieldSolver& fieldSolver() const { return *solver_; }
  // #V of body(): 1 = open, 0 = fully occluded; empty when not computed.
  const std::vector<float>& bodyOcclusion() const { return occlusion_; }

private:
  Workspace() = default;

  BodySource source_;
  std::unique_ptr<Body> body_;
  std::optional<Anatomy> anatomy_;
  std::optional<GarmentDomain> domain_;
  std::string domainError_;
  std::optional<BodyMeasurements> measured_;
  BodyFitState fit_;
  std::vector<std::string> notes_;
  std::vector<std::string> timings_;
  std::unique_ptr<FaceBvh> surfaceBvh_;
  std::unique_ptr<SurfacePathTracer> tracer_;
  std::unique_ptr<DirectionFieldSolver> solver_;
  std::vector<float> occlusion_;
};

// Per-vertex ambient occlusion by ray casting: `rays` cosine-weighted directions per vertex within `radius` cm
// (deterministic: the generator is seeded by the vertex index).
std::vector<float> vertexOcclusion(const Body& body, const FaceBvh& bvh, int rays = 16, double radius = 30.0);

} // namespace stylevo::gui
