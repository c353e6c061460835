// The hand-policy generator as a library (hand/urdf/urdf_hand_layout.hpp,
// hand/urdf/hand_policy_source.hpp): how a URDF maps onto a palm and chains, what the header
// says, and every refusal naming the file and the element. The compiled results are checked
// in generated_hands.cpp.

#include "graspdb/hand/urdf/hand_policy_source.hpp"

#include <gtest/gtest.h>

#include <string>

#include "graspdb/hand/urdf/read_urdf_hand.hpp"
#include "graspdb/hand/urdf/urdf_hand_layout.hpp"

namespace graspdb {
namespace {

const std::string generator_dir = GRASPDB_TEST_DATA_DIR "/urdf/generator/";

UrdfHand gripper() { return read_urdf_hand(generator_dir + "gripper.urdf"); }

std::size_t gripper_link(const UrdfHand& hand, const std::string& name) {
  for (std::size_t l = 0; l < hand.links.size(); ++l) {
    if (hand.links[l].name == name) return l;
  }
  ADD_FAILURE() << "no link " << name;
  return 0;
}

/// The error message of `f()`, or "" when it throws none.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfHandLayout, FoldsFixedLinksIntoTheirHostsAndTheRootIntoThePalm) {
  const UrdfHand hand = gripper();
  const UrdfHandLayout layout = layout_urdf_hand(hand, "palm");
  // Bodies: the palm (with root and plate), the left carriage, the left finger (with its pad),
  // the right finger.
  ASSERT_EQ(layout.bodies.size(), 4u);
  const UrdfBody& palm = layout.bodies[0];
  EXPECT_EQ(palm.link, gripper_link(hand, "palm"));
  EXPECT_EQ(palm.links.size(), 3u);
  EXPECT_EQ(layout.body_of_link[gripper_link(hand, "root")], 0u);
  EXPECT_EQ(layout.body_of_link[gripper_link(hand, "plate")], 0u);
  EXPECT_EQ(layout.body_of_link[gripper_link(hand, "left_pad")], layout.body_of_link[gripper_link(hand, "left_finger")]);
  // The root sits below the palm by the inverse of its fixed joint: 10 mm down, turned back.
  for (std::size_t i = 0; i < palm.links.size(); ++i) {
    if (palm.links[i] != gripper_link(hand, "root")) continue;
    const Pose root_to_palm = hand.joints[gripper_link(hand, "palm") - 1].origin;
    EXPECT_LT((palm.link_poses[i].matrix() - root_to_palm.inverse().matrix()).norm(), 1e-15);
  }
  // Two chains: left (turn, slide), right (slide).
  ASSERT_EQ(layout.chains.size(), 2u);
  EXPECT_EQ(layout.chains[0].size(), 2u);
  EXPECT_EQ(layout.chains[1].size(), 1u);
  EXPECT_FALSE(layout.bodies[1].has_geometry(hand));  // the carriage: a joint, no body
}

TEST(UrdfHandLayout, RefusesAFingerThatBranches) {
  const UrdfHand hand = read_urdf_hand(generator_dir + "branching.urdf");
  const std::string what = error_of([&] { layout_urdf_hand(hand); });
  EXPECT_NE(what.find("branching.urdf"), std::string::npos) << what;
  EXPECT_NE(what.find("link 'proximal'"), std::string::npos) << what;
  EXPECT_NE(what.find("serial chains"), std::string::npos) << what;
}

TEST(UrdfHandLayout, RefusesAPalmThatAJointMoves) {
  const UrdfHand hand = gripper();
  const std::string what = error_of([&] { layout_urdf_hand(hand, "left_finger"); });
  EXPECT_NE(what.find("palm link 'left_finger'"), std::string::npos) << what;
  EXPECT_NE(what.find("prismatic joint 'left_slide'"), std::string::npos) << what;
}

TEST(UrdfHandLayout, RefusesAnUnknownPalm) {
  const std::string what = error_of([] { layout_urdf_hand(gripper(), "wrist"); });
  EXPECT_NE(what.find("palm link 'wrist': no such link"), std::string::npos) << what;
}

TEST(HandPolicyName, TakesLowercaseWordsJoinedBySingleDashes) {
  for (const char* good : {"franka-hand", "allegro", "leap-v2", "a"}) EXPECT_TRUE(is_hand_policy_name(good)) << good;
  for (const char* bad : {"", "Franka", "2finger", "franka--hand", "franka-", "-franka", "franka_hand", "fr anka"}) {
    EXPECT_FALSE(is_hand_policy_name(bad)) << bad;
  }
  EXPECT_EQ(hand_policy_type_name("franka-hand"), "FrankaHand");
  EXPECT_EQ(hand_policy_type_name("barrett-urdf"), "BarrettUrdf");
  EXPECT_EQ(hand_policy_type_name("leap-v2"), "LeapV2");
}

HandPolicyConfig palm_config() {
  HandPolicyConfig config;
  config.palm_link = "palm";
  return config;
}

TEST(HandPolicySource, WritesTheSameHeaderForTheSameInputs) {
  const HandPolicyIdentity id{"test-gripper", {"From gripper.urdf."}};
  const std::string first = hand_policy_source(gripper(), palm_config(), id);
  EXPECT_EQ(first, hand_policy_source(gripper(), palm_config(), id));
  EXPECT_NE(first.find("struct TestGripper {"), std::string::npos);
  EXPECT_NE(first.find("/// From gripper.urdf."), std::string::npos);
  // The mimic: ratio -1, its 5 mm offset folded into the origin as a slide along -y.
  EXPECT_NE(first.find("prismatic_joint(\"right_slide\", 1, 1, {.xyz = {0.0, -0.075, 0.005}}, {0.0, -1.0, 0.0}, "
                       "{-0.065, 0.005}, -1.0)"),
            std::string::npos)
      << first;
  // The continuous joint, revolute within [-pi, pi].
  EXPECT_NE(first.find("revolute_joint(\"left_turn\", 0, 0, {.xyz = {0.0, 0.06, 0.005}}, {0.0, 0.0, 1.0}, "
                       "{-3.14159265358979, 3.14159265358979})"),
            std::string::npos)
      << first;
  EXPECT_NE(first.find("hull_at(hull_0"), std::string::npos);
}

TEST(HandPolicySource, ScalesAMeshIntoItsHull) {
  const std::string source = hand_policy_source(gripper(), palm_config(), {"test-gripper", {}});
  // pad.obj is 20 x 4 x 30 mm, scaled by 0.001: its eight corners.
  EXPECT_NE(source.find("std::array<std::array<double, 3>, 8> hull_0"), std::string::npos) << source;
  EXPECT_NE(source.find("{0.01, 0.002, 0.015}"), std::string::npos) << source;
}

TEST(HandPolicySource, RefusesConfigurationsThatDoNotFitTheHand) {
  const UrdfHand hand = gripper();
  const HandPolicyIdentity id{"test-gripper", {}};
  HandPolicyConfig bad_link;
  bad_link.contact_links = std::vector<std::string>{"thumb"};
  EXPECT_NE(error_of([&] { hand_policy_source(hand, bad_link, id); }).find("config: contact_links 'thumb': no such link"),
            std::string::npos);
  HandPolicyConfig zero_approach;
  zero_approach.approach = Vec3::Zero();
  EXPECT_NE(error_of([&] { hand_policy_source(hand, zero_approach, id); }).find("config: approach"), std::string::npos);
  HandPolicyConfig negative_friction;
  negative_friction.friction = -0.1;
  EXPECT_NE(error_of([&] { hand_policy_source(hand, negative_friction, id); }).find("config: friction"), std::string::npos);
  HandPolicyConfig dependent;
  dependent.eigengrasps = EigengraspTable{{{0.0, 0.0}}, {0.0, 0.01}};
  EXPECT_NE(error_of([&] { hand_policy_source(hand, dependent, id); }).find("config: eigengrasp 0: must be finite and non-zero"),
            std::string::npos);
  HandPolicyConfig too_many;
  too_many.eigengrasps = EigengraspTable{{{1.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}}, {0.0, 0.01}};
  EXPECT_NE(error_of([&] { hand_policy_source(hand, too_many, id); }).find("more vectors than the hand has DOFs"),
            std::string::npos);
  EXPECT_NE(error_of([&] { hand_policy_source(hand, {}, {"Gripper", {}}); }).find("hand name 'Gripper'"), std::string::npos);
}

}  // namespace
}  // namespace graspdb
