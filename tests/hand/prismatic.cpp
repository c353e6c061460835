// Prismatic joints through the hand layer, on the parallel-jaw test hand (parallel_jaw.hpp):
// kinematics, reach, autograsp closing along the axis, opening, contacts and virtual contacts
// on the pads; and the hand battery on the jaw.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/hand_state.hpp"
#include "graspdb/hand/motion.hpp"
#include "graspdb/hand/virtual_contacts.hpp"
#include "graspdb/testing/hand_battery.hpp"
#include "hand/parallel_jaw.hpp"

namespace graspdb {
namespace {

using test_hands::ParallelJaw;
using JawDofs = Hand<ParallelJaw>::Dofs;

GRASPDB_HAND_BATTERY(ParallelJawHand, test_hands::ParallelJaw);

// Joint indices of the fingers' slides.
constexpr int left_slide = 0, right_slide = 2;

// Where a finger's gripping face is across the jaw (m) after sliding `travel` metres in.
double jaw_face_y(double travel) { return ParallelJaw::finger_y - travel - ParallelJaw::pad_half_thickness; }

// A box `size` (m) centred at `centre`, in the palm frame (the hand at the identity pose).
Object jaw_box(const Vec3& size, const Vec3& centre) {
  Pose at = Pose::Identity();
  at.translation() = centre;
  return Object(transformed(make_box(size), at), "box");
}

TEST(Prismatic, FingersSlideAlongTheirAxesTowardTheCentreLine) {
  const Hand<ParallelJaw> hand;
  Hand<ParallelJaw>::LinkPoses poses;
  const Mat3 half_turn = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitZ()).toRotationMatrix();
  for (const double q : {0.0, 0.013, 0.06}) {
    hand.forward_kinematics(hand.joint_values(JawDofs::Constant(q)), poses);
    const double y = ParallelJaw::finger_y - q;
    EXPECT_LT((poses[ParallelJaw::left_finger].translation() - Vec3(0.0, y, 0.0)).norm(), 1e-15) << q;
    EXPECT_LT((poses[ParallelJaw::right_finger].translation() - Vec3(0.0, -y, 0.0)).norm(), 1e-15) << q;
    EXPECT_LT((poses[ParallelJaw::left_finger].linear() - Mat3::Identity()).norm(), 1e-15);
    EXPECT_LT((poses[ParallelJaw::right_finger].linear() - half_turn).norm(), 1e-15);
  }
  // A slide moves its own finger's links one metre per metre, and the other finger's not at all.
  EXPECT_EQ(hand.reach(left_slide, ParallelJaw::left_finger), 1.0);
  EXPECT_EQ(hand.reach(left_slide, ParallelJaw::left_pad), 1.0);
  EXPECT_EQ(hand.reach(left_slide, ParallelJaw::right_pad), 0.0);
  EXPECT_EQ(hand.joint_axis(left_slide), Vec3(-Vec3::UnitY()));
}

TEST(Prismatic, AutograspStopsBothPadsAtAnOffCentreBoxsFaces) {
  // The box lies between the pads 5 mm toward the left finger, clear of the palm: the left
  // pad stops at y = 35 mm and holds (breakaway), the right one runs on to y = -25 mm.
  const Hand<ParallelJaw> hand;
  HandScratch<ParallelJaw> scratch;
  const Object box = jaw_box(Vec3(0.04, 0.06, 0.05), Vec3(0.0, 0.005, 0.04));
  const auto start = HandState<ParallelJaw>::at(hand, Pose::Identity(), JawDofs::Zero());
  ASSERT_FALSE(in_collision(hand, start, box, scratch));
  const auto closed = autograsp(hand, start, box, scratch);
  const double left = ParallelJaw::finger_y - ParallelJaw::pad_half_thickness - 0.035;
  const double right = ParallelJaw::finger_y - ParallelJaw::pad_half_thickness - 0.025;
  EXPECT_NEAR(closed.state.joints[left_slide], left, 1e-4);
  EXPECT_NEAR(closed.state.joints[right_slide], right, 1e-4);
  EXPECT_NEAR(closed.state.dofs[0], right, 1e-4);
  EXPECT_NEAR(jaw_face_y(closed.state.joints[left_slide]), 0.035, 1e-4);
  EXPECT_NEAR(-jaw_face_y(closed.state.joints[right_slide]), -0.025, 1e-4);
  EXPECT_FALSE(in_collision(hand, closed.state, box, scratch));
  // Contacts only on the pads, on the box's faces, pushing inward across the jaw.
  int on_left = 0, on_right = 0;
  for (const Contact& c : closed.contacts) {
    ASSERT_TRUE(c.link == ParallelJaw::left_pad || c.link == ParallelJaw::right_pad) << c.link;
    const bool is_left = c.link == ParallelJaw::left_pad;
    (is_left ? on_left : on_right) += 1;
    EXPECT_NEAR(c.point.y(), is_left ? 0.035 : -0.025, 1e-4);
    const Vec3 inward = is_left ? Vec3(-Vec3::UnitY()) : Vec3(Vec3::UnitY());
    EXPECT_LT((c.normal - inward).norm(), 1e-9);
    EXPECT_LE(std::abs(c.point.x()), 0.01 + 1e-9);  // within the pad's face
  }
  EXPECT_GE(on_left, 1);
  EXPECT_GE(on_right, 1);
}

TEST(Prismatic, CentredBoxStopsBothPadsTogether) {
  const Hand<ParallelJaw> hand;
  HandScratch<ParallelJaw> scratch;
  const Object box = jaw_box(Vec3(0.03, 0.08, 0.03), Vec3(0.0, 0.0, 0.04));
  const auto closed =
      autograsp(hand, HandState<ParallelJaw>::at(hand, Pose::Identity(), JawDofs::Zero()), box, scratch);
  const double travel = ParallelJaw::finger_y - ParallelJaw::pad_half_thickness - 0.04;
  EXPECT_NEAR(closed.state.joints[left_slide], travel, 1e-4);
  EXPECT_NEAR(closed.state.joints[right_slide], travel, 1e-4);
  EXPECT_NEAR(closed.state.joints[left_slide], closed.state.joints[right_slide], 1e-9);
}

// The jaw written the other way round: each slide's axis points outward and its values run
// from -stroke (closed) to 0 (open), so the DOF closes with a negative velocity factor.
struct OutwardJaw : ParallelJaw {
  static constexpr std::array<DofSpec, dof> dofs{{
      {"grip", -stroke, 0.0, -0.1, DofKind::breakaway},
  }};
  static constexpr std::array<JointSpec, joint_count> joints = [] {
    std::array<JointSpec, joint_count> out = ParallelJaw::joints;
    for (const int j : {left_slide, right_slide}) {
      out[static_cast<std::size_t>(j)].axis = {0.0, 1.0, 0.0};
      out[static_cast<std::size_t>(j)].lower = -stroke;
      out[static_cast<std::size_t>(j)].upper = 0.0;
    }
    return out;
  }();
};

TEST(Prismatic, NegativeVelocityClosesTowardTheLowerLimit) {
  const Hand<OutwardJaw> hand;
  HandScratch<OutwardJaw> scratch;
  const Object box = jaw_box(Vec3(0.04, 0.06, 0.05), Vec3(0.0, 0.005, 0.04));
  const auto closed =
      autograsp(hand, HandState<OutwardJaw>::at(hand, Pose::Identity(), Hand<OutwardJaw>::Dofs::Zero()), box, scratch);
  EXPECT_NEAR(closed.state.joints[left_slide], -(ParallelJaw::finger_y - ParallelJaw::pad_half_thickness - 0.035), 1e-4);
  EXPECT_NEAR(closed.state.joints[right_slide], -(ParallelJaw::finger_y - ParallelJaw::pad_half_thickness - 0.025), 1e-4);
  EXPECT_FALSE(in_collision(hand, closed.state, box, scratch));
}

TEST(Prismatic, OpeningReleasesPadsPressedIntoABox) {
  // Closed 10 mm too far on a 60 mm box, the jaw opens back to where the pads come free.
  const Hand<ParallelJaw> hand;
  HandScratch<ParallelJaw> scratch;
  const Object box = jaw_box(Vec3(0.04, 0.06, 0.05), Vec3(0.0, 0.0, 0.04));
  const double touching = ParallelJaw::finger_y - ParallelJaw::pad_half_thickness - 0.03;
  const auto pressed = HandState<ParallelJaw>::at(hand, Pose::Identity(), JawDofs::Constant(touching + 0.01));
  ASSERT_TRUE(in_collision(hand, pressed, box, scratch));
  const auto opened = open_until_free(hand, pressed, box, scratch);
  EXPECT_TRUE(opened.free);
  EXPECT_FALSE(in_collision(hand, opened.state, box, scratch));
  EXPECT_LE(opened.state.dofs[0], touching + 1e-9);
  EXPECT_GT(opened.state.dofs[0], touching - 1e-4);
}

TEST(Prismatic, VirtualContactsPushAlongTheSlideFromTheGrippingFaces) {
  // Every link the slides close (the blocks and, through their fixed joints, the pads) gets
  // virtual contacts on its inner face, pushing along the link frame's -y.
  const Hand<ParallelJaw> hand;
  int pads = 0, blocks = 0;
  for (const VirtualContact& v : virtual_contacts(hand)) {
    if (v.link == ParallelJaw::palm) continue;
    const bool pad = v.link == ParallelJaw::left_pad || v.link == ParallelJaw::right_pad;
    (pad ? pads : blocks) += 1;
    EXPECT_LT((v.normal + Vec3::UnitY()).norm(), 1e-12) << v.link;
    EXPECT_NEAR(v.point.y(), pad ? -ParallelJaw::pad_half_thickness : -0.002, 1e-7) << v.link;
  }
  EXPECT_EQ(pads, 4);  // the face centre and the fingertip point, per pad
  EXPECT_EQ(blocks, 2);
}

}  // namespace
}  // namespace graspdb
