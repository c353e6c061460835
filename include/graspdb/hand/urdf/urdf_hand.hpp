#pragma once
/// \file
/// A hand as its URDF describes it: links with their collision shapes, joints with origins,
/// axes, limits and mimic couplings, in tree order. Plain data, already checked by its reader
/// (`read_urdf_hand`, in read_urdf_hand.hpp); the facts derived from it (DOFs, couplings,
/// forward kinematics) are free functions in urdf_dofs.hpp and urdf_kinematics.hpp.
/// Units are the URDF's: metres and radians.

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "graspdb/core/types.hpp"

namespace graspdb {

/// A `<box>`: half its `size` along each axis of the shape's frame.
struct UrdfBox {
  Vec3 half_extents = Vec3::Zero();
};

/// A `<cylinder>`: its axis is the shape frame's z, centred on the origin.
struct UrdfCylinder {
  double radius = 0.0;
  /// Half the URDF's `length`.
  double half_height = 0.0;
};

/// A `<sphere>` centred on the shape frame's origin.
struct UrdfSphere {
  double radius = 0.0;
};

/// A `<mesh>`, read and reduced to the vertices of its convex hull, `scale` applied (per
/// axis of the shape frame), so the shape is the hull of `hull_vertices`. A mesh of several
/// separate bodies (connected parts) is one `UrdfMesh` per body, each in its own
/// `UrdfCollision`.
struct UrdfMesh {
  /// The file read, after resolving the URDF's `filename` (relative to the URDF's folder,
  /// `file://` or `package://`).
  std::string path;
  Vec3 scale = Vec3::Ones();
  std::vector<Vec3> hull_vertices;
};

using UrdfGeometry = std::variant<UrdfBox, UrdfCylinder, UrdfSphere, UrdfMesh>;

/// A shape of a `<collision>` element, placed by its `origin` in its link's frame (a mesh of
/// several bodies gives one per body).
struct UrdfCollision {
  Pose origin = Pose::Identity();
  UrdfGeometry geometry;
};

/// A `<link>`: its name as written and its collision shapes in the file's order.
struct UrdfLink {
  std::string name;
  std::vector<UrdfCollision> collisions;
};

/// The joint types a hand may have (floating and planar joints are refused on reading).
enum class UrdfJointKind { revolute, continuous, prismatic, fixed };

/// "revolute", "continuous", "prismatic" or "fixed".
constexpr const char* urdf_joint_kind_name(UrdfJointKind kind) noexcept {
  switch (kind) {
    case UrdfJointKind::revolute: return "revolute";
    case UrdfJointKind::continuous: return "continuous";
    case UrdfJointKind::prismatic: return "prismatic";
    case UrdfJointKind::fixed: return "fixed";
  }
  return "fixed";
}

/// True for the joints that move (all but fixed).
constexpr bool is_movable(UrdfJointKind kind) noexcept { return kind != UrdfJointKind::fixed; }

/// A `<mimic>`: this joint's value is `multiplier * value(joint) + offset`.
struct UrdfMimic {
  std::string joint;
  double multiplier = 1.0;
  double offset = 0.0;
};

/// A `<joint>`. Its child link's frame is `origin * motion(value)` in the parent link's
/// frame, with motion a rotation by `value` radians about `axis` (revolute, continuous) or a
/// translation by `value` metres along it (prismatic).
struct UrdfJoint {
  std::string name;
  UrdfJointKind kind = UrdfJointKind::fixed;
  /// Indices into `UrdfHand::links`; the parent comes before the child.
  std::size_t parent = 0;
  std::size_t child = 0;
  Pose origin = Pose::Identity();
  /// A unit vector in the joint frame (x for a fixed joint, which has none).
  Vec3 axis = Vec3::UnitX();
  /// The value's range: the file's `<limit>`; a continuous joint without limits gets
  /// [-pi, pi]; a fixed joint [0, 0].
  double lower = 0.0;
  double upper = 0.0;
  std::optional<UrdfMimic> mimic;
};

/// A whole hand in tree order: `links[0]` is the root, and `joints[i]` is the joint whose
/// child is `links[i + 1]`, so every joint comes after the joint that moves its parent
/// (breadth first from the root; siblings by joint name, as urdfdom keeps them).
struct UrdfHand {
  /// The URDF file as given to the reader: errors about this hand name it.
  std::string source;
  /// The `<robot name=...>`.
  std::string name;
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
};

}  // namespace graspdb
