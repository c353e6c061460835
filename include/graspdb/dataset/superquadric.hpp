#pragma once
/// \file
/// Ellipsoids and superquadrics (Barr's superellipsoids), centred at the origin with their
/// semi-axes along x, y and z, in metres. Closed, watertight and wound counter-clockwise seen
/// from outside, like every procedural solid of the toolkit.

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

/// The ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 with `semi_axes` (a, b, c): the icosphere of
/// `make_icosphere(1, subdivisions)` stretched along the axes, so every vertex lies on the
/// ellipsoid (20 * 4^s triangles). Throws `Error` unless every semi-axis is positive and
/// 0 <= subdivisions <= 10.
inline TriMesh make_ellipsoid(const Vec3& semi_axes, int subdivisions) {
  detail::require_positive("make_ellipsoid", "semi_axes.x", semi_axes.x());
  detail::require_positive("make_ellipsoid", "semi_axes.y", semi_axes.y());
  detail::require_positive("make_ellipsoid", "semi_axes.z", semi_axes.z());
  TriMesh mesh = make_icosphere(1.0, subdivisions);
  for (Vec3& v : mesh.vertices) v = v.cwiseProduct(semi_axes);
  return mesh;
}

namespace detail {

/// sign(x) |x|^e: the signed power of the superquadric parametrisation.
inline double signed_power(double x, double e) noexcept {
  const double magnitude = std::pow(std::abs(x), e);
  return x < 0.0 ? -magnitude : magnitude;
}

}  // namespace detail

/// The superquadric (superellipsoid) with `semi_axes` (a, b, c), latitude exponent
/// `north_south` (e1) and longitude exponent `east_west` (e2): the surface
/// (|x/a|^(2/e2) + |y/b|^(2/e2))^(e2/e1) + |z/c|^(2/e1) = 1, sampled at the parameters
/// x = a C(eta)^e1 C(w)^e2, y = b C(eta)^e1 S(w)^e2, z = c S(eta)^e1 (C, S the signed powers of
/// cos and sin), latitudes eta = -pi/2 + pi r / rings (r = 1 .. rings - 1, plus a vertex at each
/// pole) and longitudes w = 2 pi k / segments. Exponents 1 give the ellipsoid, towards 0 a
/// rounded box, 2 an octahedron-like diamond, above 2 pinched star shapes; the solid is
/// star-shaped about the origin for any exponents, so the mesh never intersects itself.
/// (rings - 1) * segments + 2 vertices, 2 * (rings - 1) * segments triangles. Throws `Error`
/// unless the semi-axes are positive, the exponents lie in [0.05, 5], 3 <= segments <= 16384
/// and 2 <= rings <= 4096.
inline TriMesh make_superquadric(const Vec3& semi_axes, double north_south, double east_west,
                                 int segments, int rings) {
  detail::require_positive("make_superquadric", "semi_axes.x", semi_axes.x());
  detail::require_positive("make_superquadric", "semi_axes.y", semi_axes.y());
  detail::require_positive("make_superquadric", "semi_axes.z", semi_axes.z());
  for (const auto& [name, e] : {std::pair{"north_south", north_south}, {"east_west", east_west}}) {
    if (!(e >= 0.05 && e <= 5.0)) {
      throw Error("make_superquadric", name, "must be in [0.05, 5], got " + std::to_string(e));
    }
  }
  detail::require_count("make_superquadric", "segments", segments, 3, detail::max_segments);
  detail::require_count("make_superquadric", "rings", rings, 2, 4096);
  const auto n = static_cast<std::uint32_t>(segments);
  const auto inner = static_cast<std::uint32_t>(rings - 1);
  TriMesh mesh;
  mesh.vertices.reserve(inner * n + 2);
  mesh.vertices.emplace_back(0.0, 0.0, -semi_axes.z());
  for (std::uint32_t r = 1; r <= inner; ++r) {
    const double eta = -0.5 * std::numbers::pi + std::numbers::pi * r / rings;
    const double ring = detail::signed_power(std::cos(eta), north_south);
    const double z = semi_axes.z() * detail::signed_power(std::sin(eta), north_south);
    for (std::uint32_t k = 0; k < n; ++k) {
      const double w = 2.0 * std::numbers::pi * k / n;
      mesh.vertices.emplace_back(semi_axes.x() * ring * detail::signed_power(std::cos(w), east_west),
                                 semi_axes.y() * ring * detail::signed_power(std::sin(w), east_west),
                                 z);
    }
  }
  mesh.vertices.emplace_back(0.0, 0.0, semi_axes.z());
  mesh.triangles.reserve(2 * inner * n);
  detail::append_ring_grid(mesh, {0, 1, inner, n, inner * n + 1});
  return mesh;
}

}  // namespace graspdb
