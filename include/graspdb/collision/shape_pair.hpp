#pragma once
/// \file
/// Queries between two convex shapes (a hand's links against each other): the gap between
/// them, by the toolkit's GJK on their cores minus both roundings, exact for spheres and
/// capsules and to GJK's precision for the others.

#include <cmath>
#include <limits>
#include <variant>

#include "graspdb/collision/detail/gjk.hpp"
#include "graspdb/geometry/convex_shapes.hpp"

namespace graspdb {

/// A convex shape given as a core and a rounding (every model in convex_shapes.hpp).
template <class S>
concept RoundedShape = ConvexShape<S> && requires(const S& s, const Vec3& d) {
  { s.core_support(d) } -> std::convertible_to<Vec3>;
  { s.rounding() } -> std::convertible_to<double>;
};

/// The gap (m) between shape `a` at `pose_a` and shape `b` at `pose_b` when it is at most
/// `max_gap`; `max_gap` itself (or more) when they are farther apart; negative when they
/// overlap (then only the sign is meaningful: -inf when the cores overlap).
template <RoundedShape A, RoundedShape B>
double shape_gap(const A& a, const Pose& pose_a, const B& b, const Pose& pose_b,
                 double max_gap = std::numeric_limits<double>::infinity()) noexcept {
  const Mat3 ra = pose_a.linear(), rb = pose_b.linear();
  const Vec3 ta = pose_a.translation(), tb = pose_b.translation();
  const auto support_a = [&](const Vec3& d) -> Vec3 {
    return ra * a.core_support(ra.transpose() * d) + ta;
  };
  const auto support_b = [&](const Vec3& d) -> Vec3 {
    return rb * b.core_support(rb.transpose() * d) + tb;
  };
  const double rounding = a.rounding() + b.rounding();
  Vec3 start = support_a(Vec3::UnitX()) - support_b(-Vec3::UnitX());
  if (!(start.squaredNorm() > 0.0)) start = ta - tb;
  const detail::GjkResult r =
      detail::gjk_distance(support_a, support_b, start, max_gap + rounding, 0.0);
  if (r.overlap) return -std::numeric_limits<double>::infinity();
  if (r.beyond) return std::max(max_gap, r.distance - rounding);
  return r.distance - rounding;
}

/// `shape_gap` for whichever models `a` and `b` hold.
inline double shape_gap(const AnyShape& a, const Pose& pose_a, const AnyShape& b,
                        const Pose& pose_b,
                        double max_gap = std::numeric_limits<double>::infinity()) noexcept {
  return std::visit(
      [&](const auto& sa, const auto& sb) { return shape_gap(sa, pose_a, sb, pose_b, max_gap); },
      a, b);
}

}  // namespace graspdb
