#pragma once
/// \file
/// The integral of the distance to a point over a triangle, by a symmetric quadrature rule on
/// an adaptive subdivision. The distance is smooth away from the point, with derivatives of
/// order k falling off as D^(1 - k) at distance D, so a triangle of diameter h is accurate
/// once h / D is small; triangles failing that test are split into their four midpoint
/// children, down to a fixed depth.

#include <algorithm>
#include <array>
#include <cmath>

#include "graspdb/core/types.hpp"

namespace graspdb::detail {

/// Dunavant's 7-point rule, exact for polynomials of degree 5 (so for the squared distance),
/// with positive weights summing to 1: points as barycentric triples.
struct Dunavant7 {
  static constexpr double w0 = 0.225;
  static constexpr double w1 = 0.13239415278850618074;
  static constexpr double w2 = 0.12593918054482715260;
  static constexpr double a1 = 0.05971587178976982046;
  static constexpr double b1 = 0.47014206410511508977;
  static constexpr double a2 = 0.79742698535308732240;
  static constexpr double b2 = 0.10128650732345633880;
};

/// Splitting stops when the triangle's diameter bound is at most this fraction of its distance
/// bound from the point. At 0.5 the 7-point rule is within about 1e-8 relative on one
/// triangle (measured against deep subdivision), far inside the 0.05 % asked of the radius.
inline constexpr double distance_quadrature_ratio = 0.5;
/// At most this many halvings of a triangle; reached only next to the point itself, where the
/// integrand is below the triangle's diameter and the remainder is negligible.
inline constexpr int distance_quadrature_depth = 14;

/// The 7-point rule for the integral of |x - p| over the triangle (a, b, c) (relative to p)
/// with area `area`.
inline double distance_rule(const Vec3& a, const Vec3& b, const Vec3& c, double area) noexcept {
  using R = Dunavant7;
  const auto at = [&](double la, double lb, double lc) {
    return (la * a + lb * b + lc * c).norm();
  };
  const double third = 1.0 / 3.0;
  const double sum =
      R::w0 * at(third, third, third) +
      R::w1 * (at(R::a1, R::b1, R::b1) + at(R::b1, R::a1, R::b1) + at(R::b1, R::b1, R::a1)) +
      R::w2 * (at(R::a2, R::b2, R::b2) + at(R::b2, R::a2, R::b2) + at(R::b2, R::b2, R::a2));
  return area * sum;
}

/// The integral over the triangle (a, b, c) of the distance to `centre`, in metres cubed.
/// Allocation-free: subdivision runs on a fixed stack.
inline double integrate_distance(const Vec3& a, const Vec3& b, const Vec3& c,
                                 const Vec3& centre) noexcept {
  struct Piece {
    Vec3 a, b, c;
    int depth;
  };
  // Depth-first: each split replaces one piece by four, so the stack never exceeds
  // 3 * depth + 1 pieces.
  std::array<Piece, 3 * distance_quadrature_depth + 4> stack;
  std::size_t top = 0;
  stack[top++] = {a - centre, b - centre, c - centre, 0};
  double total = 0.0;
  while (top > 0) {
    const Piece p = stack[--top];
    const double area = 0.5 * (p.b - p.a).cross(p.c - p.a).norm();
    // Diameter bound 2 s and distance bound |g| - s from the centroid g and the largest
    // centroid-to-corner distance s; 2 s <= k (|g| - s) is tested squared, without roots.
    const Vec3 g = (p.a + p.b + p.c) / 3.0;
    const double spread_sq =
        std::max({(p.a - g).squaredNorm(), (p.b - g).squaredNorm(), (p.c - g).squaredNorm()});
    // Split only on a definite "too large": a NaN comparison (overflowed corners) stops the
    // subdivision instead of running it to full depth everywhere.
    constexpr double k = distance_quadrature_ratio;
    const bool large = (2.0 + k) * (2.0 + k) * spread_sq > k * k * g.squaredNorm();
    if (!large || p.depth >= distance_quadrature_depth) {
      total += distance_rule(p.a, p.b, p.c, area);
      continue;
    }
    const Vec3 ab = 0.5 * (p.a + p.b);
    const Vec3 bc = 0.5 * (p.b + p.c);
    const Vec3 ca = 0.5 * (p.c + p.a);
    const int d = p.depth + 1;
    stack[top++] = {p.a, ab, ca, d};
    stack[top++] = {ab, p.b, bc, d};
    stack[top++] = {ca, bc, p.c, d};
    stack[top++] = {ab, bc, ca, d};
  }
  return total;
}

}  // namespace graspdb::detail
