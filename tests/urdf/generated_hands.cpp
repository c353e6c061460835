// The hand policies generated at build time from URDF files (CMake's graspdb_add_hand): the
// shipped franka-hand, allegro, leap and barrett-urdf, and the generator's test gripper
// (tests/data/urdf/generator/). Each compiled policy is checked against the URDF it came
// from, read again here: the forward kinematics of `Hand<H>` against the URDF's own
// (urdf_kinematics.hpp) over random DOF vectors, and the defaults the generator derived.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>
#include <string_view>

#include <graspdb/hands/allegro.hpp>
#include <graspdb/hands/barrett-urdf.hpp>
#include <graspdb/hands/franka-hand.hpp>
#include <graspdb/hands/leap.hpp>
#include <graspdb/hands/test-gripper.hpp>

#include "graspdb/contact/soft_finger.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/urdf/hand_policy_source.hpp"
#include "graspdb/hand/urdf/read_urdf_hand.hpp"
#include "graspdb/hand/urdf/urdf_hand_layout.hpp"
#include "graspdb/hand/urdf/urdf_kinematics.hpp"
#include "graspdb/precompiled_hands.hpp"
#include "graspdb/testing/hand_battery.hpp"

namespace graspdb {
namespace {

/// The URDF each generated hand came from, and its palm link.
template <class H>
struct Source;
template <>
struct Source<FrankaHand> {
  static std::string path() { return GRASPDB_EXAMPLES_DATA_DIR "/hands/franka-hand/franka_hand.urdf"; }
  static std::string palm() { return "panda_hand"; }
};
template <>
struct Source<Allegro> {
  static std::string path() { return GRASPDB_EXAMPLES_DATA_DIR "/hands/allegro-right/allegro_hand_right.urdf"; }
  static std::string palm() { return "base_link"; }
};
template <>
struct Source<Leap> {
  static std::string path() { return GRASPDB_EXAMPLES_DATA_DIR "/hands/leap-right/leap_hand_right.urdf"; }
  static std::string palm() { return ""; }
};
template <>
struct Source<BarrettUrdf> {
  static std::string path() { return GRASPDB_EXAMPLES_DATA_DIR "/hands/barrett-bh8-280/bhand_model.urdf"; }
  static std::string palm() { return ""; }
};
template <>
struct Source<TestGripper> {
  static std::string path() { return GRASPDB_TEST_DATA_DIR "/urdf/generator/gripper.urdf"; }
  static std::string palm() { return "palm"; }
};

template <class H>
class GeneratedHand : public ::testing::Test {
 protected:
  const Hand<H> hand_;
  const UrdfHand urdf_ = read_urdf_hand(Source<H>::path());
  const UrdfDofs dofs_ = urdf_dofs(urdf_);

  /// The URDF's DOF index of the generated hand's DOF d (DOFs are named by their joints).
  std::size_t urdf_dof(int d) const {
    for (std::size_t u = 0; u < dofs_.size(); ++u) {
      if (urdf_.joints[dofs_.joint_of_dof[u]].name == hand_.dof_spec(d).name) return u;
    }
    ADD_FAILURE() << "no URDF DOF named " << hand_.dof_spec(d).name;
    return 0;
  }
  std::size_t urdf_link(std::string_view name) const {
    for (std::size_t l = 0; l < urdf_.links.size(); ++l) {
      if (urdf_.links[l].name == name) return l;
    }
    ADD_FAILURE() << "no URDF link named " << name;
    return 0;
  }
  std::size_t palm_link() const {
    return Source<H>::palm().empty() ? 0 : urdf_link(Source<H>::palm());
  }
};

using Generated = ::testing::Types<FrankaHand, Allegro, Leap, BarrettUrdf, TestGripper>;
struct GeneratedNames {
  template <class H>
  static std::string GetName(int) {
    return std::string(H::name);
  }
};
TYPED_TEST_SUITE(GeneratedHand, Generated, GeneratedNames);

TYPED_TEST(GeneratedHand, ForwardKinematicsEqualsTheUrdfsOverRandomPostures) {
  const auto& hand = this->hand_;
  Rng rng(20261222);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    typename Hand<TypeParam>::Dofs q;
    std::vector<double> urdf_q(this->dofs_.size());
    for (int d = 0; d < Hand<TypeParam>::dof; ++d) {
      q[d] = hand.lower()[d] + rng.uniform() * (hand.upper()[d] - hand.lower()[d]);
      urdf_q[this->urdf_dof(d)] = q[d];
    }
    typename Hand<TypeParam>::LinkPoses poses;
    hand.forward_kinematics(hand.joint_values(q), poses);
    const std::vector<Pose> urdf = urdf_link_poses(this->urdf_, this->dofs_, urdf_q);
    const Pose palm_inverse = urdf[this->palm_link()].inverse();
    for (int k = 0; k < Hand<TypeParam>::link_count; ++k) {
      const Pose expected = palm_inverse * urdf[this->urdf_link(hand.link(k).name)];
      const Pose& got = poses[static_cast<std::size_t>(k)];
      worst = std::max({worst, (got.translation() - expected.translation()).norm(),
                        (got.linear() - expected.linear()).norm()});
    }
  }
  // The tables carry 15 significant digits. Rotations are written as roll-pitch-yaw, and
  // several LEAP origins are pitched +-1.57079 rad, 6e-6 rad off pi/2, where roll and yaw hold
  // the rotation only to about 1e-11.
  EXPECT_LT(worst, 1e-10);
}

TYPED_TEST(GeneratedHand, DofLimitsAreTheUrdfsCoupledLimits) {
  for (int d = 0; d < Hand<TypeParam>::dof; ++d) {
    const std::size_t u = this->urdf_dof(d);
    // 15 significant digits: a continuous joint's [-pi, pi] to 3e-15.
    EXPECT_NEAR(this->hand_.lower()[d], this->dofs_.lower[u], 1e-14) << this->hand_.dof_spec(d).name;
    EXPECT_NEAR(this->hand_.upper()[d], this->dofs_.upper[u], 1e-14) << this->hand_.dof_spec(d).name;
  }
}

TYPED_TEST(GeneratedHand, EveryLinkWithGeometryIsABodyWithAllItsShapes) {
  const UrdfHandLayout layout = layout_urdf_hand(this->urdf_, Source<TypeParam>::palm());
  std::size_t expected = 0;
  for (const UrdfBody& body : layout.bodies) expected += body.has_geometry(this->urdf_);
  EXPECT_EQ(static_cast<std::size_t>(Hand<TypeParam>::link_count), expected);
  std::size_t urdf_shapes = 0, shapes = this->hand_.shapes().size();
  for (const UrdfLink& link : this->urdf_.links) urdf_shapes += link.collisions.size();
  EXPECT_EQ(shapes, urdf_shapes);
}

TEST(GeneratedFrankaHand, ClosesItsFingersTowardEachOther) {
  const Hand<FrankaHand> hand;
  // Both fingers follow one DOF; at its lower limit (0) the fingers meet.
  ASSERT_EQ(Hand<FrankaHand>::dof, 1);
  EXPECT_LT(hand.velocity()[0], 0.0);
  EXPECT_DOUBLE_EQ(hand.velocity()[0], -0.1);
  typename Hand<FrankaHand>::LinkPoses open, closed;
  hand.forward_kinematics(hand.joint_values(hand.upper()), open);
  hand.forward_kinematics(hand.joint_values(hand.lower()), closed);
  const auto gap = [](const auto& poses) { return (poses[1].translation() - poses[2].translation()).norm(); };
  EXPECT_NEAR(gap(open), 0.08, 1e-12);
  EXPECT_NEAR(gap(closed), 0.0, 1e-12);
  // The fingers stand along the palm's +z: the approach.
  EXPECT_LT((hand.approach_frame().linear().col(2) - Vec3::UnitZ()).norm(), 1e-12);
  EXPECT_EQ(hand.joint(1).ratio, 1.0);
}

TEST(GeneratedBarrettUrdf, ClosesAtTheRealHandsCouplingRates) {
  // barrett-urdf.json: spreads held, each distal joint closing at a third of its proximal's
  // rate (GraspIt!'s distal = q / 3 + 40 deg), toward the URDF's negative flexion limits.
  const Hand<BarrettUrdf> hand;
  for (int d = 0; d < Hand<BarrettUrdf>::dof; ++d) {
    const std::string_view name = hand.dof_spec(d).name;
    const double expected = name.find("prox") != std::string_view::npos  ? 0.0
                            : name.find("med") != std::string_view::npos ? -1.0
                                                                         : -1.0 / 3.0;
    EXPECT_NEAR(hand.velocity()[d], expected, 1e-15) << name;
  }
}

TEST(GeneratedBarrettUrdf, TheDefaultClosingHoldsTheSpreadsAndClosesTheFingers) {
  // Without the config: the derived directions agree with the URDF's signs.
  const UrdfHand urdf = read_urdf_hand(Source<BarrettUrdf>::path());
  const std::string source = hand_policy_source(urdf, {}, {"barrett-urdf", {}});
  for (const char* row : {"{\"finger_1_prox_joint\", -3.14, 0.0, 0.0,", "{\"finger_2_prox_joint\", 0.0, 3.14, 0.0,",
                          "{\"finger_3_med_joint\", -2.44, 0.0, -1.0,", "{\"finger_3_dist_joint\", -0.785, 0.0, -1.0,"}) {
    EXPECT_NE(source.find(row), std::string::npos) << row;
  }
}

TEST(GeneratedAllegro, ItsConfigurationHoldsTheAbductionsAndDofsGoFingerByFinger) {
  const Hand<Allegro> hand;
  ASSERT_EQ(Hand<Allegro>::dof, 16);
  for (const std::string_view held : {"joint_0.0", "joint_4.0", "joint_8.0"}) {
    bool found = false;
    for (int d = 0; d < 16; ++d) {
      if (hand.dof_spec(d).name != held) continue;
      found = true;
      EXPECT_EQ(hand.velocity()[d], 0.0) << held;
    }
    EXPECT_TRUE(found) << held;
  }
  // Finger by finger: each chain's joints follow consecutive DOFs.
  for (int c = 0; c < Hand<Allegro>::chain_count; ++c) {
    const auto [first, last] = hand.chain_joints(c);
    for (int j = first + 1; j < last; ++j) EXPECT_EQ(hand.joint(j).dof, hand.joint(j - 1).dof + 1);
  }
}

TEST(GeneratedTestGripper, TakesEverySettingFromItsConfiguration) {
  const Hand<TestGripper> hand;
  static_assert(std::is_same_v<TestGripper::contact_model, SoftFinger<6>>);
  EXPECT_LT((hand.approach_frame().linear().col(2) - Vec3::UnitZ()).norm(), 1e-12);
  for (const LinkSpec& link : hand.links()) {
    EXPECT_EQ(link.mu, 0.7) << link.name;
    const bool contact = link.name == "left_finger" || link.name == "right_finger";  // left_pad rides on left_finger
    EXPECT_EQ(link.counts_in_grasp, contact) << link.name;
  }
  // DOFs: the continuous turn (held by the config) and the left slide; the right slide mimics
  // it with multiplier -1, its offset folded into its origin.
  ASSERT_EQ(Hand<TestGripper>::dof, 2);
  EXPECT_EQ(hand.dof_spec(0).name, "left_turn");
  EXPECT_EQ(hand.velocity()[0], 0.0);
  EXPECT_NEAR(hand.lower()[0], -std::numbers::pi, 1e-14);
  EXPECT_EQ(hand.dof_spec(1).name, "left_slide");
  EXPECT_EQ(hand.velocity()[1], 0.1);  // both fingers slide toward the middle as it grows
  EXPECT_EQ(hand.joint(2).ratio, -1.0);
  EXPECT_EQ(hand.joint(2).kind, JointKind::prismatic);
}

// The battery (graspdb/testing/hand_battery.hpp) on every shipped generated hand.
GRASPDB_HAND_BATTERY(ShippedUrdfHands, FrankaHand, Allegro, Leap, BarrettUrdf);

}  // namespace
}  // namespace graspdb
