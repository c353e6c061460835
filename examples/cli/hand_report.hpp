#pragma once
// JSON and table pieces shared by the subcommands that print hands and grasps (README.md,
// "The graspdb CLI"): a pose is {"position": [x, y, z], "orientation": [w, x, y, z]} in metres, a
// contact {"point", "normal", "mu", "link"} with the inward normal and the link's name.

#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "json.hpp"
#include "graspdb/contact/contact.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/hand/hand.hpp"

namespace graspdb::cli {

inline void write_pose(JsonWriter& json, const Pose& pose) {
  const Quat q(pose.linear());
  json.field("position", Vec3(pose.translation()));
  json.field("orientation", Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
}

/// A pre-grasp's posture: `dofs` (the DOF values, rad or m) and `eigen` (the eigengrasp
/// amplitudes), after `joints`, the DOF values under their old name (dropped in 1.0).
template <class Dofs, class Amplitudes>
void write_pregrasp_posture(JsonWriter& json, const Dofs& dofs, const Amplitudes& eigen) {
  json.field("joints", dofs).field("eigen", eigen).field("dofs", dofs);
}

/// A grasp's posture: `dofs` (the DOF values) and `joint_values` (each joint's value, ratio
/// times its DOF unless a breakaway clutch holds it), after their old names `joints` and
/// `joint_angles` (dropped in 1.0).
template <class Dofs, class JointValues>
void write_grasp_posture(JsonWriter& json, const Dofs& dofs, const JointValues& joint_values) {
  json.field("joints", dofs).field("joint_angles", joint_values);
  json.field("dofs", dofs).field("joint_values", joint_values);
}

template <HandModel H>
void write_contacts(JsonWriter& json, const Hand<H>& hand, std::span<const Contact> contacts) {
  json.key("contacts").begin_array();
  for (const Contact& c : contacts) {
    json.begin_object();
    json.field("point", c.point).field("normal", c.normal).field("mu", c.mu);
    json.field("link", hand.link(c.link).name);
    json.end_object();
  }
  json.end_array();
}

/// `--pose x,y,z,qw,qx,qy,qz` as a pose (the quaternion is normalised; zero is refused).
inline Pose parse_pose(const Arguments& args, const std::string& flag) {
  if (!args.value(flag)) throw UsageError("missing " + flag + " x,y,z,qw,qx,qy,qz");
  const std::vector<double> v = args.numbers(flag, 7, {});
  const Quat q(v[3], v[4], v[5], v[6]);
  if (!(q.norm() > 1e-12)) throw UsageError(flag + ": the quaternion is zero");
  Pose pose = Pose::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = Vec3(v[0], v[1], v[2]);
  return pose;
}

/// `--eigen a1,a2,...` with one amplitude per eigengrasp (default all zero: the origin).
template <HandModel H>
typename Hand<H>::Amplitudes parse_eigen(const Arguments& args) {
  const std::vector<double> a = args.numbers(
      "--eigen", static_cast<std::size_t>(Hand<H>::eigengrasp_dim),
      std::vector<double>(static_cast<std::size_t>(Hand<H>::eigengrasp_dim), 0.0));
  typename Hand<H>::Amplitudes out;
  for (int e = 0; e < out.size(); ++e) out[e] = a[static_cast<std::size_t>(e)];
  return out;
}

inline void print_vector(const char* label, const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::printf("  %-12s", label);
  for (Eigen::Index i = 0; i < v.size(); ++i) std::printf(" %.6g", v[i]);
  std::printf("\n");
}

}  // namespace graspdb::cli
