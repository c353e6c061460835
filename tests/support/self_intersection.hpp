#pragma once
// A slow, obviously right check that a triangle mesh does not intersect itself: every pair of
// triangles that share no vertex and whose boxes overlap is tested edge against triangle with
// orientation signs. Only proper crossings count (an edge passing strictly through the inside
// of the other triangle); touching and coplanar pairs are not tested.

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::testing {

inline double orient(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).cross(c - a).dot(d - a);
}

// The sign of an orientation value, zero within `tolerance` (rounding noise of nearly
// coplanar points: the cube of the pair's longest edge times 1e-10).
inline int sign(double x, double tolerance) { return (x > tolerance) - (x < -tolerance); }

// Segment pq against triangle abc: true when pq crosses the triangle's plane strictly between
// its ends at a point strictly inside the triangle.
inline bool segment_hits_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                                  const Vec3& c, double tolerance) {
  const int sp = sign(orient(a, b, c, p), tolerance);
  const int sq = sign(orient(a, b, c, q), tolerance);
  if (sp * sq >= 0) return false;  // same side, or an end in the plane
  const int s1 = sign(orient(p, q, a, b), tolerance);
  const int s2 = sign(orient(p, q, b, c), tolerance);
  const int s3 = sign(orient(p, q, c, a), tolerance);
  return s1 != 0 && s1 == s2 && s2 == s3;
}

inline bool triangles_intersect(const TriMesh& mesh, std::size_t s, std::size_t t) {
  const auto u = mesh.corners(s);
  const auto v = mesh.corners(t);
  double longest = 0.0;
  for (int k = 0; k < 3; ++k) {
    longest = std::max({longest, (u[k] - u[(k + 1) % 3]).norm(), (v[k] - v[(k + 1) % 3]).norm()});
  }
  const double tolerance = 1e-10 * longest * longest * longest;
  for (int k = 0; k < 3; ++k) {
    if (segment_hits_triangle(u[k], u[(k + 1) % 3], v[0], v[1], v[2], tolerance)) return true;
    if (segment_hits_triangle(v[k], v[(k + 1) % 3], u[0], u[1], u[2], tolerance)) return true;
  }
  return false;
}

// The number of intersecting pairs of vertex-disjoint triangles.
inline std::size_t self_intersections(const TriMesh& mesh) {
  const std::size_t n = mesh.triangles.size();
  std::vector<Vec3> lo(n), hi(n);
  for (std::size_t t = 0; t < n; ++t) {
    const auto c = mesh.corners(t);
    lo[t] = c[0].cwiseMin(c[1]).cwiseMin(c[2]);
    hi[t] = c[0].cwiseMax(c[1]).cwiseMax(c[2]);
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lo[a].x() < lo[b].x(); });
  std::size_t hits = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t s = order[i];
    for (std::size_t j = i + 1; j < n && lo[order[j]].x() <= hi[s].x(); ++j) {
      const std::size_t t = order[j];
      if (!((lo[s].array() <= hi[t].array()).all() && (lo[t].array() <= hi[s].array()).all())) continue;
      const Triangle& a = mesh.triangles[s];
      const Triangle& b = mesh.triangles[t];
      bool shared = false;
      for (auto x : a) {
        for (auto y : b) shared = shared || x == y;
      }
      if (!shared && triangles_intersect(mesh, s, t)) ++hits;
    }
  }
  return hits;
}

}  // namespace graspdb::testing
