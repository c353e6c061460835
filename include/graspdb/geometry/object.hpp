#pragma once
/// \file
/// An object prepared for grasping: its mesh, its mass properties and its collision tree,
/// computed once and then shared read-only by every query, planner and thread.

#include <filesystem>
#include <string>
#include <utility>

#include "graspdb/core/out_of_memory.hpp"
#include "graspdb/geometry/aabb_tree.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// A triangle-mesh object in its own frame (metres). Immutable after construction, so const
/// access from many threads is safe. The grasp-quality torque scale and the planners' search
/// ranges come from `max_radius()` and `approximate_radius()` about `center()`.
class Object {
 public:
  /// Validates `mesh`, then computes its mass properties and builds its AABB tree. Throws
  /// `Error` naming `name` for a mesh with no triangle of positive area, a non-finite vertex,
  /// an index out of range, coordinates outside the supported magnitudes
  /// (`check_mesh_magnitude`), or too little memory to prepare it.
  explicit Object(TriMesh mesh, std::string name = "mesh")
      : name_(std::move(name)), mesh_(std::move(mesh)) {
    validate(mesh_, name_);
    const std::string doing =
        "preparing " + std::to_string(mesh_.triangles.size()) + " triangles";
    naming_out_of_memory(name_, doing, [&] {
      try {
        properties_ = mass_properties(mesh_);
      } catch (const Error& e) {
        throw Error(name_, e.location(), e.reason());
      }
      tree_ = AabbTree(mesh_, name_);
    });
  }

  const std::string& name() const noexcept { return name_; }
  const TriMesh& mesh() const noexcept { return mesh_; }
  const MassProperties& properties() const noexcept { return properties_; }
  const AabbTree& tree() const noexcept { return tree_; }

  /// The centre of mass, or the surface centroid of a mesh that bounds no solid (object frame).
  const Vec3& center() const noexcept { return properties_.center; }
  /// Largest vertex distance from `center()` (m): GraspIt!'s torque scale.
  double max_radius() const noexcept { return properties_.max_radius; }
  /// The paper's size measure: mean + 2 standard deviations of the surface's distance from
  /// `center()` (m).
  double approximate_radius() const noexcept { return properties_.approximate_radius; }

 private:
  std::string name_;
  TriMesh mesh_;
  MassProperties properties_;
  AabbTree tree_;
};

/// Loads a mesh file of any supported format and prepares it; the object is named by the path.
inline Object load_object(const std::filesystem::path& path) {
  return Object(load_mesh(path), path.string());
}

}  // namespace graspdb
