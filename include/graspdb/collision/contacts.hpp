#pragma once
/// \file
/// The contact search: every triangle within a distance threshold of a convex shape, with
/// the nearest points, the inward normal and the signed gap. Gaps come from the toolkit's
/// own GJK distance between the shape's core and the triangle minus the core's rounding
/// (exact for spheres and capsules; libccd has no distance query), and from libccd's MPR
/// penetration depth when the cores themselves overlap. Zero-area triangles have no normal
/// and are skipped: their points lie on the edges of their neighbours.

#include <cmath>
#include <string>
#include <vector>

#include "graspdb/collision/detail/shape_triangle.hpp"
#include "graspdb/collision/detail/traversal.hpp"
#include "graspdb/collision/mesh_contact.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/geometry/aabb_tree.hpp"
#include "graspdb/geometry/convex_shapes.hpp"

namespace graspdb {

/// Replaces the contents of `out` by one contact per triangle whose signed gap to `shape`
/// (margin included) at `pose` is at most `threshold` metres, in tree order. Reuse `out`
/// across calls: it allocates only when it must grow. Throws `Error` unless the threshold
/// is finite and non-negative. Safe from many threads on one tree (each with its own `out`).
template <ConvexShape S>
void find_contacts(const AabbTree& tree, const S& shape, const Pose& pose, double threshold,
                   std::vector<MeshContact>& out) {
  if (!(std::isfinite(threshold) && threshold >= 0.0)) {
    throw Error("find_contacts", "threshold",
                "must be finite and non-negative, got " + std::to_string(threshold));
  }
  out.clear();
  if (tree.empty()) return;
  const Aabb box = world_bounds(shape, pose).inflated(threshold);
  const detail::LocalFrame frame(pose);
  const detail::OrientedBox oriented(frame.rt, frame.offset, shape.local_bounds());
  const auto nodes = tree.nodes();
  const auto triangles = tree.triangles();
  detail::TraversalStack<std::uint32_t> stack;
  stack.push(0);
  while (!stack.empty()) {
    const AabbTree::Node& node = nodes[stack.pop()];
    if (!node.box.overlaps(box) || oriented.misses(node.box, threshold)) continue;
    if (!node.is_leaf()) {
      stack.push(node.index + 1);
      stack.push(node.index);
      continue;
    }
    for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
      const AabbTree::LeafTriangle& t = triangles[i];
      if (t.normal.isZero(0.0) || detail::triangle_misses_box(t, box)) continue;
      detail::TriangleGap gap;
      if (!detail::shape_triangle_gap(shape, detail::triangle_to_local(frame, t), threshold, gap)) {
        continue;
      }
      out.push_back({pose * gap.object_point, pose * gap.shape_point, -t.normal, gap.gap, t.id});
    }
  }
}

/// `find_contacts` for whichever model `shape` holds.
inline void find_contacts(const AabbTree& tree, const AnyShape& shape, const Pose& pose,
                          double threshold, std::vector<MeshContact>& out) {
  std::visit([&](const auto& s) { find_contacts(tree, s, pose, threshold, out); }, shape);
}

}  // namespace graspdb
