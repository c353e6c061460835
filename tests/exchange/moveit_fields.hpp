#pragma once
// The exchange tests' view of a written moveit_msgs/Grasp: its scalars flattened to paths
// ("grasp_pose.pose.position.x", "grasp_posture.points.0.positions.3"), each value as text
// (strings unquoted, numbers in the writer's shortest form), so the YAML and the JSON form are
// checked against the message by one function, to the bit.

#include <gtest/gtest.h>

#include <charconv>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <system_error>
#include <vector>

#include "graspdb/exchange/detail/ros_text.hpp"
#include "graspdb/exchange/moveit_grasp.hpp"

namespace graspdb::test {

using MessageFields = std::map<std::string, std::string>;

/// The number at `path` (a failure, and NaN, when it is missing or not a number).
inline double field_number(const MessageFields& fields, const std::string& path) {
  const auto it = fields.find(path);
  if (it == fields.end()) {
    ADD_FAILURE() << "no field " << path;
    return std::numeric_limits<double>::quiet_NaN();
  }
  double value = 0.0;
  const char* end = it->second.data() + it->second.size();
  const auto [ptr, ec] = std::from_chars(it->second.data(), end, value);
  if (ec != std::errc() || ptr != end) {
    ADD_FAILURE() << path << " is not a number: " << it->second;
    return std::numeric_limits<double>::quiet_NaN();
  }
  return value;
}

inline std::string field_text(const MessageFields& fields, const std::string& path) {
  const auto it = fields.find(path);
  if (it == fields.end()) {
    ADD_FAILURE() << "no field " << path;
    return {};
  }
  return it->second;
}

/// How many items the list at `path` has (items are `path.0`, `path.1`, ...).
inline std::size_t field_count(const MessageFields& fields, const std::string& path) {
  std::size_t n = 0;
  while (fields.count(path + "." + std::to_string(n)) || fields.count(path + "." + std::to_string(n) + ".x")) ++n;
  return n;
}

inline void expect_header(const MessageFields& f, const std::string& p, const std::string& frame) {
  EXPECT_EQ(field_text(f, p + "header.frame_id"), frame) << p;
  EXPECT_EQ(field_number(f, p + "header.seq"), 0.0) << p;
  EXPECT_EQ(field_number(f, p + "header.stamp.secs"), 0.0) << p;
  EXPECT_EQ(field_number(f, p + "header.stamp.nsecs"), 0.0) << p;
}

inline void expect_posture(const MessageFields& f, const std::string& p, const MoveItPosture& m) {
  expect_header(f, p, m.frame_id);
  ASSERT_EQ(field_count(f, p + "joint_names"), m.joint_names.size()) << p;
  for (std::size_t i = 0; i < m.joint_names.size(); ++i) {
    EXPECT_EQ(field_text(f, p + "joint_names." + std::to_string(i)), m.joint_names[i]);
  }
  const std::string point = p + "points.0.";
  ASSERT_EQ(field_count(f, point + "positions"), m.positions.size()) << p;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_EQ(field_number(f, point + "positions." + std::to_string(i)), m.positions[i]) << p << i;
  }
  EXPECT_EQ(field_count(f, point + "velocities"), 0u);
  const auto [secs, nsecs] = detail::ros_duration(m.time_from_start);
  EXPECT_EQ(field_number(f, point + "time_from_start.secs"), static_cast<double>(secs));
  EXPECT_EQ(field_number(f, point + "time_from_start.nsecs"), static_cast<double>(nsecs));
  EXPECT_FALSE(f.count(p + "points.1.positions.0")) << "one trajectory point";
}

inline void expect_translation(const MessageFields& f, const std::string& p, const MoveItTranslation& m) {
  expect_header(f, p + "direction.", m.frame_id);
  EXPECT_EQ(field_number(f, p + "direction.vector.x"), m.direction.x()) << p;
  EXPECT_EQ(field_number(f, p + "direction.vector.y"), m.direction.y()) << p;
  EXPECT_EQ(field_number(f, p + "direction.vector.z"), m.direction.z()) << p;
  EXPECT_EQ(field_number(f, p + "desired_distance"), m.desired_distance) << p;
  EXPECT_EQ(field_number(f, p + "min_distance"), m.min_distance) << p;
}

/// Checks that `f` (the fields under `p`, e.g. "" or "2.") hold exactly message `m`: every
/// number bit for bit, the orientation in ROS's x y z w order, and that the orientation read
/// back is `m`'s rotation to 1e-12.
inline void expect_message(const MessageFields& f, const std::string& p, const MoveItGrasp& m) {
  EXPECT_EQ(field_text(f, p + "id"), m.id);
  expect_posture(f, p + "pre_grasp_posture.", m.pre_grasp_posture);
  expect_posture(f, p + "grasp_posture.", m.grasp_posture);
  expect_header(f, p + "grasp_pose.", m.pose_frame_id);
  const std::string pose = p + "grasp_pose.pose.";
  const Vec3 t = m.grasp_pose.translation();
  EXPECT_EQ(field_number(f, pose + "position.x"), t.x());
  EXPECT_EQ(field_number(f, pose + "position.y"), t.y());
  EXPECT_EQ(field_number(f, pose + "position.z"), t.z());
  const Quat q(m.grasp_pose.linear());
  const Quat read(field_number(f, pose + "orientation.w"), field_number(f, pose + "orientation.x"),
                  field_number(f, pose + "orientation.y"), field_number(f, pose + "orientation.z"));
  EXPECT_EQ(read.coeffs(), q.coeffs());  // Eigen's coeffs are x y z w
  EXPECT_LT((read.toRotationMatrix() - m.grasp_pose.linear()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(field_number(f, p + "grasp_quality"), m.grasp_quality);
  expect_translation(f, p + "pre_grasp_approach.", m.pre_grasp_approach);
  expect_translation(f, p + "post_grasp_retreat.", m.post_grasp_retreat);
  expect_translation(f, p + "post_place_retreat.", m.post_place_retreat);
  EXPECT_EQ(field_number(f, p + "max_contact_force"), m.max_contact_force);
  ASSERT_EQ(field_count(f, p + "allowed_touch_objects"), m.allowed_touch_objects.size());
  for (std::size_t i = 0; i < m.allowed_touch_objects.size(); ++i) {
    EXPECT_EQ(field_text(f, p + "allowed_touch_objects." + std::to_string(i)), m.allowed_touch_objects[i]);
  }
}

}  // namespace graspdb::test
