#pragma once
/// \file
/// Rotations and placements as a person (or a URDF) writes them in a hand's tables:
/// roll-pitch-yaw angles, an axis and an angle, and URDF's `<origin xyz="..." rpy="..."/>`.
/// The tables hold the numbers (constexpr, no trigonometry at compile time); these functions
/// turn them into matrices and poses when `Hand<H>` is built, or when a policy's `links()`
/// places its shapes.
///
/// Roll-pitch-yaw follows URDF: R = Rz(yaw) Ry(pitch) Rx(roll), angles in radians, a rotation
/// about the fixed x axis first, then the fixed y, then the fixed z.

#include <array>
#include <cmath>

#include <Eigen/Geometry>

#include "graspdb/core/types.hpp"

namespace graspdb {

/// A placement of a child frame in its parent frame, as URDF writes it: the child's origin
/// `xyz` (m) and its orientation `rpy` (rad, R = Rz(yaw) Ry(pitch) Rx(roll)), both in the
/// parent frame.
struct Origin {
  std::array<double, 3> xyz{0.0, 0.0, 0.0};
  std::array<double, 3> rpy{0.0, 0.0, 0.0};
};

/// A rotation by `angle` (rad) about `axis` (any non-zero length; the right-hand rule).
struct AxisAngle {
  std::array<double, 3> axis{0.0, 0.0, 1.0};
  double angle = 0.0;
};

/// The array as an Eigen vector.
inline Vec3 to_vec3(const std::array<double, 3>& v) noexcept { return Vec3(v[0], v[1], v[2]); }

/// R = Rz(yaw) Ry(pitch) Rx(roll) for `rpy` = {roll, pitch, yaw} (rad).
inline Mat3 rpy_rotation(const std::array<double, 3>& rpy) noexcept {
  return (Eigen::AngleAxisd(rpy[2], Vec3::UnitZ()) * Eigen::AngleAxisd(rpy[1], Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Vec3::UnitX()))
      .toRotationMatrix();
}

/// The rotation of `r`, its axis normalised (the identity for a zero angle, whatever the axis).
inline Mat3 axis_angle_rotation(const AxisAngle& r) noexcept {
  if (r.angle == 0.0) return Mat3::Identity();
  return Eigen::AngleAxisd(r.angle, to_vec3(r.axis).normalized()).toRotationMatrix();
}

/// The pose of a child frame placed by `origin` in its parent frame.
inline Pose origin_pose(const Origin& origin) noexcept {
  Pose pose = Pose::Identity();
  pose.linear() = rpy_rotation(origin.rpy);
  pose.translation() = to_vec3(origin.xyz);
  return pose;
}

/// The URDF origin of `pose`: its translation and its rotation as roll, pitch, yaw (the
/// inverse of `origin_pose`; at pitch +-pi/2, where roll and yaw turn about one axis, yaw 0).
inline Origin origin_of(const Pose& pose) noexcept {
  const Mat3& r = pose.linear();
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  double roll = 0.0, yaw = 0.0;
  if (std::hypot(r(0, 0), r(1, 0)) > 1e-12) {
    roll = std::atan2(r(2, 1), r(2, 2));
    yaw = std::atan2(r(1, 0), r(0, 0));
  } else {
    roll = std::atan2(-r(1, 2), r(1, 1));
  }
  const Vec3 t = pose.translation();
  return {{t.x(), t.y(), t.z()}, {roll, pitch, yaw}};
}

/// The pose at `xyz` (m) turned by `rotation`: a shape offset written as an axis and angle.
inline Pose axis_angle_pose(const std::array<double, 3>& xyz, const AxisAngle& rotation) noexcept {
  Pose pose = Pose::Identity();
  pose.linear() = axis_angle_rotation(rotation);
  pose.translation() = to_vec3(xyz);
  return pose;
}

}  // namespace graspdb
