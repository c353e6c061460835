#pragma once
/// \file
/// Axis-aligned bounding boxes: the bounds of convex shapes and the nodes of the AABB tree.

#include <algorithm>
#include <limits>

#include "graspdb/core/types.hpp"

namespace graspdb {

/// The box [lo, hi] in some frame (metres). A default-constructed box is empty (lo = +inf,
/// hi = -inf), so extending it by a first point yields that point.
struct Aabb {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());

  /// True when the box holds no point (lo > hi along some axis).
  bool is_empty() const noexcept { return (lo.array() > hi.array()).any(); }

  /// Grows the box to contain point `p`.
  void extend(const Vec3& p) noexcept {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }

  /// Grows the box to contain box `b`.
  void extend(const Aabb& b) noexcept {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }

  /// The box grown by `d` metres on every side.
  Aabb inflated(double d) const noexcept {
    return {lo - Vec3::Constant(d), hi + Vec3::Constant(d)};
  }

  Vec3 center() const noexcept { return 0.5 * (lo + hi); }
  /// Edge lengths (hi - lo).
  Vec3 size() const noexcept { return hi - lo; }

  /// Half the surface area, the cost measure of the surface area heuristic; 0 when empty.
  double half_area() const noexcept {
    if (is_empty()) return 0.0;
    const Vec3 e = size();
    return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
  }

  /// True when the closed boxes share a point.
  bool overlaps(const Aabb& b) const noexcept {
    return lo.x() <= b.hi.x() && b.lo.x() <= hi.x() && lo.y() <= b.hi.y() &&
           b.lo.y() <= hi.y() && lo.z() <= b.hi.z() && b.lo.z() <= hi.z();
  }

  /// True when `p` lies in the closed box.
  bool contains(const Vec3& p) const noexcept {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }

  /// Squared distance from `p` to the box (0 inside).
  double squared_distance(const Vec3& p) const noexcept {
    const Vec3 d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
    return d.squaredNorm();
  }

  /// Squared distance between the boxes (0 when they overlap).
  double squared_distance(const Aabb& b) const noexcept {
    const Vec3 d = (lo - b.hi).cwiseMax(b.lo - hi).cwiseMax(0.0);
    return d.squaredNorm();
  }
};

}  // namespace graspdb
