#pragma once
/// \file
/// Point containment in a closed mesh by ray parity: a point is inside when a ray from it
/// crosses the surface an odd number of times. Three rays in fixed, mutually skew directions
/// vote, so a ray grazing an edge or a vertex (where a crossing may count twice or not at
/// all) cannot decide alone. Meaningful only for closed meshes (MassProperties::watertight);
/// the surface queries (intersects, contacts) cannot see a shape lying wholly inside one.

#include <cstdint>
#include <limits>

#include "graspdb/collision/ray_cast.hpp"
#include "graspdb/geometry/aabb_tree.hpp"

namespace graspdb {

namespace detail {

/// The number of triangles the ray from `origin` along unit `d` crosses.
inline int ray_crossings(const AabbTree& tree, const Vec3& origin, const Vec3& d) noexcept {
  constexpr double unbounded = std::numeric_limits<double>::infinity();
  const Vec3 inverse = d.cwiseInverse();
  const ShearedRay ray(origin, d);
  const auto nodes = tree.nodes();
  const auto triangles = tree.triangles();
  int crossings = 0;
  TraversalStack<std::uint32_t> stack;
  stack.push(0);
  while (!stack.empty()) {
    const AabbTree::Node& node = nodes[stack.pop()];
    if (!std::isfinite(ray_box_entry(origin, inverse, node.box, unbounded))) continue;
    if (!node.is_leaf()) {
      stack.push(node.index + 1);
      stack.push(node.index);
      continue;
    }
    for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
      if (std::isfinite(ray_triangle(ray, triangles[i], unbounded))) ++crossings;
    }
  }
  return crossings;
}

}  // namespace detail

/// True when `point` lies inside the closed mesh of `tree` (object frame). Points outside
/// the mesh's bounding box are outside at once. Safe from many threads.
inline bool contains(const AabbTree& tree, const Vec3& point) noexcept {
  if (tree.empty() || !tree.bounds().contains(point)) return false;
  static const Vec3 directions[3] = {Vec3(0.5773502691896258, 0.5773502691896258, 0.5773502691896258),
                                     Vec3(-0.7071067811865476, 0.0, 0.7071067811865476),
                                     Vec3(0.2672612419124244, -0.8017837257372732, 0.5345224838248488)};
  int odd = 0;
  for (const Vec3& d : directions) odd += detail::ray_crossings(tree, point, d) & 1;
  return odd >= 2;
}

}  // namespace graspdb
