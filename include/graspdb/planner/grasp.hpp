#pragma once
/// \file
/// `Grasp`: the plain record every planner produces and the database stores, hand-agnostic
/// (the hand is named, DOFs are plain vectors): the pre-grasp (where the search placed the
/// hand, before it approached and closed), the final grasp, its contacts and both qualities.
/// Poses place the hand's approach frame in the object frame (metres).

#include <string>
#include <vector>

#include "graspdb/contact/contact.hpp"
#include "graspdb/core/types.hpp"

namespace graspdb {

struct Grasp {
  /// The hand's registry name (`barrett-rubber`, ...).
  std::string hand;
  /// The pre-grasp: approach-frame pose, DOF values (rad), eigengrasp amplitudes.
  Pose pregrasp_pose = Pose::Identity();
  std::vector<double> pregrasp_dofs;
  std::vector<double> pregrasp_eigen;
  /// The grasp: approach-frame pose after the approach, DOF and joint values after closing
  /// (joints differ from ratio x DOF only where a breakaway clutch holds them).
  Pose grasp_pose = Pose::Identity();
  std::vector<double> grasp_dofs;
  std::vector<double> grasp_joints;
  /// Contacts on the object (inward normals; `link` indexes the hand's links).
  std::vector<Contact> contacts;
  double epsilon = 0.0;
  double volume = 0.0;
  /// The search energy of the pre-grasp (lower is better).
  double energy = 0.0;
};

}  // namespace graspdb
