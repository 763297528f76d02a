#include "core/mesh/bvh.h"
#include "core/mesh/primitives.h"
#include "core/util/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace stylevo;

namespace {

// Brute-force closest point: sample-free exact distance by projecting onto each triangle's plane and edges.
double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Independent of the BVH's Ericson routine: inside test through the plane projection's barycentrics, else the
// nearest edge.
double triangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  const Eigen::Vector3d proj = p - n * (p - a).dot(n) / n2;
  const double u = (c - b).cross(proj - b).dot(n) / n2;
  const double v = (a - c).cross(proj - c).dot(n) / n2;
  const double w = 1.0 - u - v;
  if (u >= 0 && v >= 0 && w >= 0) return (proj - p).norm();
  return std::min({segmentDistance(p, a, b), segmentDistance(p, b, c), segmentDistance(p, c, a)});
}

double bruteClosest(const Body& body, const Eigen::Vector3d& q) {
  double best = std::numeric_limits<double>::infinity();
  for (int f = 0; f < body.numFaces(); ++f)
    best = std::min(best, triangleDistance(q, body.corner(f, 0), body.corner(f, 1), body.corner(f, 2)));
  return best;
}

// Brute-force ray: intersect each face's plane and test the barycentrics.
std::optional<double> bruteRay(const Body& body, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  std::optional<double> best;
  for (int f = 0; f < body.numFaces(); ++f) {
    const Eigen::Vector3d a = body.corner(f, 0), b = body.corner(f, 1), c = body.corner(f, 2);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double denom = n.dot(d);
    if (std::abs(denom) < 1e-14) continue;
    const double t = n.dot(a - o) / denom;
    if (t <= 0) continue;
    const Eigen::Vector3d p = o + t * d;
    const double n2 = n.squaredNorm();
    const double u = (c - b).cross(p - b).dot(n) / n2;
    const double v = (a - c).cross(p - c).dot(n) / n2;
    if (u < -1e-12 || v < -1e-12 || 1.0 - u - v < -1e-12) continue;
    if (!best || t < *best) best = t;
  }
  return best;
}

void expectConvex(const SurfacePoint& p, int numFaces) {
  ASSERT_GE(p.face, 0);
  ASSERT_LT(p.face, numFaces);
  EXPECT_GE(p.bary.minCoeff(), 0.0);
  EXPECT_LE(p.bary.maxCoeff(), 1.0);
  EXPECT_NEAR(p.bary.sum(), 1.0, 1e-12);
}

} // namespace

TEST(FaceBvh, ClosestPointMatchesBruteForceOnSphere) {
  const Body s = makeIcosphere(20.0, 3);
  const FaceBvh bvh(s);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-35.0, 35.0);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    const ClosestPoint cp = bvh.closestPoint(q);
    expectConvex(cp.point, s.numFaces());
    EXPECT_NEAR(cp.distance, bruteClosest(s, q), 1e-9) << "query " << q.transpose();
    EXPECT_NEAR((cp.position - q).norm(), cp.distance, 1e-9);
    EXPECT_LT((s.position(cp.point) - cp.position).norm(), 1e-9);
  }
}

TEST(FaceBvh, ClosestPointMatchesBruteForceOnCylinderAndGrid) {
  const Body c = makeCylinder(8.0, 30.0, 1.5);
  const Body g = makeGrid(20, 15, 1.0);
  std::mt19937 rng(11);
  for (const Body* body : {&c, &g}) {
    const FaceBvh bvh(*body);
    const Eigen::Vector3d lo = body->bboxMin() - Eigen::Vector3d::Constant(5.0);
    const Eigen::Vector3d hi = body->bboxMax() + Eigen::Vector3d::Constant(5.0);
    for (int i = 0; i < 200; ++i) {
      Eigen::Vector3d q;
      for (int k = 0; k < 3; ++k) q(k) = std::uniform_real_distribution<double>(lo(k), hi(k))(rng);
      const ClosestPoint cp = bvh.closestPoint(q);
      expectConvex(cp.point, body->numFaces());
      EXPECT_NEAR(cp.distance, bruteClosest(*body, q), 1e-9) << body->name() << " query " << q.transpose();
    }
  }
}

TEST(FaceBvh, PointOnSurfaceProjectsToItself) {
  const Body s = makeIcosphere(20.0, 3);
  const FaceBvh bvh(s);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const int f = static_cast<int>(u(rng) * s.numFaces()) % s.numFaces();
    Eigen::Vector3d b(u(rng), u(rng), u(rng));
    b /= b.sum();
    const Eigen::Vector3d p = s.position(SurfacePoint(f, b));
    const ClosestPoint cp = bvh.closestPoint(p);
    EXPECT_LT(cp.distance, 1e-9);
    EXPECT_LT((cp.position - p).norm(), 1e-9);
  }
}

TEST(FaceBvh, MaxDistanceLimitsTheSearch) {
  const Body s = makeIcosphere(20.0, 2);
  const FaceBvh bvh(s);
  const Eigen::Vector3d q(0.0, 0.0, 30.0); // ~10 cm outside
  const ClosestPoint far = bvh.closestPoint(q, 5.0);
  EXPECT_FALSE(far.point.valid());
  EXPECT_TRUE(std::isinf(far.distance));
  const ClosestPoint near = bvh.closestPoint(q, 15.0);
  ASSERT_TRUE(near.point.valid());
  EXPECT_NEAR(near.distance, bruteClosest(s, q), 1e-9);
  EXPECT_THROW(bvh.closestPoint(Eigen::Vector3d(NAN, 0, 0)), Error);
}

TEST(FaceBvh, RayHitsMatchBruteForce) {
  const Body s = makeIcosphere(20.0, 3);
  const Body g = makeGrid(10, 10, 2.0);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  int hits = 0, misses = 0;
  for (const Body* body : {&s, &g}) {
    const FaceBvh bvh(*body);
    const Eigen::Vector3d centre = 0.5 * (body->bboxMin() + body->bboxMax());
    for (int i = 0; i < 300; ++i) {
      const Eigen::Vector3d o = centre + 40.0 * Eigen::Vector3d(n(rng), n(rng), n(rng));
      // Aim roughly at the body, with spread so some rays miss; also rays starting inside the sphere.
      Eigen::Vector3d target = centre + 15.0 * Eigen::Vector3d(n(rng), n(rng), n(rng));
      const Eigen::Vector3d origin =
          (i % 5 == 0 && body == &s) ? Eigen::Vector3d(centre + 3.0 * (o - centre).normalized()) : o;
      const Eigen::Vector3d d = (target - origin) * 0.37; // not unit on purpose
      const auto hit = bvh.intersect(origin, d);
      const auto ref = bruteRay(*body, origin, d);
      ASSERT_EQ(hit.has_value(), ref.has_value()) << body->name() << " ray " << i;
      if (!hit) {
        ++misses;
        continue;
      }
      ++hits;
      EXPECT_NEAR(hit->t, *ref, 1e-9 * (1.0 + *ref));
      expectConvex(hit->point, body->numFaces());
      EXPECT_LT((hit->position - (origin + hit->t * d)).norm(), 1e-8);
      // tMax just below the hit excludes it unless another face is hit before.
      const auto limited = bvh.intersect(origin, d, 0.999 * hit->t);
      EXPECT_FALSE(limited.has_value());
    }
  }
  EXPECT_GT(hits, 100);
  EXPECT_GT(misses, 10);
}

TEST(FaceBvh, AxisAlignedRaysOnGrid) {
  const Body g = makeGrid(8, 8, 1.0);
  const FaceBvh bvh(g);
  // Straight down through the grid (normal +Y): zero x and z direction components exercise the slab test.
  const auto hit = bvh.intersect(Eigen::Vector3d(2.3, 5.0, 4.6), Eigen::Vector3d(0, -1, 0));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 5.0, 1e-12);
  EXPECT_LT((hit->position - Eigen::Vector3d(2.3, 0.0, 4.6)).norm(), 1e-12);
  EXPECT_FALSE(bvh.intersect(Eigen::Vector3d(2.3, 5.0, 4.6), Eigen::Vector3d(0, 1, 0)).has_value());
  EXPECT_FALSE(bvh.intersect(Eigen::Vector3d(20.0, 5.0, 4.6), Eigen::Vector3d(0, -1, 0)).has_value());
  EXPECT_FALSE(bvh.intersect(Eigen::Vector3d(2.3, 5.0, 4.6), Eigen::Vector3d(0, -1, 0), 4.0).has_value());
}

// A strip whose columns double in width: the SAH splits off the widest few faces at every level, so the tree is
// hundreds of levels deep and a query at the narrow end holds that many nodes on its stack, past the traversal's
// inline storage of 64 (bvh.cpp's TraversalStack; these queries pass it 347 times): the results must not
// depend on where the stack lives.
TEST(FaceBvh, DeepTreeMatchesBruteForce) {
  constexpr int kColumns = 400;
  Eigen::MatrixX3d V(2 * (kColumns + 1), 3);
  Eigen::MatrixX3i F(2 * kColumns, 3);
  for (int k = 0; k <= kColumns; ++k) {
    const double x = std::pow(2.0, k) - 1.0;
    V.row(2 * k) << x, 0.0, 0.0;
    V.row(2 * k + 1) << x, 1.0, 0.0;
  }
  for (int k = 0; k < kColumns; ++k) {
    F.row(2 * k) << 2 * k, 2 * k + 2, 2 * k + 1;
    F.row(2 * k + 1) << 2 * k + 1, 2 * k + 2, 2 * k + 3;
  }
  const Body strip(V, F, "geometric strip");
  const FaceBvh bvh(strip);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    // Mostly at the narrow end (the deepest leaves), some along the whole strip (x = 2^i).
    const double x = i % 4 == 0 ? std::pow(2.0, i) - 1.0 : 2.0 * std::abs(u(rng));
    const Eigen::Vector3d q(x, 0.5 + u(rng), 0.3 * u(rng));
    const ClosestPoint cp = bvh.closestPoint(q);
    expectConvex(cp.point, strip.numFaces());
    EXPECT_NEAR(cp.distance, bruteClosest(strip, q), 1e-9 * (1.0 + x)) << "query " << q.transpose();
    const Eigen::Vector3d down(0.0, 0.0, q(2) > 0.0 ? -1.0 : 1.0);
    const auto hit = bvh.intersect(q, down);
    const auto brute = bruteRay(strip, q, down);
    ASSERT_EQ(hit.has_value(), brute.has_value()) << "query " << q.transpose();
    if (hit) {
      EXPECT_NEAR(hit->t, *brute, 1e-9);
    }
  }
}
