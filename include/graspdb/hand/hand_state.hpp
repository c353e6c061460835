#pragma once
/// \file
/// `HandState<H>`: where a hand is and how it is shaped. The pose places the hand's approach
/// frame in the object frame; the DOFs set the posture; the joint values are the posture the
/// links actually have, which differs from `ratio * q` only for joints held by a breakaway
/// clutch (a Barrett proximal link stopped by the object while its distal link closed on).

#include <cmath>
#include <numbers>
#include <ostream>

#include "graspdb/hand/hand.hpp"

namespace graspdb {

template <HandModel H>
struct HandState {
  using Dofs = typename Hand<H>::Dofs;
  using JointValues = typename Hand<H>::JointValues;

  /// The approach frame in the object frame.
  Pose pose = Pose::Identity();
  Dofs dofs = Dofs::Zero();
  JointValues joints = JointValues::Zero();

  /// The state at `pose` with `dofs` clamped into the limits and the joints following them.
  static HandState at(const Hand<H>& hand, const Pose& pose, const Dofs& dofs) noexcept {
    HandState s;
    s.pose = pose;
    s.dofs = hand.clamp(dofs);
    s.joints = hand.joint_values(s.dofs);
    return s;
  }

  /// Exactly equal pose, DOFs and joints.
  friend bool operator==(const HandState& a, const HandState& b) noexcept {
    return a.pose.matrix() == b.pose.matrix() && a.dofs == b.dofs && a.joints == b.joints;
  }
};

/// The palm frame in the object frame.
template <HandModel H>
Pose palm_pose(const Hand<H>& hand, const HandState<H>& state) noexcept {
  return state.pose * hand.approach_frame().inverse(Eigen::Isometry);
}

/// GraspIt!'s distance between two hand placements (`HandObjectState::distance`): the larger
/// of the translation between the approach frames divided by `object_radius` (the object's
/// maximum radius, m) and half the relative rotation angle divided by pi. 0 for equal poses,
/// at most about 1 for placements a radius apart or opposite; postures are not compared.
template <HandModel H>
double state_distance(const HandState<H>& a, const HandState<H>& b, double object_radius) noexcept {
  const double translation = (a.pose.translation() - b.pose.translation()).norm() / object_radius;
  const Quat qa(a.pose.linear()), qb(b.pose.linear());
  const double angle = qa.angularDistance(qb);
  return std::max(translation, 0.5 * angle / std::numbers::pi);
}

/// Prints the pose as position (m) and `w x y z` quaternion, then the DOFs (rad, or m for prismatic DOFs).
template <HandModel H>
std::ostream& operator<<(std::ostream& os, const HandState<H>& s) {
  const Quat q(s.pose.linear());
  const Vec3 p = s.pose.translation();
  os << "position " << p.x() << ' ' << p.y() << ' ' << p.z() << " orientation " << q.w() << ' '
     << q.x() << ' ' << q.y() << ' ' << q.z() << " dofs";
  for (int d = 0; d < s.dofs.size(); ++d) os << ' ' << s.dofs[d];
  return os;
}

}  // namespace graspdb
