#pragma once
/// \file
/// Combinatorial checks of a triangle mesh: is it closed, edge-manifold and consistently
/// oriented (so that volume and inertia by the divergence theorem mean something), how many
/// pieces has it, what is its Euler characteristic. Edges are found by sorting packed 64-bit
/// edge keys (a radix sort), not by a map, so a call costs a few linear passes over 3F integers
/// and allocates nothing when a `TopologyScratch` is reused.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/detail/radix_sort.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// The result of `analyze_topology`. Counts only what the triangles reference: a vertex no
/// triangle uses is in neither `vertices`, `components` nor the Euler characteristic.
struct MeshTopology {
  /// Vertices referenced by at least one triangle.
  std::size_t vertices = 0;
  /// Distinct undirected edges (a triangle with a repeated index contributes no edge a-a).
  std::size_t edges = 0;
  std::size_t triangles = 0;
  /// Edges used by exactly one triangle.
  std::size_t boundary_edges = 0;
  /// Edges used by three or more triangles.
  std::size_t non_manifold_edges = 0;
  /// Edges used by exactly two triangles that traverse it in the same direction, i.e. one of
  /// the pair is wound the other way round.
  std::size_t misoriented_edges = 0;
  /// Connected pieces, two triangles being connected when they share a vertex.
  std::size_t components = 0;
  /// Triangles with a repeated vertex index or twice their area at most 1e-12 times the
  /// square of their longest edge (zero area up to rounding).
  std::size_t degenerate_triangles = 0;
  /// V - E + F: 2 per sphere-like piece, 0 per torus-like piece, 2 - 2g for genus g.
  long euler_characteristic = 0;

  /// No boundary edges (and at least one triangle).
  bool closed = false;
  /// No edge used by more than two triangles. Vertex links (bow-ties) are not checked.
  bool manifold = false;
  /// Every edge used by two triangles is traversed in opposite directions by them.
  bool consistently_oriented = false;
  /// Closed, manifold and consistently oriented: the mesh bounds a solid and the divergence
  /// theorem gives its volume (positive when wound counter-clockwise seen from outside).
  bool watertight = false;
};

/// Reusable buffers for `analyze_topology`; keep one per thread to avoid allocation.
struct TopologyScratch {
  std::vector<std::uint64_t> edge_keys;
  std::vector<std::uint64_t> sort_buffer;
  std::vector<std::uint32_t> parent;
  std::vector<std::uint8_t> referenced;
};

namespace detail {

inline std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t v) noexcept {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

inline void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) noexcept {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

inline bool is_degenerate(const TriMesh& mesh, const Triangle& t) noexcept {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Vec3& a = mesh.vertices[t[0]];
  const Vec3& b = mesh.vertices[t[1]];
  const Vec3& c = mesh.vertices[t[2]];
  const double longest =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return (b - a).cross(c - a).norm() <= 1e-12 * longest;
}

}  // namespace detail

/// Analyses the edges, pieces and orientation of `mesh`. Throws `Error` (input "mesh") when a
/// triangle refers to a vertex that does not exist or the mesh has 2^31 vertices or more.
inline MeshTopology analyze_topology(const TriMesh& mesh, TopologyScratch& scratch) {
  const std::size_t vertex_count = mesh.vertices.size();
  if (vertex_count >= (std::size_t{1} << 31)) {
    throw Error("mesh", "",
                "too many vertices for 32-bit edge keys: " + std::to_string(vertex_count));
  }
  MeshTopology result;
  result.triangles = mesh.triangles.size();

  auto& keys = scratch.edge_keys;
  auto& parent = scratch.parent;
  auto& referenced = scratch.referenced;
  keys.clear();
  keys.reserve(3 * mesh.triangles.size());
  parent.resize(vertex_count);
  for (std::uint32_t v = 0; v < vertex_count; ++v) parent[v] = v;
  referenced.assign(vertex_count, 0);

  // Key of a directed edge a -> b: min(a,b) above max(a,b) above one bit saying whether it
  // runs from the larger index to the smaller; each index takes `index_bits`.
  int index_bits = 1;
  while ((std::size_t{1} << index_bits) < vertex_count) ++index_bits;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    for (std::uint32_t v : tri) {
      if (v >= vertex_count) {
        throw Error("mesh", "triangle " + std::to_string(t),
                    "vertex index " + std::to_string(v) + " out of range (" +
                        std::to_string(vertex_count) + " vertices)");
      }
    }
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tri[k];
      const std::uint32_t b = tri[(k + 1) % 3];
      referenced[a] = 1;
      if (a == b) continue;
      const std::uint64_t lo = std::min(a, b);
      const std::uint64_t hi = std::max(a, b);
      keys.push_back((lo << (index_bits + 1)) | (hi << 1) | (a > b ? 1u : 0u));
    }
    detail::unite(parent, tri[0], tri[1]);
    detail::unite(parent, tri[1], tri[2]);
    if (detail::is_degenerate(mesh, tri)) ++result.degenerate_triangles;
  }

  detail::radix_sort(keys, scratch.sort_buffer, 2 * index_bits + 1);
  for (std::size_t i = 0; i < keys.size();) {
    const std::uint64_t edge = keys[i] >> 1;
    std::size_t uses = 0;
    std::size_t reversed = 0;
    for (; i < keys.size() && (keys[i] >> 1) == edge; ++i) {
      ++uses;
      reversed += keys[i] & 1u;
    }
    ++result.edges;
    if (uses == 1) {
      ++result.boundary_edges;
    } else if (uses == 2) {
      if (reversed != 1) ++result.misoriented_edges;
    } else {
      ++result.non_manifold_edges;
    }
  }

  for (std::uint32_t v = 0; v < vertex_count; ++v) {
    if (!referenced[v]) continue;
    ++result.vertices;
    if (detail::find_root(parent, v) == v) ++result.components;
  }
  result.euler_characteristic = static_cast<long>(result.vertices) -
                                static_cast<long>(result.edges) +
                                static_cast<long>(result.triangles);
  result.closed = result.triangles > 0 && result.boundary_edges == 0;
  result.manifold = result.non_manifold_edges == 0;
  result.consistently_oriented = result.misoriented_edges == 0;
  result.watertight = result.closed && result.manifold && result.consistently_oriented;
  return result;
}

/// `analyze_topology` with buffers of its own (allocates).
inline MeshTopology analyze_topology(const TriMesh& mesh) {
  TopologyScratch scratch;
  return analyze_topology(mesh, scratch);
}

}  // namespace graspdb
