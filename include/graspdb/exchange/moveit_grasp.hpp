#pragma once
/// \file
/// A graspdb grasp as MoveIt's `moveit_msgs/Grasp` message: the plain data of its fields, to
/// be written as YAML (moveit_yaml.hpp) or JSON (moveit_json.hpp). How graspdb's record maps
/// onto the message:
///
/// - `grasp_pose`: the palm frame (the hand's base link, where MoveIt's end effector is
///   attached) in the object frame, metres; graspdb stores the approach frame, so the palm is
///   `grasp_pose * approach_frame^-1` (`palm_pose`). The header's frame is `frame_id`.
/// - `pre_grasp_posture` / `grasp_posture`: one trajectory point each, the joint values (rad,
///   `ratio * DOF` before the DH offset, in the hand's joint order) of the pre-grasp (its DOFs'
///   joint values) and of the closed grasp (as stored: a breakaway clutch may hold a joint),
///   named by `JointSpec::name`, reached at `posture_time` seconds.
/// - `pre_grasp_approach`: along the hand's approach axis (the approach frame's z axis) in the
///   palm frame (header `hand_frame_id`). Its distances come from the pre-grasp to grasp offset:
///   `desired_distance` = `min_distance` = the distance between the two palm positions, since
///   the pre-grasp is where graspdb checked the hand free of the object and a shorter approach
///   would start from a pose it never checked (0 when the hand closed where it was placed, as
///   the eigengrasp planner's grasps do). `approach_standoff` raises `desired_distance` to at
///   least its value, leaving `min_distance` the checked distance.
/// - `post_grasp_retreat` and `post_place_retreat`: back the way the hand came, the reversed
///   approach axis in the palm frame over the same distances.
/// - `grasp_quality`: the grasp's epsilon (Ferrari-Canny, torques scaled by 1/r).
/// - `max_contact_force`: 0 (MoveIt: no limit); `allowed_touch_objects`: as given.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "graspdb/core/types.hpp"
#include "graspdb/exchange/detail/grasp_posture.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/planner/grasp.hpp"

namespace graspdb {

/// A `trajectory_msgs/JointTrajectory` with one point (positions only).
struct MoveItPosture {
  std::string frame_id;
  std::vector<std::string> joint_names;
  std::vector<double> positions;
  /// The point's `time_from_start` (s).
  double time_from_start = 0.0;
};

/// A `moveit_msgs/GripperTranslation`: a direction (`geometry_msgs/Vector3Stamped`) and the
/// distances (m) to move along it.
struct MoveItTranslation {
  std::string frame_id;
  Vec3 direction = Vec3::Zero();
  double desired_distance = 0.0;
  double min_distance = 0.0;
};

/// A `moveit_msgs/Grasp`; `grasp_pose` is a `geometry_msgs/PoseStamped` in `pose_frame_id`.
struct MoveItGrasp {
  std::string id;
  MoveItPosture pre_grasp_posture;
  MoveItPosture grasp_posture;
  std::string pose_frame_id;
  Pose grasp_pose = Pose::Identity();
  double grasp_quality = 0.0;
  MoveItTranslation pre_grasp_approach;
  MoveItTranslation post_grasp_retreat;
  MoveItTranslation post_place_retreat;
  double max_contact_force = 0.0;
  std::vector<std::string> allowed_touch_objects;
};

/// The choices of `moveit_grasp` a MoveIt configuration fixes.
struct MoveItOptions {
  /// The frame of `grasp_pose`: the object's frame in the user's scene.
  std::string frame_id = "object";
  /// The palm's frame (the end effector's parent link); empty: the hand's palm link name.
  std::string hand_frame_id;
  /// `time_from_start` of both postures (s).
  double posture_time = 0.5;
  /// The least `desired_distance` of the approach and the retreats (m).
  double approach_standoff = 0.0;
  std::vector<std::string> allowed_touch_objects;
};

/// The message for grasp `g` of hand `hand` (see the file comment), with id `id`. Throws
/// `Error` naming `input` (where the grasp came from) when its DOF or joint counts are not the
/// hand's.
template <HandModel H>
MoveItGrasp moveit_grasp(const Hand<H>& hand, const Grasp& g, std::string id,
                         const MoveItOptions& options, const std::string& input) {
  using HandType = Hand<H>;
  const auto pre_dofs =
      detail::fixed_values<HandType::dof>(g.pregrasp_dofs, hand.name(), input, "pregrasp.dofs");
  const auto joints = detail::fixed_values<HandType::joint_count>(g.grasp_joints, hand.name(), input,
                                                                  "grasp.joint_values");
  const auto pre_joints = hand.joint_values(pre_dofs);
  const std::string hand_frame =
      options.hand_frame_id.empty() ? std::string(hand.link(0).name) : options.hand_frame_id;

  MoveItGrasp m;
  m.id = std::move(id);
  std::vector<std::string> names;
  for (int j = 0; j < HandType::joint_count; ++j) names.emplace_back(hand.joint(j).name);
  const auto posture = [&](const typename HandType::JointValues& v) {
    MoveItPosture p;
    p.frame_id = hand_frame;
    p.joint_names = names;
    p.positions.assign(v.data(), v.data() + v.size());
    p.time_from_start = options.posture_time;
    return p;
  };
  m.pre_grasp_posture = posture(pre_joints);
  m.grasp_posture = posture(joints);

  const Pose to_palm = hand.approach_frame().inverse(Eigen::Isometry);
  const Pose pre_palm = g.pregrasp_pose * to_palm;
  m.pose_frame_id = options.frame_id;
  m.grasp_pose = g.grasp_pose * to_palm;
  m.grasp_quality = g.epsilon;

  const double distance = (m.grasp_pose.translation() - pre_palm.translation()).norm();
  const Vec3 approach = hand.approach_direction().normalized();
  const double desired = std::max(distance, options.approach_standoff);
  m.pre_grasp_approach = {hand_frame, approach, desired, distance};
  // 0 - a, not -a: a zero component stays +0 rather than printing as -0.
  m.post_grasp_retreat = {hand_frame, Vec3::Zero() - approach, desired, distance};
  m.post_place_retreat = m.post_grasp_retreat;
  m.max_contact_force = 0.0;
  m.allowed_touch_objects = options.allowed_touch_objects;
  return m;
}

}  // namespace graspdb
