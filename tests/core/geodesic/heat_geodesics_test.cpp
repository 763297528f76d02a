#include "core/geodesic/heat_geodesics.h"
#include "core/mesh/primitives.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <functional>
#include <thread>

using namespace stylevo;

namespace {

// The curve where the linear function s(x) = n.x - c crosses zero, as face segments (edge crossings in barycentrics).
// The level must avoid vertices (generic planes do).
SurfacePolyline levelSetSegments(const Body& body, const std::function<double(const Eigen::Vector3d&)>& s) {
  SurfacePolyline out;
  for (int f = 0; f < body.numFaces(); ++f) {
    double v[3];
    for (int k = 0; k < 3; ++k) v[k] = s(body.corner(f, k));
    std::vector<Eigen::Vector3d> pts;
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      if ((v[k] < 0) != (v[j] < 0)) {
        const double a = v[k] / (v[k] - v[j]);
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        b(k) = 1.0 - a;
        b(j) = a;
        pts.push_back(b);
      }
    }
    if (pts.size() == 2) {
      FaceSegment seg;
      seg.face = f;
      seg.a = pts[0];
      seg.b = pts[1];
      out.push_back(seg);
    }
  }
  return out;
}

struct ErrorStats {
  double maxRelative = 0.0;
  double meanRelative = 0.0;
  double maxAbsolute = 0.0;
  int count = 0;
};

// Relative error of d against the exact distance at vertices farther than minDistance from the source.
ErrorStats compare(const Body& body, const Eigen::VectorXd& d, const std::function<double(int)>& exact,
                   double minDistance) {
  ErrorStats e;
  double sum = 0.0;
  for (int i = 0; i < body.numVertices(); ++i) {
    const double x = exact(i);
    e.maxAbsolute = std::max(e.maxAbsolute, std::abs(d(i) - x));
    if (x < minDistance) continue;
    const double r = std::abs(d(i) - x) / x;
    e.maxRelative = std::max(e.maxRelative, r);
    sum += r;
    ++e.count;
  }
  e.meanRelative = e.count ? sum / e.count : 0.0;
  return e;
}

// max over edges of |d_i - d_j| / |e|.
double maxEdgeSlope(const Body& body, const Eigen::VectorXd& d) {
  double worst = 0.0;
  for (int f = 0; f < body.numFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = body.faces()(f, k), j = body.faces()(f, (k + 1) % 3);
      const double len = (body.positions().row(i) - body.positions().row(j)).norm();
      worst = std::max(worst, std::abs(d(i) - d(j)) / len);
    }
  }
  return worst;
}

double greatCircle(double r, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  return r * std::acos(std::clamp(p.normalized().dot(q.normalized()), -1.0, 1.0));
}

class SphereGeodesics : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    sphere_ = new Body(makeIcosphere(kRadius, 5));
    solver_ = new HeatGeodesicSolver(*sphere_);
  }
  static void TearDownTestSuite() {
    delete solver_;
    delete sphere_;
  }
  static constexpr double kRadius = 20.0;
  static Body* sphere_;
  static HeatGeodesicSolver* solver_;
};
Body* SphereGeodesics::sphere_ = nullptr;
HeatGeodesicSolver* SphereGeodesics::solver_ = nullptr;

} // namespace

TEST_F(SphereGeodesics, MeshIsAtCentimetreResolution) {
  EXPECT_GT(sphere_->meanEdgeLength(), 0.7);
  EXPECT_LT(sphere_->meanEdgeLength(), 1.3);
  EXPECT_NEAR(solver_->time(), sphere_->meanEdgeLength() * sphere_->meanEdgeLength(), 1e-12);
  EXPECT_FALSE(solver_->averagesBoundaryConditions());
}

TEST_F(SphereGeodesics, DistanceFromAVertexMatchesGreatCircle) {
  const Body& s = *sphere_;
  const SurfacePoint src = s.vertexPoint(17);
  const Eigen::Vector3d p = s.position(src);
  const Eigen::VectorXd d = solver_->distance({src});
  ASSERT_EQ(d.size(), s.numVertices());
  const ErrorStats e = compare(
      s, d, [&](int i) { return greatCircle(kRadius, p, s.positions().row(i).transpose()); }, 3.0);
  RecordProperty("max_relative_error", std::to_string(e.maxRelative));
  RecordProperty("mean_relative_error", std::to_string(e.meanRelative));
  std::printf("vertex source: max rel %.4f, mean rel %.4f over %d vertices (>= 3 cm), max abs %.3f cm\n", e.maxRelative,
              e.meanRelative, e.count, e.maxAbsolute);
  EXPECT_GT(e.count, s.numVertices() * 9 / 10);
  EXPECT_LT(e.maxRelative, 0.03);
  EXPECT_LT(e.meanRelative, 0.01);
  EXPECT_LT(d(17), 0.3 * s.meanEdgeLength()); // ~0 on the source (a cone is not piecewise linear)
  EXPECT_GE(d.minCoeff(), 0.0);
  // The antipode is pi r away.
  EXPECT_NEAR(d.maxCoeff(), M_PI * kRadius, 0.02 * M_PI * kRadius);
}

TEST_F(SphereGeodesics, DistanceFromAFacePointMatchesGreatCircle) {
  const Body& s = *sphere_;
  const SurfacePoint src(1234, Eigen::Vector3d(0.2, 0.5, 0.3));
  const Eigen::Vector3d p = s.position(src);
  const Eigen::VectorXd d = solver_->distance({src});
  const ErrorStats e = compare(
      s, d, [&](int i) { return greatCircle(kRadius, p, s.positions().row(i).transpose()); }, 3.0);
  std::printf("face-point source: max rel %.4f, mean rel %.4f, max abs %.3f cm\n", e.maxRelative, e.meanRelative,
              e.maxAbsolute);
  EXPECT_LT(e.maxRelative, 0.03);
  EXPECT_LT(e.meanRelative, 0.01);
  // Near the source: the source face's corners get their distances to the point, so the interpolated value at
  // the source is below half an edge.
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(d(s.faces()(src.face, k)), (s.corner(src.face, k) - p).norm(), 0.1 * s.meanEdgeLength());
  double cornerInterpolant = 0.0;
  for (int k = 0; k < 3; ++k) cornerInterpolant += src.bary(k) * (s.corner(src.face, k) - p).norm();
  EXPECT_LT(interpolate(s, d, src), cornerInterpolant + 0.1 * s.meanEdgeLength());
}

TEST_F(SphereGeodesics, DistanceFromAGreatCircleMatchesAnalytic) {
  const Body& s = *sphere_;
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, 0.2, 1.0).normalized(); // generic plane through the centre
  const SurfacePolyline circle = levelSetSegments(s, [&](const Eigen::Vector3d& x) { return n.dot(x); });
  ASSERT_GT(circle.size(), 100u);
  const Eigen::VectorXd d = solver_->distance(circle);
  auto exact = [&](int i) {
    const Eigen::Vector3d x = s.positions().row(i).transpose();
    return kRadius * std::asin(std::min(1.0, std::abs(n.dot(x)) / x.norm()));
  };
  const ErrorStats e = compare(s, d, exact, 3.0);
  std::printf("great-circle source: max rel %.4f, mean rel %.4f over %d vertices, max abs %.3f cm\n", e.maxRelative,
              e.meanRelative, e.count, e.maxAbsolute);
  EXPECT_LT(e.maxRelative, 0.03);
  EXPECT_LT(e.meanRelative, 0.01);
  // Everywhere (also near the curve) the absolute error is a fraction of an edge.
  EXPECT_LT(e.maxAbsolute, 0.5 * s.meanEdgeLength());
  // On the source: the corners of the crossed faces have their exact distances, and the field interpolated on the
  // curve is below half an edge (the linear interpolant of |distance| across a face).
  double worstCorner = 0.0, worstOnCurve = 0.0;
  for (const FaceSegment& seg : circle) {
    worstOnCurve = std::max({worstOnCurve, interpolate(s, d, seg.start()), interpolate(s, d, seg.end())});
    for (int k = 0; k < 3; ++k)
      worstCorner = std::max(worstCorner, std::abs(d(s.faces()(seg.face, k)) - exact(s.faces()(seg.face, k))));
  }
  std::printf("great-circle source: max corner error %.3f cm, max on curve %.3f cm\n", worstCorner, worstOnCurve);
  EXPECT_LT(worstCorner, 0.15 * s.meanEdgeLength());
  EXPECT_LT(worstOnCurve, 0.5 * s.meanEdgeLength());
  // The farthest points are the poles of the circle, a quarter great circle away.
  EXPECT_NEAR(d.maxCoeff(), 0.5 * M_PI * kRadius, 0.02 * 0.5 * M_PI * kRadius);
}

TEST_F(SphereGeodesics, DistancesAreOneLipschitzAlongEdges) {
  const Body& s = *sphere_;
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();
  const Eigen::VectorXd fromPoint = solver_->distance({s.vertexPoint(5)});
  const Eigen::VectorXd fromCircle =
      solver_->distance(levelSetSegments(s, [&](const Eigen::Vector3d& x) { return n.dot(x); }));
  const double a = maxEdgeSlope(s, fromPoint), b = maxEdgeSlope(s, fromCircle);
  std::printf("max |d_i - d_j| / |e|: point %.4f, circle %.4f\n", a, b);
  EXPECT_LE(a, 1.05);
  EXPECT_LE(b, 1.05);
}

TEST_F(SphereGeodesics, MixedSourcesGiveTheDistanceToTheUnion) {
  const Body& s = *sphere_;
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();
  const SurfacePolyline circle = levelSetSegments(s, [&](const Eigen::Vector3d& x) { return n.dot(x); });
  // A point at the circle's pole: 0.5 pi r from the circle, so the union's equidistant set is at 0.25 pi r.
  const Eigen::Vector3d pole = n * kRadius;
  int poleVertex = 0;
  for (int i = 0; i < s.numVertices(); ++i)
    if ((s.positions().row(i).transpose() - pole).norm() < (s.positions().row(poleVertex).transpose() - pole).norm())
      poleVertex = i;
  const SurfacePoint src = s.vertexPoint(poleVertex);
  const Eigen::Vector3d p = s.position(src);
  const Eigen::VectorXd d = solver_->distance({src}, circle);
  auto exact = [&](int i) {
    const Eigen::Vector3d x = s.positions().row(i).transpose();
    return std::min(greatCircle(kRadius, p, x), kRadius * std::asin(std::min(1.0, std::abs(n.dot(x)) / x.norm())));
  };
  const ErrorStats e = compare(s, d, exact, 3.0);
  std::printf("point + circle: max rel %.4f, mean rel %.4f, max abs %.3f cm\n", e.maxRelative, e.meanRelative,
              e.maxAbsolute);
  EXPECT_LT(e.maxRelative, 0.05);
  EXPECT_LT(e.meanRelative, 0.01);
  EXPECT_NEAR(d(poleVertex), 0.0, 0.3 * s.meanEdgeLength());
}

TEST(HeatGeodesics, OpenCylinderDistanceFromARingIsTheHeightDifference) {
  const double height = 30.0;
  const Body c = makeCylinder(8.0, height, 1.0);
  ASSERT_TRUE(c.hasBoundary());
  const double y0 = 11.37; // between vertex rows
  const SurfacePolyline ring = levelSetSegments(c, [&](const Eigen::Vector3d& x) { return x(1) - y0; });
  ASSERT_GT(ring.size(), 40u);
  for (bool average : {true, false}) {
    HeatGeodesicOptions opt;
    opt.averageBoundaryConditions = average;
    const HeatGeodesicSolver solver(c, opt);
    EXPECT_EQ(solver.averagesBoundaryConditions(), average);
    const Eigen::VectorXd d = solver.distance(ring);
    const ErrorStats e = compare(
        c, d, [&](int i) { return std::abs(c.positions()(i, 1) - y0); }, 3.0);
    std::printf("cylinder ring (%s): max rel %.4f, mean rel %.4f, max abs %.3f cm\n",
                average ? "Neumann+Dirichlet" : "Neumann", e.maxRelative, e.meanRelative, e.maxAbsolute);
    EXPECT_LT(e.maxRelative, 0.03);
    EXPECT_LT(e.maxAbsolute, 0.5 * c.meanEdgeLength());
    EXPECT_LE(maxEdgeSlope(c, d), 1.05);
  }
}

TEST(HeatGeodesics, OpenCylinderDistanceFromAPointMatchesUnrolledPlane) {
  const double r = 8.0, height = 30.0;
  const Body c = makeCylinder(r, height, 1.0);
  const HeatGeodesicSolver solver(c);
  ASSERT_TRUE(solver.averagesBoundaryConditions());
  // Source near mid-height; exact distance on the developable cylinder: straight line in the unrolled strip.
  int src = 0;
  for (int i = 0; i < c.numVertices(); ++i)
    if (std::abs(c.positions()(i, 1) - 15.0) < std::abs(c.positions()(src, 1) - 15.0)) src = i;
  const Eigen::Vector3d p = c.positions().row(src).transpose();
  auto exact = [&](int i) {
    const Eigen::Vector3d x = c.positions().row(i).transpose();
    const double dTheta = std::acos(std::clamp((p(0) * x(0) + p(2) * x(2)) / (r * r), -1.0, 1.0));
    return std::hypot(r * dTheta, x(1) - p(1));
  };
  const Eigen::VectorXd d = solver.distance({c.vertexPoint(src)});
  const ErrorStats e = compare(c, d, exact, 3.0);
  std::printf("cylinder point: max rel %.4f, mean rel %.4f, max abs %.3f cm\n", e.maxRelative, e.meanRelative,
              e.maxAbsolute);
  // The polygonal cylinder's chords are ~0.2% shorter than the arcs; the heat method adds its own error.
  EXPECT_LT(e.maxRelative, 0.04);
  EXPECT_LT(e.meanRelative, 0.015);
}

TEST(HeatGeodesics, FlatGridDistanceIsEuclidean) {
  const Body g = makeGrid(40, 30, 1.0);
  const HeatGeodesicSolver solver(g);
  const SurfacePoint src(2 * (15 * 40 + 22) + 1, Eigen::Vector3d(0.25, 0.35, 0.4));
  const Eigen::Vector3d p = g.position(src);
  const Eigen::VectorXd d = solver.distance({src});
  const ErrorStats e = compare(
      g, d, [&](int i) { return (g.positions().row(i).transpose() - p).norm(); }, 3.0);
  std::printf("grid point: max rel %.4f, mean rel %.4f, max abs %.3f cm\n", e.maxRelative, e.meanRelative,
              e.maxAbsolute);
  // The grid's diagonals all run one way: its anisotropy costs accuracy against the sphere's near-uniform mesh.
  EXPECT_LT(e.maxRelative, 0.05);
  EXPECT_LT(e.meanRelative, 0.015);
  EXPECT_LT(e.maxAbsolute, 1.0); // at the far corners
  EXPECT_LE(maxEdgeSlope(g, d), 1.1);

  // A straight segment source: distance to the segment.
  const Eigen::Vector3d a(5.3, 0.0, 10.2), b(30.7, 0.0, 19.6);
  const Eigen::Vector3d dir = (b - a).normalized(), nrm(dir(2), 0.0, -dir(0));
  const SurfacePolyline line = levelSetSegments(g, [&](const Eigen::Vector3d& x) { return nrm.dot(x - a); });
  SurfacePolyline inside; // keep the pieces between a and b
  for (const FaceSegment& s : line) {
    const double ta = (g.position(s.start()) - a).dot(dir), tb = (g.position(s.end()) - a).dot(dir);
    if (std::min(ta, tb) >= 0.0 && std::max(ta, tb) <= (b - a).norm()) inside.push_back(s);
  }
  ASSERT_GT(inside.size(), 20u);
  double lo = 1e9, hi = -1e9;
  for (const FaceSegment& s : inside)
    for (const Eigen::Vector3d& x : {g.position(s.start()), g.position(s.end())}) {
      lo = std::min(lo, (x - a).dot(dir));
      hi = std::max(hi, (x - a).dot(dir));
    }
  const Eigen::VectorXd dl = solver.distance(inside);
  auto exactLine = [&](int i) {
    const Eigen::Vector3d x = g.positions().row(i).transpose();
    const double t = std::clamp((x - a).dot(dir), lo, hi);
    return (x - (a + t * dir)).norm();
  };
  const ErrorStats el = compare(g, dl, exactLine, 3.0);
  // Beside the segment (the band a seam's field needs) the error is small; beyond its ends the heat gradient leans
  // towards the segment's bulk at t = h^2 (the heat method's smoothing, shrinking with h), and the caps come out
  // too far by up to ~1.5 edges at 10-20 cm (1.0 at h = 0.5, 0.57 at h = 0.25).
  double besideMax = 0.0;
  for (int i = 0; i < g.numVertices(); ++i) {
    const Eigen::Vector3d x = g.positions().row(i).transpose();
    const double t = (x - a).dot(dir);
    if (t < lo + 3.0 || t > hi - 3.0 || exactLine(i) > 8.0) continue;
    besideMax = std::max(besideMax, std::abs(dl(i) - exactLine(i)));
  }
  std::printf("grid segment: max rel %.4f, mean rel %.4f, max abs %.3f cm; within 8 cm beside it max abs %.3f cm\n",
              el.maxRelative, el.meanRelative, el.maxAbsolute, besideMax);
  EXPECT_LT(besideMax, 0.5 * g.meanEdgeLength());
  EXPECT_LT(el.meanRelative, 0.1);
  EXPECT_LT(el.maxAbsolute, 2.0 * g.meanEdgeLength());
}

TEST(HeatGeodesics, ComponentsWithoutASourceAreUnreachable) {
  const Body a = makeIcosphere(5.0, 2);
  Eigen::MatrixX3d v(2 * a.numVertices(), 3);
  Eigen::MatrixX3i f(2 * a.numFaces(), 3);
  v << a.positions(), (a.positions().rowwise() + Eigen::RowVector3d(20.0, 0.0, 0.0));
  f << a.faces(), (a.faces().array() + a.numVertices()).matrix();
  const Body two(v, f, "two spheres");
  const HeatGeodesicSolver solver(two);
  const Eigen::VectorXd d = solver.distance({two.vertexPoint(0)});
  for (int i = 0; i < a.numVertices(); ++i) ASSERT_TRUE(std::isfinite(d(i)));
  for (int i = a.numVertices(); i < two.numVertices(); ++i) ASSERT_TRUE(std::isinf(d(i)));
  // Sources on both: each sphere gets its own distance field, identical up to the translation.
  const Eigen::VectorXd both = solver.distance({two.vertexPoint(0), two.vertexPoint(a.numVertices())});
  EXPECT_LT((both.head(a.numVertices()) - both.tail(a.numVertices())).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((both.head(a.numVertices()) - d.head(a.numVertices())).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(HeatGeodesics, BadSourcesThrow) {
  const Body s = makeIcosphere(5.0, 2);
  const HeatGeodesicSolver solver(s);
  EXPECT_THROW(solver.distance(std::vector<SurfacePoint>{}), Error);
  EXPECT_THROW(solver.distance(SurfacePolyline{}), Error);
  EXPECT_THROW(solver.distance({SurfacePoint(s.numFaces(), Eigen::Vector3d(1, 0, 0))}), Error);
  EXPECT_THROW(solver.distance({SurfacePoint(-1, Eigen::Vector3d(1, 0, 0))}), Error);
  EXPECT_THROW(solver.distance({SurfacePoint(0, Eigen::Vector3d(NAN, 0, 0))}), Error);
  EXPECT_THROW(solver.distance({SurfacePoint(0, Eigen::Vector3d(0, 0, 0))}), Error);
  FaceSegment bad;
  bad.face = 3 * s.numFaces();
  EXPECT_THROW(solver.distance(SurfacePolyline{bad}), Error);
  HeatGeodesicOptions opt;
  opt.timeScale = -1.0;
  EXPECT_THROW(HeatGeodesicSolver(s, opt), Error);
  try {
    solver.distance(SurfacePolyline{});
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("icosphere"), std::string::npos) << e.what();
  }
}

TEST(HeatGeodesics, DegenerateSegmentActsAsAPoint) {
  const Body s = makeIcosphere(10.0, 3);
  const HeatGeodesicSolver solver(s);
  const SurfacePoint p(40, Eigen::Vector3d(0.3, 0.3, 0.4));
  FaceSegment seg;
  seg.face = p.face;
  seg.a = seg.b = p.bary;
  const Eigen::VectorXd a = solver.distance({p});
  const Eigen::VectorXd b = solver.distance(SurfacePolyline{seg});
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(HeatGeodesics, SplittingASegmentDoesNotChangeTheField) {
  // Heat is an integral along the curve: one segment or the same segment cut in two deposit the same heat.
  const Body s = makeIcosphere(10.0, 3);
  const HeatGeodesicSolver solver(s);
  FaceSegment whole;
  whole.face = 77;
  whole.a = Eigen::Vector3d(0.8, 0.1, 0.1);
  whole.b = Eigen::Vector3d(0.1, 0.2, 0.7);
  FaceSegment h1 = whole, h2 = whole;
  h1.b = h2.a = 0.5 * (whole.a + whole.b);
  const Eigen::VectorXd a = solver.distance(SurfacePolyline{whole});
  const Eigen::VectorXd b = solver.distance(SurfacePolyline{h1, h2});
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(HeatGeodesics, QueriesAreThreadSafe) {
  const Body s = makeIcosphere(10.0, 4);
  const HeatGeodesicSolver solver(s);
  std::vector<Eigen::VectorXd> serial, parallel(8);
  for (int k = 0; k < 8; ++k) serial.push_back(solver.distance({s.vertexPoint(97 * k)}));
  std::vector<std::thread> threads;
  for (int k = 0; k < 8; ++k) threads.emplace_back([&, k] { parallel[k] = solver.distance({s.vertexPoint(97 * k)}); });
  for (auto& t : threads) t.join();
  for (int k = 0; k < 8; ++k) EXPECT_EQ((serial[k] - parallel[k]).cwiseAbs().maxCoeff(), 0.0);
  // Factoring on one thread gives the same solver.
  HeatGeodesicOptions opt;
  opt.parallelFactorisation = false;
  const HeatGeodesicSolver sequential(s, opt);
  EXPECT_EQ((sequential.distance({s.vertexPoint(0)}) - serial[0]).cwiseAbs().maxCoeff(), 0.0);
}

TEST(HeatGeodesics, BuildingBlocksSolveTheirSystems) {
  const Body c = makeCylinder(5.0, 10.0, 1.0);
  const HeatGeodesicSolver solver(c);
  Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(c.numVertices(), -1.0, 2.0);
  const SparseMatrix a = c.lumpedMass() + solver.time() * c.cotanLaplacian();
  EXPECT_LT((a * solver.solveHeat(rhs) - rhs).norm(), 1e-9 * rhs.norm());
  const Eigen::VectorXd ud = solver.solveHeatDirichlet(rhs);
  const Eigen::VectorXd res = a * ud - rhs;
  for (int i = 0; i < c.numVertices(); ++i) {
    if (c.boundaryVertices()[i])
      EXPECT_EQ(ud(i), 0.0);
    else
      EXPECT_LT(std::abs(res(i)), 1e-9);
  }
  rhs.array() -= rhs.sum() / rhs.size();
  const Eigen::VectorXd phi = solver.solvePoisson(rhs);
  EXPECT_LT((c.cotanLaplacian() * phi - rhs).norm(), 1e-8 * rhs.norm());
}

TEST(HeatGeodesics, IntrinsicDelaunayHeatStaysPositiveOnObtuseMeshes) {
  // A flat grid whose rows are sheared alternately: most triangles get an angle near 150 degrees, so the mesh's own
  // cotan Laplacian has negative weights and M + tL loses the maximum principle.
  Body grid = makeGrid(30, 30, 1.0);
  Eigen::MatrixX3d v = grid.positions();
  for (int i = 0; i < v.rows(); ++i) v(i, 0) += (static_cast<int>(std::lround(v(i, 2))) % 2 == 0 ? 0.45 : -0.45);
  const Body sheared(v, grid.faces(), "sheared grid");
  int negative = 0;
  for (int c = 0; c < sheared.cotanLaplacian().outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(sheared.cotanLaplacian(), c); it; ++it)
      if (it.row() != it.col() && it.value() > 1e-12) ++negative;
  ASSERT_GT(negative, 100);

  const HeatGeodesicSolver solver(sheared);
  EXPECT_GT(solver.intrinsicFlips(), 100);
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(sheared.numVertices());
  delta(15 * 31 + 15) = 1.0;
  EXPECT_GE(solver.solveHeat(delta).minCoeff(), 0.0); // maximum principle
  const SparseMatrix plain = sheared.lumpedMass() + solver.time() * sheared.cotanLaplacian();
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(plain);
  EXPECT_LT(ldlt.solve(delta).minCoeff(), 0.0); // the mesh's own Laplacian does not have it

  // The distances: the gradient and divergence still live on the needles, so the error is well above the regular
  // grid's, but the intrinsic heat step cuts it by more than half against clamping the negative weights.
  const SurfacePoint src = sheared.vertexPoint(15 * 31 + 15);
  const Eigen::Vector3d p = sheared.position(src);
  double meanError[2] = {0.0, 0.0};
  for (bool idt : {true, false}) {
    HeatGeodesicOptions opt;
    opt.intrinsicDelaunay = idt;
    const HeatGeodesicSolver s(sheared, opt);
    const Eigen::VectorXd d = s.distance({src});
    const ErrorStats e = compare(
        sheared, d, [&](int i) { return (sheared.positions().row(i).transpose() - p).norm(); }, 3.0);
    std::printf("sheared grid (%s): max rel %.4f, mean rel %.4f, max abs %.3f cm\n",
                idt ? "intrinsic Delaunay" : "clamped weights", e.maxRelative, e.meanRelative, e.maxAbsolute);
    meanError[idt ? 0 : 1] = e.meanRelative;
    if (idt) {
      EXPECT_LT(e.maxRelative, 0.15);
      EXPECT_LT(e.meanRelative, 0.05);
    }
  }
  EXPECT_LT(meanError[0], 0.5 * meanError[1]);
}
