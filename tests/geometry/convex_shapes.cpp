// Specification of the convex shapes: every model's support function against brute force
// over a dense sampling of its surface, support points on the surface, margins, local and
// world bounds; the polytope's hull-climbing support against a scan of its input points on
// clouds, grids, flat and degenerate sets; refusal of invalid parameters.

#include "graspdb/geometry/convex_shapes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace graspdb {
namespace {

Vec3 random_direction(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 d;
  do d = Vec3(g(rng), g(rng), g(rng));
  while (d.norm() < 1e-3);
  return d;
}

Pose random_shape_pose(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Pose p = Pose::Identity();
  p.linear() = Quat(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  p.translation() = Vec3(g(rng), g(rng), g(rng)) * 0.1;
  return p;
}

double point_box_distance(const Vec3& p, const Vec3& h) {
  return (p.cwiseAbs() - h).cwiseMax(0.0).norm();
}

double point_segment_distance(const Vec3& p, double half_length) {
  return (p - Vec3(0, 0, std::clamp(p.z(), -half_length, half_length))).norm();
}

// Distance from a point outside (or on) a solid cylinder about z.
double point_cylinder_distance(const Vec3& p, double r, double hh) {
  const double radial = std::max(0.0, std::hypot(p.x(), p.y()) - r);
  const double axial = std::max(0.0, std::abs(p.z()) - hh);
  return std::hypot(radial, axial);
}

// One case per shape model: the shape, a dense sampling of its core's surface (the shape is
// the core grown by `rounding`), how far a point is from the core, and how much the
// sampling can under-estimate a support value.
struct SphereCase {
  static Sphere make(double margin) { return Sphere(0.02, margin); }
  static double rounding(double margin) { return 0.02 + margin; }
  static std::vector<Vec3> core_samples() { return {Vec3::Zero()}; }
  static double core_distance(const Vec3& p) { return p.norm(); }
  static double sampling_error() { return 0.0; }
};

struct BoxCase {
  static Box make(double margin) { return Box(Vec3(0.01, 0.02, 0.03), margin); }
  static double rounding(double margin) { return margin; }
  static std::vector<Vec3> core_samples() {
    // A 21 x 21 grid on each face, corners included (so the sampling is exact for a box).
    const Vec3 h(0.01, 0.02, 0.03);
    std::vector<Vec3> s;
    for (int axis = 0; axis < 3; ++axis) {
      for (double side : {-1.0, 1.0}) {
        for (int i = 0; i <= 20; ++i) {
          for (int j = 0; j <= 20; ++j) {
            Vec3 p;
            p[axis] = side * h[axis];
            p[(axis + 1) % 3] = (-1.0 + i / 10.0) * h[(axis + 1) % 3];
            p[(axis + 2) % 3] = (-1.0 + j / 10.0) * h[(axis + 2) % 3];
            s.push_back(p);
          }
        }
      }
    }
    return s;
  }
  static double core_distance(const Vec3& p) { return point_box_distance(p, {0.01, 0.02, 0.03}); }
  static double sampling_error() { return 0.0; }
};

struct CapsuleCase {
  static Capsule make(double margin) { return Capsule(0.01, 0.04, margin); }
  static double rounding(double margin) { return 0.01 + margin; }
  static std::vector<Vec3> core_samples() {
    std::vector<Vec3> s;
    for (int i = 0; i <= 100; ++i) s.emplace_back(0, 0, -0.04 + 0.08 * i / 100.0);
    return s;
  }
  static double core_distance(const Vec3& p) { return point_segment_distance(p, 0.04); }
  static double sampling_error() { return 0.0; }
};

struct CylinderCase {
  static constexpr int rim = 3600;
  static Cylinder make(double margin) { return Cylinder(0.015, 0.025, margin); }
  static double rounding(double margin) { return margin; }
  static std::vector<Vec3> core_samples() {
    std::vector<Vec3> s;
    for (int i = 0; i < rim; ++i) {
      const double a = 2 * std::numbers::pi * i / rim;
      for (double z : {-0.025, 0.025}) s.emplace_back(0.015 * std::cos(a), 0.015 * std::sin(a), z);
    }
    return s;
  }
  static double core_distance(const Vec3& p) { return point_cylinder_distance(p, 0.015, 0.025); }
  // The rim polygon falls short of the circle by at most r (1 - cos(pi / rim)).
  static double sampling_error() { return 0.015 * (1.0 - std::cos(std::numbers::pi / rim)); }
};

// An ellipsoidal cloud of 400 points: hull climbing, interior points dropped.
struct PolytopeCase {
  static std::vector<Vec3> points() {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g;
    std::vector<Vec3> p;
    for (int i = 0; i < 400; ++i) p.emplace_back(0.03 * g(rng), 0.02 * g(rng), 0.01 * g(rng));
    return p;
  }
  static ConvexPolytope make(double margin) { return ConvexPolytope(points(), margin); }
  static double rounding(double margin) { return margin; }
  static std::vector<Vec3> core_samples() { return points(); }
  // Only used at support points, which are input points grown by the margin.
  static double core_distance(const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec3& q : points()) best = std::min(best, (p - q).norm());
    return best;
  }
  static double sampling_error() { return 0.0; }
};

template <class Case>
class ShapeBattery : public ::testing::Test {};

using Cases = ::testing::Types<SphereCase, BoxCase, CapsuleCase, CylinderCase, PolytopeCase>;
TYPED_TEST_SUITE(ShapeBattery, Cases);

TYPED_TEST(ShapeBattery, ModelsTheConcept) {
  static_assert(ConvexShape<decltype(TypeParam::make(0.0))>);
}

// Brute force: the support value of core ⊕ ball(r) along unit d is max over the core's
// samples of d.q plus r (the ball's support is exact), which is the maximum over the dense
// sampling {q + r u} of the whole surface as the ball's sampling u gets dense.
TYPED_TEST(ShapeBattery, SupportValueMatchesBruteForceOverTheSurface) {
  std::mt19937_64 rng(11);
  const auto samples = TypeParam::core_samples();
  for (double margin : {0.0, 0.004}) {
    const auto shape = TypeParam::make(margin);
    for (int i = 0; i < 500; ++i) {
      const Vec3 d = random_direction(rng);
      const Vec3 u = d.normalized();
      double brute = -std::numeric_limits<double>::infinity();
      for (const Vec3& q : samples) brute = std::max(brute, u.dot(q));
      brute += TypeParam::rounding(margin);
      const double value = u.dot(shape.support(d));
      EXPECT_GE(value, brute - 1e-12);
      EXPECT_LE(value, brute + TypeParam::sampling_error() + 1e-12);
    }
  }
}

TYPED_TEST(ShapeBattery, SupportPointLiesOnTheSurface) {
  std::mt19937_64 rng(12);
  for (double margin : {0.0, 0.004}) {
    const auto shape = TypeParam::make(margin);
    for (int i = 0; i < 300; ++i) {
      const Vec3 s = shape.support(random_direction(rng));
      EXPECT_NEAR(TypeParam::core_distance(s), TypeParam::rounding(margin), 1e-12);
    }
  }
}

TYPED_TEST(ShapeBattery, MarginMovesSupportByMarginAlongTheDirection) {
  std::mt19937_64 rng(13);
  const auto bare = TypeParam::make(0.0);
  const auto grown = TypeParam::make(0.003);
  EXPECT_EQ(grown.margin(), 0.003);
  for (int i = 0; i < 300; ++i) {
    const Vec3 d = random_direction(rng);
    const Vec3 delta = grown.support(d) - bare.support(d);
    EXPECT_LT((delta - 0.003 * d.normalized()).norm(), 1e-15);
  }
}

TYPED_TEST(ShapeBattery, LocalBoundsAreTightAndBoundingRadiusEncloses) {
  std::mt19937_64 rng(14);
  const auto shape = TypeParam::make(0.002);
  const Aabb box = shape.local_bounds();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(box.hi[k], shape.support(Vec3::Unit(k))[k], 1e-15);
    EXPECT_NEAR(box.lo[k], shape.support(-Vec3::Unit(k))[k], 1e-15);
  }
  for (int i = 0; i < 300; ++i) {
    const Vec3 s = shape.support(random_direction(rng));
    EXPECT_TRUE(box.inflated(1e-15).contains(s));
    EXPECT_LE(s.norm(), shape.bounding_radius() + 1e-15);
  }
}

TYPED_TEST(ShapeBattery, WorldBoundsAreTheBoxOfTheTransformedSurface) {
  std::mt19937_64 rng(15);
  const auto shape = TypeParam::make(0.002);
  const double r = TypeParam::rounding(0.002);
  for (int i = 0; i < 20; ++i) {
    const Pose pose = random_shape_pose(rng);
    Aabb brute;
    for (const Vec3& q : TypeParam::core_samples()) {
      brute.extend(pose * q + Vec3::Constant(r));
      brute.extend(pose * q - Vec3::Constant(r));
    }
    const Aabb box = world_bounds(shape, pose);
    const double slack = TypeParam::sampling_error() + 1e-14;
    EXPECT_LT((box.lo - brute.lo).cwiseAbs().maxCoeff(), slack);
    EXPECT_LT((box.hi - brute.hi).cwiseAbs().maxCoeff(), slack);
    EXPECT_LT((world_bounds(AnyShape(shape), pose).lo - box.lo).norm(), 1e-18);
  }
}

TYPED_TEST(ShapeBattery, CoreSupportPlusRoundingIsTheSupport) {
  std::mt19937_64 rng(16);
  const auto shape = TypeParam::make(0.002);
  std::uint32_t hint = 0;
  for (int i = 0; i < 200; ++i) {
    const Vec3 d = random_direction(rng);
    const Vec3 full = detail::shape_core_support(shape, d, hint) +
                      detail::shape_rounding(shape) * d.normalized();
    EXPECT_LT((full - shape.support(d)).norm(), 1e-15);
  }
}

// --- the polytope's hull and climbing support ------------------------------------------

double scan_support(const std::vector<Vec3>& points, const Vec3& d) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Vec3& p : points) best = std::max(best, p.dot(d));
  return best;
}

void expect_support_matches_scan(const std::vector<Vec3>& points, std::uint64_t seed,
                                 double tolerance) {
  const ConvexPolytope poly(points);
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 d = random_direction(rng).normalized();
    EXPECT_NEAR(poly.support(d).dot(d), scan_support(points, d), tolerance);
  }
}

TEST(ConvexPolytope, PointsOnASphereAreAllHullVerticesAndSupportClimbs) {
  std::mt19937_64 rng(21);
  std::vector<Vec3> points;
  for (int i = 0; i < 500; ++i) points.push_back(0.05 * random_direction(rng).normalized());
  const ConvexPolytope poly(points);
  EXPECT_TRUE(poly.climbs());
  EXPECT_EQ(poly.vertices().size(), 500u);
  expect_support_matches_scan(points, 22, 1e-15);
}

TEST(ConvexPolytope, GaussianCloudKeepsOnlyHullVertices) {
  std::mt19937_64 rng(23);
  std::normal_distribution<double> g;
  std::vector<Vec3> points;
  for (int i = 0; i < 5000; ++i) points.emplace_back(g(rng), 0.5 * g(rng), 0.2 * g(rng));
  const ConvexPolytope poly(points);
  EXPECT_TRUE(poly.climbs());
  EXPECT_LT(poly.vertices().size(), 200u);
  expect_support_matches_scan(points, 24, 1e-12);
}

TEST(ConvexPolytope, CubeGridWithCoplanarPointsReducesToItsCorners) {
  std::vector<Vec3> points;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j)
      for (int k = 0; k < 7; ++k) points.emplace_back(0.01 * i, 0.01 * j, 0.01 * k);
  const ConvexPolytope poly(points);
  EXPECT_EQ(poly.vertices().size(), 8u);
  expect_support_matches_scan(points, 25, 1e-15);
}

TEST(ConvexPolytope, FlatPointSetIsScanned) {
  std::mt19937_64 rng(26);
  std::normal_distribution<double> g;
  std::vector<Vec3> points;
  for (int i = 0; i < 100; ++i) points.emplace_back(g(rng), g(rng), 0.25);
  const ConvexPolytope poly(points);
  EXPECT_FALSE(poly.climbs());
  expect_support_matches_scan(points, 27, 0.0);
}

TEST(ConvexPolytope, CollinearDuplicateAndSinglePointSetsWork) {
  std::vector<Vec3> line, same;
  for (int i = 0; i < 50; ++i) line.emplace_back(0.001 * i, 0.002 * i, -0.001 * i);
  for (int i = 0; i < 50; ++i) same.emplace_back(0.1, 0.2, 0.3);
  expect_support_matches_scan(line, 28, 0.0);
  expect_support_matches_scan(same, 29, 0.0);
  expect_support_matches_scan({Vec3(1, 2, 3)}, 30, 0.0);
}

TEST(ConvexPolytope, CloudFarFromTheOriginKeepsExactSupport) {
  std::mt19937_64 rng(31);
  std::vector<Vec3> points;
  for (int i = 0; i < 300; ++i) {
    points.push_back(Vec3(1000, -500, 250) + 0.02 * random_direction(rng).normalized());
  }
  expect_support_matches_scan(points, 32, 1e-9);
}

TEST(ConvexPolytope, AnyHintGivesTheSameSupport) {
  std::mt19937_64 rng(33);
  std::vector<Vec3> points;
  for (int i = 0; i < 300; ++i) points.push_back(random_direction(rng).normalized());
  const ConvexPolytope poly(points);
  std::uniform_int_distribution<std::uint32_t> any(0, 1000);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 d = random_direction(rng);
    std::uint32_t hint = any(rng);
    const Vec3 s = poly.core_support(d, hint);
    EXPECT_EQ(s.dot(d), poly.core_support(d).dot(d));
    ASSERT_LT(hint, poly.vertices().size());
    EXPECT_EQ(poly.vertices()[hint], s);
  }
}

TEST(ConvexPolytope, CenterIsInsideTheHull) {
  const ConvexPolytope poly(PolytopeCase::points());
  std::mt19937_64 rng(34);
  for (int i = 0; i < 500; ++i) {
    const Vec3 d = random_direction(rng);
    EXPECT_LT(poly.center().dot(d), poly.support(d).dot(d));
  }
}

// --- invalid parameters ------------------------------------------------------------------

TEST(ConvexShapes, NegativeOrNonFiniteSizesAreRefusedNamingTheParameter) {
  try {
    Sphere(-0.1);
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "Sphere");
    EXPECT_EQ(e.location(), "radius");
  }
  EXPECT_THROW(Box(Vec3(0.1, std::nan(""), 0.1)), Error);
  EXPECT_THROW(Capsule(0.1, 0.1, -1e-3), Error);
  EXPECT_THROW(Cylinder(std::numeric_limits<double>::infinity(), 0.1), Error);
}

TEST(ConvexShapes, PolytopeRefusesEmptyAndNonFinitePointsNamingThePoint) {
  EXPECT_THROW(ConvexPolytope(std::vector<Vec3>{}), Error);
  try {
    ConvexPolytope(std::vector<Vec3>{Vec3::Zero(), Vec3::Ones(), Vec3(0, std::nan(""), 0)});
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "ConvexPolytope");
    EXPECT_EQ(e.location(), "point 2");
  }
}

TEST(ConvexShapes, ZeroDirectionGivesAPointOfTheCore) {
  EXPECT_EQ(Sphere(0.1, 0.01).support(Vec3::Zero()), Vec3::Zero());
  EXPECT_EQ(Box(Vec3(1, 2, 3), 0.5).support(Vec3::Zero()), Vec3(1, 2, 3));
  EXPECT_TRUE(Cylinder(1, 2).support(Vec3::Zero()).allFinite());
}

}  // namespace
}  // namespace graspdb
