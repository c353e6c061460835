#pragma once
// A real grasp for the exchange tests: the rubber Barrett hand from 20 cm above the bundled
// sphere scaled to a 4 cm radius, approaching along -z with the fingers open (eigen 0, -2),
// approached and closed by `develop_grasp` (what `graspdb grasp ... --pose 0,0,0.2,0,1,0,0
// --eigen 0,-2` does), as the `Grasp` record the planners store, its pre-grasp the start.

#include <string>

#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/develop_grasp.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/grasp.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace graspdb::test {

using ExchangeHand = Barrett<Rubber>;

inline const Object& exchange_sphere() {
  static const Object sphere(
      scaled_about_center_of_mass(load_mesh(std::string(GRASPDB_EXAMPLES_DATA_DIR) + "/sphere.off"), 0.08),
      "sphere.off");
  return sphere;
}

inline Grasp exchange_grasp() {
  const Hand<ExchangeHand>& hand = shared_hand<ExchangeHand>();
  Pose start_pose = Pose::Identity();
  start_pose.linear() = Quat(0.0, 1.0, 0.0, 0.0).toRotationMatrix();
  start_pose.translation() = Vec3(0.0, 0.0, 0.2);
  const auto start = HandState<ExchangeHand>::at(hand, start_pose,
                                                 eigengrasp_to_dofs(hand, Eigen::Vector2d(0.0, -2.0)));
  HandScratch<ExchangeHand> scratch;
  DevelopOptions options;
  options.approach_distance = 0.5;
  const DevelopedGrasp<ExchangeHand> d = develop_grasp(hand, start, exchange_sphere(), scratch, options);
  Grasp g;
  g.hand = std::string(hand.name());
  g.pregrasp_pose = start.pose;
  g.pregrasp_dofs.assign(start.dofs.data(), start.dofs.data() + start.dofs.size());
  g.pregrasp_eigen = {0.0, -2.0};
  g.grasp_pose = d.closed.pose;
  g.grasp_dofs.assign(d.closed.dofs.data(), d.closed.dofs.data() + d.closed.dofs.size());
  g.grasp_joints.assign(d.closed.joints.data(), d.closed.joints.data() + d.closed.joints.size());
  g.contacts = d.contacts;
  g.epsilon = d.quality.epsilon;
  g.volume = d.quality.volume;
  return g;
}

}  // namespace graspdb::test
