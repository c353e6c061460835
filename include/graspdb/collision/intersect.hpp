#pragma once
/// \file
/// Does a convex shape at a pose touch a mesh's surface? The tree culls with the shape's
/// tight world box and its own box in its frame, each surviving triangle's box is checked
/// against the world box and the triangle against the local box (separating axes), then
/// the chosen narrowphase decides. Only the surface counts: a shape wholly inside a closed mesh
/// does not touch it (motion queries start outside and stop at the surface, so they never get
/// there). Safe to call from many threads on one tree; never allocates.

#include "graspdb/collision/detail/shape_triangle.hpp"
#include "graspdb/collision/detail/traversal.hpp"
#include "graspdb/collision/narrowphase.hpp"
#include "graspdb/geometry/aabb_tree.hpp"
#include "graspdb/geometry/convex_shapes.hpp"

namespace graspdb {

/// True when `shape` (margin included) placed at `pose` in the mesh frame shares a point
/// with some triangle of the tree's mesh. False for an empty mesh.
template <ConvexShape S>
bool intersects(const AabbTree& tree, const S& shape, const Pose& pose,
                Narrowphase method = Narrowphase::gjk) noexcept {
  if (tree.empty()) return false;
  const Aabb box = world_bounds(shape, pose);
  const detail::LocalFrame frame(pose);
  const detail::OrientedBox oriented(frame.rt, frame.offset, shape.local_bounds());
  const auto nodes = tree.nodes();
  const auto triangles = tree.triangles();
  detail::TraversalStack<std::uint32_t> stack;
  stack.push(0);
  while (!stack.empty()) {
    const AabbTree::Node& node = nodes[stack.pop()];
    if (!node.box.overlaps(box) || oriented.misses(node.box, 0.0)) continue;
    if (!node.is_leaf()) {
      stack.push(node.index + 1);
      stack.push(node.index);
      continue;
    }
    for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
      const AabbTree::LeafTriangle& t = triangles[i];
      if (detail::triangle_misses_box(t, box)) continue;
      if (detail::shape_touches_triangle(shape, detail::triangle_to_local(frame, t), method))
        return true;
    }
  }
  return false;
}

/// `intersects` for whichever model `shape` holds.
inline bool intersects(const AabbTree& tree, const AnyShape& shape, const Pose& pose,
                       Narrowphase method = Narrowphase::gjk) noexcept {
  return std::visit([&](const auto& s) { return intersects(tree, s, pose, method); }, shape);
}

}  // namespace graspdb
