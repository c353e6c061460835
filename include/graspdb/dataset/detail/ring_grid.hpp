#pragma once
/// \file
/// Triangles for meshes laid out as two poles joined by rings of equally many vertices (the
/// topology of a sphere): the superquadric, the bent tube and the mug share it.

#include <cstdint>

#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::detail {

/// Vertex layout of a ring grid inside a mesh: `south`, then `rings` rings of `segments`
/// vertices stored ring after ring from `first`, then `north`.
struct RingGrid {
  std::uint32_t south;
  std::uint32_t first;
  std::uint32_t rings;
  std::uint32_t segments;
  std::uint32_t north;

  /// Vertex `k` (taken modulo `segments`) of ring `ring`.
  std::uint32_t vertex(std::uint32_t ring, std::uint32_t k) const noexcept {
    return first + ring * segments + k % segments;
  }
};

/// Appends the triangles of `grid` to `mesh`: a fan at each pole and two triangles per quad
/// between consecutive rings. Wound counter-clockwise seen from outside when the rings run
/// from south to north and each ring turns counter-clockwise about the south-to-north
/// direction (right-hand rule). `skip_quad(band, k)` may drop the quad between rings `band`
/// and `band + 1` from vertex `k` to `k + 1` (to cut a hole the caller stitches a tube to).
template <class SkipQuad>
void append_ring_grid(TriMesh& mesh, const RingGrid& grid, SkipQuad skip_quad) {
  const std::uint32_t n = grid.segments;
  for (std::uint32_t k = 0; k < n; ++k) {
    mesh.triangles.push_back({grid.south, grid.vertex(0, k + 1), grid.vertex(0, k)});
  }
  for (std::uint32_t r = 0; r + 1 < grid.rings; ++r) {
    for (std::uint32_t k = 0; k < n; ++k) {
      if (skip_quad(r, k)) continue;
      const std::uint32_t a = grid.vertex(r, k);
      const std::uint32_t b = grid.vertex(r, k + 1);
      const std::uint32_t c = grid.vertex(r + 1, k + 1);
      const std::uint32_t d = grid.vertex(r + 1, k);
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
    }
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    mesh.triangles.push_back(
        {grid.north, grid.vertex(grid.rings - 1, k), grid.vertex(grid.rings - 1, k + 1)});
  }
}

/// `append_ring_grid` without holes.
inline void append_ring_grid(TriMesh& mesh, const RingGrid& grid) {
  append_ring_grid(mesh, grid, [](std::uint32_t, std::uint32_t) { return false; });
}

}  // namespace graspdb::detail
