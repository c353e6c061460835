#pragma once
/// \file
/// A hand and the object it grasps as one triangle mesh, for OBJ and PLY exports and pictures:
/// every link's convex shapes tessellated (`shape_mesh`, inscribed in the shapes) and placed
/// by forward kinematics, the palm where the grasp puts it. Metres, in the object frame (the
/// frame graspdb's grasp poses are in). The result is a soup of closed convex pieces, not one
/// watertight solid: links overlap at their hinges and touch the object.

#include <string>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/exchange/detail/grasp_posture.hpp"
#include "graspdb/geometry/shape_mesh.hpp"
#include "graspdb/geometry/trimesh.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/planner/grasp.hpp"

namespace graspdb {

/// Appends `part`, each vertex mapped by `pose`, to `mesh`.
inline void append_mesh(TriMesh& mesh, const TriMesh& part, const Pose& pose) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vec3& v : part.vertices) mesh.vertices.push_back(pose * v);
  for (const Triangle& t : part.triangles) mesh.triangles.push_back({base + t[0], base + t[1], base + t[2]});
}

/// Each shape of the hand tessellated once (`Hand::shapes()` order, shape frame), so posing it
/// in many grasps costs only the vertex transforms.
template <HandModel H>
class HandShapeMeshes {
 public:
  /// `subdivisions` as in `shape_mesh`.
  explicit HandShapeMeshes(const Hand<H>& hand, int subdivisions = 2) : hand_(&hand) {
    for (const PlacedShape& s : hand.shapes()) meshes_.push_back(shape_mesh(s.shape, subdivisions));
  }

  /// The hand's links at joint values `joints` with the palm frame at `palm` (palm frame into
  /// the target frame), as one mesh.
  TriMesh posed(const typename Hand<H>::JointValues& joints, const Pose& palm) const {
    typename Hand<H>::LinkPoses links;
    hand_->forward_kinematics(joints, links);
    TriMesh mesh;
    for (std::size_t s = 0; s < meshes_.size(); ++s) {
      const int k = hand_->shape_link(static_cast<int>(s));
      const Pose at = palm * links[static_cast<std::size_t>(k)] * hand_->shapes()[s].offset;
      append_mesh(mesh, meshes_[s], at);
    }
    return mesh;
  }

 private:
  const Hand<H>* hand_;
  std::vector<TriMesh> meshes_;
};

/// The object's mesh (object frame) and the hand closed at grasp `g` (its `grasp_pose` places
/// the approach frame, its `grasp_joints` shape the links) as one mesh in the object frame.
/// Throws `Error` naming `input` (the grasp, e.g. "result.json grasp 3") when the grasp's joint
/// count is not the hand's.
template <HandModel H>
TriMesh grasp_scene_mesh(const TriMesh& object, const HandShapeMeshes<H>& hand_meshes,
                         const Hand<H>& hand, const Grasp& g, const std::string& input) {
  const auto joints = detail::fixed_values<Hand<H>::joint_count>(g.grasp_joints, hand.name(), input,
                                                                 "grasp.joint_values");
  const Pose palm = g.grasp_pose * hand.approach_frame().inverse(Eigen::Isometry);
  TriMesh mesh = object;
  append_mesh(mesh, hand_meshes.posed(joints, palm), Pose::Identity());
  return mesh;
}

}  // namespace graspdb
