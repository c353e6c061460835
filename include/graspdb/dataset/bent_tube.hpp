#pragma once
/// \file
/// A tube about a circular arc, closed at both ends: the bent cylinder of a banana, a
/// croissant, a curved handle. Closed, watertight, wound counter-clockwise seen from outside.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/dataset/detail/ring_grid.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// A tube whose centreline is the arc of radius `bend_radius` about the z axis in the z = 0
/// plane, from angle -bend_angle/2 to +bend_angle/2 (so it bulges towards +x), and whose
/// circular cross-section has radius r(u) = tube_radius (1 - |u|^p)^(1/2) at the arc position
/// u in [-1, 1], p = `bluntness`: p = 2 gives a bent ellipsoid (rounded tips like a spindle),
/// larger p a bent cylinder with rounded ends. The ends are single pole vertices on the arc;
/// the `rings` - 1 rings of `segments` vertices sit at u = -cos(pi r / rings), closer together
/// near the tips where the radius changes fastest. Every ring lies in a plane through the z
/// axis and the tube is thinner than the bend, so the surface never intersects itself.
/// (rings - 1) segments + 2 vertices, 2 (rings - 1) segments triangles. Throws `Error` unless
/// 0 < tube_radius < bend_radius, 0 < bend_angle <= pi, 2 <= bluntness <= 64,
/// 3 <= segments <= 16384 and 2 <= rings <= 4096.
inline TriMesh make_bent_tube(double bend_radius, double bend_angle, double tube_radius,
                              double bluntness, int segments, int rings) {
  const char* const name = "make_bent_tube";
  detail::require_positive(name, "bend_radius", bend_radius);
  detail::require_positive(name, "tube_radius", tube_radius);
  if (!(tube_radius < bend_radius)) {
    throw Error(name, "tube_radius",
                "must be smaller than bend_radius (" + std::to_string(bend_radius) + "), got " +
                    std::to_string(tube_radius));
  }
  if (!(bend_angle > 0.0 && bend_angle <= std::numbers::pi)) {
    throw Error(name, "bend_angle", "must be in (0, pi], got " + std::to_string(bend_angle));
  }
  if (!(bluntness >= 2.0 && bluntness <= 64.0)) {
    throw Error(name, "bluntness", "must be in [2, 64], got " + std::to_string(bluntness));
  }
  detail::require_count(name, "segments", segments, 3, detail::max_segments);
  detail::require_count(name, "rings", rings, 2, 4096);
  const auto n = static_cast<std::uint32_t>(segments);
  const auto inner = static_cast<std::uint32_t>(rings - 1);
  const auto centre = [&](double u) {
    const double theta = 0.5 * bend_angle * u;
    return Vec3(bend_radius * std::cos(theta), bend_radius * std::sin(theta), 0.0);
  };
  TriMesh mesh;
  mesh.vertices.reserve(inner * n + 2);
  mesh.vertices.push_back(centre(-1.0));
  for (std::uint32_t r = 1; r <= inner; ++r) {
    const double u = -std::cos(std::numbers::pi * r / rings);
    const double radius =
        tube_radius * std::sqrt(std::max(0.0, 1.0 - std::pow(std::abs(u), bluntness)));
    const double theta = 0.5 * bend_angle * u;
    const Vec3 c = centre(u);
    const Vec3 outward(std::cos(theta), std::sin(theta), 0.0);
    // (z, outward) turns counter-clockwise about the arc's tangent: z x outward = tangent.
    for (std::uint32_t k = 0; k < n; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / n;
      mesh.vertices.push_back(c + radius * (std::cos(phi) * Vec3::UnitZ() + std::sin(phi) * outward));
    }
  }
  mesh.vertices.push_back(centre(1.0));
  mesh.triangles.reserve(2 * inner * n);
  detail::append_ring_grid(mesh, {0, 1, inner, n, inner * n + 1});
  return mesh;
}

}  // namespace graspdb
