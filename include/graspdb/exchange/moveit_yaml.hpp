#pragma once
/// \file
/// `moveit_msgs/Grasp` messages as YAML in the form `rostopic echo` prints and `rostopic pub
/// -f` reads back: one YAML document per grasp, each ended by a `---` line, every field of
/// the message present (ROS 1 names: headers with `seq`, `stamp.secs`, `stamp.nsecs`,
/// `frame_id`; durations as `secs`, `nsecs`). In Python, `yaml.safe_load_all` gives one dict
/// per grasp. Numbers are written in their shortest form that reads back to the same double;
/// strings double-quoted; orientations in ROS's `x y z w` order.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "graspdb/exchange/detail/ros_text.hpp"
#include "graspdb/exchange/moveit_grasp.hpp"

namespace graspdb {

namespace detail {

/// Writes YAML lines at a given indentation.
class YamlLines {
 public:
  explicit YamlLines(std::string& out) : out_(out) {}

  /// `key:` opening a nested mapping, one level deeper until `close()`.
  void open(std::string_view key) {
    line(key);
    out_ += '\n';
    ++depth_;
  }
  void close() { --depth_; }

  void number(std::string_view key, double value) {
    line(key);
    out_ += ' ';
    append_ros_number(out_, value, false);
    out_ += '\n';
  }
  void integer(std::string_view key, std::int64_t value) {
    line(key);
    out_ += ' ' + std::to_string(value) + '\n';
  }
  void text(std::string_view key, std::string_view value) {
    line(key);
    out_ += ' ';
    append_quoted(out_, value);
    out_ += '\n';
  }
  void numbers(std::string_view key, std::span<const double> values) {
    line(key);
    out_ += " [";
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i > 0) out_ += ", ";
      append_ros_number(out_, values[i], false);
    }
    out_ += "]\n";
  }
  void texts(std::string_view key, std::span<const std::string> values) {
    line(key);
    out_ += " [";
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i > 0) out_ += ", ";
      append_quoted(out_, values[i]);
    }
    out_ += "]\n";
  }
  /// A `- ` list item whose mapping follows, one level deeper (two spaces past the dash).
  void item() {
    out_.append(2 * static_cast<std::size_t>(depth_), ' ');
    out_ += "-\n";
    ++depth_;
  }

 private:
  void line(std::string_view key) {
    out_.append(2 * static_cast<std::size_t>(depth_), ' ');
    out_ += key;
    out_ += ':';
  }

  std::string& out_;
  int depth_ = 0;
};

inline void yaml_header(YamlLines& y, const std::string& frame_id) {
  y.open("header");
  y.integer("seq", 0);
  y.open("stamp");
  y.integer("secs", 0);
  y.integer("nsecs", 0);
  y.close();
  y.text("frame_id", frame_id);
  y.close();
}

inline void yaml_vector(YamlLines& y, std::string_view key, const Vec3& v) {
  y.open(key);
  y.number("x", v.x());
  y.number("y", v.y());
  y.number("z", v.z());
  y.close();
}

inline void yaml_posture(YamlLines& y, std::string_view key, const MoveItPosture& p) {
  y.open(key);
  yaml_header(y, p.frame_id);
  y.texts("joint_names", p.joint_names);
  y.open("points");
  y.item();
  y.numbers("positions", p.positions);
  y.numbers("velocities", {});
  y.numbers("accelerations", {});
  y.numbers("effort", {});
  const auto [secs, nsecs] = ros_duration(p.time_from_start);
  y.open("time_from_start");
  y.integer("secs", secs);
  y.integer("nsecs", nsecs);
  y.close();
  y.close();
  y.close();
  y.close();
}

inline void yaml_translation(YamlLines& y, std::string_view key, const MoveItTranslation& t) {
  y.open(key);
  y.open("direction");
  yaml_header(y, t.frame_id);
  yaml_vector(y, "vector", t.direction);
  y.close();
  y.number("desired_distance", t.desired_distance);
  y.number("min_distance", t.min_distance);
  y.close();
}

}  // namespace detail

/// One grasp as one YAML document (its fields, then the `---` line that ends it).
inline void append_moveit_yaml(std::string& out, const MoveItGrasp& g) {
  detail::YamlLines y(out);
  y.text("id", g.id);
  detail::yaml_posture(y, "pre_grasp_posture", g.pre_grasp_posture);
  detail::yaml_posture(y, "grasp_posture", g.grasp_posture);
  y.open("grasp_pose");
  detail::yaml_header(y, g.pose_frame_id);
  y.open("pose");
  detail::yaml_vector(y, "position", g.grasp_pose.translation());
  const Quat q(g.grasp_pose.linear());
  y.open("orientation");
  y.number("x", q.x());
  y.number("y", q.y());
  y.number("z", q.z());
  y.number("w", q.w());
  y.close();
  y.close();
  y.close();
  y.number("grasp_quality", g.grasp_quality);
  detail::yaml_translation(y, "pre_grasp_approach", g.pre_grasp_approach);
  detail::yaml_translation(y, "post_grasp_retreat", g.post_grasp_retreat);
  detail::yaml_translation(y, "post_place_retreat", g.post_place_retreat);
  y.number("max_contact_force", g.max_contact_force);
  y.texts("allowed_touch_objects", g.allowed_touch_objects);
  out += "---\n";
}

/// The grasps as a YAML stream of one document per grasp (see the file comment).
inline std::string format_moveit_yaml(std::span<const MoveItGrasp> grasps) {
  std::string out;
  for (const MoveItGrasp& g : grasps) append_moveit_yaml(out, g);
  return out;
}

}  // namespace graspdb
