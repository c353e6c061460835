#pragma once
/// \file
/// What a viewer page shows, hand-independent: objects (triangle meshes at graspable size),
/// hands (their collision shapes as parameters: a box's half extents, a polytope's vertices),
/// and tables of grasps, each grasp holding every hand shape's pose at its pre-grasp and at
/// its grasp (so the page needs no kinematics and shows any hand), its contacts and its
/// qualities. Metres, object frame. `viewer_page.hpp` writes a scene as a page.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "graspdb/contact/contact.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/exchange/detail/grasp_posture.hpp"
#include "graspdb/geometry/convex_shapes.hpp"
#include "graspdb/geometry/trimesh.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/planner/grasp.hpp"

namespace graspdb {

/// One collision shape of a hand: the shape in its own frame and the link it belongs to.
struct ViewerShape {
  std::string link;
  AnyShape shape;
};

/// A hand as the page draws it: its name and its shapes in `Hand::shapes()` order.
struct ViewerHand {
  std::string name;
  std::vector<ViewerShape> shapes;
};

/// An object: its mesh at graspable size (scale 1, m, object frame) and the point its scaled
/// versions are scaled about (the mesh's centre of mass: `scaled_model_mesh`).
struct ViewerModel {
  std::string name;
  TriMesh mesh;
  Vec3 scale_center = Vec3::Zero();
};

/// One grasp as drawn: every shape's pose (shape frame into the object frame) open at the
/// pre-grasp and closed at the grasp, its contacts, qualities and, for a grasp a database
/// planner transferred, the neighbour and scale it came from (empty name and NaN otherwise).
struct ViewerGrasp {
  /// How the input names the grasp (`grasps.3`, a database's grasp id), shown in its row.
  std::string id;
  std::vector<Pose> pregrasp_shapes;
  std::vector<Pose> grasp_shapes;
  std::vector<Contact> contacts;
  double epsilon = 0.0;
  double volume = 0.0;
  std::string neighbour;
  double neighbour_scale = std::nan("");
};

/// One grasp table: the grasps of hand `hand` on model `model` at `scale` (indices into the
/// scene's `models` and `hands`), in the order the page lists them.
struct ViewerGraspSet {
  std::size_t model = 0;
  double scale = 1.0;
  std::size_t hand = 0;
  std::vector<ViewerGrasp> grasps;
};

/// Everything one page shows; `title` heads it (the input's name).
struct ViewerScene {
  std::string title;
  std::vector<ViewerModel> models;
  std::vector<ViewerHand> hands;
  std::vector<ViewerGraspSet> sets;
};

/// `hand`'s name and shapes.
template <HandModel H>
ViewerHand viewer_hand(const Hand<H>& hand) {
  ViewerHand out{std::string(hand.name()), {}};
  for (std::size_t s = 0; s < hand.shapes().size(); ++s) {
    out.shapes.push_back({std::string(hand.link(hand.shape_link(static_cast<int>(s))).name),
                          hand.shapes()[s].shape});
  }
  return out;
}

namespace detail {

/// Every shape of `hand` placed with its palm at `palm` and its joints at `joints`.
template <HandModel H>
std::vector<Pose> posed_shapes(const Hand<H>& hand, const typename Hand<H>::JointValues& joints,
                               const Pose& palm) {
  typename Hand<H>::LinkPoses links;
  hand.forward_kinematics(joints, links);
  std::vector<Pose> out;
  out.reserve(hand.shapes().size());
  for (std::size_t s = 0; s < hand.shapes().size(); ++s) {
    const auto k = static_cast<std::size_t>(hand.shape_link(static_cast<int>(s)));
    out.push_back(palm * links[k] * hand.shapes()[s].offset);
  }
  return out;
}

}  // namespace detail

/// `g` as drawn with `hand`, named `id`: its poses place the hand's approach frame, its DOFs
/// (pre-grasp) and joint values (grasp) shape the links. Throws `Error` naming `input` (e.g.
/// "plan.json grasps.3") when a count is not the hand's.
template <HandModel H>
ViewerGrasp viewer_grasp(const Hand<H>& hand, const Grasp& g, std::string id, const std::string& input) {
  const auto pre_dofs = detail::fixed_values<Hand<H>::dof>(g.pregrasp_dofs, hand.name(), input,
                                                           "pregrasp.dofs");
  const auto joints = detail::fixed_values<Hand<H>::joint_count>(g.grasp_joints, hand.name(), input,
                                                                 "grasp.joint_values");
  const Pose to_palm = hand.approach_frame().inverse(Eigen::Isometry);
  ViewerGrasp out;
  out.id = std::move(id);
  out.pregrasp_shapes = detail::posed_shapes(hand, hand.joint_values(pre_dofs), g.pregrasp_pose * to_palm);
  out.grasp_shapes = detail::posed_shapes(hand, joints, g.grasp_pose * to_palm);
  out.contacts = g.contacts;
  out.epsilon = g.epsilon;
  out.volume = g.volume;
  return out;
}

/// Sorts a set's grasps by epsilon, largest first (a grasp without an epsilon, NaN, last);
/// stable, so equal grasps keep their order.
inline void sort_by_epsilon(std::vector<ViewerGrasp>& grasps) {
  std::stable_sort(grasps.begin(), grasps.end(), [](const ViewerGrasp& a, const ViewerGrasp& b) {
    if (std::isnan(b.epsilon)) return !std::isnan(a.epsilon);
    return a.epsilon > b.epsilon;
  });
}

}  // namespace graspdb
