#pragma once
/// \file
/// Solids of revolution about the z axis from a meridian profile: bottles, glasses, bowls,
/// tool handles. A profile that doubles back on itself describes a hollow vessel: outer wall
/// up to the rim, across the rim, inner wall down to the inner bottom, which ends on the axis
/// above the outer bottom. Closed, watertight, wound counter-clockwise seen from outside.

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/detail/revolve.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// One point of a meridian: `radius` (distance from the z axis) and height `z`, in metres.
using ProfilePoint = detail::ProfilePoint;

namespace detail {

inline double cross_2d(const ProfilePoint& o, const ProfilePoint& a, const ProfilePoint& b) {
  return (a.radius - o.radius) * (b.z - o.z) - (a.z - o.z) * (b.radius - o.radius);
}

/// Whether the closed segments pq and rs share a point (collinear overlaps included).
inline bool segments_touch(const ProfilePoint& p, const ProfilePoint& q, const ProfilePoint& r,
                           const ProfilePoint& s) {
  const double d1 = cross_2d(r, s, p);
  const double d2 = cross_2d(r, s, q);
  const double d3 = cross_2d(p, q, r);
  const double d4 = cross_2d(p, q, s);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  const auto on = [](const ProfilePoint& a, const ProfilePoint& b, const ProfilePoint& c,
                     double d) {
    return d == 0.0 && std::min(a.radius, b.radius) <= c.radius &&
           c.radius <= std::max(a.radius, b.radius) && std::min(a.z, b.z) <= c.z &&
           c.z <= std::max(a.z, b.z);
  };
  return on(r, s, p, d1) || on(r, s, q, d2) || on(p, q, r, d3) || on(p, q, s, d4);
}

}  // namespace detail

/// Revolves `profile` about the z axis into a closed mesh with rings of `segments` vertices at
/// angles 2 pi k / segments. The profile's first and last points lie on the axis (radius 0)
/// and become single pole vertices; every point between has a positive radius. The profile
/// and the axis between its ends must bound a simple polygon (no two segments cross or
/// touch): either direction of travel is accepted, the winding is chosen so the normals
/// point out of the solid. (n - 2) * segments + 2 vertices, 2 (n - 2) segments triangles for
/// n profile points. Throws `Error` naming the offending point or segment otherwise, or
/// unless 3 <= n <= 4096 and 3 <= segments <= 16384.
inline TriMesh make_solid_of_revolution(std::span<const ProfilePoint> profile, int segments) {
  const char* const name = "make_solid_of_revolution";
  detail::require_count(name, "segments", segments, 3, detail::max_segments);
  const auto count = static_cast<int>(std::min<std::size_t>(profile.size(), 1 << 20));
  detail::require_count(name, "profile size", count, 3, 4096);
  const auto point_name = [](std::size_t i) { return "profile point " + std::to_string(i); };
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (!std::isfinite(profile[i].radius) || !std::isfinite(profile[i].z)) {
      throw Error(name, point_name(i), "coordinate is NaN or infinite");
    }
    const bool end = i == 0 || i + 1 == profile.size();
    if (end && profile[i].radius != 0.0) {
      throw Error(name, point_name(i), "the first and last points must lie on the axis");
    }
    if (!end && !(profile[i].radius > 0.0)) {
      throw Error(name, point_name(i), "must have a positive radius");
    }
  }
  const std::size_t n = profile.size();
  if (profile.front().z == profile.back().z) {
    throw Error(name, "profile", "the first and last points coincide");
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (profile[i].radius == profile[i + 1].radius && profile[i].z == profile[i + 1].z) {
      throw Error(name, point_name(i + 1), "repeats the point before it");
    }
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (i + 2 < n) {
      const ProfilePoint& a = profile[i];
      const ProfilePoint& b = profile[i + 1];
      const ProfilePoint& c = profile[i + 2];
      const double dot = (a.radius - b.radius) * (c.radius - b.radius) + (a.z - b.z) * (c.z - b.z);
      if (detail::cross_2d(b, a, c) == 0.0 && dot > 0.0) {
        throw Error(name, point_name(i + 1), "the profile doubles back on itself here");
      }
    }
    for (std::size_t j = i + 2; j + 1 < n; ++j) {
      if (detail::segments_touch(profile[i], profile[i + 1], profile[j], profile[j + 1])) {
        throw Error(name, "profile segments " + std::to_string(i) + " and " + std::to_string(j),
                    "cross or touch: the profile must not intersect itself");
      }
    }
  }
  // Shoelace area with r as abscissa and z as ordinate, closed along the axis: positive when
  // the solid lies on the left of the direction of travel, which `revolve` expects.
  double twice_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const ProfilePoint& a = profile[i];
    const ProfilePoint& b = profile[(i + 1) % n];
    twice_area += a.radius * b.z - b.radius * a.z;
  }
  if (twice_area == 0.0) throw Error(name, "profile", "encloses no area");
  if (twice_area > 0.0) return detail::revolve(profile, segments);
  std::vector<ProfilePoint> reversed(profile.rbegin(), profile.rend());
  return detail::revolve(reversed, segments);
}

}  // namespace graspdb
