#pragma once
// The measured body generator: a standing human in A-pose (arms ~40 deg from the torso, legs slightly apart)
// from measurements, on ONE template connectivity for every size and both presets (measurements move vertices,
// never change the mesh), mirror-symmetric (vertex i has an exact mirror vertex), ~1 cm edges.
//
// How: a skeleton of bones with smooth elliptical cross-section profiles driven by the measurements defines a
// smooth implicit surface (smooth-min blend of torso, limbs, head, hands, feet). The template is the
// polygonisation (mirror-symmetric surface nets, relaxed, with the garment cut loops inserted as edge loops) of
// the reference body. generate() maps the template vertices through the skeleton of the requested body and
// projects them onto its implicit surface, then corrects the girth profiles in a few passes until the measured
// girths hit the request (<= 2 %) and the height (<= 0.5 cm).
#include "core/anatomy/anatomy.h"
#include "core/anatomy/body_measurements.h"
#include "core/anatomy/garment_domain.h"
#include "core/mesh/body.h"

#include <array>
#include <memory>

namespace stylevo {

struct BodyGeneratorOptions {
  double edgeLength = 1.0;     // target template edge length, cm (grid spacing of the polygonisation)
  int relaxIterations = 5;     // tangential relaxation passes of the template
  int girthPasses = 6;         // girth correction passes in generate()
  bool improveTemplate = true; // collapses, flips and smoothing after the cut loops (template_quality.h)
};

// Where the girth fit of one request ended. Handing it to the next request (the next position of a dragged
// slider) starts that fit there, so it needs one or two passes instead of several. Without it every request
// starts from the preset's proportions; either way the result meets the same tolerances, so results may differ
// by a fraction of a millimetre depending on the start (connectivity never changes). Opaque to callers.
struct BodyFitState {
  bool valid = false;
  BodyPreset preset = BodyPreset::Male;
  std::array<double, 54> values{};
};

struct GeneratedBody {
  Body body;
  Anatomy anatomy; // the template's regions/cuts, landmarks and midlines at this body's positions
  BodyMeasurements requested;
  BodyMeasurements measured; // measureBody() on the result
  BodyFitState fit;
};

// Just the vertex positions for a request: the live path while a slider is dragged (no Body, no anatomy).
struct BodyPreview {
  Eigen::MatrixX3d positions; // #V x 3, cm, on BodyGenerator::faces()
  BodyMeasurements measured;
  BodyFitState fit;
};

class BodyGenerator {
public:
  // Builds the template (polygonisation, relaxation, cut loops, regions): slow (~seconds); do it once.
  explicit BodyGenerator(BodyGeneratorOptions options = {});
  ~BodyGenerator();
  BodyGenerator(const BodyGenerator&) = delete;
  BodyGenerator& operator=(const BodyGenerator&) = delete;

  // The process-wide template with default options (built on first use, thread-safe, const afterwards).
  static const BodyGenerator& shared();

  // Throws Error (validateMeasurements) for unsupported measurements. Thread-safe (const). `start` (may be null)
  // is the fit of a previous request, used only when it is valid and of the same preset.
  GeneratedBody generate(const BodyMeasurements& m, const BodyFitState* start = nullptr) const;
  // The same positions generate() makes for (m, start), without building the Body and anatomy.
  BodyPreview preview(const BodyMeasurements& m, const BodyFitState* start = nullptr) const;
  // Just the vertex positions (#V x 3, cm): preview(m).positions.
  Eigen::MatrixX3d positions(const BodyMeasurements& m) const;

  const Eigen::MatrixX3i& faces() const;
  // #V x 3, cm: the template itself (the reference male shape the cut loops were cut on; no fit applied).
  const Eigen::MatrixX3d& templatePositions() const;
  int numVertices() const;
  const std::vector<Region>& vertexRegion() const; // template labels (same for every size)
  const std::vector<int>& mirrorVertex() const;    // exact mirror vertex of each vertex
  const BodyGeneratorOptions& options() const { return options_; }

  struct Impl;

private:
  BodyGeneratorOptions options_;
  std::unique_ptr<Impl> impl_;
};

struct DefaultBody {
  Body body;
  Anatomy anatomy;
  GarmentDomain domain; // FullSuit
  BodyMeasurements measurements;
};

// The default body: the MALE preset (presetMeasurements(BodyPreset::Male), 175 cm) with its anatomy and its
// full-suit garment domain. Uses BodyGenerator::shared().
DefaultBody makeDefaultBody();
// Any preset/measurements with its domain.
DefaultBody makeBody(const BodyMeasurements& m, GarmentKind kind = GarmentKind::FullSuit);

} // namespace stylevo
