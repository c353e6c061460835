#pragma once
/// \file
/// GJK distance between two convex sets given by support functions (van den Bergen,
/// "A fast and robust GJK implementation for collision detection of convex objects", 1999):
/// the point of the Minkowski difference A - B closest to the origin, found on a simplex of
/// at most four support points; sub-simplex selection by Voronoi regions (Ericson,
/// "Real-Time Collision Detection", 5.1.5 and 5.1.6). libccd offers only intersection and
/// penetration, so the toolkit's distances (contact search, conservative advancement) come
/// from here. The supports are template callables, inlined into the loop.

#include <array>
#include <cmath>
#include <limits>

#include "graspdb/core/types.hpp"

namespace graspdb::detail {

/// A support point w = a - b of A - B with its witnesses a in A and b in B.
struct GjkVertex {
  Vec3 w, a, b;
};

/// The current simplex and the barycentric weights of its closest point to the origin.
struct GjkSimplex {
  std::array<GjkVertex, 4> v;
  std::array<double, 4> weight{};
  int size = 0;

  Vec3 closest() const noexcept {
    Vec3 p = Vec3::Zero();
    for (int i = 0; i < size; ++i) p += weight[i] * v[i].w;
    return p;
  }

  void keep(std::initializer_list<int> which, std::initializer_list<double> weights) noexcept {
    std::array<GjkVertex, 4> kept;
    int k = 0;
    for (int i : which) kept[k++] = v[i];
    k = 0;
    for (double x : weights) weight[k++] = x;
    for (int i = 0; i < k; ++i) v[i] = kept[i];
    size = k;
  }
};

/// Closest point of segment v0 v1 to the origin; keeps its Voronoi feature.
inline void gjk_segment(GjkSimplex& s) noexcept {
  const Vec3& a = s.v[0].w;
  const Vec3 ab = s.v[1].w - a;
  const double t = -a.dot(ab);
  const double denom = ab.squaredNorm();
  if (t <= 0.0 || !(denom > 0.0)) {
    s.keep({0}, {1.0});
  } else if (t >= denom) {
    s.keep({1}, {1.0});
  } else {
    s.keep({0, 1}, {1.0 - t / denom, t / denom});
  }
}

/// Closest point of triangle v0 v1 v2 to the origin (Ericson's region tests with p = 0);
/// keeps its Voronoi feature. A zero-area triangle falls back to its best edge.
inline void gjk_triangle(GjkSimplex& s) noexcept {
  const Vec3& a = s.v[0].w;
  const Vec3& b = s.v[1].w;
  const Vec3& c = s.v[2].w;
  const Vec3 ab = b - a, ac = c - a;
  const double d1 = -ab.dot(a), d2 = -ac.dot(a);
  if (d1 <= 0.0 && d2 <= 0.0) return s.keep({0}, {1.0});
  const double d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= 0.0 && d4 <= d3) return s.keep({1}, {1.0});
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double den = d1 - d3;
    const double t = den > 0.0 ? d1 / den : 0.0;
    return s.keep({0, 1}, {1.0 - t, t});
  }
  const double d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= 0.0 && d5 <= d6) return s.keep({2}, {1.0});
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double den = d2 - d6;
    const double t = den > 0.0 ? d2 / den : 0.0;
    return s.keep({0, 2}, {1.0 - t, t});
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    const double den = (d4 - d3) + (d5 - d6);
    const double t = den > 0.0 ? (d4 - d3) / den : 0.0;
    return s.keep({1, 2}, {1.0 - t, t});
  }
  const double sum = va + vb + vc;
  if (sum > 0.0) return s.keep({0, 1, 2}, {va / sum, vb / sum, vc / sum});
  // Degenerate: the nearest of the three edges.
  GjkSimplex best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& [i, j] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
    GjkSimplex e;
    e.v[0] = s.v[i];
    e.v[1] = s.v[j];
    e.size = 2;
    gjk_segment(e);
    const double d = e.closest().squaredNorm();
    if (d < best_d) best_d = d, best = e;
  }
  s = best;
}

/// Closest point of tetrahedron v0..v3 to the origin; returns false when the origin lies
/// inside it (the sets overlap). Faces the origin is outside of compete as triangles; when
/// the tetrahedron is flat to within rounding (its fourth corner less than 1e-9 of its
/// distance above a face's plane), every face does.
inline bool gjk_tetrahedron(GjkSimplex& s) noexcept {
  constexpr std::array<std::array<int, 4>, 4> faces{{
      {0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}}};  // three corners, then opposite
  GjkSimplex best;
  double best_d = std::numeric_limits<double>::infinity();
  bool outside_any = false;
  for (const auto& f : faces) {
    const Vec3& a = s.v[f[0]].w;
    const Vec3 n = (s.v[f[1]].w - a).cross(s.v[f[2]].w - a);
    const Vec3 to_opposite = s.v[f[3]].w - a;
    const double side_origin = -n.dot(a);
    const double side_opposite = n.dot(to_opposite);
    // A (nearly) flat tetrahedron has no trustworthy sides: every face competes.
    const bool flat = std::abs(side_opposite) <= 1e-9 * n.norm() * to_opposite.norm();
    if (flat || side_origin * side_opposite < 0.0) {
      outside_any = true;
      GjkSimplex t;
      t.v[0] = s.v[f[0]];
      t.v[1] = s.v[f[1]];
      t.v[2] = s.v[f[2]];
      t.size = 3;
      gjk_triangle(t);
      const double d = t.closest().squaredNorm();
      if (d < best_d) best_d = d, best = t;
    }
  }
  if (!outside_any) return false;
  s = best;
  return true;
}

/// The outcome of `gjk_distance`.
struct GjkResult {
  /// |closest point of A - B|: the distance between A and B (a lower bound when `beyond`).
  double distance = 0.0;
  /// Witnesses: closest points on A and on B (valid when neither flag below is set).
  Vec3 point_a = Vec3::Zero();
  Vec3 point_b = Vec3::Zero();
  /// A and B overlap (the distance is 0 to within rounding).
  bool overlap = false;
  /// Stopped early: the distance is certainly larger than the caller's `upper`.
  bool beyond = false;
};

/// Distance between A and B. `support_a(d)` and `support_b(d)` return the farthest point
/// of each set along d; `start` is any point of A - B (e.g. centre of A minus centre of B).
/// Stops early once the distance is proven above `upper` (then `beyond`) or found at most
/// `lower` (then the distance and witnesses are those of the current simplex). Converges
/// to a relative 1e-12 on polytopes; curved sets stop after 96 iterations at worst.
template <class SupportA, class SupportB>
GjkResult gjk_distance(SupportA&& support_a, SupportB&& support_b, const Vec3& start,
                       double upper, double lower) noexcept {
  constexpr double relative = 1e-12;
  constexpr int max_iterations = 96;
  GjkResult out;
  Vec3 v = start;
  if (!(v.squaredNorm() > 0.0)) {
    out.overlap = true;
    return out;
  }
  GjkSimplex s;
  double previous = std::numeric_limits<double>::infinity();
  double scale2 = 0.0;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    GjkVertex p;
    p.a = support_a(-v);
    p.b = support_b(v);
    p.w = p.a - p.b;
    const double vv = v.squaredNorm();
    const double vw = v.dot(p.w);
    if (vw > 0.0 && (upper < 0.0 || vw * vw > upper * upper * vv)) {
      out.distance = vw / std::sqrt(vv);
      out.beyond = true;
      return out;
    }
    if (s.size > 0) {
      if (vv - vw <= relative * vv) break;
      bool repeated = false;
      for (int i = 0; i < s.size; ++i) repeated = repeated || s.v[i].w == p.w;
      if (repeated) break;
    }
    s.v[s.size++] = p;
    scale2 = std::max(scale2, p.w.squaredNorm());
    switch (s.size) {
      case 1: s.weight[0] = 1.0; break;
      case 2: gjk_segment(s); break;
      case 3: gjk_triangle(s); break;
      default:
        if (!gjk_tetrahedron(s)) {
          out.overlap = true;
          return out;
        }
    }
    v = s.closest();
    const double now = v.squaredNorm();
    if (now <= 1e-28 * scale2) {
      out.overlap = true;
      return out;
    }
    if (now <= lower * lower || now >= previous) break;
    previous = now;
  }
  for (int i = 0; i < s.size; ++i) {
    out.point_a += s.weight[i] * s.v[i].a;
    out.point_b += s.weight[i] * s.v[i].b;
  }
  out.distance = (out.point_a - out.point_b).norm();
  return out;
}

}  // namespace graspdb::detail
