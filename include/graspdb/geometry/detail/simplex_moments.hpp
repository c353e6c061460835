#pragma once
/// \file
/// Exact polynomial integrals over a triangle and over the tetrahedron it spans with the
/// origin, the building blocks of mass properties and of the surface PCA.
///
/// Derivation. Map the standard simplex onto the element with barycentric coordinates; the
/// Dirichlet integral gives, for an n-simplex of measure |T| and exponents k_i,
///   integral of prod lambda_i^k_i = n! |T| prod k_i! / (n + sum k_i)!.
/// Triangle (n = 2) with corners a, b, c and area A, s = a + b + c:
///   integral x dA       = A s / 3,
///   integral x x^T dA   = A / 12 (a a^T + b b^T + c c^T + s s^T),
///   integral (u . x)^3  = A / 10 h3(u.a, u.b, u.c), h3 the complete homogeneous cubic.
/// Tetrahedron (n = 3) on the origin, a, b, c with signed volume V = det[a b c] / 6 (the fourth
/// corner contributes zero terms):
///   integral x dV       = V s / 4,
///   integral x x^T dV   = V / 20 (a a^T + b b^T + c c^T + s s^T).
/// Summed over the triangles of a closed outward mesh, the tetrahedra cancel outside the solid
/// (divergence theorem) and the sums are the solid's moments.

#include "graspdb/core/types.hpp"

namespace graspdb::detail {

/// a a^T + b b^T + c c^T + s s^T with s = a + b + c: the shared factor of both second moments.
inline Mat3 corner_outer_sum(const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
  const Vec3 s = a + b + c;
  return a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose();
}

/// The complete homogeneous symmetric cubic in three variables: the sum of every monomial of
/// degree 3, each with coefficient 1.
inline double complete_cubic(double x, double y, double z) noexcept {
  return x * x * x + y * y * y + z * z * z + x * x * (y + z) + y * y * (x + z) + z * z * (x + y) +
         x * y * z;
}

/// Running sums of the volume and surface moments of a mesh, about a reference point chosen by
/// the caller (subtracted from the corners first, to keep the sums well conditioned).
struct MomentSums {
  double six_volume = 0.0;            // sum of det[a b c]
  Vec3 volume_first = Vec3::Zero();   // sum of det * s      (= 24 * integral x dV)
  Mat3 volume_second = Mat3::Zero();  // sum of det * outer  (= 120 * integral x x^T dV)
  double twice_area = 0.0;            // sum of |(b - a) x (c - a)|
  Vec3 area_first = Vec3::Zero();     // sum of 2A * s       (= 6 * integral x dA)
  Mat3 area_second = Mat3::Zero();    // sum of 2A * outer   (= 24 * integral x x^T dA)

  void add(const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
    const Vec3 s = a + b + c;
    const Mat3 outer = corner_outer_sum(a, b, c);
    const double det = a.dot(b.cross(c));
    const double twice = (b - a).cross(c - a).norm();
    six_volume += det;
    volume_first += det * s;
    volume_second += det * outer;
    twice_area += twice;
    area_first += twice * s;
    area_second += twice * outer;
  }

  double volume() const noexcept { return six_volume / 6.0; }
  Vec3 volume_moment() const noexcept { return volume_first / 24.0; }
  Mat3 volume_second_moment() const noexcept { return volume_second / 120.0; }
  double area() const noexcept { return 0.5 * twice_area; }
  Vec3 area_moment() const noexcept { return area_first / 6.0; }
  Mat3 area_second_moment() const noexcept { return area_second / 24.0; }
};

}  // namespace graspdb::detail
