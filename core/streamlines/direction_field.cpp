#include "core/streamlines/direction_field.h"

#include "core/streamlines/field_multigrid.h"
#include "core/util/error.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace stylevo {

struct DirectionFieldSolver::Factors {
  int n = 4;
  ComplexSparse a; // E + εM
  Eigen::SimplicialLDLT<ComplexSparse> ldlt;
  std::unique_ptr<FieldMultigrid> multigrid; // the edit solver (solveEdit)
};

DirectionFieldSolver::DirectionFieldSolver(const Body& body, FieldOptions options) : body_(body), options_(options) {
  if (!(options_.smoothnessLength > 0.0)) throw Error("DirectionFieldSolver: smoothnessLength must be positive");
  if (!(options_.strokeWeight > 0.0)) throw Error("DirectionFieldSolver: strokeWeight must be positive");
  if (!(options_.editTolerance > 0.0 && options_.editTolerance < 1.0) ||
      !(options_.coldEditTolerance > 0.0 && options_.coldEditTolerance < 1.0))
    throw Error("DirectionFieldSolver: edit tolerances must lie in (0, 1)");
  const int nf = body.numFaces();
  e1_.resize(nf, 3);
  e2_.resize(nf, 3);
  for (int f = 0; f < nf; ++f) {
    Eigen::Vector3d e = body.corner(f, 1) - body.corner(f, 0);
    Eigen::Vector3d n = body.faceNormals().row(f).transpose();
    e = (e - e.dot(n) * n).normalized();
    e1_.row(f) = e.transpose();
    e2_.row(f) = n.cross(e).normalized().transpose();
  }
  const Eigen::MatrixX3i& adj = body.faceAdjacency();
  const Eigen::VectorXd& area = body.faceAreas();
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int g = adj(f, k);
      if (g <= f) continue;
      const Eigen::Vector3d v = body.corner(f, (k + 1) % 3) - body.corner(f, k);
      edgeF_.push_back(f);
      edgeG_.push_back(g);
      edgeW_.push_back(v.squaredNorm() / std::max(area(f) + area(g), 1e-300));
      edgeDelta_.push_back(angleInFace(g, v) - angleInFace(f, v));
    }
  }
  factors_ = makeFactors(symmetryOrder(options_.symmetry));
}

DirectionFieldSolver::~DirectionFieldSolver() = default;

Eigen::VectorXd fieldAngleDifferenceDegrees(const DirectionField& a, const DirectionField& b) {
  if (a.numFaces() != b.numFaces() || a.symmetry != b.symmetry || a.symmetry < 1)
    throw Error("fieldAngleDifferenceDegrees: the fields differ in size or symmetry");
  const double period = 360.0 / a.symmetry;
  Eigen::VectorXd out(a.numFaces());
  for (int f = 0; f < a.numFaces(); ++f) {
    const Eigen::Vector3d u = a.direction(f), v = b.direction(f);
    const double angle = std::fmod(std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI, period);
    out(f) = std::min(angle, period - angle);
  }
  return out;
}

double DirectionFieldSolver::angleInFace(int f, const Eigen::Vector3d& v) const {
  return std::atan2(v.dot(e2_.row(f).transpose()), v.dot(e1_.row(f).transpose()));
}

ComplexSparse DirectionFieldSolver::smoothnessMatrix(int n) const {
  const int nf = body_.numFaces();
  std::vector<Eigen::Triplet<Complex>> trip;
  trip.reserve(4 * edgeF_.size() + nf);
  for (size_t e = 0; e < edgeF_.size(); ++e) {
    const int f = edgeF_[e], g = edgeG_[e];
    const double w = edgeW_[e];
    const Complex r = std::polar(1.0, n * edgeDelta_[e]);
    trip.emplace_back(f, f, w);
    trip.emplace_back(g, g, w);
    trip.emplace_back(g, f, -w * r);
    trip.emplace_back(f, g, -w * std::conj(r));
  }
  for (int f = 0; f < nf; ++f) trip.emplace_back(f, f, 0.0); // keep the full diagonal in the pattern
  ComplexSparse e(nf, nf);
  e.setFromTriplets(trip.begin(), trip.end());
  return e;
}

std::unique_ptr<DirectionFieldSolver::Factors> DirectionFieldSolver::makeFactors(int n) const {
  auto fac = std::make_unique<Factors>();
  fac->n = n;
  const double eps = 1.0 / (options_.smoothnessLength * options_.smoothnessLength);
  fac->a = smoothnessMatrix(n);
  for (int f = 0; f < body_.numFaces(); ++f) fac->a.coeffRef(f, f) += eps * body_.faceAreas()(f);
  fac->a.makeCompressed();
  fac->ldlt.compute(fac->a);
  if (fac->ldlt.info() != Eigen::Success)
    throw Error(body_.name() + ": direction field operator could not be factored");
  fac->multigrid = std::make_unique<FieldMultigrid>(fac->a, options_.edit);
  return fac;
}

StrokeTargets DirectionFieldSolver::targets(const StrokeSet& strokes, int n) const {
  const int nf = body_.numFaces();
  StrokeTargets t;
  t.q = Eigen::VectorXcd::Zero(nf);
  t.weight = Eigen::VectorXd::Zero(nf);
  const double h = body_.meanEdgeLength();
  for (size_t s = 0; s < strokes.strokes.size(); ++s) {
    const AnchorStroke& stroke = strokes.strokes[s];
    if (!(stroke.weight > 0.0) || !std::isfinite(stroke.weight))
      throw Error("stroke " + std::to_string(s) + ": weight must be positive and finite");
    for (const FaceSegment& seg : stroke.segments) {
      if (seg.face < 0 || seg.face >= nf)
        throw Error("stroke " + std::to_string(s) + ": face " + std::to_string(seg.face) + " out of range");
      const Eigen::Vector3d db = seg.b - seg.a; // barycentric difference: d = Σ db_k corner_k
      const Eigen::Vector3d d =
          db(0) * body_.corner(seg.face, 0) + db(1) * body_.corner(seg.face, 1) + db(2) * body_.corner(seg.face, 2);
      const double len = d.norm();
      if (!(len > 1e-12 * h)) continue;
      const double w = stroke.weight * len / h;
      // e^{iNφ} as the N-th power of the unit tangent in the face's frame (no trigonometry).
      const Complex u = Complex(d.dot(e1_.row(seg.face)), d.dot(e2_.row(seg.face))) / len;
      Complex un = u;
      for (int k = 1; k < n; ++k) un *= u;
      t.q(seg.face) += w * un;
      t.weight(seg.face) += w;
    }
  }
  return t;
}

DirectionField DirectionFieldSolver::solve(const StrokeSet& strokes) const {
  return solve(strokes, options_.formulation);
}

DirectionField DirectionFieldSolver::solve(const StrokeSet& strokes, FieldFormulation formulation) const {
  const int n = symmetryOrder(strokes.symmetry);
  if (n == factors_->n) return solveWith(*factors_, strokes, formulation);
  return solveWith(*makeFactors(n), strokes, formulation);
}

namespace {

// Stroke faces whose targets agree (the segments in the face do not cancel out in the power representation).
bool consistentTarget(const StrokeTargets& t, int f) {
  return t.weight(f) > 0.0 && std::abs(t.q(f)) >= 0.5 * t.weight(f);
}

} // namespace

DirectionField DirectionFieldSolver::solveFrom(const StrokeSet& strokes, const DirectionField& previous) const {
  const int n = symmetryOrder(strokes.symmetry);
  if (n != factors_->n || previous.symmetry != n || previous.sources.size() != body_.numFaces())
    return solve(strokes, FieldFormulation::Guidance);
  return solveWith(*factors_, strokes, FieldFormulation::Guidance, &previous.sources);
}

DirectionField DirectionFieldSolver::solveEdit(const StrokeSet& strokes, const DirectionField& previous) const {
  const int nf = body_.numFaces();
  const int n = symmetryOrder(strokes.symmetry);
  std::unique_ptr<Factors> other;
  if (n != factors_->n) other = makeFactors(n);
  const Factors& fac = other ? *other : *factors_;
  const StrokeTargets t = targets(strokes, n);
  if (!(t.weight.maxCoeff() > 0.0)) return toField(Eigen::VectorXcd::Zero(nf), t, n);
  // A field of no strokes (zero) is no warm start: its residual is the whole problem, to be solved to the cold
  // tolerance.
  const bool warm = previous.symmetry == n && previous.power.size() == nf && previous.power.squaredNorm() > 0.0;
  Eigen::VectorXcd z = warm ? previous.power : Eigen::VectorXcd::Zero(nf);
  std::vector<char> constrained(nf, 0);
  for (int f = 0; f < nf; ++f)
    if (consistentTarget(t, f)) {
      constrained[f] = 1;
      z(f) = t.q(f) / std::abs(t.q(f));
    }
  const FieldMultigridStats stats =
      fac.multigrid->solve(constrained, z, warm ? options_.editTolerance : options_.coldEditTolerance);
  DirectionField field = toField(z, t, n);
  field.iterations = stats.iterations;
  return field;
}

DirectionField DirectionFieldSolver::solveWith(const Factors& fac, const StrokeSet& strokes,
                                               FieldFormulation formulation, const Eigen::VectorXcd* warm) const {
  const int nf = body_.numFaces();
  const int n = fac.n;
  StrokeTargets t = targets(strokes, n);
  std::vector<int> strokeFaces;
  for (int f = 0; f < nf; ++f)
    if (consistentTarget(t, f)) strokeFaces.push_back(f);
  if (t.weight.maxCoeff() <= 0.0) return toField(Eigen::VectorXcd::Zero(nf), t, n);

  Eigen::VectorXcd z, sources;
  int iterations = 0;
  if (formulation == FieldFormulation::Constrained) {
    ComplexSparse b = fac.a;
    const double lambda = options_.strokeWeight;
    for (int f = 0; f < nf; ++f)
      if (t.weight(f) > 0.0) b.coeffRef(f, f) += lambda * t.weight(f);
    // Same pattern as A: reuse A's fill-reducing ordering, so only the numeric factorisation is redone.
    const auto& perm = fac.ldlt.permutationP();
    ComplexSparse bp(nf, nf);
    bp.selfadjointView<Eigen::Lower>() = b.selfadjointView<Eigen::Lower>().twistedBy(perm);
    Eigen::SimplicialLDLT<ComplexSparse, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt(bp);
    if (ldlt.info() != Eigen::Success) throw Error(body_.name() + ": constrained field system could not be factored");
    const Eigen::VectorXcd rhs = perm * Eigen::VectorXcd(lambda * t.q);
    z = perm.inverse() * Eigen::VectorXcd(ldlt.solve(rhs));
    iterations = 1;
  } else {
    // Hard constraints z_K = q̂_K on the stroke faces K with the fixed factorisation of A: z = A⁻¹ Pᵀ μ where
    // S μ = q̂_K, S = P A⁻¹ Pᵀ (Hermitian positive definite). Conjugate gradients on S: every product is one
    // back-substitution, and z is accumulated alongside, so we stop as soon as every stroke face is within the
    // angle tolerance (the phase is all the field keeps).
    const int k = static_cast<int>(strokeFaces.size());
    Eigen::VectorXcd target(k);
    for (int i = 0; i < k; ++i) target(i) = t.q(strokeFaces[i]) / std::abs(t.q(strokeFaces[i]));
    auto applyS = [&](const Eigen::VectorXcd& p, Eigen::VectorXcd& full) {
      Eigen::VectorXcd scattered = Eigen::VectorXcd::Zero(nf);
      for (int i = 0; i < k; ++i) scattered(strokeFaces[i]) = p(i);
      full = fac.ldlt.solve(scattered);
      Eigen::VectorXcd out(k);
      for (int i = 0; i < k; ++i) out(i) = full(strokeFaces[i]);
      return out;
    };
    const double tol = options_.guidanceToleranceDegrees * M_PI / 180.0 * n;
    auto worstPhase = [&](const Eigen::VectorXcd& zz) {
      double worst = 0.0;
      for (int i = 0; i < k; ++i) {
        const Complex e = target(i) * std::conj(zz(strokeFaces[i]));
        worst = std::max(worst, std::abs(e) > 0.0 ? std::abs(std::arg(e)) : M_PI);
      }
      return worst;
    };
    // Start from Knöppel's right-hand-side guidance (μ = weighted targets), rescaled to best fit the targets; after
    // an edit, from the previous sources where there were any (new stroke faces get the rescaled targets).
    Eigen::VectorXcd x(k);
    for (int i = 0; i < k; ++i) x(i) = t.q(strokeFaces[i]);
    Eigen::VectorXcd zx;
    Eigen::VectorXcd sx;
    double scale = 0.0;
    if (warm) {
      double num = 0.0, den = 0.0;
      for (int i = 0; i < k; ++i)
        if (std::abs((*warm)(strokeFaces[i])) > 0.0) num += std::abs((*warm)(strokeFaces[i])), den += std::abs(x(i));
      scale = den > 0.0 ? num / den : 0.0;
    }
    if (scale > 0.0) {
      for (int i = 0; i < k; ++i) {
        const Complex w = (*warm)(strokeFaces[i]);
        x(i) = std::abs(w) > 0.0 ? w : scale * x(i);
      }
      sx = applyS(x, zx);
      z = zx;
    } else {
      sx = applyS(x, zx);
      scale = std::real(sx.dot(target)) / std::max(sx.squaredNorm(), 1e-300);
      x *= scale;
      sx *= scale;
      z = zx * scale;
    }
    iterations = 1;
    // Preconditioner: the stroke-face block A_KK of A (S⁻¹ is its Schur complement A_KK − A_KU A_UU⁻¹ A_UK), applied
    // as a sparse product.
    std::vector<int> slot(nf, -1);
    for (int i = 0; i < k; ++i) slot[strokeFaces[i]] = i;
    std::vector<Eigen::Triplet<Complex>> trip;
    for (int i = 0; i < k; ++i)
      for (ComplexSparse::InnerIterator it(fac.a, strokeFaces[i]); it; ++it)
        if (slot[it.row()] >= 0) trip.emplace_back(slot[it.row()], i, it.value());
    ComplexSparse akk(k, k);
    akk.setFromTriplets(trip.begin(), trip.end());
    const bool precondition = options_.preconditionGuidance;
    auto applyP = [&](const Eigen::VectorXcd& v) -> Eigen::VectorXcd {
      return precondition ? Eigen::VectorXcd(akk * v) : v;
    };
    Eigen::VectorXcd r = target - sx;
    Eigen::VectorXcd pr = applyP(r);
    Eigen::VectorXcd p = pr;
    Complex rz = r.dot(pr);
    for (int it = 0; it < options_.maxGuidanceIterations && worstPhase(z) > tol; ++it) {
      Eigen::VectorXcd zp;
      const Eigen::VectorXcd sp = applyS(p, zp);
      ++iterations;
      const Complex alpha = rz / p.dot(sp);
      x += alpha * p;
      z += alpha * zp;
      r -= alpha * sp;
      pr = applyP(r);
      const Complex rzNew = r.dot(pr);
      p = pr + (rzNew / rz) * p;
      rz = rzNew;
    }
    sources = Eigen::VectorXcd::Zero(nf);
    for (int i = 0; i < k; ++i) sources(strokeFaces[i]) = x(i);
  }
  DirectionField field = toField(z, t, n);
  field.iterations = iterations;
  field.sources = std::move(sources);
  return field;
}

namespace {

// The unit complex number in the direction of (re, im), or ±i when it vanishes (the square root of a negative real).
inline Complex normalised(double re, double im) {
  const double m2 = re * re + im * im;
  if (!(m2 > 1e-300)) return {0.0, std::copysign(1.0, im)};
  const double inv = 1.0 / std::sqrt(m2);
  return {re * inv, im * inv};
}

// e^{i arg(z) / n}, the principal root: for n = 2, 4 by bisection (z + |z| halves the angle; no trigonometry: toField
// runs on every face after every edit).
inline Complex principalRoot(Complex z, double m, int n) {
  if (n != 2 && n != 4) return std::polar(1.0, std::arg(z) / n);
  const Complex half = normalised(z.real() + m, z.imag());
  return n == 2 ? half : normalised(half.real() + 1.0, half.imag());
}

} // namespace

DirectionField DirectionFieldSolver::toField(const Eigen::VectorXcd& z, const StrokeTargets& t, int n) const {
  const int nf = body_.numFaces();
  DirectionField field;
  field.symmetry = n;
  field.directions.resize(nf, 3);
  field.magnitudes.resize(nf);
  std::vector<int> strokeFaces;
  std::vector<double> strokeMagnitudes;
  for (int f = 0; f < nf; ++f)
    if (consistentTarget(t, f)) {
      strokeFaces.push_back(f);
      strokeMagnitudes.push_back(std::abs(z(f)));
    }
  double scale = 0.0;
  if (!strokeMagnitudes.empty()) {
    auto mid = strokeMagnitudes.begin() + strokeMagnitudes.size() / 2;
    std::nth_element(strokeMagnitudes.begin(), mid, strokeMagnitudes.end());
    scale = *mid;
  }
  const double invScale = scale > 0.0 ? 1.0 / scale : 0.0;
  // Column-major #F by 3 arrays: column c of face f at [c * nf + f].
  const double* e1 = e1_.data();
  const double* e2 = e2_.data();
  double* dir = field.directions.data();
  double* mag = field.magnitudes.data();
  const Complex* zp = z.data();
  for (int f = 0; f < nf; ++f) {
    const double m = std::sqrt(std::norm(zp[f])); // no hypot: |z| is far from overflow
    const Complex u = m > 0.0 ? principalRoot(zp[f], m, n) : Complex(1.0, 0.0);
    // e1, e2 are orthonormal: the direction is a unit vector.
    for (int c = 0; c < 3; ++c) dir[c * nf + f] = u.real() * e1[c * nf + f] + u.imag() * e2[c * nf + f];
    mag[f] = std::min(1.0, m * invScale);
  }
  double worst = 0.0;
  for (int f : strokeFaces)
    if (std::norm(zp[f]) > 0.0) worst = std::max(worst, std::abs(std::arg(t.q(f) * std::conj(zp[f]))) / n);
  field.maxStrokeErrorDegrees = worst * 180.0 / M_PI;
  field.power = z;
  return field;
}

} // namespace stylevo
