#pragma once
/// \file
/// The closest point of a triangle to a point (Ericson, "Real-Time Collision Detection",
/// 5.1.5): Voronoi region tests on the corners and edges, then the face.

#include <algorithm>

#include "graspdb/core/types.hpp"

namespace graspdb::detail {

/// The closest point to `p` of segment a b (a zero-length segment is its end point).
inline Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) noexcept {
  const Vec3 ab = b - a;
  const double denom = ab.squaredNorm();
  if (!(denom > 0.0)) return a;
  return a + std::clamp((p - a).dot(ab) / denom, 0.0, 1.0) * ab;
}

/// The closest point to `p` of triangle a b c; zero-area triangles are handled as their
/// longest edge.
inline Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                      const Vec3& c) noexcept {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double den = d1 - d3;
    return den > 0.0 ? Vec3(a + (d1 / den) * ab) : a;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double den = d2 - d6;
    return den > 0.0 ? Vec3(a + (d2 / den) * ac) : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    const double den = (d4 - d3) + (d5 - d6);
    return den > 0.0 ? Vec3(b + ((d4 - d3) / den) * (c - b)) : b;
  }
  const double sum = va + vb + vc;
  if (sum > 0.0) return a + (vb / sum) * ab + (vc / sum) * ac;
  const Vec3 e0 = closest_point_on_segment(p, a, b);
  const Vec3 e1 = closest_point_on_segment(p, b, c);
  const Vec3 e2 = closest_point_on_segment(p, c, a);
  const double s0 = (e0 - p).squaredNorm(), s1 = (e1 - p).squaredNorm(),
               s2 = (e2 - p).squaredNorm();
  return s0 <= s1 ? (s0 <= s2 ? e0 : e2) : (s1 <= s2 ? e1 : e2);
}

}  // namespace graspdb::detail
