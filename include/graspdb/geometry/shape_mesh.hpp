#pragma once
/// \file
/// Convex shapes as triangle meshes, for pictures and exports (a hand's links drawn beside the
/// object). `shape_mesh(shape)` is the convex hull of the shape's farthest points along an even,
/// fixed spread of directions, the vertices of an icosphere. So the mesh is inscribed in the
/// shape: every vertex lies on the shape's surface (margin included); corners whose normal cone
/// holds one of the directions (every corner of a box) are exact, rounded parts are faceted.
/// Metres, in the shape's own frame; triangles counter-clockwise seen from outside.

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/convex_shapes.hpp"
#include "graspdb/geometry/detail/convex_hull.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// The mesh of `shape` (see the file comment) from the 10 * 4^s + 2 directions of an icosphere
/// of `subdivisions` s in [0, 5]. When rounding spoils the hull at s, it is built from fewer
/// directions. Throws `Error` when the shape is flat (its surface points span no volume).
template <ConvexShape S>
TriMesh shape_mesh(const S& shape, int subdivisions = 2) {
  detail::require_count("shape_mesh", "subdivisions", subdivisions, 0, 5);
  const double rounding = detail::shape_rounding(shape);
  for (int s = subdivisions; s >= 0; --s) {
    const TriMesh directions = make_icosphere(1.0, s);
    std::vector<Vec3> points;
    points.reserve(directions.vertices.size());
    std::uint32_t hint = ~std::uint32_t{0};
    for (const Vec3& d : directions.vertices) {
      points.push_back(detail::shape_core_support(shape, d, hint) + rounding * d);
    }
    const std::optional<std::vector<detail::HullFace>> faces = detail::hull_faces(points);
    if (!faces) continue;
    TriMesh mesh;
    std::vector<std::int64_t> index(points.size(), -1);
    for (const detail::HullFace& face : *faces) {
      if (!face.alive) continue;
      Triangle t{};
      for (std::size_t k = 0; k < 3; ++k) {
        std::int64_t& at = index[face.v[k]];
        if (at < 0) {
          at = static_cast<std::int64_t>(mesh.vertices.size());
          mesh.vertices.push_back(points[face.v[k]]);
        }
        t[k] = static_cast<std::uint32_t>(at);
      }
      mesh.triangles.push_back(t);
    }
    return mesh;
  }
  throw Error("shape_mesh", "shape", "is flat: its surface points span no volume");
}

/// `shape_mesh` of whichever model `shape` holds.
inline TriMesh shape_mesh(const AnyShape& shape, int subdivisions = 2) {
  return std::visit([&](const auto& s) { return shape_mesh(s, subdivisions); }, shape);
}

}  // namespace graspdb
