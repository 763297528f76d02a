#pragma once
// The body the app works on: the core work surface (body, anatomy, garment domain, BVH, path tracer, design
// converter with the design-field heat options, direction-field solver, fitness options with the fitted sagittal
// plane, the operators' data; core/work/work_surface.h) plus what only the display needs (per-vertex ambient
// occlusion). Built once off the UI thread, then immutable and shared as shared_ptr<const Workspace>; results
// computed for a workspace that was replaced meanwhile are dropped by pointer comparison.
//
// Strokes, the field and designs live on `surface()`: the garment domain when there is one, else the body.
#include "core/work/work_surface.h"

#include <memory>
#include <string>
#include <vector>

namespace stylevo::gui {

class Workspace {
public:
  // Builds everything; throws stylevo::Error (InputError for files) when the body itself cannot be made. A
  // failure to make the anatomy or domain of a loaded body is not fatal: the work surface is then the whole body
  // and domainError() says why.
  // `previous` (may be null): the workspace this one replaces; when its body has the same connectivity (a
  // generated body at other measurements) its ambient occlusion is reused instead of recomputed (~1 s): the
  // occlusion of a body changes little with its measurements. `computeOcclusion` false leaves it empty.
  static std::shared_ptr<const Workspace>
  build(const BodySource& source, std::shared_ptr<const Workspace> previous = nullptr, bool computeOcclusion = true);

  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  // The core work surface, shared with the jobs and operators that run on it.
  const WorkSurface& work() const { return *work_; }
  const std::shared_ptr<const WorkSurface>& workPtr() const { return work_; }

  const BodySource& source() const { return work_->source(); }
  std::string description() const; // one line for the UI
  const Body& body() const { return work_->body(); }
  const GarmentDomain* domain() const { return work_->domain(); }
  const std::string& domainError() const { return work_->domainError(); }
  const std::optional<BodyMeasurements>& measured() const { return work_->measured(); }
  const BodyFitState& fit() const { return work_->fit(); }
  const std::vector<std::string>& notes() const { return work_->notes(); }
  // How long each build step took ("body + domain 3.10 s", ...), the work surface's and the display's.
  const std::vector<std::string>& timings() const { return timings_; }

  const Body& surface() const { return work_->surface(); }
  const FaceBvh& surfaceBvh() const { return work_->bvh(); }
  const SurfacePathTracer& tracer() const { return work_->tracer(); }
  // #V of body(): 1 = open, 0 = fully occluded; empty when not computed.
  const std::vector<float>& bodyOcclusion() const { return occlusion_; }

private:
  Workspace() = default;

  std::shared_ptr<const WorkSurface> work_;
  std::vector<std::string> timings_;
  std::vector<float> occlusion_;
};

// Per-vertex ambient occlusion by ray casting: `rays` cosine-weighted directions per vertex within `radius` cm
// (deterministic: the generator is seeded by the vertex index).
std::vector<float> vertexOcclusion(const Body& body, const FaceBvh& bvh, int rays = 16, double radius = 30.0);

} // namespace stylevo::gui
