#pragma once
// The fitness score of a styling design against the streamline field (paper §3.2, Eqs. (1), (2), (4)).
//
// Eq. (1): a face-coupled segment l in face f makes the angle θ = asin(|l × s~(f)| / (|l| |s~(f)|)) ∈ [0, π/2]
//          with the field and scores E(l) = π/4 − |π/4 − θ| ∈ [0, π/4] (0 = parallel or perpendicular).
// Eq. (2): m bins of equal width on [0, π/4]; segment l adds |l| / L to the bin of E(l) (L = total length, so
//          Σ h_i = 1);  F = m Σ_{i=1}^{m−1} 2/(σ√(2π)) exp(−½((i−1−μ)/σ)²) |h_{i−1} − h_i|₊, σ = (m−1)/6, μ = 0.
//          All length in bin 0 gives F = m · 2/(σ√(2π)) ≈ 5.32 for m = 10.
// Eq. (4): E(C) = (1/L_C) Σ_{l∈C} |l| E(l) per curve (radians).
// Works on plain curves (SurfacePolyline), so it does not depend on the curve-network types.
#include "core/mesh/body.h"
#include "core/mesh/face_segment.h"
#include "core/streamlines/direction_field.h"

#include <Eigen/Dense>
#include <optional>
#include <vector>

namespace stylevo {

struct FitnessOptions {
  int bins = 10;     // m
  double mean = 0.0; // μ of the Gaussian weight
  // Sagittal plane n.x + d = 0 with n towards the body's left, for leftF / rightF. Unset: x = 0, n = +X (the
  // generated bodies' frame: Y up, facing +Z, left at +X).
  std::optional<Eigen::Vector4d> sagittalPlane;
};

struct FitnessReport {
  double F = 0.0;                   // Eq. (2); 0 for a design with no length
  std::vector<double> histogram;    // m values, Σ = 1 (all 0 when there is no length)
  std::vector<double> curveScores;  // E(C) per curve, Eq. (4), radians in [0, π/4] (0 for an empty curve)
  double totalLength = 0.0;         // L, cm
  double leftF = 0.0, rightF = 0.0; // Eq. (2) on the parts of the curves on each side of the sagittal plane
  std::vector<double> leftHistogram, rightHistogram;
};

// Eq. (1) for a 3D segment l against the field direction s (any non-zero vectors).
double segmentAngleScore(const Eigen::Vector3d& l, const Eigen::Vector3d& s);
// Eq. (2) from a histogram of m values.
double fitnessFromHistogram(const std::vector<double>& histogram, double mean = 0.0);
// Bin index of a score E in [0, π/4] among m bins (E = π/4 falls in the last bin).
int scoreBin(double score, int bins);

// Throws Error when the field does not match the body or a segment's face is out of range.
FitnessReport evaluateFitness(const Body& body, const DirectionField& field, const std::vector<SurfacePolyline>& curves,
                              const FitnessOptions& options = {});

} // namespace stylevo
