// Specification of the per-triangle kernels against answers computed independently: the GJK
// gap of a sphere, capsule and box to a triangle against closest-feature brute force, a
// cylinder's against its inscribed prism, a polytope's against libccd's intersection tests
// of the shape grown by just under and just over that gap; witnesses on their sets; GJK and
// MPR (libccd) agreeing on posed shape pairs; MPR's penetration direction.

#include "graspdb/collision/detail/gjk.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "brute_force.hpp"
#include "graspdb/collision/detail/shape_triangle.hpp"

namespace graspdb {
namespace {

using detail::LocalTriangle;

LocalTriangle random_triangle(std::mt19937_64& rng, const Vec3& around, double size) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto corner = [&]() -> Vec3 { return around + size * Vec3(u(rng), u(rng), u(rng)); };
  return {corner(), corner(), corner()};
}

// Closest distance between segments p0 p1 and q0 q1, by minimising over a fine parameter
// grid and then the exact clamped solution on each end: independent of the kernels.
double segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  const double c = d1.dot(r), b = d1.dot(d2);
  double best = std::numeric_limits<double>::infinity();
  // Candidate s values: the unconstrained optimum (clamped) and both ends; for each, the
  // optimal t clamped, then s re-optimised for that t.
  std::vector<double> ss{0.0, 1.0};
  const double denom = a * e - b * b;
  if (denom > 1e-300) ss.push_back(std::clamp((b * f - c * e) / denom, 0.0, 1.0));
  for (double s : ss) {
    double t = e > 0.0 ? std::clamp((b * s + f) / e, 0.0, 1.0) : 0.0;
    const double s2 = a > 0.0 ? std::clamp((b * t - c) / a, 0.0, 1.0) : 0.0;
    t = e > 0.0 ? std::clamp((b * s2 + f) / e, 0.0, 1.0) : 0.0;
    best = std::min(best, ((p0 + s2 * d1) - (q0 + t * d2)).norm());
    best = std::min(best, ((p0 + s * d1) - (q0 + (e > 0.0 ? std::clamp((b * s + f) / e, 0.0, 1.0)
                                                          : 0.0) * d2)).norm());
  }
  return best;
}

double point_triangle_distance(const Vec3& p, const LocalTriangle& t) {
  return (detail::closest_point_on_triangle(p, t.a, t.b, t.c) - p).norm();
}

// Does segment p q cross triangle t? (then their distance is 0)
bool segment_crosses_triangle(const Vec3& p, const Vec3& q, const LocalTriangle& t) {
  const Vec3 n = (t.b - t.a).cross(t.c - t.a);
  const double dp = n.dot(p - t.a), dq = n.dot(q - t.a);
  if (dp * dq > 0.0 || dp == dq) return false;
  const Vec3 x = p + (dp / (dp - dq)) * (q - p);
  return point_triangle_distance(x, t) < 1e-15;
}

// Segment to triangle: zero when it crosses the triangle, else the nearest of its ends to
// the triangle and of its distances to the triangle's edges.
double segment_triangle_distance(const Vec3& p, const Vec3& q, const LocalTriangle& t) {
  if (segment_crosses_triangle(p, q, t)) return 0.0;
  double best = std::min(point_triangle_distance(p, t), point_triangle_distance(q, t));
  const std::array<std::pair<Vec3, Vec3>, 3> edges{{{t.a, t.b}, {t.b, t.c}, {t.c, t.a}}};
  for (const auto& [x, y] : edges) best = std::min(best, segment_segment_distance(p, q, x, y));
  return best;
}

// Does segment p q pass through the box [-h, h]? (slab clipping)
bool segment_crosses_box(const Vec3& p, const Vec3& q, const Vec3& h) {
  double enter = 0.0, leave = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double d = q[k] - p[k];
    if (d == 0.0) {
      if (std::abs(p[k]) > h[k]) return false;
      continue;
    }
    const double t1 = (-h[k] - p[k]) / d, t2 = (h[k] - p[k]) / d;
    enter = std::max(enter, std::min(t1, t2));
    leave = std::min(leave, std::max(t1, t2));
  }
  return enter <= leave;
}

// Box [-h, h] to triangle: zero when an edge of either crosses the other, else the nearest
// of corner-to-triangle, triangle-corner-to-box and edge-to-edge distances.
double box_triangle_distance(const Vec3& h, const LocalTriangle& t) {
  for (const auto& [x, y] : {std::pair{t.a, t.b}, std::pair{t.b, t.c}, std::pair{t.c, t.a}}) {
    if (segment_crosses_box(x, y, h)) return 0.0;
  }
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i) {
    corners.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  }
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& c : corners) best = std::min(best, point_triangle_distance(c, t));
  for (const Vec3& v : {t.a, t.b, t.c})
    best = std::min(best, (v.cwiseAbs() - h).cwiseMax(0.0).norm());
  for (int i = 0; i < 8; ++i) {
    for (int k = 0; k < 3; ++k) {
      if (i & (1 << k)) continue;
      best = std::min(best, segment_triangle_distance(corners[i], corners[i | (1 << k)], t));
    }
  }
  return best;
}

template <ConvexShape S>
double kernel_gap(const S& shape, const LocalTriangle& t) {
  detail::TriangleGap gap;
  EXPECT_TRUE(detail::shape_triangle_gap(shape, t, std::numeric_limits<double>::infinity(), gap));
  return gap.gap;
}

TEST(ShapeTriangleGap, SphereGapIsCentreDistanceMinusRadius) {
  std::mt19937_64 rng(201);
  const Sphere sphere(0.01, 0.002);
  for (int i = 0; i < 2000; ++i) {
    const LocalTriangle t = random_triangle(rng, 0.05 * reference::random_unit(rng), 0.02);
    EXPECT_NEAR(kernel_gap(sphere, t), point_triangle_distance(Vec3::Zero(), t) - 0.012, 1e-15);
  }
}

TEST(ShapeTriangleGap, CapsuleGapIsSegmentDistanceMinusRadius) {
  std::mt19937_64 rng(202);
  const Capsule capsule(0.006, 0.02, 0.001);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const LocalTriangle t = random_triangle(rng, 0.04 * reference::random_unit(rng), 0.02);
    const double core = segment_triangle_distance(Vec3(0, 0, -0.02), Vec3(0, 0, 0.02), t);
    if (core < 1e-6) continue;  // deep penetration has its own definition
    EXPECT_NEAR(kernel_gap(capsule, t), core - 0.007, 1e-13);
    ++checked;
  }
  EXPECT_GT(checked, 1500);
}

TEST(ShapeTriangleGap, BoxGapIsClosestFeatureDistanceMinusMargin) {
  std::mt19937_64 rng(203);
  const Vec3 h(0.01, 0.02, 0.005);
  for (double margin : {0.0, 0.003}) {
    const Box box(h, margin);
    int checked = 0;
    for (int i = 0; i < 2000; ++i) {
      const LocalTriangle t = random_triangle(rng, 0.04 * reference::random_unit(rng), 0.02);
      const double core = box_triangle_distance(h, t);
      if (core < 1e-6) continue;
      EXPECT_NEAR(kernel_gap(box, t), core - margin, 1e-13);
      ++checked;
    }
    EXPECT_GT(checked, 1500);
  }
}

// The 2048-gon prism inscribed in the cylinder is at most r (1 - cos(pi / 2048)) inside it.
TEST(ShapeTriangleGap, CylinderGapIsWithinItsInscribedPrismGap) {
  std::mt19937_64 rng(204);
  const double r = 0.012, hh = 0.02;
  std::vector<Vec3> rim;
  constexpr int n = 2048;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    for (double z : {-hh, hh}) rim.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  const ConvexPolytope prism(rim);
  const Cylinder cylinder(r, hh);
  const double slack = r * (1.0 - std::cos(std::numbers::pi / n)) + 1e-12;
  int checked = 0;
  for (int i = 0; i < 1000; ++i) {
    const LocalTriangle t = random_triangle(rng, 0.045 * reference::random_unit(rng), 0.02);
    const double inscribed = kernel_gap(prism, t);
    if (inscribed < 1e-6) continue;
    const double g = kernel_gap(cylinder, t);
    EXPECT_LE(g, inscribed + 1e-12);
    EXPECT_GE(g, inscribed - slack);
    ++checked;
  }
  EXPECT_GT(checked, 700);
}

// libccd knows nothing of our distances: the polytope grown by a hair less than the gap
// misses the triangle, grown by a hair more it touches, says libccd's MPR. libccd's GJK is
// looser with rounded shapes: measured here, it reports contact for some gaps within 1e-5
// of the margin, misses about 1 in 100 overlaps as deep as 1% of the gap and none beyond
// 10%, so it gets a wider bracket.
TEST(ShapeTriangleGap, PolytopeGapBracketsLibccdIntersection) {
  std::mt19937_64 rng(205);
  const ConvexPolytope source = reference::random_polytope(rng, 0.02);
  const std::vector<Vec3> points(source.vertices().begin(), source.vertices().end());
  const ConvexPolytope bare(points);
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    const LocalTriangle t = random_triangle(rng, 0.04 * reference::random_unit(rng), 0.02);
    const double g = kernel_gap(bare, t);
    if (g < 1e-5) continue;
    const detail::CcdTriangle tri{t.a, t.b, t.c};
    const auto mpr_touches = [&](double grow) {
      const ConvexPolytope grown(points, grow);
      return detail::ccd_mpr_intersect(detail::CcdLocal<ConvexPolytope>{&grown}, tri);
    };
    const auto gjk_touches = [&](double grow) {
      const ConvexPolytope grown(points, grow);
      return detail::ccd_gjk_intersect(detail::CcdLocal<ConvexPolytope>{&grown}, tri);
    };
    EXPECT_FALSE(mpr_touches(g * (1 - 1e-6)));
    EXPECT_TRUE(mpr_touches(g * (1 + 1e-6)));
    EXPECT_FALSE(gjk_touches(g * (1 - 1e-4)));
    EXPECT_TRUE(gjk_touches(g * (1 + 1e-1)));
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

TEST(ShapeTriangleGap, WitnessesLieOnTheirSetsAtTheGap) {
  std::mt19937_64 rng(206);
  const Box box(Vec3(0.01, 0.02, 0.005), 0.002);
  for (int i = 0; i < 1000; ++i) {
    const LocalTriangle t = random_triangle(rng, 0.045 * reference::random_unit(rng), 0.015);
    detail::TriangleGap gap;
    ASSERT_TRUE(detail::shape_triangle_gap(box, t, 1.0, gap));
    if (gap.gap < 1e-6) continue;
    EXPECT_NEAR((gap.shape_point - gap.object_point).norm(), gap.gap, 1e-13);
    EXPECT_LT(point_triangle_distance(gap.object_point, t), 1e-14);
    const double to_core = (gap.shape_point.cwiseAbs() - box.half_extents()).cwiseMax(0.0).norm();
    EXPECT_NEAR(to_core, 0.002, 1e-13);
  }
}

TEST(ShapeTriangleGap, ThresholdRejectsFartherTriangles) {
  const Box box(Vec3(0.01, 0.01, 0.01));
  const LocalTriangle t{Vec3(-1, -1, 0.03), Vec3(1, -1, 0.03), Vec3(0, 1, 0.03)};
  detail::TriangleGap gap;
  EXPECT_FALSE(detail::shape_triangle_gap(box, t, 0.019, gap));
  EXPECT_TRUE(detail::shape_triangle_gap(box, t, 0.021, gap));
  EXPECT_NEAR(gap.gap, 0.02, 1e-15);
}

// A box whose core crosses a big triangle: MPR's depth is the shorter way out, here the
// 4 mm the box reaches below the plane z = 0 (its centre is 6 mm above, half height 10 mm).
TEST(ShapeTriangleGap, DeepPenetrationReportsMprDepth) {
  const Box box(Vec3(0.05, 0.05, 0.01));
  const LocalTriangle t{Vec3(-1, -1, -0.006), Vec3(1, -1, -0.006), Vec3(0, 1, -0.006)};
  detail::TriangleGap gap;
  ASSERT_TRUE(detail::shape_triangle_gap(box, t, 0.0, gap));
  EXPECT_NEAR(gap.gap, -0.004, 1e-9);
  EXPECT_NEAR(gap.object_point.z(), -0.006, 1e-15);
}

// "Moving b by depth * direction separates them."
TEST(CcdAdapter, MprPenetrationDirectionSeparates) {
  std::mt19937_64 rng(207);
  const Box box(Vec3(0.02, 0.01, 0.015));
  const Sphere sphere(0.01);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const Mat3 r = reference::random_rotation(rng);
    const Vec3 at = 0.025 * reference::random_unit(rng);
    const detail::CcdPosed<Box> a{&box, Mat3::Identity(), Vec3::Zero()};
    const detail::CcdPosed<Sphere> b{&sphere, r, at};
    double depth;
    Vec3 dir, pos;
    if (!detail::ccd_mpr_penetration(a, b, depth, dir, pos)) continue;
    const detail::CcdPosed<Sphere> moved{&sphere, r, at + (depth + 1e-7) * dir};
    EXPECT_FALSE(detail::ccd_mpr_intersect(a, moved));
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

// Shape pairs at random poses: the toolkit's GJK distance and libccd's MPR agree on
// touching or not wherever the distance is clear of zero; libccd's GJK does too but for
// rare overlaps of rounded shapes it calls free (measured: 1 or 2 in 4000 pairs, up to 1 mm
// deep, sphere pairs and a capsule-sphere pair, varying with the last bits of the poses).
TEST(CcdAdapter, GjkAndMprAgreeOnPosedShapePairs) {
  std::mt19937_64 rng(208);
  const auto shapes = reference::link_like_shapes();
  int checked = 0, touching = 0, gjk_misses = 0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    for (std::size_t j = 0; j < shapes.size(); ++j) {
      for (int k = 0; k < 40; ++k) {
        const Mat3 ra = reference::random_rotation(rng), rb = reference::random_rotation(rng);
        const Vec3 ta = 0.02 * reference::random_unit(rng), tb = 0.02 * reference::random_unit(rng);
        std::visit(
            [&](const auto& a, const auto& b) {
              using A = std::decay_t<decltype(a)>;
              using B = std::decay_t<decltype(b)>;
              std::uint32_t ha = 0, hb = 0;
              const auto sa = [&](const Vec3& d) {
                return Vec3(ra * detail::shape_core_support(a, ra.transpose() * d, ha) + ta);
              };
              const auto sb = [&](const Vec3& d) {
                return Vec3(rb * detail::shape_core_support(b, rb.transpose() * d, hb) + tb);
              };
              const detail::GjkResult g = detail::gjk_distance(
                  sa, sb,
                  Vec3(ra * detail::shape_center(a) + ta - rb * detail::shape_center(b) - tb),
                  std::numeric_limits<double>::infinity(), 0.0);
              const double gap = (g.overlap ? 0.0 : g.distance) - detail::shape_rounding(a) -
                                 detail::shape_rounding(b);
              if (std::abs(gap) < 1e-6) return;
              const detail::CcdPosed<A> pa{&a, ra, ta};
              const detail::CcdPosed<B> pb{&b, rb, tb};
              EXPECT_EQ(detail::ccd_mpr_intersect(pa, pb), gap < 0.0);
              gjk_misses += detail::ccd_gjk_intersect(pa, pb) != (gap < 0.0);
              ++checked;
              touching += gap < 0.0;
            },
            shapes[i], shapes[j]);
      }
    }
  }
  EXPECT_GT(checked, 3500);
  EXPECT_LE(gjk_misses, checked / 500);
  EXPECT_GT(touching, checked / 10);
  EXPECT_LT(touching, checked * 9 / 10);
}

TEST(Gjk, TriangleThroughTheCoreOverlaps) {
  const Box box(Vec3(0.01, 0.01, 0.01));
  const LocalTriangle t{Vec3(-0.01, -0.01, 0.002), Vec3(0.02, -0.01, 0.002),
                        Vec3(-0.01, 0.02, 0.002)};
  EXPECT_TRUE(detail::core_triangle_distance(box, t, 1.0, 0.0).overlap);
  EXPECT_TRUE(detail::core_triangle_distance(Capsule(0.001, 0.01), t, 1.0, 0.0).overlap);
}

TEST(Gjk, ZeroAreaTrianglesGiveFiniteGaps) {
  const Box box(Vec3(0.01, 0.01, 0.01));
  const LocalTriangle segment{Vec3(0.02, -1, 0.0), Vec3(0.02, 0, 0.0), Vec3(0.02, 1, 0.0)};
  const LocalTriangle point{Vec3(0.0, 0.0, 0.03), Vec3(0.0, 0.0, 0.03), Vec3(0.0, 0.0, 0.03)};
  EXPECT_NEAR(kernel_gap(box, segment), 0.01, 1e-15);
  EXPECT_NEAR(kernel_gap(box, point), 0.02, 1e-15);
  EXPECT_NEAR(kernel_gap(Sphere(0.01), point), 0.02, 1e-15);
}

}  // namespace
}  // namespace graspdb
