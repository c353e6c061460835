#pragma once
/// \file
/// Reading a hand's URDF into a checked `UrdfHand` through urdfdom (Debian's
/// liburdfdom-dev; link `graspdb::urdf`). Collision meshes are read with graspdb's mesh
/// readers (OFF, OBJ, STL, PLY), scaled and reduced to their convex hulls.

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/convex_shapes.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/hand/urdf/detail/mesh_parts.hpp"
#include "graspdb/hand/urdf/detail/urdf_mesh_path.hpp"
#include "graspdb/hand/urdf/detail/urdfdom_model.hpp"
#include "graspdb/hand/urdf/urdf_dofs.hpp"
#include "graspdb/hand/urdf/urdf_hand.hpp"

namespace graspdb {

/// How `read_urdf_hand` resolves what the file leaves open.
struct UrdfReadOptions {
  /// The folder of each ROS package a `package://NAME/...` mesh path may name.
  std::map<std::string, std::filesystem::path> packages;
};

namespace detail {

/// Converts and checks urdfdom's model; `source` names the file in errors.
class UrdfHandBuilder {
 public:
  UrdfHandBuilder(const urdf::ModelInterface& model, std::string source,
                  std::filesystem::path folder, const UrdfReadOptions& options)
      : model_(model), folder_(std::move(folder)), options_(options) {
    hand_.source = std::move(source);
    hand_.name = model.getName();
  }

  UrdfHand build() {
    check_joints();
    const urdf::LinkConstSharedPtr root = model_.getRoot();
    add_link(*root);
    for (std::size_t next = 0; next < hand_.links.size(); ++next) add_children(next);
    for (const auto& [name, link] : model_.links_) {
      if (!index_of_link_.contains(name)) {
        throw Error(hand_.source, "link '" + name + "'",
                    "kinematic loop: not reachable from the root link '" + root->name + "'");
      }
    }
    return std::move(hand_);
  }

 private:
  // Every joint's type, and every link the child of at most one joint.
  void check_joints() const {
    std::map<std::string, std::string> parent_joint_of_link;
    for (const auto& [name, joint] : model_.joints_) {
      if (joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR) {
        throw Error(hand_.source, "joint '" + name + "'",
                    std::string(joint->type == urdf::Joint::FLOATING ? "floating" : "planar") +
                        " joints are not supported (revolute, continuous, prismatic, fixed)");
      }
      if (joint->type == urdf::Joint::UNKNOWN) {
        throw Error(hand_.source, "joint '" + name + "'", "unknown joint type");
      }
      const auto [at, fresh] = parent_joint_of_link.emplace(joint->child_link_name, name);
      if (!fresh) {
        throw Error(
            hand_.source, "link '" + joint->child_link_name + "'",
            "has two parents (joints '" + at->second + "' and '" + name + "'): a kinematic loop");
      }
    }
  }

  // Breadth first from the root, siblings in urdfdom's order (by joint name): every link
  // comes after its parent.
  void add_children(std::size_t parent) {
    const urdf::LinkConstSharedPtr link = model_.getLink(hand_.links[parent].name);
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      const urdf::LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
      if (index_of_link_.contains(child->name)) {
        throw Error(hand_.source, "joint '" + joint->name + "'",
                    "kinematic loop: link '" + child->name + "' is reached twice");
      }
      add_link(*child);
      hand_.joints.push_back(convert_joint(*joint, parent, hand_.links.size() - 1));
    }
  }

  void add_link(const urdf::Link& link) {
    index_of_link_[link.name] = hand_.links.size();
    UrdfLink out;
    out.name = link.name;
    for (std::size_t c = 0; c < link.collision_array.size(); ++c) {
      const std::string location = "link '" + link.name + "': collision " + std::to_string(c + 1);
      const urdf::Collision& collision = *link.collision_array[c];
      if (!collision.geometry) throw Error(hand_.source, location, "no geometry");
      const Pose origin = pose(collision.origin, location);
      for (UrdfGeometry& g : geometries(*collision.geometry, location)) out.collisions.push_back({origin, std::move(g)});
    }
    hand_.links.push_back(std::move(out));
  }

  UrdfJoint convert_joint(const urdf::Joint& joint, std::size_t parent, std::size_t child) const {
    const std::string location = "joint '" + joint.name + "'";
    UrdfJoint out;
    out.name = joint.name;
    out.parent = parent;
    out.child = child;
    out.origin = pose(joint.parent_to_joint_origin_transform, location + ": origin");
    switch (joint.type) {
      case urdf::Joint::REVOLUTE: out.kind = UrdfJointKind::revolute; break;
      case urdf::Joint::CONTINUOUS: out.kind = UrdfJointKind::continuous; break;
      case urdf::Joint::PRISMATIC: out.kind = UrdfJointKind::prismatic; break;
      default: out.kind = UrdfJointKind::fixed; break;
    }
    if (joint.mimic) {
      out.mimic = UrdfMimic{joint.mimic->joint_name,
                            finite(joint.mimic->multiplier, location + ": mimic multiplier"),
                            finite(joint.mimic->offset, location + ": mimic offset")};
    }
    if (!is_movable(out.kind)) return out;
    const Vec3 axis = vector(joint.axis, location + ": axis");
    if (axis.norm() == 0.0) throw Error(hand_.source, location + ": axis", "is the zero vector");
    out.axis = axis.normalized();
    if (out.kind == UrdfJointKind::continuous &&
        (!joint.limits || !(joint.limits->lower < joint.limits->upper))) {
      out.lower = -std::numbers::pi;
      out.upper = std::numbers::pi;
      return out;
    }
    if (!joint.limits) throw Error(hand_.source, location, "has no <limit>");
    out.lower = finite(joint.limits->lower, location + ": limit lower");
    out.upper = finite(joint.limits->upper, location + ": limit upper");
    if (out.lower > out.upper) {
      throw Error(hand_.source, location + ": limit", "lower exceeds upper");
    }
    return out;
  }

  /// The shape of a `<geometry>`: one, or one per separate body of a mesh.
  std::vector<UrdfGeometry> geometries(const urdf::Geometry& shape, const std::string& location) const {
    switch (shape.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(shape);
        return {UrdfBox{0.5 * size(vector(box.dim, location + ": box size"), location)}};
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(shape);
        return {UrdfCylinder{length(cylinder.radius, location + ": cylinder radius"),
                             0.5 * length(cylinder.length, location + ": cylinder length")}};
      }
      case urdf::Geometry::SPHERE: {
        const auto& sphere = static_cast<const urdf::Sphere&>(shape);
        return {UrdfSphere{length(sphere.radius, location + ": sphere radius")}};
      }
      case urdf::Geometry::MESH: break;
    }
    const auto& mesh = static_cast<const urdf::Mesh&>(shape);
    UrdfMesh out;
    out.scale = vector(mesh.scale, location + ": mesh scale");
    const std::filesystem::path path =
        resolve_urdf_mesh_path(mesh.filename, folder_, options_.packages, hand_.source, location);
    out.path = path.string();
    TriMesh triangles;
    try {
      triangles = load_mesh(path);
    } catch (const Error& e) {
      std::string reason = "cannot read mesh '" + mesh.filename + "' (" + out.path + ")";
      if (!e.location().empty()) reason += ": " + e.location();
      throw Error(hand_.source, location, reason + ": " + e.reason());
    }
    if (triangles.vertices.empty()) {
      throw Error(hand_.source, location, "mesh '" + mesh.filename + "' has no vertices");
    }
    for (Vec3& v : triangles.vertices) v = v.cwiseProduct(out.scale);
    std::vector<UrdfGeometry> parts;
    for (const std::vector<Vec3>& part : mesh_part_vertices(triangles)) {
      const ConvexPolytope hull(part);
      out.hull_vertices.assign(hull.vertices().begin(), hull.vertices().end());
      parts.push_back(out);
    }
    return parts;
  }

  Pose pose(const urdf::Pose& p, const std::string& location) const {
    const Vec3 position = vector(p.position, location + ": xyz");
    const Eigen::Vector4d q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
    if (!q.allFinite()) throw Error(hand_.source, location + ": rpy", "is not finite");
    Pose out = Pose::Identity();
    out.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    out.translation() = position;
    return out;
  }

  Vec3 vector(const urdf::Vector3& v, const std::string& location) const {
    const Vec3 out(v.x, v.y, v.z);
    if (!out.allFinite()) throw Error(hand_.source, location, "is not finite");
    return out;
  }

  Vec3 size(const Vec3& v, const std::string& location) const {
    if ((v.array() < 0.0).any()) throw Error(hand_.source, location, "box size is negative");
    return v;
  }

  double finite(double value, const std::string& location) const {
    if (!std::isfinite(value)) throw Error(hand_.source, location, "is not finite");
    return value;
  }

  double length(double value, const std::string& location) const {
    if (!(finite(value, location) >= 0.0)) throw Error(hand_.source, location, "is negative");
    return value;
  }

  const urdf::ModelInterface& model_;
  std::filesystem::path folder_;
  const UrdfReadOptions& options_;
  UrdfHand hand_;
  std::map<std::string, std::size_t> index_of_link_;
};

}  // namespace detail

/// Reads the URDF at `path` into a checked `UrdfHand`. Throws `Error` naming `path` and the
/// element when the file cannot be read or is not URDF (not XML, no <robot>, a malformed
/// element: urdfdom's words), a joint names a missing link, a link has two parents or is
/// cut off from the root (a kinematic loop), a joint is floating or planar, a number is not
/// finite, a movable joint's axis is zero, a collision mesh cannot be read (naming its
/// path), a mimic names an unknown joint or mimic chains loop, or no joint moves. Safe to
/// call from several threads: urdfdom reports through console_bridge's one global handler,
/// so the parses themselves take turns.
inline UrdfHand read_urdf_hand(const std::filesystem::path& path,
                               const UrdfReadOptions& options = {}) {
  const std::string source = path.string();
  const std::vector<char> bytes = read_file_bytes(path);
  const urdf::ModelInterfaceSharedPtr model =
      detail::parse_urdfdom_model(std::string(bytes.begin(), bytes.end()), source);
  UrdfHand hand = detail::UrdfHandBuilder(*model, source, path.parent_path(), options).build();
  urdf_dofs(hand);  // checks the mimics and that some joint moves
  return hand;
}

}  // namespace graspdb
