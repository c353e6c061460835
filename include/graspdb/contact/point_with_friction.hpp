#pragma once
/// \file
/// The point contact with Coulomb friction (GraspIt!'s PCWF): the finger can push along the
/// normal and, through friction, sideways up to mu times the normal force.

#include <cstddef>
#include <span>
#include <string_view>

#include "graspdb/contact/concepts.hpp"
#include "graspdb/contact/detail/unit_circle.hpp"

namespace graspdb {

/// The friction cone {f : |f_t| <= mu f_n} linearised by `Edges` edge forces of unit normal
/// component,
///   f_j = n + mu (cos t_j u + sin t_j v),   t_j = 2 pi j / Edges,   j = 0 .. Edges - 1,
/// with (u, v) the contact's tangent basis (`Contact::frame`, GraspIt!'s choice by default:
/// see `contact_frame`). The linearised cone is inscribed in the true one. GraspIt! uses 8
/// edges. Each edge force becomes the wrench (f_j, (p - c) x f_j / r) of `WrenchFrame`.
template <int Edges = 8>
struct PointWithFriction {
  static_assert(Edges >= 3, "a friction cone needs at least 3 edges");
  static constexpr int edges = Edges;
  static constexpr std::size_t wrench_count = Edges;
  static constexpr std::string_view name = "point";

  void wrenches(const Contact& contact, const WrenchFrame& frame,
                std::span<Wrench, wrench_count> out) const noexcept {
    const auto& circle = detail::unit_circle<Edges>();
    const Vec3 u = contact.frame.col(0), v = contact.frame.col(1), n = contact.normal;
    const Vec3 arm = (contact.point - frame.center) / frame.torque_scale;
    const Vec3 tn = arm.cross(n), tu = arm.cross(u), tv = arm.cross(v);
    for (int j = 0; j < Edges; ++j) {
      const double a = contact.mu * circle.cos[j], b = contact.mu * circle.sin[j];
      Wrench& w = out[static_cast<std::size_t>(j)];
      w.head<3>() = n + a * u + b * v;
      w.tail<3>() = tn + a * tu + b * tv;
    }
  }
};

static_assert(ContactModel<PointWithFriction<>>);

}  // namespace graspdb
