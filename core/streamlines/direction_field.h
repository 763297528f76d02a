#pragma once
// Per-face N-direction field s~(f) interpolated from anchor strokes (paper §3.2; ALGORITHMS.md
// "4-direction field from strokes"; Knöppel et al. 2013 power representation).
//
// Per face f a frame (e1 = first edge normalised, e2 = n × e1); a direction at angle φ is stored as
// z_f = e^{iNφ}. Across an interior edge the transport is r_fg = e^{iN(α_g − α_f)} (α = the edge's angle in each
// frame); smoothness E(z) = Σ_e w_e |z_g − r_fg z_f|², w_e = |e|² / (A_f + A_g). The screened operator
// A = E + εM (M = face areas, ε = 1 / smoothnessLength²) is Hermitian positive definite.
//
// Stroke targets q_f = Σ w ℓ e^{iNφ_segment} / h over the segments crossing f (ℓ their length in f, h the mean
// edge length). Two formulations (see FieldFormulation):
//  - Constrained:  (A + λC) z = λ C q̂ with C = diag(Σ w ℓ / h): a penalty, accurate on isolated strokes but a few
//    degrees off where strokes at different angles run close together; the matrix changes with the stroke faces,
//    so every solve is a numeric refactorisation (A's fill-reducing ordering is reused).
//  - Guidance:     hard constraints z_K = q̂_K on the stroke faces K, through the fixed factorisation of A (computed
//    once per body): z = A⁻¹ Pᵀ μ with S μ = q̂_K, S = P A⁻¹ Pᵀ, solved by conjugate gradients started from
//    Knöppel's right-hand-side guidance (μ = weighted targets, one back-substitution) or, after an edit, from the
//    previous sources (solveFrom), and preconditioned by the sparse stroke-face block A_KK (S⁻¹ is its Schur
//    complement). Each iteration is one back-substitution; it stops when every stroke face is within
//    guidanceToleranceDegrees. Off the stroke faces both formulations satisfy A z = 0 (screened smoothest
//    interpolation). This is the default: measured on the default body (57.8k faces, 42 default strokes, 2 cores)
//    it reaches 0.6° in 14 back-substitutions cold and a stroke edit takes 6-9 (~11 ms each), while the
//    constrained penalty costs a refactorisation (~90 ms) per edit and stays ~6° off where strokes crowd.
//    A stroke edit at frame rate goes around A's factor altogether: solveEdit (field_multigrid.h), 4 multigrid CG
//    iterations, ~11 ms CPU on the default body (a loaded 2-core machine), closer to the converged field than the
//    guidance solve.
// A face crossed by segments at different angles (a kink, or two strokes) gets their length-weighted mean q̂_f;
// faces whose segments cancel out (|q_f| < weight / 2) are left unconstrained in the guidance formulation.
#include "core/mesh/body.h"
#include "core/streamlines/anchor_stroke.h"
#include "core/streamlines/field_multigrid.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <complex>
#include <memory>

namespace stylevo {

using Complex = std::complex<double>;

enum class FieldFormulation { Guidance, Constrained };

struct FieldOptions {
  FieldSymmetry symmetry = FieldSymmetry::Four; // the symmetry factored in the constructor (others: slow path)
  FieldFormulation formulation = FieldFormulation::Guidance;
  double smoothnessLength = 30.0;        // cm; screening ε = 1 / length²; larger = smoother, farther-reaching strokes
  double strokeWeight = 1.0e3;           // λ of the constrained formulation (dimensionless, relative to E)
  int maxGuidanceIterations = 40;        // CG iterations of the guidance formulation (0 = Knöppel's single solve)
  double guidanceToleranceDegrees = 1.0; // stop when every stroke face is this close to its stroke
  bool preconditionGuidance = true;      // precondition the CG with the stroke-face block of A
  // solveEdit: the multigrid, and the factor by which an edit's residual is reduced (from a previous field; a solve
  // from no previous field reduces the whole residual by coldEditTolerance).
  FieldMultigridOptions edit;
  double editTolerance = 0.03;
  double coldEditTolerance = 1e-3;
};

// #F by 3 unit tangent directions (one representative of the N), #F confidences |z_f| (scaled so the median over
// stroke faces is 1, clamped to [0, 1]; small near singularities and far from strokes).
struct DirectionField {
  Eigen::MatrixX3d directions;
  Eigen::VectorXd magnitudes;
  int symmetry = 4; // N
  // Solve statistics.
  int iterations = 0;                 // back-substitutions (guidance), 1 (constrained), CG iterations (solveEdit)
  double maxStrokeErrorDegrees = 0.0; // largest angle (modulo 2π/N) between the field and a stroke face target
  // Guidance formulation: the sources μ (#F, non-zero on stroke faces) with z = A⁻¹ μ; a warm start for the next
  // solve after an edit (DirectionFieldSolver::solveFrom). Empty for the constrained formulation and solveEdit.
  Eigen::VectorXcd sources;
  // The power representation z (#F): the warm start of DirectionFieldSolver::solveEdit.
  Eigen::VectorXcd power;

  Eigen::Vector3d direction(int f) const { return directions.row(f).transpose(); }
  int numFaces() const { return static_cast<int>(directions.rows()); }
};

// Per face, the angle in degrees between the directions of two fields of one surface and symmetry, modulo 2π/N
// (0 .. 180/N): #F. Throws Error when the sizes or symmetries differ.
Eigen::VectorXd fieldAngleDifferenceDegrees(const DirectionField& a, const DirectionField& b);

// Per-face target of a stroke set: q_f = Σ weight · length-in-face / h · e^{iNφ}, and its weight C_f = Σ weight ·
// length / h. Faces without segments have C_f = 0.
struct StrokeTargets {
  Eigen::VectorXcd q;
  Eigen::VectorXd weight;
};

class DirectionFieldSolver {
public:
  // Builds the frames and connection and factors A for options.symmetry (and analyses A + λC's pattern).
  DirectionFieldSolver(const Body& body, FieldOptions options = {});
  ~DirectionFieldSolver();
  DirectionFieldSolver(const DirectionFieldSolver&) = delete;
  DirectionFieldSolver& operator=(const DirectionFieldSolver&) = delete;

  // The field interpolating the strokes. Strokes whose segments name faces out of range throw Error. A stroke
  // set with a symmetry other than options().symmetry is solved with a temporary factorisation (slower).
  // An empty stroke set gives magnitudes 0 and e1 directions.
  DirectionField solve(const StrokeSet& strokes) const;
  DirectionField solve(const StrokeSet& strokes, FieldFormulation formulation) const;

  // After an edit: the guidance solve started from `previous` (a field of this solver with the same symmetry), so
  // only the change has to be resolved. Falls back to solve(strokes) when previous has no sources.
  DirectionField solveFrom(const StrokeSet& strokes, const DirectionField& previous) const;

  // A stroke edit at frame rate: the same hard-constrained field as the guidance formulation (z_K = q̂_K on the
  // stroke faces, A z = 0 elsewhere), solved by multigrid-preconditioned conjugate gradients on the faces off the
  // strokes (field_multigrid.h) started from previous.power (any earlier field of this solver; a field of another
  // symmetry or size, or of no strokes, is ignored and the solve starts from zero, to options().coldEditTolerance). No
  // back-substitution of A's factor. iterations counts the CG iterations; sources is left empty.
  DirectionField solveEdit(const StrokeSet& strokes, const DirectionField& previous) const;

  StrokeTargets targets(const StrokeSet& strokes, int n) const;
  // Angle of a 3D tangent in face f's frame, and the frame vectors.
  double angleInFace(int f, const Eigen::Vector3d& v) const;
  Eigen::Vector3d frameE1(int f) const { return e1_.row(f).transpose(); }
  Eigen::Vector3d frameE2(int f) const { return e2_.row(f).transpose(); }
  // The smoothness matrix E for symmetry order n (#F by #F, Hermitian PSD).
  ComplexSparse smoothnessMatrix(int n) const;

  const Body& body() const { return body_; }
  const FieldOptions& options() const { return options_; }

private:
  struct Factors;
  std::unique_ptr<Factors> makeFactors(int n) const;
  DirectionField solveWith(const Factors& factors, const StrokeSet& strokes, FieldFormulation formulation,
                           const Eigen::VectorXcd* warm = nullptr) const;
  DirectionField toField(const Eigen::VectorXcd& z, const StrokeTargets& t, int n) const;

  const Body& body_;
  FieldOptions options_;
  Eigen::MatrixX3d e1_, e2_;
  // Per interior edge: faces f < g, weight, α_g − α_f.
  std::vector<int> edgeF_, edgeG_;
  std::vector<double> edgeW_, edgeDelta_;
  std::unique_ptr<Factors> factors_;
};

} // namespace stylevo
