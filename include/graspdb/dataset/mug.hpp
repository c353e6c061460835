#pragma once
/// \file
/// A mug: a cylindrical cup with a wall and a bottom, and a handle joined to its outer wall
/// as one closed surface (genus 1), not a second shell pushed into the first. The handle's
/// rectangular cross-section starts as a rectangular hole in the wall's vertex grid and is
/// swept along a half ellipse back to a second hole, so wall and handle share their seams'
/// vertices and the mesh is closed, manifold, consistently wound and free of
/// self-intersection. Its volume, inertia and voxels therefore need no special care.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/dataset/detail/ring_grid.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/revolution.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// The shape of `make_mug`, in metres. The cup stands on z = 0 about the z axis; the handle
/// sits on the +x side, in the x-z plane.
struct MugShape {
  /// Outer radius of the cylindrical body.
  double radius = 0.04;
  /// Height of the body, bottom to rim.
  double height = 0.095;
  /// Wall thickness (radial).
  double wall = 0.004;
  /// Thickness of the bottom: the inner bottom is at z = base.
  double base = 0.006;
  /// Height of the handle's midpoint.
  double handle_height = 0.05;
  /// Distance between the centres of the handle's two joints with the wall (vertical).
  double handle_span = 0.06;
  /// How far the handle's centreline reaches out from the wall.
  double handle_reach = 0.028;
  /// Thickness of the handle's cross-section across its path (vertical where it meets the
  /// wall).
  double handle_thickness = 0.008;
  /// Width of the handle in wall segments: the handle spans the angles
  /// +-pi handle_columns / segments about +x, so its width is 2 radius sin(pi columns / segments).
  int handle_columns = 4;
  /// Vertices per ring of the body.
  int segments = 48;
  /// Cross-sections along the handle, wall joints included.
  int handle_rings = 17;
};

/// The mug of `shape`. Throws `Error` naming the field unless every length is positive, the
/// wall is thinner than the radius, the base lower than the height, the handle's joints lie
/// within the outer wall (handle_height +- (span + thickness) / 2 inside (0, height)), the
/// handle clears the wall (reach > thickness) and its path bends gently enough for its
/// thickness (the half ellipse's smallest radius of curvature, min(s^2 / d, d^2 / s) with
/// s = span / 2 and d = reach, exceeds thickness), 1 <= handle_columns <= segments / 4,
/// 12 <= segments <= 16384 and 3 <= handle_rings <= 4096.
inline TriMesh make_mug(const MugShape& shape) {
  const char* const name = "make_mug";
  detail::require_positive(name, "radius", shape.radius);
  detail::require_positive(name, "height", shape.height);
  detail::require_positive(name, "wall", shape.wall);
  detail::require_positive(name, "base", shape.base);
  detail::require_positive(name, "handle_height", shape.handle_height);
  detail::require_positive(name, "handle_span", shape.handle_span);
  detail::require_positive(name, "handle_reach", shape.handle_reach);
  detail::require_positive(name, "handle_thickness", shape.handle_thickness);
  detail::require_count(name, "segments", shape.segments, 12, detail::max_segments);
  detail::require_count(name, "handle_columns", shape.handle_columns, 1, shape.segments / 4);
  detail::require_count(name, "handle_rings", shape.handle_rings, 3, 4096);
  const auto refuse = [&](const char* field, const std::string& why) {
    throw Error(name, field, why);
  };
  if (!(shape.wall < shape.radius)) refuse("wall", "must be smaller than the radius");
  if (!(shape.base < shape.height)) refuse("base", "must be smaller than the height");
  const double s = 0.5 * shape.handle_span;
  const double h = 0.5 * shape.handle_thickness;
  const double d = shape.handle_reach;
  const double z0 = shape.handle_height - s - h;  // the four wall rows of the joints
  const double z1 = shape.handle_height - s + h;
  const double z2 = shape.handle_height + s - h;
  const double z3 = shape.handle_height + s + h;
  if (!(z0 > 0.0 && z3 < shape.height)) {
    refuse("handle_height", "the handle's joints must lie within the outer wall");
  }
  if (!(z1 < z2)) refuse("handle_span", "must exceed the handle's thickness");
  if (!(d > shape.handle_thickness)) refuse("handle_reach", "must exceed the handle's thickness");
  if (!(std::min(s * s / d, d * d / s) > shape.handle_thickness)) {
    refuse("handle_thickness", "too thick for the bend of the handle's path");
  }

  const auto n = static_cast<std::uint32_t>(shape.segments);
  const auto columns = static_cast<std::uint32_t>(shape.handle_columns);
  // Ring angles put vertices 0 .. columns of every ring symmetrically about +x.
  const auto angle = [&](std::uint32_t k) {
    return 2.0 * std::numbers::pi * (static_cast<double>(k) - 0.5 * columns) / n;
  };
  const double inner = shape.radius - shape.wall;
  // Meridian from the outer bottom's centre (south pole) out, up the outer wall, over the rim,
  // down the inner wall to the inner bottom's centre (north pole). Rows 1..4 are the joints.
  const std::vector<ProfilePoint> rows{
      {shape.radius, 0.0}, {shape.radius, z0},     {shape.radius, z1},   {shape.radius, z2},
      {shape.radius, z3},  {shape.radius, shape.height}, {inner, shape.height}, {inner, shape.base}};
  const auto ring_count = static_cast<std::uint32_t>(rows.size());
  const auto tube_rings = static_cast<std::uint32_t>(shape.handle_rings);
  const std::uint32_t loop = 2 * (columns + 1);  // vertices around the handle's cross-section

  TriMesh mesh;
  mesh.vertices.reserve(ring_count * n + 2 + (tube_rings - 2) * loop);
  mesh.vertices.emplace_back(0.0, 0.0, 0.0);
  for (const ProfilePoint& p : rows) {
    for (std::uint32_t k = 0; k < n; ++k) {
      mesh.vertices.emplace_back(p.radius * std::cos(angle(k)), p.radius * std::sin(angle(k)), p.z);
    }
  }
  mesh.vertices.emplace_back(0.0, 0.0, shape.base);
  const detail::RingGrid body{0, 1, ring_count, n, ring_count * n + 1};
  // The joints are the quads of bands 1 (rows 1-2, lower joint) and 3 (rows 3-4, upper joint)
  // between vertices 0 and `columns`.
  detail::append_ring_grid(mesh, body, [columns](std::uint32_t band, std::uint32_t k) {
    return (band == 1 || band == 3) && k < columns;
  });

  // The handle's centreline P(t) = (R + d sin t, 0, m + s cos t), t in [0, pi], from the upper
  // joint to the lower; N = T x y is its in-plane normal (+z at the upper joint, -z at the
  // lower). Cross-section vertex j = (k, side): k along y at the wall vertices' y, side -1 or
  // +1 along N; the loop runs k = 0..columns at side -1, then k = columns..0 at side +1.
  const auto loop_k = [columns](std::uint32_t j) { return j <= columns ? j : 2 * columns + 1 - j; };
  const auto loop_side = [columns](std::uint32_t j) { return j <= columns ? -1.0 : 1.0; };
  std::vector<std::uint32_t> ring_vertices(static_cast<std::size_t>(tube_rings) * loop);
  for (std::uint32_t j = 0; j < loop; ++j) {
    const std::uint32_t k = loop_k(j);
    const bool lower_side = loop_side(j) < 0.0;
    ring_vertices[j] = body.vertex(lower_side ? 3 : 4, k);  // upper joint: rows 3 (below), 4
    ring_vertices[(tube_rings - 1) * loop + j] = body.vertex(lower_side ? 2 : 1, k);
  }
  for (std::uint32_t i = 1; i + 1 < tube_rings; ++i) {
    const double t = std::numbers::pi * i / (tube_rings - 1);
    const Vec3 centre(shape.radius + d * std::sin(t), 0.0, shape.handle_height + s * std::cos(t));
    const Vec3 normal = Vec3(s * std::sin(t), 0.0, d * std::cos(t)).normalized();
    for (std::uint32_t j = 0; j < loop; ++j) {
      const double y = shape.radius * std::sin(angle(loop_k(j)));
      const Vec3 p = centre + Vec3(0.0, y, 0.0) + loop_side(j) * h * normal;
      if (!(p.x() > shape.radius)) {
        refuse("handle_reach", "the handle would cut into the wall");
      }
      ring_vertices[i * loop + j] = static_cast<std::uint32_t>(mesh.vertices.size());
      mesh.vertices.push_back(p);
    }
  }
  for (std::uint32_t i = 0; i + 1 < tube_rings; ++i) {
    for (std::uint32_t j = 0; j < loop; ++j) {
      const std::uint32_t a = ring_vertices[i * loop + j];
      const std::uint32_t b = ring_vertices[i * loop + (j + 1) % loop];
      const std::uint32_t c = ring_vertices[(i + 1) * loop + (j + 1) % loop];
      const std::uint32_t e = ring_vertices[(i + 1) * loop + j];
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, e});
    }
  }
  return mesh;
}

}  // namespace graspdb
