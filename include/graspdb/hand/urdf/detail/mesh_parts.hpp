#pragma once
/// \file
/// The separate bodies of a collision mesh: its triangles grouped into connected parts, where
/// triangles are connected through shared corners (corners at the same coordinates count as
/// shared, so a mesh split along seams stays one part). One OBJ may hold several bodies (the
/// BH8-280's palm mesh holds the palm and the thumb's hinge): each becomes its own hull.

#include <array>
#include <cstddef>
#include <map>
#include <numeric>
#include <vector>

#include "graspdb/core/types.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::detail {

/// The vertices of each connected part of `mesh`, parts in the order of their first triangle;
/// all the vertices as one part when the mesh has no triangles.
inline std::vector<std::vector<Vec3>> mesh_part_vertices(const TriMesh& mesh) {
  if (mesh.triangles.empty()) return {mesh.vertices};
  // Weld equal coordinates: every vertex to the first vertex at its position.
  std::map<std::array<double, 3>, std::size_t> first_at;
  std::vector<std::size_t> welded(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3& p = mesh.vertices[v];
    welded[v] = first_at.try_emplace({p.x(), p.y(), p.z()}, v).first->second;
  }
  std::vector<std::size_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto root = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const Triangle& t : mesh.triangles) {
    const std::size_t a = root(welded[t[0]]);
    for (int k = 1; k < 3; ++k) parent[root(welded[t[static_cast<std::size_t>(k)]])] = a;
  }
  std::map<std::size_t, std::size_t> part_of_root;
  std::vector<std::vector<Vec3>> parts;
  std::vector<bool> taken(mesh.vertices.size(), false);
  for (const Triangle& t : mesh.triangles) {
    const std::size_t r = root(welded[t[0]]);
    const auto [at, added] = part_of_root.try_emplace(r, parts.size());
    if (added) parts.emplace_back();
    for (const auto v : t) {
      if (taken[welded[v]]) continue;
      taken[welded[v]] = true;
      parts[at->second].push_back(mesh.vertices[welded[v]]);
    }
  }
  return parts;
}

}  // namespace graspdb::detail
