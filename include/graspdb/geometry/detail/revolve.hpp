#pragma once
/// \file
/// Surfaces of revolution about the z axis, the common shape of the cylinder, cone and capsule
/// primitives.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>

#include "graspdb/core/types.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::detail {

/// One point of a meridian: distance from the z axis and height, in metres.
struct ProfilePoint {
  double radius;
  double z;
};

/// Revolves a meridian about the z axis into a closed mesh. The profile runs from the south
/// pole to the north pole: its first and last points lie on the axis (radius 0) and become
/// single vertices; every point between has radius > 0 and becomes a ring of `segments`
/// vertices at angles 2 pi k / segments. Consecutive rings are joined by quads split into two
/// triangles and the poles are fanned, wound so that the normal points away from the solid
/// (the meridian has the solid on its left when seen with z up and the radius to the right).
inline TriMesh revolve(std::span<const ProfilePoint> profile, int segments) {
  const auto rings = static_cast<std::uint32_t>(profile.size() - 2);
  const auto n = static_cast<std::uint32_t>(segments);
  TriMesh mesh;
  mesh.vertices.reserve(rings * n + 2);
  mesh.triangles.reserve(2 * n * rings);

  mesh.vertices.emplace_back(0.0, 0.0, profile.front().z);
  for (std::uint32_t r = 0; r < rings; ++r) {
    const ProfilePoint& p = profile[r + 1];
    for (std::uint32_t k = 0; k < n; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / n;
      mesh.vertices.emplace_back(p.radius * std::cos(angle), p.radius * std::sin(angle), p.z);
    }
  }
  mesh.vertices.emplace_back(0.0, 0.0, profile.back().z);

  const std::uint32_t south = 0;
  const std::uint32_t north = rings * n + 1;
  const auto ring_vertex = [n](std::uint32_t ring, std::uint32_t k) {
    return 1 + ring * n + k % n;
  };
  for (std::uint32_t k = 0; k < n; ++k) {
    mesh.triangles.push_back({south, ring_vertex(0, k + 1), ring_vertex(0, k)});
  }
  for (std::uint32_t r = 0; r + 1 < rings; ++r) {
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t a = ring_vertex(r, k);
      const std::uint32_t b = ring_vertex(r, k + 1);
      const std::uint32_t c = ring_vertex(r + 1, k + 1);
      const std::uint32_t d = ring_vertex(r + 1, k);
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
    }
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    mesh.triangles.push_back({north, ring_vertex(rings - 1, k), ring_vertex(rings - 1, k + 1)});
  }
  return mesh;
}

}  // namespace graspdb::detail
