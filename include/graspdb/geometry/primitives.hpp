#pragma once
/// \file
/// Procedural solids: boxes, spheres, cylinders, cones, tori and capsules, in metres and centred
/// at the origin unless stated. Every mesh is closed, watertight (shared vertices, none
/// duplicated) and wound counter-clockwise seen from outside, so it can be fed straight to
/// `mass_properties`, the collision layer and the database builder. Polygonal primitives are
/// inscribed in the smooth solid they approximate: their vertices lie on its surface.

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <unordered_map>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/detail/revolve.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

namespace detail {

inline void require_positive(const char* function, const char* parameter, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw Error(function, parameter, "must be positive and finite, got " + std::to_string(value));
  }
}

inline void require_count(const char* function, const char* parameter, int value, int low,
                          int high) {
  if (value < low || value > high) {
    throw Error(function, parameter,
                "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "], got " +
                    std::to_string(value));
  }
}

/// The largest ring resolution the primitives accept: keeps every index inside 32 bits.
inline constexpr int max_segments = 1 << 14;

}  // namespace detail

/// An axis-aligned box with full edge lengths `size` (x, y, z): 8 vertices, 12 triangles, two
/// per face. Throws `Error` unless every edge length is positive.
inline TriMesh make_box(const Vec3& size) {
  detail::require_positive("make_box", "size.x", size.x());
  detail::require_positive("make_box", "size.y", size.y());
  detail::require_positive("make_box", "size.z", size.z());
  TriMesh mesh;
  mesh.vertices.reserve(8);
  // Vertex i has coordinate +size/2 along axis k when bit k of i is set.
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                               (i & 4 ? 0.5 : -0.5) * size.z());
  }
  constexpr std::array<std::array<std::uint32_t, 4>, 6> faces{{
      {0, 4, 6, 2},  // -x
      {1, 3, 7, 5},  // +x
      {0, 1, 5, 4},  // -y
      {2, 6, 7, 3},  // +y
      {0, 2, 3, 1},  // -z
      {4, 5, 7, 6},  // +z
  }};
  mesh.triangles.reserve(12);
  for (const auto& f : faces) {
    mesh.triangles.push_back({f[0], f[1], f[2]});
    mesh.triangles.push_back({f[0], f[2], f[3]});
  }
  return mesh;
}

/// A sphere of `radius` metres approximated by a regular icosahedron whose faces are split into
/// four `subdivisions` times, each new vertex pushed out onto the sphere: 20 * 4^s triangles,
/// 10 * 4^s + 2 vertices, every vertex exactly on the sphere. Throws `Error` unless the radius
/// is positive and 0 <= subdivisions <= 10.
inline TriMesh make_icosphere(double radius, int subdivisions) {
  detail::require_positive("make_icosphere", "radius", radius);
  detail::require_count("make_icosphere", "subdivisions", subdivisions, 0, 10);

  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  std::vector<Vec3> unit;
  for (double s : {-1.0, 1.0}) {
    for (double t : {-phi, phi}) {
      unit.emplace_back(0.0, s, t);
      unit.emplace_back(s, t, 0.0);
      unit.emplace_back(t, 0.0, s);
    }
  }
  // The faces of the icosahedron are the triples of mutually adjacent vertices (edge length 2),
  // wound so that their normal points away from the centre.
  std::vector<Triangle> triangles;
  const auto adjacent = [&](std::size_t i, std::size_t j) {
    return std::abs((unit[i] - unit[j]).squaredNorm() - 4.0) < 1e-9;
  };
  for (std::uint32_t i = 0; i < 12; ++i) {
    for (std::uint32_t j = i + 1; j < 12; ++j) {
      for (std::uint32_t k = j + 1; k < 12; ++k) {
        if (!adjacent(i, j) || !adjacent(j, k) || !adjacent(i, k)) continue;
        const bool outward = unit[i].dot((unit[j] - unit[i]).cross(unit[k] - unit[i])) > 0.0;
        triangles.push_back(outward ? Triangle{i, j, k} : Triangle{i, k, j});
      }
    }
  }
  for (Vec3& v : unit) v.normalize();

  for (int level = 0; level < subdivisions; ++level) {
    std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
    midpoints.reserve(triangles.size() * 3 / 2);
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const std::uint64_t key = a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
      const auto [it, inserted] =
          midpoints.try_emplace(key, static_cast<std::uint32_t>(unit.size()));
      if (inserted) unit.push_back((unit[a] + unit[b]).normalized());
      return it->second;
    };
    std::vector<Triangle> finer;
    finer.reserve(triangles.size() * 4);
    for (const Triangle& t : triangles) {
      const std::uint32_t ab = midpoint(t[0], t[1]);
      const std::uint32_t bc = midpoint(t[1], t[2]);
      const std::uint32_t ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({ab, t[1], bc});
      finer.push_back({ca, bc, t[2]});
      finer.push_back({ab, bc, ca});
    }
    triangles = std::move(finer);
  }

  TriMesh mesh;
  mesh.vertices.reserve(unit.size());
  for (const Vec3& v : unit) mesh.vertices.push_back(radius * v);
  mesh.triangles = std::move(triangles);
  return mesh;
}

/// A cylinder of `radius` about the z axis spanning z in [-height/2, height/2], its side a
/// prism over the regular `segments`-gon inscribed in the circle and its caps fanned around a
/// centre vertex: 2 * segments + 2 vertices, 4 * segments triangles. Throws `Error` unless the
/// sizes are positive and 3 <= segments <= 16384.
inline TriMesh make_cylinder(double radius, double height, int segments) {
  detail::require_positive("make_cylinder", "radius", radius);
  detail::require_positive("make_cylinder", "height", height);
  detail::require_count("make_cylinder", "segments", segments, 3, detail::max_segments);
  const std::array<detail::ProfilePoint, 4> profile{
      {{0.0, -0.5 * height}, {radius, -0.5 * height}, {radius, 0.5 * height}, {0.0, 0.5 * height}}};
  return detail::revolve(profile, segments);
}

/// A cone about the z axis with its base disc of `radius` at z = 0 (fanned around a centre
/// vertex) and its apex at z = height; the base is the regular `segments`-gon inscribed in the
/// circle: segments + 2 vertices, 2 * segments triangles. Throws `Error` unless the sizes are
/// positive and 3 <= segments <= 16384.
inline TriMesh make_cone(double radius, double height, int segments) {
  detail::require_positive("make_cone", "radius", radius);
  detail::require_positive("make_cone", "height", height);
  detail::require_count("make_cone", "segments", segments, 3, detail::max_segments);
  const std::array<detail::ProfilePoint, 3> profile{{{0.0, 0.0}, {radius, 0.0}, {0.0, height}}};
  return detail::revolve(profile, segments);
}

/// A ring torus about the z axis: the tube of `minor_radius` swept by a circle of
/// `major_radius` in the z = 0 plane. Vertex (i, j) sits at major angle 2 pi i / M and minor
/// angle 2 pi j / N: exactly M * N vertices and 2 * M * N triangles. Throws `Error` unless
/// 0 < minor_radius < major_radius, 3 <= M, N <= 16384 and M * N <= 2^26.
inline TriMesh make_torus(double major_radius, double minor_radius, int major_segments,
                          int minor_segments) {
  detail::require_positive("make_torus", "major_radius", major_radius);
  detail::require_positive("make_torus", "minor_radius", minor_radius);
  if (!(minor_radius < major_radius)) {
    throw Error("make_torus", "minor_radius",
                "must be smaller than major_radius (" + std::to_string(major_radius) + "), got " +
                    std::to_string(minor_radius));
  }
  detail::require_count("make_torus", "major_segments", major_segments, 3, detail::max_segments);
  detail::require_count("make_torus", "minor_segments", minor_segments, 3, detail::max_segments);
  const auto m = static_cast<std::uint32_t>(major_segments);
  const auto n = static_cast<std::uint32_t>(minor_segments);
  if (std::uint64_t{m} * n > (std::uint64_t{1} << 26)) {
    throw Error("make_torus", "major_segments * minor_segments",
                "must be at most 2^26, got " + std::to_string(std::uint64_t{m} * n));
  }
  TriMesh mesh;
  mesh.vertices.reserve(m * n);
  for (std::uint32_t i = 0; i < m; ++i) {
    const double theta = 2.0 * std::numbers::pi * i / m;
    for (std::uint32_t j = 0; j < n; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / n;
      const double rho = major_radius + minor_radius * std::cos(phi);
      mesh.vertices.emplace_back(rho * std::cos(theta), rho * std::sin(theta),
                                 minor_radius * std::sin(phi));
    }
  }
  const auto vertex = [m, n](std::uint32_t i, std::uint32_t j) { return (i % m) * n + j % n; };
  mesh.triangles.reserve(2 * m * n);
  // d/d(theta) x d/d(phi) points away from the tube's core, so (i,j) -> (i+1,j) -> (i+1,j+1)
  // is counter-clockwise seen from outside.
  for (std::uint32_t i = 0; i < m; ++i) {
    for (std::uint32_t j = 0; j < n; ++j) {
      const std::uint32_t a = vertex(i, j);
      const std::uint32_t b = vertex(i + 1, j);
      const std::uint32_t c = vertex(i + 1, j + 1);
      const std::uint32_t d = vertex(i, j + 1);
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
    }
  }
  return mesh;
}

/// A capsule about the z axis: a cylinder of `radius` spanning z in [-L/2, L/2] with
/// `L = cylinder_length`, closed by two hemispheres. Each hemisphere has `rings` latitude
/// bands between its equator and its pole (rings of vertices at latitudes pi k / (2 rings),
/// k = 0 .. rings - 1, then a pole vertex), every ring a regular `segments`-gon inscribed in
/// its circle: 2 * rings * segments + 2 vertices, 4 * rings * segments triangles. The whole
/// capsule spans z in [-L/2 - radius, L/2 + radius]. Throws `Error` unless the sizes are
/// positive, 3 <= segments <= 16384 and 1 <= rings <= 4096.
inline TriMesh make_capsule(double radius, double cylinder_length, int segments, int rings) {
  detail::require_positive("make_capsule", "radius", radius);
  detail::require_positive("make_capsule", "cylinder_length", cylinder_length);
  detail::require_count("make_capsule", "segments", segments, 3, detail::max_segments);
  detail::require_count("make_capsule", "rings", rings, 1, 4096);
  const double half = 0.5 * cylinder_length;
  std::vector<detail::ProfilePoint> profile;
  profile.reserve(2 * static_cast<std::size_t>(rings) + 2);
  profile.push_back({0.0, -half - radius});
  for (int k = rings - 1; k >= 0; --k) {
    const double latitude = 0.5 * std::numbers::pi * k / rings;
    profile.push_back({radius * std::cos(latitude), -half - radius * std::sin(latitude)});
  }
  for (int k = 0; k < rings; ++k) {
    const double latitude = 0.5 * std::numbers::pi * k / rings;
    profile.push_back({radius * std::cos(latitude), half + radius * std::sin(latitude)});
  }
  profile.push_back({0.0, half + radius});
  return detail::revolve(profile, segments);
}

}  // namespace graspdb
