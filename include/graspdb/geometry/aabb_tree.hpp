#pragma once
/// \file
/// A bounding volume hierarchy of axis-aligned boxes over a mesh's triangles, built once per
/// object and queried by the collision layer (`graspdb/collision/*.hpp`). Nodes live in one
/// flat array, children side by side; triangle corners are copied into leaf order, so a
/// traversal reads memory front to back. The tree is immutable after construction: queries
/// on a const tree are safe from any number of threads.

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/aabb.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// How the tree is built: binned surface area heuristic (SAH) over all three axes.
struct AabbTreeOptions {
  /// A node with at most this many triangles becomes a leaf.
  std::uint32_t max_leaf_size = 4;
  /// Centroid bins per axis for the SAH sweep.
  int bins = 16;
};

/// The tree. `nodes()[0]` is the root (absent for an empty mesh).
class AabbTree {
 public:
  /// The deepest level the builder creates; traversals keep a stack of this size.
  static constexpr int max_depth = 60;

  /// A node: its box and either two children (`count == 0`: children `index` and
  /// `index + 1`) or a leaf's `count` triangles starting at `triangles()[index]`.
  struct Node {
    Aabb box;
    std::uint32_t index = 0;
    std::uint32_t count = 0;
    bool is_leaf() const noexcept { return count != 0; }
  };

  /// A triangle in leaf order: corners (object frame), unit outward normal (zero for a
  /// zero-area triangle) and its index in the source mesh.
  struct LeafTriangle {
    Vec3 a, b, c;
    Vec3 normal;
    std::uint32_t id;
  };

  /// The tree of an empty mesh.
  AabbTree() = default;

  /// Builds the tree of `mesh`. Throws `Error` naming `input` when the mesh has a non-finite
  /// vertex, an index out of range, or more than 2^32 - 1 triangles.
  explicit AabbTree(const TriMesh& mesh, const std::string& input = "mesh",
                    const AabbTreeOptions& options = {});

  std::span<const Node> nodes() const noexcept { return nodes_; }
  std::span<const LeafTriangle> triangles() const noexcept { return triangles_; }
  bool empty() const noexcept { return triangles_.empty(); }
  /// The number of triangles.
  std::size_t size() const noexcept { return triangles_.size(); }
  /// The box of the whole mesh (empty for an empty mesh).
  Aabb bounds() const noexcept { return nodes_.empty() ? Aabb{} : nodes_[0].box; }
  /// Levels below the root of the deepest leaf.
  int depth() const noexcept { return depth_; }

 private:
  std::vector<Node> nodes_;
  std::vector<LeafTriangle> triangles_;
  int depth_ = 0;
};

}  // namespace graspdb

#include "graspdb/geometry/detail/aabb_tree_build.hpp"
