#pragma once
/// \file
/// The soft-finger contact (GraspIt!'s SFCL, used for the human hand's elastic fingertips):
/// besides the Coulomb cone, the contact patch resists a moment about the normal.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <string_view>

#include "graspdb/contact/concepts.hpp"
#include "graspdb/contact/detail/unit_circle.hpp"

namespace graspdb {

/// GraspIt!'s torsional semi-axis e2 (m) of a soft contact patch, from its mattress model
/// (GraspIt! `SoftContact::CalcContact_Mattress`, static case; Johnson, Contact Mechanics):
/// a layer of thickness `thickness` (m, GraspIt! 3 mm) and Young's modulus `youngs` (Pa)
/// pressed with `normal_force` (N, GraspIt! 5 N) against relative principal radii of curvature
/// r1, r2 (m) sinks by delta = sqrt(F h / (E pi sqrt(r1 r2))); the elliptical patch has the
/// semi-axes a = sqrt(2 delta r1), b = sqrt(2 delta r2), and the limit-surface approximation
/// gives the largest moment about the normal per unit friction force as e2 = 8 sqrt(a b) / 15.
/// Example: r1 = r2 = 20 mm (GraspIt!'s value for flat patches), E = 1.5 MPa: e2 = 2.1 mm.
inline double mattress_torsion_radius(double r1, double r2, double youngs,
                                      double normal_force = 5.0,
                                      double thickness = 3e-3) noexcept {
  const double delta =
      std::sqrt(normal_force * thickness / (youngs * std::numbers::pi * std::sqrt(r1 * r2)));
  const double a = std::sqrt(2.0 * delta * r1), b = std::sqrt(2.0 * delta * r2);
  return 8.0 * std::sqrt(a * b) / 15.0;
}

/// The soft-finger contact, linearised: the friction limit surface is the ellipsoid
///   (f_u / mu)^2 + (f_v / mu)^2 + (m_n / (mu e2))^2 <= 1   (per unit normal force)
/// over the tangential force (f_u, f_v) and the moment m_n about the normal, with e2 =
/// `torsion_radius`. It is sampled, as in GraspIt!, on five latitudes phi = -90, -45, 0, 45,
/// 90 degrees with 1, M, Edges, M, 1 directions at angles theta = 2 pi j / count, M =
/// max(3, round(5 Edges / 8)) (GraspIt!'s 1, 5, 8, 5, 1 = 20 edges at Edges = 8). The sample
/// at (phi, theta) is the ellipsoid point of parametric latitude phi:
///   f = n + mu cos(phi) (cos(theta) u + sin(theta) v),   m_n = mu e2 sin(phi),
/// and the wrench is (f, ((p - c) x f + m_n n) / r). (GraspIt! instead projects the direction
/// (cos phi cos theta, cos phi sin theta, sin phi) radially onto the ellipsoid with e2 in
/// millimetres, which makes its +-45 degree rings depend on the length unit; the equator and
/// the poles are the same.)
template <int Edges = 8>
struct SoftFinger {
  static_assert(Edges >= 3, "a friction cone needs at least 3 edges");
  static constexpr int edges = Edges;
  /// Directions on each of the +-45 degree latitudes.
  static constexpr int ring_edges = std::max(3, (5 * Edges + 4) / 8);
  static constexpr std::size_t wrench_count = Edges + 2 * ring_edges + 2;
  static constexpr std::string_view name = "soft";
  /// GraspIt!'s torsional semi-axis of the human hand's virtual fingertip contacts (m).
  static constexpr double default_torsion_radius = 1.505412e-3;

  /// e2 (m): the largest moment about the normal per unit friction force. GraspIt! computes
  /// it per contact with `mattress_torsion_radius` from the local curvature.
  double torsion_radius = default_torsion_radius;

  void wrenches(const Contact& contact, const WrenchFrame& frame,
                std::span<Wrench, wrench_count> out) const noexcept {
    const Vec3 u = contact.frame.col(0), v = contact.frame.col(1), n = contact.normal;
    const Vec3 arm = (contact.point - frame.center) / frame.torque_scale;
    const Vec3 tn = arm.cross(n), tu = arm.cross(u), tv = arm.cross(v);
    const Vec3 twist = (contact.mu * torsion_radius / frame.torque_scale) * n;
    std::size_t k = 0;
    const auto put = [&](double a, double b, double s) {
      Wrench& w = out[k++];
      w.head<3>() = n + a * u + b * v;
      w.tail<3>() = tn + a * tu + b * tv + s * twist;
    };
    const auto& equator = detail::unit_circle<Edges>();
    for (int j = 0; j < Edges; ++j) put(contact.mu * equator.cos[j], contact.mu * equator.sin[j], 0.0);
    const auto& ring = detail::unit_circle<ring_edges>();
    const double c45 = std::numbers::sqrt2 / 2.0;
    for (const double s : {c45, -c45}) {
      for (int j = 0; j < ring_edges; ++j) {
        put(contact.mu * c45 * ring.cos[j], contact.mu * c45 * ring.sin[j], s);
      }
    }
    put(0.0, 0.0, 1.0);
    put(0.0, 0.0, -1.0);
  }
};

static_assert(ContactModel<SoftFinger<>>);
static_assert(SoftFinger<8>::wrench_count == 20);

}  // namespace graspdb
