#include <gtest/gtest.h>

#include <vector>

#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/grasp_quality.hpp"
#include "graspdb/hand/human.hpp"
#include "graspdb/hand/motion.hpp"
#include "graspdb/precompiled_hands.hpp"
#include "support.hpp"

namespace graspdb {
namespace {

/// The palm facing a vertical cylinder from +x, the fingers across its axis (the palm's z
/// axis, index to pinky, along the cylinder), wide open.
HandState<Human> facing_cylinder(const Hand<Human>& hand, const Eigen::Vector2d& eigen) {
  Mat3 r;
  r.col(2) = -Vec3::UnitX();  // approach direction
  r.col(1) = Vec3::UnitZ();   // across the fingers
  r.col(0) = r.col(1).cross(r.col(2));
  Pose pose = Pose::Identity();
  pose.linear() = r;
  pose.translation() = Vec3(0.2, 0.0, 0.0);
  return HandState<Human>::at(hand, pose, eigengrasp_to_dofs(hand, eigen));
}

TEST(HumanAutograsp, PowerGraspOfACylinderReachesFormClosure) {
  const Hand<Human> hand;
  HandScratch<Human> scratch;
  const Object cylinder(make_cylinder(0.035, 0.2, 64), "cylinder");
  const auto start = facing_cylinder(hand, {-3.0, -2.0});
  ASSERT_FALSE(in_collision(hand, start, cylinder, scratch));
  const auto approached = approach_until_contact(hand, start, cylinder, 0.3, scratch);
  ASSERT_TRUE(approached.contact);
  // The palm face starts 0.2 m from the axis: the hand travels less than 0.2 - 0.035 m.
  EXPECT_LT(approached.distance, 0.165 + 1e-9);
  const auto grasp = autograsp(hand, approached.state, cylinder, scratch);
  const std::vector<Contact> contacts(grasp.contacts.begin(), grasp.contacts.end());
  const auto quality = hand_grasp_quality(hand, cylinder, contacts, scratch);
  EXPECT_TRUE(quality.form_closure);
  EXPECT_GT(quality.epsilon, 0.01);
  EXPECT_GE(contacts.size(), 4u);
  test::expect_contacts_on_surface(hand, cylinder, contacts);
  EXPECT_FALSE(in_collision(hand, grasp.state, cylinder, scratch));
  // Fingertip contacts are soft (20 wrenches), the others point contacts (8).
  std::size_t expected = 0;
  for (const Contact& c : contacts) expected += hand.link(c.link).contact == LinkContact::soft ? 20 : 8;
  EXPECT_EQ(scratch.wrenches.size(), expected);
  // The abductions and the thumb base keep their pre-grasp values.
  for (const int d : {0, 4, 8, 12, 16, 17}) EXPECT_EQ(grasp.state.dofs[d], approached.state.dofs[d]);
}

TEST(HumanMotion, BackOffAlongTheHumanApproachDirection) {
  const Hand<Human> hand;
  HandScratch<Human> scratch;
  const Object cylinder(make_cylinder(0.035, 0.2, 64), "cylinder");
  const auto approached = approach_until_contact(hand, facing_cylinder(hand, {-3.0, -2.0}), cylinder, 0.3, scratch);
  // Pushed 1 cm further in, the hand backs off along +x of the object by about 1 cm.
  auto pushed = approached.state;
  pushed.pose.translation() += Vec3(-0.01, 0.0, 0.0);
  ASSERT_TRUE(in_collision(hand, pushed, cylinder, scratch, {false, false}));
  const auto r = back_off_until_free(hand, pushed, cylinder, 0.05, scratch);
  ASSERT_TRUE(r.free);
  EXPECT_NEAR(r.state.pose.translation().x(), approached.state.pose.translation().x(), 2e-4);
  EXPECT_NEAR(r.state.pose.translation().y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace graspdb
