#pragma once
/// \file
/// Culling by the shape's own bounding box, in its local frame, where that box is tight:
/// a separating axis test of a triangle against it (Akenine-Möller, "Fast 3D triangle-box
/// overlap testing", 2001: the box's three axes, the triangle's normal, and the nine cross
/// products of their edges), and a distance bound between a tree node and it. World boxes
/// of rotated shapes are loose; these tests discard what the world box lets through.

#include <algorithm>
#include <cmath>

#include "graspdb/core/types.hpp"
#include "graspdb/geometry/aabb.hpp"

namespace graspdb::detail {

/// True when a separating axis proves triangle a b c (local frame) disjoint from `box`.
inline bool triangle_box_separated(const Vec3& a, const Vec3& b, const Vec3& c,
                                   const Aabb& box) noexcept {
  for (int k = 0; k < 3; ++k) {
    if (std::min({a[k], b[k], c[k]}) > box.hi[k]) return true;
    if (std::max({a[k], b[k], c[k]}) < box.lo[k]) return true;
  }
  const Vec3 center = box.center();
  const Vec3 half = 0.5 * box.size();
  const Vec3 v0 = a - center, v1 = b - center, v2 = c - center;
  const Vec3 e0 = v1 - v0, e1 = v2 - v1, e2 = v0 - v2;
  const Vec3 n = e0.cross(e1);
  if (std::abs(n.dot(v0)) > half.dot(n.cwiseAbs())) return true;
  for (const Vec3& e : {e0, e1, e2}) {
    for (int k = 0; k < 3; ++k) {
      // Axis e x unit_k.
      Vec3 axis = Vec3::Zero();
      axis[(k + 1) % 3] = e[(k + 2) % 3];
      axis[(k + 2) % 3] = -e[(k + 1) % 3];
      const double p0 = axis.dot(v0), p1 = axis.dot(v1), p2 = axis.dot(v2);
      const double r = half.dot(axis.cwiseAbs());
      if (std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r) return true;
    }
  }
  return false;
}

/// A shape's local box seen from the object frame, to bound distances to tree nodes.
struct OrientedBox {
  Mat3 rt;      // object -> local rotation
  Mat3 abs_rt;  // its entrywise absolute value
  Vec3 offset;  // local = rt * p + offset
  Aabb local;   // the shape's local bounds

  OrientedBox(const Mat3& rotation_to_local, const Vec3& local_offset, const Aabb& bounds) noexcept
      : rt(rotation_to_local), abs_rt(rotation_to_local.cwiseAbs()), offset(local_offset),
        local(bounds) {}

  /// A lower bound of the distance from `node` (object frame) to the local box: the node
  /// lies in its own box along the local axes, whose gap to the local box is measured.
  double gap(const Aabb& node) const noexcept {
    const Vec3 c = rt * node.center() + offset;
    const Vec3 r = abs_rt * (0.5 * node.size());
    return (c - r - local.hi).cwiseMax(local.lo - c - r).cwiseMax(0.0).norm();
  }

  /// True when `node` is disjoint from the local box grown by `reach`.
  bool misses(const Aabb& node, double reach) const noexcept {
    const Vec3 c = rt * node.center() + offset;
    const Vec3 r = abs_rt * (0.5 * node.size()) + Vec3::Constant(reach);
    return ((c - r).array() > local.hi.array()).any() ||
           ((c + r).array() < local.lo.array()).any();
  }
};

}  // namespace graspdb::detail
