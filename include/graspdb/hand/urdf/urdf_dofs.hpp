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

/// The joint that joint `j` (movable, with a mimic) mimics; throws `Error` naming it when
/// that joint is unknown or fixed.
inline std::size_t urdf_mimicked_joint(const UrdfHand& hand, std::size_t j) {
  const UrdfJoint& joint = hand.joints[j];
  const std::optional<std::size_t> target = urdf_joint_index(hand, joint.mimic->joint);
  if (!target) {
    throw Error(hand.source, urdf_joint_location(joint),
                "mimics unknown joint '" + joint.mimic->joint + "'");
  }
  if (!is_movable(hand.joints[*target].kind)) {
    throw Error(hand.source, urdf_joint_location(joint),
                "mimics fixed joint '" + joint.mimic->joint + "'");
  }
  return *target;
}

/// Throws `Error` naming the joint at which a chain of mimics from joint `j` meets itself.
inline void check_urdf_mimic_chain(const UrdfHand& hand, std::size_t j) {
  std::vector<bool> visited(hand.joints.size(), false);
  for (std::size_t at = j; hand.joints[at].mimic;) {
    visited[at] = true;
    const std::size_t target = urdf_mimicked_joint(hand, at);
    if (visited[target]) {
      throw Error(hand.source, urdf_joint_location(hand.joints[at]),
                  target == at
                      ? std::string("mimics itself")
                      : "mimic chain loops back to joint '" + hand.joints[target].name + "'");
    }
    at = target;
  }
}

}  // namespace detail

/// The DOFs of `hand` with every joint's coupling, mimic-of-mimic chains composed down to
/// the independent joint at their end. Throws `Error` naming `hand.source` and the joint when
/// a mimic names an unknown or fixed joint, when a chain of mimics loops (a joint mimicking
/// itself included), when a fixed joint mimics, when no joint moves, and when the coupled
/// limits leave a DOF no value.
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
    if (is_movable(joint.kind) && joint.mimic) detail::check_urdf_mimic_chain(hand, j);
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
    // Follow the chain j -> mimicked -> ... (checked loop-free above) to an independent
    // joint, composing the maps.
    double multiplier = 1.0;
    double offset = 0.0;
    std::size_t at = j;
    while (!dofs.coupling_of_joint[at]) {
      const UrdfMimic& mimic = *hand.joints[at].mimic;
      // value(at) = m * value(next) + o, and value(j) = multiplier * value(at) + offset.
      offset += multiplier * mimic.offset;
      multiplier *= mimic.multiplier;
      at = detail::urdf_mimicked_joint(hand, at);
    }
    const JointCoupling& end = *dofs.coupling_of_joint[at];
    dofs.coupling_of_joint[j] =
        JointCoupling{end.dof, multiplier * end.multiplier, multiplier * end.offset + offset};
  }
  dofs.lower.assign(dofs.size(), -std::numeric_limits<double>::infinity());
  dofs.upper.assign(dofs.size(), std::numeric_limits<double>::infinity());
  std::vector<std::size_t> bounded_by = dofs.joint_of_dof;  // the last joint to narrow a DOF
  for (std::size_t j = 0; j < count; ++j) {
    if (!dofs.coupling_of_joint[j]) continue;
    const JointCoupling& c = *dofs.coupling_of_joint[j];
    const UrdfJoint& joint = hand.joints[j];
    if (c.multiplier == 0.0) continue;  // a constant joint: its limits do not bound the DOF
    double from = (joint.lower - c.offset) / c.multiplier;
    double to = (joint.upper - c.offset) / c.multiplier;
    if (from > to) std::swap(from, to);
    if (std::max(dofs.lower[c.dof], from) > std::min(dofs.upper[c.dof], to)) {
      throw Error(hand.source, detail::urdf_joint_location(joint),
                  "no value of DOF '" + hand.joints[dofs.joint_of_dof[c.dof]].name +
                      "' keeps this joint and joint '" + hand.joints[bounded_by[c.dof]].name +
                      "' within their limits");
    }
    if (from > dofs.lower[c.dof] || to < dofs.upper[c.dof]) bounded_by[c.dof] = j;
    dofs.lower[c.dof] = std::max(dofs.lower[c.dof], from);
    dofs.upper[c.dof] = std::min(dofs.upper[c.dof], to);
  }
  return dofs;
}

}  // namespace graspdb
