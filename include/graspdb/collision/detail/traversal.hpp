#pragma once
/// \file
/// The fixed-size stack of a depth-first tree traversal: no allocation, and bounded because
/// the builder caps the depth.

#include <array>

#include "graspdb/geometry/aabb_tree.hpp"

namespace graspdb::detail {

/// Holds pending nodes (or node-bound pairs). A depth-first walk that pushes both children
/// of each node popped never holds more than depth + 2 entries.
template <class T>
class TraversalStack {
 public:
  void push(const T& item) noexcept { items_[static_cast<std::size_t>(size_++)] = item; }
  T pop() noexcept { return items_[static_cast<std::size_t>(--size_)]; }
  bool empty() const noexcept { return size_ == 0; }

 private:
  std::array<T, 2 * AabbTree::max_depth + 4> items_;
  int size_ = 0;
};

}  // namespace graspdb::detail
