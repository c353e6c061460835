#pragma once
/// \file
/// The distance from a convex shape to a mesh: the triangle with the smallest signed gap,
/// found nearest-box-first with pruning by the best gap so far. Gaps as in the contact
/// search (contacts.hpp); zero-area triangles take part, with a zero normal.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "graspdb/collision/detail/shape_triangle.hpp"
#include "graspdb/collision/detail/traversal.hpp"
#include "graspdb/collision/mesh_contact.hpp"
#include "graspdb/geometry/aabb_tree.hpp"
#include "graspdb/geometry/convex_shapes.hpp"

namespace graspdb {

namespace detail {

/// The nearest triangle with a gap of at most `max_distance`; returns as soon as a gap of
/// at most `good_enough` is found.
/// With `relative` < 1, nodes and triangles that cannot bring the gap below `relative` times
/// the best so far are skipped: the result's gap g is then only known to satisfy
/// relative * g <= true gap <= g, which is all conservative advancement needs, and much
/// cheaper when a large shape lies along a finely tessellated surface.
template <ConvexShape S>
std::optional<MeshContact> nearest_triangle(const AabbTree& tree, const S& shape,
                                            const Pose& pose, double max_distance,
                                            double good_enough, double relative = 1.0) noexcept {
  if (tree.empty()) return std::nullopt;
  const Aabb box = world_bounds(shape, pose);
  const LocalFrame frame(pose);
  const OrientedBox oriented(frame.rt, frame.offset, shape.local_bounds());
  // A lower bound of the gap to anything in a node: its distance to either box.
  const auto bound = [&](const Aabb& node) {
    return std::max(std::sqrt(node.squared_distance(box)), oriented.gap(node));
  };
  const auto nodes = tree.nodes();
  const auto triangles = tree.triangles();
  double best = max_distance;
  const AabbTree::LeafTriangle* best_triangle = nullptr;
  TriangleGap best_gap;
  struct Pending {
    std::uint32_t node;
    double bound;
  };
  TraversalStack<Pending> stack;
  stack.push({0, bound(nodes[0].box)});
  while (!stack.empty()) {
    const Pending p = stack.pop();
    if (p.bound > relative * std::max(best, 0.0)) continue;
    const AabbTree::Node& node = nodes[p.node];
    if (!node.is_leaf()) {
      const double near = bound(nodes[node.index].box);
      const double far = bound(nodes[node.index + 1].box);
      const Pending first{node.index, near}, second{node.index + 1, far};
      // Push the farther child first so the nearer one is explored first.
      const double reach = relative * std::max(best, 0.0);
      if (near <= far) {
        if (far <= reach) stack.push(second);
        if (near <= reach) stack.push(first);
      } else {
        if (near <= reach) stack.push(first);
        if (far <= reach) stack.push(second);
      }
      continue;
    }
    for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
      const AabbTree::LeafTriangle& t = triangles[i];
      const double reach = relative * std::max(best, 0.0);
      if (triangle_box_squared_distance(t, box) > reach * reach) continue;
      TriangleGap gap;
      const double wanted = best > 0.0 ? relative * best : best;
      if (!shape_triangle_gap(shape, triangle_to_local(frame, t), wanted, gap)) continue;
      if (best_triangle != nullptr && !(gap.gap < wanted)) continue;
      best = gap.gap;
      best_gap = gap;
      best_triangle = &t;
      if (best <= good_enough) break;
    }
    if (best_triangle != nullptr && best <= good_enough) break;
  }
  if (best_triangle == nullptr) return std::nullopt;
  return MeshContact{pose * best_gap.object_point, pose * best_gap.shape_point,
                     -best_triangle->normal, best_gap.gap, best_triangle->id};
}

}  // namespace detail

/// The triangle nearest to `shape` (margin included) at `pose`, if its signed gap is at most
/// `max_distance` metres; a smaller bound makes the query cheaper. Safe from many threads.
template <ConvexShape S>
std::optional<MeshContact> shape_distance(
    const AabbTree& tree, const S& shape, const Pose& pose,
    double max_distance = std::numeric_limits<double>::infinity()) noexcept {
  return detail::nearest_triangle(tree, shape, pose, max_distance,
                                  -std::numeric_limits<double>::infinity());
}

/// A lower bound on the gap between `shape` at `pose` and the mesh, at least `relative`
/// (in (0, 1]) times the true gap when that is at most `max_distance`, else at least
/// `relative * max_distance`; negative only when they overlap. Cheaper than the exact
/// distance by skipping whatever cannot lower the answer by more than the factor: the query
/// conservative advancement needs.
template <ConvexShape S>
double shape_distance_lower_bound(const AabbTree& tree, const S& shape, const Pose& pose,
                                  double max_distance, double relative) noexcept {
  const auto found = detail::nearest_triangle(tree, shape, pose, max_distance,
                                              -std::numeric_limits<double>::infinity(), relative);
  const double gap = found ? found->distance : max_distance;
  return gap > 0.0 ? relative * gap : gap;
}

/// `shape_distance_lower_bound` for whichever model `shape` holds.
inline double shape_distance_lower_bound(const AabbTree& tree, const AnyShape& shape,
                                         const Pose& pose, double max_distance,
                                         double relative) noexcept {
  return std::visit(
      [&](const auto& s) { return shape_distance_lower_bound(tree, s, pose, max_distance, relative); },
      shape);
}

/// `shape_distance` for whichever model `shape` holds.
inline std::optional<MeshContact> shape_distance(
    const AabbTree& tree, const AnyShape& shape, const Pose& pose,
    double max_distance = std::numeric_limits<double>::infinity()) noexcept {
  return std::visit([&](const auto& s) { return shape_distance(tree, s, pose, max_distance); },
                    shape);
}

}  // namespace graspdb
