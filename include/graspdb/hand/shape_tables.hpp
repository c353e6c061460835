#pragma once
/// \file
/// Link shapes as a hand's tables write them: a box, cylinder, sphere or convex hull placed at
/// a URDF-like `Origin` in its link's frame (metres, radians). Generated hand policies
/// (`graspdb hand-policy`) list their links' collision geometry with these; hand-written
/// policies may too.

#include <array>
#include <span>
#include <vector>

#include "graspdb/collision/shape_set.hpp"
#include "graspdb/geometry/convex_shapes.hpp"
#include "graspdb/hand/placement.hpp"

namespace graspdb {

/// A box of `half_extents` (m) centred at `origin`, its edges along the origin's axes.
inline PlacedShape box_at(const std::array<double, 3>& half_extents, const Origin& origin = {}) {
  return {Box(to_vec3(half_extents)), origin_pose(origin)};
}

/// A cylinder about the z axis of `origin`, centred on it.
inline PlacedShape cylinder_at(double radius, double half_height, const Origin& origin = {}) {
  return {Cylinder(radius, half_height), origin_pose(origin)};
}

/// A sphere centred at `origin`.
inline PlacedShape sphere_at(double radius, const Origin& origin = {}) {
  return {Sphere(radius), origin_pose(origin)};
}

/// The convex hull of `points` (m, in the frame of `origin`).
inline PlacedShape hull_at(std::span<const std::array<double, 3>> points, const Origin& origin = {}) {
  std::vector<Vec3> vertices;
  vertices.reserve(points.size());
  for (const std::array<double, 3>& p : points) vertices.push_back(to_vec3(p));
  return {ConvexPolytope(vertices), origin_pose(origin)};
}

}  // namespace graspdb
