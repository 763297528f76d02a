#include "core/mesh/primitives.h"
#include "core/mesh/surface_path.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

using namespace stylevo;

namespace {

// The invariants every path must satisfy. Returns a failure message or "".
std::string checkPath(const Body& body, const SurfacePolyline& path, const SurfacePoint& a, const SurfacePoint& b) {
  if (path.empty()) return "empty path";
  for (size_t i = 0; i < path.size(); ++i) {
    const FaceSegment& s = path[i];
    if (s.face < 0 || s.face >= body.numFaces()) return "segment " + std::to_string(i) + " has an invalid face";
    for (const Eigen::Vector3d& bc : {s.a, s.b}) {
      if (bc.minCoeff() < 0.0 || bc.maxCoeff() > 1.0 || std::abs(bc.sum() - 1.0) > 1e-12)
        return "segment " + std::to_string(i) + " leaves its face";
    }
    if (i > 0) {
      const double gap = (body.position(path[i - 1].end()) - body.position(s.start())).norm();
      if (gap > 1e-9) return "segments " + std::to_string(i - 1) + " and " + std::to_string(i) + " do not join";
      if (path[i - 1].face != s.face) {
        // The joint lies on the boundary of both faces (an edge they cross, or a vertex).
        if (path[i - 1].b.minCoeff() > 1e-12 || s.a.minCoeff() > 1e-12)
          return "joint " + std::to_string(i) + " is not on an edge";
      }
    }
  }
  if ((body.position(path.front().start()) - body.position(a)).norm() > 1e-9) return "does not start at a";
  if ((body.position(path.back().end()) - body.position(b)).norm() > 1e-9) return "does not end at b";
  return "";
}

SurfacePoint randomPoint(const Body& body, std::mt19937& rng) {
  std::uniform_int_distribution<int> face(0, body.numFaces() - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::Vector3d b(u(rng), u(rng), u(rng));
  return SurfacePoint(face(rng), b / b.sum());
}

double greatCircle(double r, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  return r * std::acos(std::clamp(p.normalized().dot(q.normalized()), -1.0, 1.0));
}

// Length of the path pushed radially onto the sphere (as arcs between samples), which no curve between the end
// points can beat.
double projectedLength(const Body& body, const SurfacePolyline& path, double r) {
  double len = 0.0;
  for (const FaceSegment& s : path) {
    const Eigen::Vector3d p = body.position(s.start()), q = body.position(s.end());
    constexpr int n = 8;
    for (int k = 0; k < n; ++k) {
      len += greatCircle(r, p + (q - p) * k / n, p + (q - p) * (k + 1) / n); // arcs: the triangle inequality holds
    }
  }
  return len;
}

// A 20 x 20 grid of 1 cm cells without its top-right 10 x 10 quadrant: an L whose reflex corner is (10, 0, 10).
Body makeLShape() {
  const Body g = makeGrid(20, 20, 1.0);
  std::vector<Eigen::Vector3i> faces;
  for (int f = 0; f < g.numFaces(); ++f) {
    const Eigen::Vector3d c = (g.corner(f, 0) + g.corner(f, 1) + g.corner(f, 2)) / 3.0;
    if (c(0) > 10.0 && c(2) > 10.0) continue;
    faces.push_back(g.faces().row(f).transpose());
  }
  std::vector<int> index(g.numVertices(), -1);
  std::vector<Eigen::Vector3d> verts;
  for (auto& f : faces)
    for (int k = 0; k < 3; ++k) {
      if (index[f(k)] < 0) {
        index[f(k)] = static_cast<int>(verts.size());
        verts.push_back(g.positions().row(f(k)).transpose());
      }
      f(k) = index[f(k)];
    }
  Eigen::MatrixX3d v(verts.size(), 3);
  Eigen::MatrixX3i fm(faces.size(), 3);
  for (size_t i = 0; i < verts.size(); ++i) v.row(i) = verts[i].transpose();
  for (size_t i = 0; i < faces.size(); ++i) fm.row(i) = faces[i].transpose();
  return Body(v, fm, "L-shape");
}

// The face point at a position of a flat body in the XZ plane (invalid if outside).
SurfacePoint pointAt(const Body& body, const Eigen::Vector3d& x) {
  for (int f = 0; f < body.numFaces(); ++f) {
    const Eigen::Vector2d p(x(0), x(2));
    Eigen::Vector2d c[3];
    for (int k = 0; k < 3; ++k) c[k] = Eigen::Vector2d(body.corner(f, k)(0), body.corner(f, k)(2));
    Eigen::Matrix2d m;
    m << c[1] - c[0], c[2] - c[0];
    const Eigen::Vector2d uv = m.inverse() * (p - c[0]);
    const Eigen::Vector3d b(1.0 - uv(0) - uv(1), uv(0), uv(1));
    if (b.minCoeff() >= -1e-12) return SurfacePoint(f, b.cwiseMax(0.0) / b.cwiseMax(0.0).sum());
  }
  return SurfacePoint();
}

} // namespace

TEST(SurfacePath, ShortestPathsOnTheSphereAreGreatCircles) {
  const double r = 20.0;
  const Body s = makeIcosphere(r, 5);
  const SurfacePathTracer tracer(s);
  std::mt19937 rng(42);
  double maxRatio = 0.0, sumRatio = 0.0, minRatio = 1e9;
  int n = 0;
  for (int i = 0; i < 40; ++i) {
    const SurfacePoint a = randomPoint(s, rng), b = randomPoint(s, rng);
    const SurfacePolyline p = tracer.shortestPath(a, b);
    ASSERT_EQ(checkPath(s, p, a, b), "") << "pair " << i;
    const double gc = greatCircle(r, s.position(a), s.position(b));
    if (gc < 1.0) continue;
    const double len = polylineLength(s, p);
    const double ratio = len / gc;
    maxRatio = std::max(maxRatio, ratio);
    minRatio = std::min(minRatio, ratio);
    sumRatio += ratio;
    ++n;
    // The inscribed mesh is a little smaller than the sphere (0.02 % at this resolution), never 1 % shorter.
    EXPECT_GT(ratio, 0.99) << "pair " << i;
    EXPECT_LT(ratio, 1.02) << "pair " << i << " length " << len << " great circle " << gc;
    EXPECT_GE(projectedLength(s, p, r), gc * (1.0 - 1e-9));
  }
  std::printf("sphere shortest path / great circle over %d pairs: min %.5f mean %.5f max %.5f\n", n, minRatio,
              sumRatio / n, maxRatio);
  EXPECT_LT(sumRatio / n, 1.01);
}

TEST(SurfacePath, StraightWalkOnTheSphereReachesNearbyPoints) {
  const double r = 20.0;
  const Body s = makeIcosphere(r, 5);
  const SurfacePathTracer tracer(s);
  std::mt19937 rng(9);
  int walked = 0;
  for (int i = 0; i < 60; ++i) {
    const SurfacePoint a = randomPoint(s, rng);
    // b a few cm away: move along a random tangent and project back by picking the nearest face point.
    const Eigen::Vector3d pa = s.position(a);
    Eigen::Vector3d t = Eigen::Vector3d::Random().cross(pa).normalized();
    const Eigen::Vector3d target = (pa + (1.0 + 0.05 * i) * t).normalized() * r;
    int best = 0;
    for (int f = 0; f < s.numFaces(); ++f)
      if ((s.position(SurfacePoint(f, Eigen::Vector3d::Constant(1.0 / 3.0))) - target).squaredNorm() <
          (s.position(SurfacePoint(best, Eigen::Vector3d::Constant(1.0 / 3.0))) - target).squaredNorm())
        best = f;
    const SurfacePoint b(best, Eigen::Vector3d(0.2, 0.3, 0.5));
    const auto walk = tracer.straightWalk(a, b);
    if (!walk) continue;
    ++walked;
    ASSERT_EQ(checkPath(s, *walk, a, b), "") << "pair " << i;
    const double gc = greatCircle(r, pa, s.position(b));
    EXPECT_LT(polylineLength(s, *walk), 1.03 * gc + 1e-9) << "pair " << i;
    // path() near: a valid path too, never longer than the walk.
    const SurfacePolyline p = tracer.path(a, b);
    ASSERT_EQ(checkPath(s, p, a, b), "");
  }
  EXPECT_GT(walked, 50); // on a smooth convex surface the walk almost always arrives
}

TEST(SurfacePath, CylinderPathsMatchTheUnrolledPlane) {
  const double r = 8.0, height = 30.0;
  const Body c = makeCylinder(r, height, 1.0);
  const SurfacePathTracer tracer(c);
  std::mt19937 rng(17);
  for (int i = 0; i < 40; ++i) {
    const SurfacePoint a = randomPoint(c, rng), b = randomPoint(c, rng);
    const SurfacePolyline p = tracer.path(a, b);
    ASSERT_EQ(checkPath(c, p, a, b), "") << "pair " << i;
    const Eigen::Vector3d pa = c.position(a), pb = c.position(b);
    const double dTheta = std::acos(
        std::clamp((pa(0) * pb(0) + pa(2) * pb(2)) / (std::hypot(pa(0), pa(2)) * std::hypot(pb(0), pb(2))), -1.0, 1.0));
    const double exact = std::hypot(r * dTheta, pb(1) - pa(1));
    const double len = polylineLength(c, p);
    // Chords of the 51-gon are 0.06 % shorter than arcs.
    EXPECT_GT(len, 0.99 * exact) << "pair " << i;
    EXPECT_LT(len, 1.02 * exact + 1e-9) << "pair " << i;
  }
  // Between two vertices of the bottom boundary loop the geodesic runs along the loop's edges (a boundary is no
  // obstacle to validity).
  const int nu = static_cast<int>(std::ceil(2.0 * M_PI * r / 1.0));
  const SurfacePoint a = c.vertexPoint(0), b = c.vertexPoint(nu / 3);
  const SurfacePolyline p = tracer.path(a, b);
  ASSERT_EQ(checkPath(c, p, a, b), "");
  const double chord = 2.0 * r * std::sin(M_PI / nu);
  EXPECT_NEAR(polylineLength(c, p), (nu / 3) * chord, 1e-9);
}

TEST(SurfacePath, FlatGridPathsAreExactStraightLines) {
  const Body g = makeGrid(30, 20, 1.0);
  const SurfacePathTracer tracer(g);
  std::mt19937 rng(23);
  for (int i = 0; i < 60; ++i) {
    const SurfacePoint a = randomPoint(g, rng), b = randomPoint(g, rng);
    for (const SurfacePolyline& p : {tracer.shortestPath(a, b), tracer.path(a, b)}) {
      ASSERT_EQ(checkPath(g, p, a, b), "") << "pair " << i;
      const Eigen::Vector3d pa = g.position(a), pb = g.position(b);
      EXPECT_NEAR(polylineLength(g, p), (pb - pa).norm(), 1e-9 * (1.0 + (pb - pa).norm())) << "pair " << i;
      const Eigen::Vector3d dir = (pb - pa).normalized();
      for (const FaceSegment& s : p) {
        const Eigen::Vector3d x = g.position(s.end()) - pa;
        EXPECT_LT((x - x.dot(dir) * dir).norm(), 1e-9);
      }
    }
  }
}

TEST(SurfacePath, PointsOnEdgesOfTheSphereHaveNoDetourWhicheverFaceHoldsThem) {
  // A point on an edge, given in either face beside it: the corridor starts in that face, and the path must not run
  // out through it and back past the point (a hairpin) when the way to b leaves through the other face.
  const double r = 20.0;
  const Body s = makeIcosphere(r, 4);
  const SurfacePathTracer tracer(s);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> face(0, s.numFaces() - 1);
  std::uniform_real_distribution<double> along(0.2, 0.8);
  int checked = 0;
  for (int i = 0; i < 60; ++i) {
    const int f = face(rng), k = i % 3;
    const int g = s.faceAdjacency()(f, k), kg = s.faceAdjacencyEdge()(f, k);
    const double t = along(rng);
    Eigen::Vector3d bf = Eigen::Vector3d::Zero(), bg = Eigen::Vector3d::Zero();
    bf[k] = 1.0 - t, bf[(k + 1) % 3] = t;
    // The same edge in g runs the other way: from g's corner kg (f's corner k + 1) to kg + 1 (f's corner k).
    bg[kg] = t, bg[(kg + 1) % 3] = 1.0 - t;
    const SurfacePoint inF(f, bf), inG(g, bg);
    ASSERT_LT((s.position(inF) - s.position(inG)).norm(), 1e-9);
    const SurfacePoint b = randomPoint(s, rng);
    const double gc = greatCircle(r, s.position(inF), s.position(b));
    if (gc < 2.0) continue;
    for (const SurfacePoint& a : {inF, inG}) {
      for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
        const SurfacePolyline p = tracer.shortestPath(from, to);
        ASSERT_EQ(checkPath(s, p, from, to), "") << "pair " << i;
        EXPECT_LT(polylineLength(s, p) / gc, 1.02) << "pair " << i;
        // After its first segment the path keeps away from the edge point (no hairpin back past it).
        const Eigen::Vector3d x = s.position(a);
        const size_t n = p.size();
        for (size_t j = 1; j + 1 < n; ++j) {
          const Eigen::Vector3d q = s.position(p[j].end());
          EXPECT_GT((q - x).norm(), 1e-6) << "pair " << i << " segment " << j << " returns to the edge point";
        }
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

TEST(SurfacePath, PointsOnVerticesAndEdges) {
  const Body g = makeGrid(10, 10, 1.0);
  const SurfacePathTracer tracer(g);
  // Vertex 12 (x=1, z=1) to the midpoint of an edge and to another vertex, through each face holding them.
  const SurfacePoint v = g.vertexPoint(12);
  const SurfacePoint w = g.vertexPoint(8 * 11 + 7);
  const SurfacePoint e(57, Eigen::Vector3d(0.5, 0.5, 0.0));
  for (const auto& [a, b] : {std::pair{v, w}, std::pair{v, e}, std::pair{e, w}, std::pair{w, v}}) {
    for (const SurfacePolyline& p : {tracer.shortestPath(a, b), tracer.path(a, b)}) {
      ASSERT_EQ(checkPath(g, p, a, b), "");
      EXPECT_NEAR(polylineLength(g, p), (g.position(a) - g.position(b)).norm(), 1e-9);
    }
    const auto walk = tracer.straightWalk(a, b);
    ASSERT_TRUE(walk.has_value());
    ASSERT_EQ(checkPath(g, *walk, a, b), "");
    EXPECT_NEAR(polylineLength(g, *walk), (g.position(a) - g.position(b)).norm(), 1e-9);
  }
  // Along a row of vertices (the path runs on edges): still valid.
  const SurfacePoint r0 = g.vertexPoint(5 * 11 + 1), r1 = g.vertexPoint(5 * 11 + 9);
  const SurfacePolyline p = tracer.shortestPath(r0, r1);
  ASSERT_EQ(checkPath(g, p, r0, r1), "");
  EXPECT_NEAR(polylineLength(g, p), 8.0, 1e-9);
}

TEST(SurfacePath, TrivialCases) {
  const Body s = makeIcosphere(10.0, 3);
  const SurfacePathTracer tracer(s);
  const SurfacePoint a(10, Eigen::Vector3d(0.2, 0.3, 0.5));
  EXPECT_TRUE(tracer.path(a, a).empty());
  EXPECT_TRUE(tracer.shortestPath(a, a).empty());
  ASSERT_TRUE(tracer.straightWalk(a, a).has_value());
  EXPECT_TRUE(tracer.straightWalk(a, a)->empty());
  // Same point through two faces (a shared vertex): empty too.
  const int v = s.faces()(10, 0);
  EXPECT_TRUE(tracer.path(SurfacePoint(10, Eigen::Vector3d(1, 0, 0)), s.vertexPoint(v)).empty());
  // Same face: one segment.
  const SurfacePoint b(10, Eigen::Vector3d(0.6, 0.3, 0.1));
  const SurfacePolyline same = tracer.path(a, b);
  ASSERT_EQ(same.size(), 1u);
  EXPECT_EQ(checkPath(s, same, a, b), "");
  // Adjacent faces: two segments meeting on the shared edge.
  const int nb = s.faceAdjacency()(10, 1);
  const SurfacePoint c(nb, Eigen::Vector3d(0.3, 0.3, 0.4));
  for (const SurfacePolyline& p : {tracer.path(a, c), tracer.shortestPath(a, c)}) {
    ASSERT_EQ(checkPath(s, p, a, c), "");
    EXPECT_EQ(p.size(), 2u);
  }
}

TEST(SurfacePath, WrapsAroundTheReflexCornerOfAnLShape) {
  const Body l = makeLShape();
  ASSERT_TRUE(l.hasBoundary());
  const SurfacePathTracer tracer(l);
  const Eigen::Vector3d pa(15.3, 0.0, 4.2), pb(4.4, 0.0, 16.7), corner(10.0, 0.0, 10.0);
  const SurfacePoint a = pointAt(l, pa), b = pointAt(l, pb);
  ASSERT_TRUE(a.valid() && b.valid());
  for (const SurfacePolyline& p : {tracer.shortestPath(a, b), tracer.path(a, b)}) {
    ASSERT_EQ(checkPath(l, p, a, b), "");
    EXPECT_NEAR(polylineLength(l, p), (corner - pa).norm() + (pb - corner).norm(), 1e-9);
  }
  // The straight walk heads into the missing quadrant and stops at the boundary; path() then takes the shortest path.
  EXPECT_FALSE(tracer.straightWalk(a, b).has_value());
  // Inside one arm the path is straight.
  const SurfacePoint c = pointAt(l, Eigen::Vector3d(1.7, 0.0, 18.9));
  const SurfacePolyline p = tracer.shortestPath(b, c);
  ASSERT_EQ(checkPath(l, p, b, c), "");
  EXPECT_NEAR(polylineLength(l, p), (l.position(c) - pb).norm(), 1e-9);
}

TEST(SurfacePath, JoinPointsChainsPaths) {
  const double r = 20.0;
  const Body s = makeIcosphere(r, 4);
  const SurfacePathTracer tracer(s);
  std::mt19937 rng(5);
  std::vector<SurfacePoint> pts;
  for (int i = 0; i < 12; ++i) pts.push_back(randomPoint(s, rng));
  pts.push_back(pts.back()); // a repeated point adds nothing
  const SurfacePolyline chain = joinPoints(tracer, pts);
  ASSERT_EQ(checkPath(s, chain, pts.front(), pts.back()), "");
  double sum = 0.0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) sum += polylineLength(s, tracer.path(pts[i], pts[i + 1]));
  EXPECT_NEAR(polylineLength(s, chain), sum, 1e-9);
  EXPECT_TRUE(joinPoints(tracer, {pts[0]}).empty());
  EXPECT_TRUE(joinPoints(tracer, {}).empty());
}

TEST(SurfacePath, BadInputThrows) {
  const Body a = makeIcosphere(5.0, 1);
  Eigen::MatrixX3d v(2 * a.numVertices(), 3);
  Eigen::MatrixX3i f(2 * a.numFaces(), 3);
  v << a.positions(), (a.positions().rowwise() + Eigen::RowVector3d(20.0, 0.0, 0.0));
  f << a.faces(), (a.faces().array() + a.numVertices()).matrix();
  const Body two(v, f, "two spheres");
  const SurfacePathTracer tracer(two);
  const SurfacePoint p(0, Eigen::Vector3d(0.2, 0.3, 0.5)), q(a.numFaces() + 3, Eigen::Vector3d(0.2, 0.3, 0.5));
  EXPECT_THROW(tracer.shortestPath(p, q), Error);
  EXPECT_THROW(tracer.path(p, q), Error);
  EXPECT_FALSE(tracer.straightWalk(p, q).has_value());
  EXPECT_THROW(tracer.path(p, SurfacePoint(two.numFaces(), Eigen::Vector3d(1, 0, 0))), Error);
  EXPECT_THROW(tracer.path(p, SurfacePoint(0, Eigen::Vector3d(0.5, 0.5, 0.5))), Error);
  EXPECT_THROW(tracer.path(SurfacePoint(0, Eigen::Vector3d(NAN, 0, 1)), p), Error);
  try {
    tracer.shortestPath(p, q);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("two spheres"), std::string::npos) << e.what();
  }
}

TEST(SurfacePath, QueriesAreThreadSafe) {
  const Body s = makeIcosphere(20.0, 4);
  const SurfacePathTracer tracer(s);
  std::mt19937 rng(77);
  std::vector<std::pair<SurfacePoint, SurfacePoint>> pairs;
  for (int i = 0; i < 16; ++i) pairs.emplace_back(randomPoint(s, rng), randomPoint(s, rng));
  std::vector<double> serial, parallel(pairs.size());
  for (const auto& [a, b] : pairs) serial.push_back(polylineLength(s, tracer.path(a, b)));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (size_t i = t; i < pairs.size(); i += 4)
        parallel[i] = polylineLength(s, tracer.path(pairs[i].first, pairs[i].second));
    });
  for (auto& th : threads) th.join();
  for (size_t i = 0; i < pairs.size(); ++i) EXPECT_EQ(serial[i], parallel[i]);
}
