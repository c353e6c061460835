#pragma once
/// \file
/// Forward kinematics of a URDF hand as the file states it: every link's pose in the root
/// link's frame for a vector of DOF values. Slow and plain on purpose (it allocates and walks
/// the tree once); it is the oracle that compiled hand policies are tested against.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/hand/urdf/urdf_dofs.hpp"
#include "graspdb/hand/urdf/urdf_hand.hpp"

namespace graspdb {

/// The motion of `joint` at `value`: a rotation by `value` radians about its axis (revolute,
/// continuous), a translation by `value` metres along it (prismatic), nothing (fixed).
inline Pose urdf_joint_motion(const UrdfJoint& joint, double value) {
  Pose motion = Pose::Identity();
  switch (joint.kind) {
    case UrdfJointKind::revolute:
    case UrdfJointKind::continuous:
      motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
      break;
    case UrdfJointKind::prismatic: motion.translation() = value * joint.axis; break;
    case UrdfJointKind::fixed: break;
  }
  return motion;
}

/// Every joint's value for `dof_values` (one per DOF of `dofs`), through the couplings;
/// fixed joints get 0. Throws `Error` when the count differs from the hand's DOFs.
inline std::vector<double> urdf_joint_values(const UrdfHand& hand, const UrdfDofs& dofs,
                                             std::span<const double> dof_values) {
  if (dof_values.size() != dofs.size()) {
    throw Error(hand.source, "DOF values",
                "got " + std::to_string(dof_values.size()) + " values for " +
                    std::to_string(dofs.size()) + " DOFs");
  }
  std::vector<double> values(hand.joints.size(), 0.0);
  for (std::size_t j = 0; j < hand.joints.size(); ++j) {
    if (const auto& c = dofs.coupling_of_joint[j]) {
      values[j] = c->multiplier * dof_values[c->dof] + c->offset;
    }
  }
  return values;
}

/// The pose of every link (in `hand.links` order) in the root link's frame: along the tree,
/// child = parent * origin * motion(value). Limits are not applied.
inline std::vector<Pose> urdf_link_poses(const UrdfHand& hand, const UrdfDofs& dofs,
                                         std::span<const double> dof_values) {
  const std::vector<double> values = urdf_joint_values(hand, dofs, dof_values);
  std::vector<Pose> poses(hand.links.size(), Pose::Identity());
  for (std::size_t j = 0; j < hand.joints.size(); ++j) {
    const UrdfJoint& joint = hand.joints[j];
    poses[joint.child] = poses[joint.parent] * joint.origin * urdf_joint_motion(joint, values[j]);
  }
  return poses;
}

}  // namespace graspdb
