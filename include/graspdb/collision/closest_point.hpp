#pragma once
/// \file
/// The point of a mesh's surface nearest to a query point, found nearest-box-first with
/// pruning by the best squared distance so far. Safe from many threads; never allocates.

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "graspdb/collision/detail/point_triangle.hpp"
#include "graspdb/collision/detail/traversal.hpp"
#include "graspdb/geometry/aabb_tree.hpp"

namespace graspdb {

/// A point on a mesh's surface (object frame, metres).
struct SurfacePoint {
  Vec3 point = Vec3::Zero();
  /// Its distance from the query point.
  double distance = 0.0;
  /// The triangle it lies on (index in the source mesh).
  std::uint32_t triangle = 0;
};

/// The surface point nearest to `p`, if it is within `max_distance` metres; nullopt for an
/// empty mesh. Ties (points on shared edges) go to whichever triangle is met first.
inline std::optional<SurfacePoint> closest_point(
    const AabbTree& tree, const Vec3& p,
    double max_distance = std::numeric_limits<double>::infinity()) noexcept {
  if (tree.empty()) return std::nullopt;
  const auto nodes = tree.nodes();
  const auto triangles = tree.triangles();
  double best = max_distance * max_distance;
  std::optional<SurfacePoint> found;
  struct Pending {
    std::uint32_t node;
    double bound;
  };
  detail::TraversalStack<Pending> stack;
  stack.push({0, nodes[0].box.squared_distance(p)});
  while (!stack.empty()) {
    const Pending pending = stack.pop();
    if (pending.bound > best) continue;
    const AabbTree::Node& node = nodes[pending.node];
    if (!node.is_leaf()) {
      const Pending first{node.index, nodes[node.index].box.squared_distance(p)};
      const Pending second{node.index + 1, nodes[node.index + 1].box.squared_distance(p)};
      const bool first_nearer = first.bound <= second.bound;
      const Pending& near = first_nearer ? first : second;
      const Pending& far = first_nearer ? second : first;
      if (far.bound <= best) stack.push(far);
      if (near.bound <= best) stack.push(near);
      continue;
    }
    for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
      const AabbTree::LeafTriangle& t = triangles[i];
      const Vec3 q = detail::closest_point_on_triangle(p, t.a, t.b, t.c);
      const double d = (q - p).squaredNorm();
      if (d < best || (!found && d <= best)) {
        best = d;
        found = SurfacePoint{q, 0.0, t.id};
      }
    }
  }
  if (found) found->distance = std::sqrt(best);
  return found;
}

}  // namespace graspdb
