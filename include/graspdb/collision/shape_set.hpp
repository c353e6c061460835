#pragma once
/// \file
/// A set of convex shapes moving together: a hand's palm pieces and finger links. Each shape
/// is an `AnyShape` (a variant, see convex_shapes.hpp) placed in the set's frame, so a set
/// is a plain contiguous array and each query dispatches once per shape.

#include <cstddef>
#include <optional>
#include <span>

#include "graspdb/collision/intersect.hpp"
#include "graspdb/geometry/aabb_tree.hpp"
#include "graspdb/geometry/convex_shapes.hpp"

namespace graspdb {

/// One shape of a set and its placement: `offset` maps the shape's frame into the set's.
struct PlacedShape {
  AnyShape shape;
  Pose offset = Pose::Identity();
};

/// The index of the first shape of `shapes` that touches the mesh when the set's frame is
/// at `pose` (object frame); nullopt when none does.
inline std::optional<std::size_t> first_intersecting(
    const AabbTree& tree, std::span<const PlacedShape> shapes, const Pose& pose,
    Narrowphase method = Narrowphase::gjk) noexcept {
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (intersects(tree, shapes[i].shape, pose * shapes[i].offset, method)) return i;
  }
  return std::nullopt;
}

}  // namespace graspdb
