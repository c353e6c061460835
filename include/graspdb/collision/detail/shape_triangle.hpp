#pragma once
/// \file
/// The per-triangle kernels of the mesh queries, all in the shape's local frame (the three
/// corners are moved there once, so supports need no rotation): does the shape touch the
/// triangle, and how far apart are they.

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "graspdb/collision/detail/box_cull.hpp"
#include "graspdb/collision/detail/ccd_adapter.hpp"
#include "graspdb/collision/detail/gjk.hpp"
#include "graspdb/collision/detail/point_triangle.hpp"
#include "graspdb/collision/narrowphase.hpp"
#include "graspdb/geometry/aabb_tree.hpp"
#include "graspdb/geometry/convex_shapes.hpp"

namespace graspdb::detail {

/// Maps object-frame points into the frame of a shape at `pose`.
struct LocalFrame {
  Mat3 rt;
  Vec3 offset;

  explicit LocalFrame(const Pose& pose) noexcept
      : rt(pose.linear().transpose()), offset(-(rt * pose.translation())) {}

  Vec3 operator()(const Vec3& p) const noexcept { return rt * p + offset; }
};

/// A triangle's corners in a shape's local frame.
struct LocalTriangle {
  Vec3 a, b, c;
};

inline LocalTriangle triangle_to_local(const LocalFrame& frame,
                                       const AabbTree::LeafTriangle& t) noexcept {
  return {frame(t.a), frame(t.b), frame(t.c)};
}

/// True when the triangle's box misses `box` (both in the object frame).
inline bool triangle_misses_box(const AabbTree::LeafTriangle& t, const Aabb& box) noexcept {
  for (int k = 0; k < 3; ++k) {
    if (std::min({t.a[k], t.b[k], t.c[k]}) > box.hi[k]) return true;
    if (std::max({t.a[k], t.b[k], t.c[k]}) < box.lo[k]) return true;
  }
  return false;
}

/// Squared distance between the triangle's box and `box`.
inline double triangle_box_squared_distance(const AabbTree::LeafTriangle& t,
                                            const Aabb& box) noexcept {
  Aabb tb;
  tb.lo = t.a.cwiseMin(t.b).cwiseMin(t.c);
  tb.hi = t.a.cwiseMax(t.b).cwiseMax(t.c);
  return tb.squared_distance(box);
}

/// GJK between the shape's core and the triangle (a sphere's point core is solved exactly).
template <ConvexShape S>
GjkResult core_triangle_distance(const S& shape, const LocalTriangle& t, double upper,
                                 double lower) noexcept {
  if constexpr (std::is_same_v<S, Sphere>) {
    GjkResult r;
    r.point_b = closest_point_on_triangle(Vec3::Zero(), t.a, t.b, t.c);
    r.distance = r.point_b.norm();
    r.overlap = !(r.distance > 0.0);
    return r;
  } else {
    std::uint32_t hint = ~std::uint32_t{0};
    const auto support_a = [&](const Vec3& d) { return shape_core_support(shape, d, hint); };
    const auto support_b = [&](const Vec3& d) -> const Vec3& {
      const double da = d.dot(t.a), db = d.dot(t.b), dc = d.dot(t.c);
      return da >= db ? (da >= dc ? t.a : t.c) : (db >= dc ? t.b : t.c);
    };
    return gjk_distance(support_a, support_b, shape_center(shape) - (t.a + t.b + t.c) / 3.0, upper,
                        lower);
  }
}

/// Does the shape (margin included) share a point with the triangle?
/// A separating axis against the shape's local box rejects most candidates first; for a
/// box without margin that test is exact and decides alone.
template <ConvexShape S>
bool shape_touches_triangle(const S& shape, const LocalTriangle& t, Narrowphase method) noexcept {
  if (triangle_box_separated(t.a, t.b, t.c, shape.local_bounds())) return false;
  if constexpr (std::is_same_v<S, Box>) {
    if (method == Narrowphase::gjk && shape.margin() == 0.0) return true;
  }
  switch (method) {
    case Narrowphase::ccd_gjk:
      return ccd_gjk_intersect(CcdLocal<S>{&shape}, CcdTriangle{t.a, t.b, t.c});
    case Narrowphase::ccd_mpr:
      return ccd_mpr_intersect(CcdLocal<S>{&shape}, CcdTriangle{t.a, t.b, t.c});
    case Narrowphase::gjk:
      break;
  }
  const double r = shape_rounding(shape);
  const GjkResult g = core_triangle_distance(shape, t, r, r);
  return g.overlap || (!g.beyond && g.distance <= r);
}

/// How a shape and a triangle lie: the signed gap (negative when they overlap) and the
/// nearest points on the triangle and on the shape's surface, in the shape's frame.
struct TriangleGap {
  double gap = 0.0;
  Vec3 object_point = Vec3::Zero();
  Vec3 shape_point = Vec3::Zero();
};

/// Fills `out` and returns true when the gap is at most `threshold`. Separated cores: the
/// exact gap, |core distance| - rounding. Overlapping cores (deep penetration): libccd's MPR
/// penetration depth, negated, with its contact position as the shape point.
template <ConvexShape S>
bool shape_triangle_gap(const S& shape, const LocalTriangle& t, double threshold,
                        TriangleGap& out) noexcept {
  if (std::isfinite(threshold) &&
      triangle_box_separated(t.a, t.b, t.c,
                             shape.local_bounds().inflated(std::max(threshold, 0.0)))) {
    return false;
  }
  const double r = shape_rounding(shape);
  const GjkResult g = core_triangle_distance(shape, t, threshold + r, 0.0);
  if (g.beyond) return false;
  if (!g.overlap && g.distance > 0.0) {
    out.gap = g.distance - r;
    if (out.gap > threshold) return false;
    out.object_point = g.point_b;
    out.shape_point = g.point_a + (r / g.distance) * (g.point_b - g.point_a);
    return true;
  }
  double depth = 0.0;
  Vec3 direction, position;
  if (ccd_mpr_penetration(CcdLocal<S>{&shape}, CcdTriangle{t.a, t.b, t.c}, depth, direction,
                          position)) {
    out.gap = -depth;
    out.shape_point = position;
  } else {
    out.gap = -r;
    out.shape_point = shape_center(shape);
  }
  out.object_point = closest_point_on_triangle(out.shape_point, t.a, t.b, t.c);
  return out.gap <= threshold;
}

}  // namespace graspdb::detail
