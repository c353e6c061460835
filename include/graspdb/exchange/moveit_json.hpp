#pragma once
/// \file
/// `moveit_msgs/Grasp` messages as JSON: an array with one object per grasp holding the same
/// fields, nested the same way, as the YAML form (moveit_yaml.hpp), so a JSON-to-ROS message
/// converter (rosbridge's, `rospy_message_converter`) fills the message from it. Numbers in
/// their shortest exact form (a non-finite one as null), orientations `x y z w`.

#include <string>
#include <string_view>
#include <vector>

#include "graspdb/exchange/detail/ros_text.hpp"
#include "graspdb/exchange/moveit_grasp.hpp"

namespace graspdb {

namespace detail {

inline void json_header(std::string& out, const std::string& frame_id) {
  json_key(out, "header");
  out += "{\"seq\":0,\"stamp\":{\"secs\":0,\"nsecs\":0},";
  json_key(out, "frame_id");
  append_quoted(out, frame_id);
  out += '}';
}

inline void json_xyz(std::string& out, const Vec3& v) {
  out += "{\"x\":";
  append_ros_number(out, v.x(), true);
  out += ",\"y\":";
  append_ros_number(out, v.y(), true);
  out += ",\"z\":";
  append_ros_number(out, v.z(), true);
  out += '}';
}

inline void json_posture(std::string& out, std::string_view key, const MoveItPosture& p) {
  json_key(out, key);
  out += '{';
  json_header(out, p.frame_id);
  out += ',';
  json_key(out, "joint_names");
  json_texts(out, p.joint_names);
  out += ",\"points\":[{";
  json_key(out, "positions");
  json_numbers(out, p.positions);
  const auto [secs, nsecs] = ros_duration(p.time_from_start);
  out += ",\"velocities\":[],\"accelerations\":[],\"effort\":[],\"time_from_start\":{\"secs\":" +
         std::to_string(secs) + ",\"nsecs\":" + std::to_string(nsecs) + "}}]}";
}

inline void json_translation(std::string& out, std::string_view key, const MoveItTranslation& t) {
  json_key(out, key);
  out += "{\"direction\":{";
  json_header(out, t.frame_id);
  out += ",\"vector\":";
  json_xyz(out, t.direction);
  out += "},\"desired_distance\":";
  append_ros_number(out, t.desired_distance, true);
  out += ",\"min_distance\":";
  append_ros_number(out, t.min_distance, true);
  out += '}';
}

}  // namespace detail

/// One grasp as a JSON object (see the file comment).
inline void append_moveit_json(std::string& out, const MoveItGrasp& g) {
  out += '{';
  detail::json_key(out, "id");
  detail::append_quoted(out, g.id);
  out += ',';
  detail::json_posture(out, "pre_grasp_posture", g.pre_grasp_posture);
  out += ',';
  detail::json_posture(out, "grasp_posture", g.grasp_posture);
  out += ",\"grasp_pose\":{";
  detail::json_header(out, g.pose_frame_id);
  out += ",\"pose\":{\"position\":";
  detail::json_xyz(out, g.grasp_pose.translation());
  const Quat q(g.grasp_pose.linear());
  out += ",\"orientation\":{\"x\":";
  detail::append_ros_number(out, q.x(), true);
  out += ",\"y\":";
  detail::append_ros_number(out, q.y(), true);
  out += ",\"z\":";
  detail::append_ros_number(out, q.z(), true);
  out += ",\"w\":";
  detail::append_ros_number(out, q.w(), true);
  out += "}}},\"grasp_quality\":";
  detail::append_ros_number(out, g.grasp_quality, true);
  out += ',';
  detail::json_translation(out, "pre_grasp_approach", g.pre_grasp_approach);
  out += ',';
  detail::json_translation(out, "post_grasp_retreat", g.post_grasp_retreat);
  out += ',';
  detail::json_translation(out, "post_place_retreat", g.post_place_retreat);
  out += ",\"max_contact_force\":";
  detail::append_ros_number(out, g.max_contact_force, true);
  out += ',';
  detail::json_key(out, "allowed_touch_objects");
  detail::json_texts(out, g.allowed_touch_objects);
  out += '}';
}

/// The grasps as one JSON array, one object per grasp, ending in a newline.
inline std::string format_moveit_json(std::span<const MoveItGrasp> grasps) {
  std::string out = "[";
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    if (i > 0) out += ",\n";
    append_moveit_json(out, grasps[i]);
  }
  out += "]\n";
  return out;
}

}  // namespace graspdb
