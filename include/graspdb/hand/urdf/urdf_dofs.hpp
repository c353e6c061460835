#pragma once
/// \file
/// A URDF hand's degrees of freedom: its independent joints (movable joints that mimic
/// nothing), every movable joint as a linear function of one of them, and each DOF's range,
/// the intersection of what its own limits and every coupled joint's limits allow.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/hand/urdf/urdf_hand.hpp"

namespace graspdb {

/// A movable joint's value as `multiplier * dof_value[dof] + offset`. An independent joint
/// is its own DOF with multiplier 1 and offset 0.
struct JointCoupling {
  std::size_t dof = 0;
  double multiplier = 1.0;
  double offset = 0.0;
};

/// The DOFs of a `UrdfHand`, numbered in the hand's tree order of their joints.
struct UrdfDofs {
  /// The joint (index into `UrdfHand::joints`) that is each DOF.
  std::vector<std::size_t> joint_of_dof;
  /// Per joint, its coupling to a DOF; empty for fixed joints.
  std::vector<std::optional<JointCoupling>> coupling_of_joint;
  /// Per DOF, the values for which it and every joint coupled to it are within limits.
  std::vector<double> lower;
  std::vector<double> upper;

  std::size_t size() const noexcept { return joint_of_dof.size(); }
};

namespace detail {

inline std::optional<std::size_t> urdf_joint_index(const UrdfHand& hand, const std::string& name) {
  for (std::size_t j = 0; j < hand.joints.size(); ++j) {
    if (hand.joints[j].name == name) return j;
  }
  return std::nullopt;
}

inline std::string urdf_joint_location(const UrdfJoint& joint) {
  return "joint '" + joint.name + "'";
}

}  // namespace detail

/// The DOFs of `hand` with every joint's coupling, mimic-of-mimic chains composed down to
/// the independent joint at their end. Throws `Error` naming `hand.source` and the joint when
/// a mimic names an unknown, fixed or the same joint, when a chain of mimics loops, when a
/// fixed joint mimics, when the coupled limits leave a DOF no value, and when no joint moves.
inline UrdfDofs urdf_dofs(const UrdfHand& hand) {
  const std::size_t count = hand.joints.size();
  UrdfDofs dofs;
  dofs.coupling_of_joint.assign(count, std::nullopt);
  for (std::size_t j = 0; j < count; ++j) {
    const UrdfJoint& joint = hand.joints[j];
    if (!is_movable(joint.kind) && joint.mimic) {
      throw Error(hand.source, detail::urdf_joint_location(joint),
                  "a fixed joint cannot mimic joint '" + joint.mimic->joint + "'");
    }
    if (is_movable(joint.kind) && !joint.mimic) {
      dofs.coupling_of_joint[j] = JointCoupling{dofs.joint_of_dof.size(), 1.0, 0.0};
      dofs.joint_of_dof.push_back(j);
    }
  }
  if (dofs.joint_of_dof.empty()) {
    throw Error(hand.source, "robot '" + hand.name + "'",
                "no movable joint: a hand needs at least one revolute, continuous or "
                "prismatic joint that mimics nothing");
  }
  for (std::size_t j = 0; j < count; ++j) {
    if (dofs.coupling_of_joint[j] || !is_movable(hand.joints[j].kind)) continue;
    // Follow the chain j -> mimicked -> ... to an independent joint, composing the maps.
    double multiplier = 1.0;
    double offset = 0.0;
    std::size_t at = j;
    std::vector<bool> visited(count, false);
    while (!dofs.coupling_of_joint[at]) {
      const UrdfJoint& joint = hand.joints[at];
      visited[at] = true;
      const std::optional<std::size_t> target = detail::urdf_joint_index(hand, joint.mimic->joint);
      if (!target) {
        throw Error(hand.source, detail::urdf_joint_location(joint),
                    "mimics unknown joint '" + joint.mimic->joint + "'");
      }
      if (!is_movable(hand.joints[*target].kind)) {
        throw Error(hand.source, detail::urdf_joint_location(joint),
                    "mimics fixed joint '" + joint.mimic->joint + "'");
      }
      if (visited[*target]) {
        throw Error(hand.source, detail::urdf_joint_location(joint),
                    "mimic chain loops back to joint '" + joint.mimic->joint + "'");
      }
      // value(at) = m * value(target) + o, and value(j) = multiplier * value(at) + offset.
      offset += multiplier * joint.mimic->offset;
      multiplier *= joint.mimic->multiplier;
      at = *target;
    }
    const JointCoupling& end = *dofs.coupling_of_joint[at];
    dofs.coupling_of_joint[j] =
        JointCoupling{end.dof, multiplier * end.multiplier, multiplier * end.offset + offset};
  }
  dofs.lower.assign(dofs.size(), -std::numeric_limits<double>::infinity());
  dofs.upper.assign(dofs.size(), std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < count; ++j) {
    if (!dofs.coupling_of_joint[j]) continue;
    const JointCoupling& c = *dofs.coupling_of_joint[j];
    const UrdfJoint& joint = hand.joints[j];
    if (c.multiplier == 0.0) continue;  // a constant joint: its limits do not bound the DOF
    double from = (joint.lower - c.offset) / c.multiplier;
    double to = (joint.upper - c.offset) / c.multiplier;
    if (from > to) std::swap(from, to);
    dofs.lower[c.dof] = std::max(dofs.lower[c.dof], from);
    dofs.upper[c.dof] = std::min(dofs.upper[c.dof], to);
  }
  for (std::size_t d = 0; d < dofs.size(); ++d) {
    if (dofs.lower[d] > dofs.upper[d]) {
      throw Error(hand.source, detail::urdf_joint_location(hand.joints[dofs.joint_of_dof[d]]),
                  "the limits of the joints that mimic it leave this DOF no value");
    }
  }
  return dofs;
}

}  // namespace graspdb
