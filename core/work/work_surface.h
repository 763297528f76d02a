#pragma once
// The work surface: one body, its anatomy and garment domain, and the per-surface machinery every part of stylevo
// builds on, assembled in one place so that the CLI commands, the app and the evolution engine cannot assemble the
// pipeline each their own way (a heat solver with other options, fitness halves against another plane).
//
// Built once by WorkSurface::build, then immutable and shared as std::shared_ptr<const WorkSurface>. Every query is
// const and thread-safe: the evolution engine runs offspring on one work surface from several threads. The data only
// the evolution operators need (bi-Laplacian, D_c, region interface distances) is built on first use, once
// (std::call_once), so a CLI command that only scores a design does not pay for it.
//
// Streamlines, designs and evolution live on surface(): the garment domain's own Body when the body has a domain
// (always for generated bodies), else the whole body (a loaded body whose anatomy failed; domainError() says why).
#include "core/anatomy/anatomy.h"
#include "core/anatomy/body_generator.h"
#include "core/anatomy/body_measurements.h"
#include "core/anatomy/garment_domain.h"
#include "core/design/design.h"
#include "core/design/fitness.h"
#include "core/design/round_trip.h"
#include "core/mesh/body.h"
#include "core/mesh/mesh_loader.h"
#include "core/streamlines/anchor_stroke.h"
#include "core/streamlines/direction_field.h"

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace stylevo {

class FaceBvh;
class SurfacePathTracer;

// Where the body comes from.
struct BodySource {
  enum class Kind { Generated, File, Sphere } kind = Kind::Generated;
  BodyMeasurements measurements = presetMeasurements(BodyPreset::Male); // Generated
  BodyFitState fit;          // Generated: warm start (e.g. the last live preview's fit); may be invalid
  std::string path;          // File
  LoadOptions load;          // File: group, units, remeshing
  std::string landmarksPath; // File: landmarks JSON used instead of detecting them (may name only some; "" = detect)
  // File: landmarks placed by hand (body coordinates, cm; projected onto the loaded body), over landmarksPath's. The
  // landmarks neither names are detected (AnatomyOptions::landmarks).
  std::map<std::string, Eigen::Vector3d> placedLandmarks;
  // File: keep the mesh's triangles as they are; otherwise a mesh whose mean edge is outside 0.7-1.4 cm is remeshed
  // to 1 cm (LoadOptions::remeshToWorkScale) and the load report says so.
  bool keepMesh = false;
  GarmentKind garment = GarmentKind::FullSuit; // domain to cut (Generated and File)

  // The default body: the male preset, full suit.
  static BodySource defaultBody() { return {}; }
  static BodySource file(const std::string& path, GarmentKind garment = GarmentKind::FullSuit);
  static BodySource generated(const BodyMeasurements& m, GarmentKind garment = GarmentKind::FullSuit);
  std::string describe() const; // "generated male, 175 cm, full_suit" / "<path>, full_suit"
};

// The landmarks a file body's source gives (its landmarks JSON, then the placed ones over it), projected onto `body`.
// Throws InputError naming the file (or "placed landmarks") and the bad landmark.
PartialLandmarks givenLandmarks(const BodySource& source, const Body& body);

// Geodesic distance (heat method, on surface()) from the interface between two adjacent level-3 regions.
struct RegionInterface {
  Region a = Region::Chest, b = Region::Chest; // a < b
  int edges = 0;                               // surface edges whose ends lie in a and b
  Eigen::VectorXd distance;                    // #V of surface(), cm
};

class WorkSurface {
public:
  // Builds the body, anatomy, domain and machinery. Throws stylevo::Error (InputError naming the file for a bad
  // mesh or landmarks file) when the body itself cannot be made. A failure of the anatomy or domain on a loaded
  // body is not fatal: the surface is then the whole body and domainError() says why (no operator can run on it).
  static std::shared_ptr<const WorkSurface> build(const BodySource& source);
  ~WorkSurface();
  WorkSurface(const WorkSurface&) = delete;
  WorkSurface& operator=(const WorkSurface&) = delete;

  const BodySource& source() const { return source_; }
  const Body& body() const { return *body_; }
  const Anatomy* bodyAnatomy() const { return bodyAnatomy_ ? &*bodyAnatomy_ : nullptr; }
  const GarmentDomain* domain() const { return domain_.get(); }
  bool hasDomain() const { return domain_ != nullptr; }
  // Throws Error (with domainError()) when there is no domain: for commands that need one.
  const GarmentDomain& requireDomain() const;
  const std::string& domainError() const { return domainError_; }
  // File bodies: where each landmark came from (given, detected, missing or implausible, with the fault and the
  // plausibility check's confidence); the anatomy is built when they are all usable. Absent for other bodies.
  const std::optional<LandmarkSearch>& landmarkSearch() const { return landmarkSearch_; }
  // File bodies: what loading found and fixed.
  const std::optional<LoadReport>& loadReport() const { return loadReport_; }
  // Generated bodies: the measurements measured on the result and where the fit ended.
  const std::optional<BodyMeasurements>& measured() const { return measured_; }
  const BodyFitState& fit() const { return fit_; }
  const std::vector<std::string>& notes() const { return notes_; }
  const std::vector<std::string>& timings() const { return timings_; } // "body + domain 3.10 s", ...

  // The surface streamlines and designs live on, and its anatomy (the domain's, restricted to it). surfaceAnatomy
  // throws like requireDomain when there is none.
  const Body& surface() const { return domain_ ? domain_->surface : *body_; }
  const Anatomy& surfaceAnatomy() const { return requireDomain().anatomy; }

  const FaceBvh& bvh() const { return *bvh_; }
  const SurfacePathTracer& tracer() const { return *tracer_; }
  // Both conversions (§3.3) with the design-field heat options (designFieldHeatOptions()).
  const DesignConverter& converter() const { return *converter_; }
  const HeatGeodesicSolver& heatSolver() const { return converter_->heatSolver(); }
  // Factored on first use (~0.1-0.3 s), once; commands that never solve a field do not pay for it.
  const DirectionFieldSolver& fieldSolver() const;

  // The direction field of a stroke set on surface().
  DirectionField solveField(const StrokeSet& strokes) const;
  // The default streamlines of the domain (the shipped asset for the default body). Throws without a domain.
  StrokeSet defaultStrokes() const;

  // Fitness options with the fitted sagittal plane for the left/right halves (x = 0 only on generated bodies).
  FitnessOptions fitnessOptions() const;
  FitnessReport score(const DirectionField& field, const CurveNetwork& curves) const;
  // The design's field when it has one of the right size, else curves -> field.
  DesignField fieldOf(const Design& design) const;

  // --- For the evolution operators (built on first use, once; thread-safe). Throw without a domain. ---
  // Q = L M^-1 L (#V x #V), the bi-Laplacian of the bounded biharmonic blend (§4.1).
  const SparseMatrix& biLaplacian() const;
  // D_c (Eq. 3): geodesic distance to the central vertical trunk line (front and back midlines), #V, cm.
  const Eigen::VectorXd& trunkDistance() const;
  // D_s (Eq. 3): shoulder width, cm.
  double shoulderWidth() const { return surfaceAnatomy().shoulderWidth; }
  // Distances from every interface between two adjacent level-3 regions of the domain.
  const std::vector<RegionInterface>& regionInterfaces() const;
  // Distance (#V, cm) to the boundary between the selected level-3 regions (selected[r], kRegionCount flags) and the
  // rest of the domain: the minimum over the interfaces with exactly one side selected; +inf when there is none.
  Eigen::VectorXd distanceToSelectionBoundary(const std::vector<bool>& selected) const;

private:
  WorkSurface() = default;
  void buildOperatorData() const;

  BodySource source_;
  std::unique_ptr<Body> body_;
  std::optional<Anatomy> bodyAnatomy_;
  std::optional<LandmarkSearch> landmarkSearch_;
  std::unique_ptr<GarmentDomain> domain_;
  std::string domainError_;
  std::optional<LoadReport> loadReport_;
  std::optional<BodyMeasurements> measured_;
  BodyFitState fit_;
  std::vector<std::string> notes_;
  std::vector<std::string> timings_;
  std::unique_ptr<FaceBvh> bvh_;
  std::unique_ptr<SurfacePathTracer> tracer_;
  std::unique_ptr<DesignConverter> converter_;
  mutable std::once_flag fieldSolverOnce_;
  mutable std::unique_ptr<DirectionFieldSolver> fieldSolver_;

  mutable std::once_flag operatorDataOnce_;
  mutable SparseMatrix biLaplacian_;
  mutable Eigen::VectorXd trunkDistance_;
  mutable std::vector<RegionInterface> interfaces_;
};

} // namespace stylevo
