#pragma once
/// \file
/// Streams a polygon's vertex indices into triangles as a fan from its first vertex:
/// (v0, v1, v2), (v0, v2, v3), ... A fan keeps the polygon's orientation and is exact for
/// convex polygons, which is what mesh files hold in practice; it needs no scratch storage.

#include <cstdint>
#include <vector>

#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::detail {

class PolygonFan {
 public:
  /// Starts a polygon whose triangles are appended to `triangles`.
  explicit PolygonFan(std::vector<Triangle>& triangles) noexcept : triangles_(triangles) {}

  /// Adds the polygon's next vertex; from the third on, each one closes a triangle.
  void add(std::uint32_t vertex) {
    if (count_ >= 2) {
      triangles_.push_back({first_, previous_, vertex});
    } else if (count_ == 0) {
      first_ = vertex;
    }
    previous_ = vertex;
    ++count_;
  }

  /// The number of vertices added so far.
  std::uint64_t size() const noexcept { return count_; }

 private:
  std::vector<Triangle>& triangles_;
  std::uint32_t first_ = 0;
  std::uint32_t previous_ = 0;
  std::uint64_t count_ = 0;
};

}  // namespace graspdb::detail
