#pragma once
/// \file
/// Virtual contacts: points on the hand's grasping surfaces with the direction in which each
/// would push an object, which the planners' search energies score before any real contact
/// exists (GraspIt!'s `virtual/*.xml` files). A policy may list its own (`H::virtual_contacts()`,
/// a `std::vector<VirtualContact>`); otherwise they are derived from the geometry at the
/// eigengrasp origin: on every link its own closing joint moves (or, for a link on a fixed
/// joint, the nearest moving joint before it), the point where the ray from
/// the link shape's centre along the closing direction leaves the shape; on each fingertip the
/// same from just inside the fingertip point; on the palm four points of the working surface around the approach frame,
/// a quarter of the palm's extent from it, pushing along the approach direction.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "graspdb/collision/shape_pair.hpp"
#include "graspdb/hand/hand.hpp"

namespace graspdb {

/// A virtual contact on link `link`: `point` and the outward unit `normal` (the direction
/// the surface pushes) in the link's frame, and the friction coefficient the energies use.
struct VirtualContact {
  int link = 0;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double mu = 0.2;
};

namespace detail {

/// The boundary point of `shape` (local frame) on the ray from `from` (inside it) along unit `d`.
inline Vec3 exit_point(const AnyShape& shape, const Vec3& from, const Vec3& d) noexcept {
  const Sphere point(0.0);
  const auto inside = [&](double t) {
    Pose at = Pose::Identity();
    at.translation() = from + t * d;
    return shape_gap(shape, Pose::Identity(), AnyShape(point), at, 0.0) < 0.0;
  };
  double lo = 0.0, hi = std::visit([](const auto& s) { return 2.0 * s.bounding_radius(); }, shape);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) ? lo : hi) = mid;
  }
  return from + lo * d;
}

}  // namespace detail

/// The hand's virtual contacts (see the file comment), palm contacts first.
template <HandModel H>
std::vector<VirtualContact> virtual_contacts(const Hand<H>& hand) {
  if constexpr (requires { H::virtual_contacts(); }) {
    return H::virtual_contacts();
  } else {
    std::vector<VirtualContact> out;
    // Palm: four points around the approach frame on the working surface.
    const Pose& af = hand.approach_frame();
    Aabb box;
    const auto [pf, pl] = hand.link_shapes(0);
    for (int s = pf; s < pl; ++s) {
      const PlacedShape& p = hand.shapes()[static_cast<std::size_t>(s)];
      box.extend(world_bounds(p.shape, af.inverse(Eigen::Isometry) * p.offset));
    }
    const double qx = 0.25 * (box.hi.x() - box.lo.x()), qy = 0.25 * (box.hi.y() - box.lo.y());
    const Vec3 middle = box.center();
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        out.push_back({0, af * Vec3(middle.x() + sx * qx, middle.y() + sy * qy, 0.0),
                       af.linear().col(2), 0.2});
      }
    }
    // Fingers: the closing direction of each link's centre at the eigengrasp origin.
    const auto joints = hand.joint_values(hand.eigengrasp_origin());
    for (int c = 0; c < Hand<H>::chain_count; ++c) {
      Pose before = hand.chain_base(c);
      const auto [first, last] = hand.chain_joints(c);
      // The moving joint nearest before (or at) j in the chain: a link carried by a fixed
      // joint closes as that joint moves it.
      double closing = 0.0;
      Vec3 axis = Vec3::UnitZ(), axis_point = Vec3::Zero();
      bool turning = true;
      for (int j = first; j < last; ++j) {
        const Pose after = before * hand.joint_transform(j, joints[j]);
        const JointSpec& js = hand.joint(j);
        if (hand.follows_dof(j)) {
          const Pose frame = before * hand.joint_origin(j);
          closing = hand.velocity()[js.dof] * js.ratio;
          axis = frame.linear() * hand.joint_axis(j);
          axis_point = frame.translation();
          turning = js.kind == JointKind::revolute;
        }
        int k = -1;
        for (int m = 1; m < Hand<H>::link_count; ++m) {
          if (hand.link(m).joint == j) k = m;
        }
        if (k > 0 && closing != 0.0) {
          const auto direction_at = [&](const Vec3& p_palm) {
            const Vec3 v = turning ? Vec3(axis.cross(p_palm - axis_point)) : axis;
            return Vec3((closing > 0.0 ? 1.0 : -1.0) * v.normalized());
          };
          const auto [sf, sl] = hand.link_shapes(k);
          for (int s = sf; s < sl; ++s) {
            const PlacedShape& p = hand.shapes()[static_cast<std::size_t>(s)];
            const Vec3 centre = p.offset.translation();
            const Vec3 n_link = after.linear().transpose() * direction_at(after * centre);
            const Vec3 n_shape = p.offset.linear().transpose() * n_link;
            const Vec3 exit = p.offset * detail::exit_point(p.shape, Vec3::Zero(), n_shape);
            out.push_back({k, exit, n_link, 0.2});
          }
          if (k == hand.chain_tip(c)) {
            // The fingertip point, moved out to the surface along its pushing direction.
            const Vec3 tip = hand.fingertip(c);
            const Vec3 n_link = after.linear().transpose() * direction_at(after * tip);
            const PlacedShape& p = hand.shapes()[static_cast<std::size_t>(sf)];
            const Pose to_shape = p.offset.inverse(Eigen::Isometry);
            // (from a point a little inside: the tip itself may lie on the boundary)
            const Vec3 from = 0.85 * (to_shape * tip);
            const Vec3 exit = p.offset * detail::exit_point(p.shape, from, to_shape.linear() * n_link);
            out.push_back({k, exit, n_link, 1.0});
          }
        }
        before = after;
      }
    }
    return out;
  }
}

}  // namespace graspdb
