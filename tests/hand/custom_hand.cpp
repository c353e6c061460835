// The custom-hand example's gripper (examples/custom_hand/three_finger_gripper.hpp) as a
// specification of what a user's own hand policy gets from the toolkit: it models HandModel,
// Hand<H> derives its limits, kinematics and eigengrasps from the tables, and the motions and
// autograsp close it on an object into form closure.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "custom_hand/three_finger_gripper.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/grasp_quality.hpp"
#include "graspdb/hand/motion.hpp"
#include "graspdb/hand/virtual_contacts.hpp"
#include "graspdb/testing/hand_battery.hpp"

namespace graspdb {
namespace {

using custom_hand::ThreeFingerGripper;
using Gripper = ThreeFingerGripper<Rubber>;
using D = custom_hand::GripperDimensions;
using GripperDofs = Hand<Gripper>::Dofs;

static_assert(HandModel<ThreeFingerGripper<Rubber>>);
static_assert(HandModel<ThreeFingerGripper<Metal>>);
static_assert(HandModel<ThreeFingerGripper<Skin>>);

GRASPDB_HAND_BATTERY(CustomHand, ThreeFingerGripper<Rubber>);

// Link indices (palm 0; B 1-3, C 4-6, A 7-8) and the thumb's joints.
constexpr int b_tip = 3, c_tip = 6, a_proximal = 7, a_tip = 8;
constexpr int a_proximal_joint = 6, a_distal_joint = 7;

TEST(CustomHand, TablesBuildAHandWithTheirLimits) {
  const Hand<Gripper> hand;
  EXPECT_EQ(hand.name(), "three-finger-gripper");
  // B's scissor joint has ratio -1 and limits [-80, 0] deg, C's ratio +1 and [0, 80] deg:
  // both give the scissor DOF [0, 80] deg. The distal joints' [0, 0.8] / 0.5 equals the
  // proximal range, so each closing DOF keeps [0, 1.6] rad.
  EXPECT_DOUBLE_EQ(hand.lower()[Gripper::scissor], 0.0);
  EXPECT_DOUBLE_EQ(hand.upper()[Gripper::scissor], 80.0 * D::deg);
  for (int d : {Gripper::close_a, Gripper::close_b, Gripper::close_c}) {
    EXPECT_DOUBLE_EQ(hand.lower()[d], 0.0);
    EXPECT_DOUBLE_EQ(hand.upper()[d], 1.6);
    EXPECT_EQ(hand.velocity()[d], 1.0);
  }
  EXPECT_EQ(hand.velocity()[Gripper::scissor], 0.0);
  EXPECT_EQ(hand.chain_tip(0), b_tip);
  EXPECT_EQ(hand.chain_tip(1), c_tip);
  EXPECT_EQ(hand.chain_tip(2), a_tip);
  // Self-collision pairs: three distal links against the palm, and every cross-finger pair
  // (3 x 3 between B and C, 3 x 2 between each of them and the thumb).
  EXPECT_EQ(hand.collision_pairs().size(), 3u + 9u + 6u + 6u);
}

TEST(CustomHand, MaterialSetsFrictionAndSoftFingertips) {
  const Hand<ThreeFingerGripper<Metal>> metal;
  const Hand<ThreeFingerGripper<Skin>> skin;
  for (int k = 0; k < Gripper::link_count; ++k) {
    EXPECT_EQ(metal.link(k).mu, 0.4);
    EXPECT_EQ(metal.link(k).contact, LinkContact::point);
    const bool tip = k == b_tip || k == c_tip || k == a_tip;
    EXPECT_EQ(skin.link(k).contact, tip ? LinkContact::soft : LinkContact::point) << k;
  }
}

// The fingertip (the distal link's frame origin) and the distal hinge, derived by hand from
// the file comment's frames: a finger's plane is spanned by its outward horizontal direction
// u and the palm normal; the proximal link is at theta1 = q + 70 deg from u, the distal at
// theta1 + q / 2.
struct Finger {
  Vec3 hinge_base;  // the point the in-plane angles turn about, before the hinge offset
  Vec3 u;           // outward horizontal direction
  double offset;    // from hinge_base out to the hinge along u
};

Finger finger(int chain, double s) {
  if (chain == 2) return {Vec3(0.0, -D::thumb_y, 0.0), Vec3(0.0, -1.0, 0.0), 0.0};
  const double side = chain == 0 ? 1.0 : -1.0;
  return {Vec3(side * D::finger_x, D::finger_y, 0.0), Vec3(side * std::sin(s), std::cos(s), 0.0),
          D::hinge_offset};
}

Vec3 expected_tip(int chain, double s, double q) {
  const Finger f = finger(chain, s);
  const double t1 = q + D::proximal_offset, t2 = t1 + D::distal_ratio * q;
  const double out = f.offset + D::proximal_length * std::cos(t1) + D::distal_length * std::cos(t2);
  const double up = D::proximal_length * std::sin(t1) + D::distal_length * std::sin(t2);
  return f.hinge_base + out * f.u + up * Vec3::UnitZ();
}

Vec3 expected_distal_hinge(int chain, double s, double q) {
  const Finger f = finger(chain, s);
  const double t1 = q + D::proximal_offset;
  return f.hinge_base + (f.offset + D::proximal_length * std::cos(t1)) * f.u +
         D::proximal_length * std::sin(t1) * Vec3::UnitZ();
}

// The fingertip point (-6, 8, 0) mm of the distal frame: 6 mm back along the finger and 8 mm
// across it toward the gripping side (in the finger's plane, toward decreasing u).
Vec3 expected_fingertip(int chain, double s, double q) {
  const Finger f = finger(chain, s);
  const double t2 = q + D::proximal_offset + D::distal_ratio * q;
  const Vec3 along = std::cos(t2) * f.u + std::sin(t2) * Vec3::UnitZ();
  const Vec3 across = -std::sin(t2) * f.u + std::cos(t2) * Vec3::UnitZ();
  return expected_tip(chain, s, q) - 0.006 * along + 0.008 * across;
}

TEST(CustomHand, OpenThumbTipLeansTwentyDegreesOutward) {
  const Hand<Gripper> hand;
  Hand<Gripper>::LinkPoses poses;
  hand.forward_kinematics(hand.joint_values(GripperDofs::Zero()), poses);
  // 90 mm of straight finger from the hinge at (0, -48, 0) mm, 20 deg out from +z.
  const double lean = 20.0 * D::deg;
  const Vec3 tip(0.0, -0.048 - 0.090 * std::sin(lean), 0.090 * std::cos(lean));
  EXPECT_LT((poses[a_tip].translation() - tip).norm(), 1e-12);
  // The distal link lies along its frame's x axis, pointing from the hinge to the tip.
  EXPECT_LT((poses[a_tip].linear().col(0) - Vec3(0.0, -std::sin(lean), std::cos(lean))).norm(),
            1e-12);
}

TEST(CustomHand, FingertipsFollowTheHandDerivedKinematics) {
  const Hand<Gripper> hand;
  Hand<Gripper>::LinkPoses poses;
  const double scissors[] = {0.0, 0.3, 1.2};
  const double closes[] = {0.0, 0.45, 1.1, 1.6};
  for (double s : scissors) {
    for (double q : closes) {
      const GripperDofs dofs(s, q, 0.5 * q, 1.6 - q);
      hand.forward_kinematics(hand.joint_values(dofs), poses);
      for (int chain = 0; chain < 3; ++chain) {
        const double qc = dofs[chain == 0 ? Gripper::close_b
                               : chain == 1 ? Gripper::close_c
                                            : Gripper::close_a];
        const Pose& tip = poses[static_cast<std::size_t>(hand.chain_tip(chain))];
        const Pose& proximal = poses[static_cast<std::size_t>(hand.chain_tip(chain) - 1)];
        EXPECT_LT((tip.translation() - expected_tip(chain, s, qc)).norm(), 1e-12)
            << "chain " << chain << " s " << s << " q " << qc;
        EXPECT_LT((proximal.translation() - expected_distal_hinge(chain, s, qc)).norm(), 1e-12)
            << "chain " << chain << " s " << s << " q " << qc;
        EXPECT_LT((tip * hand.fingertip(chain) - expected_fingertip(chain, s, qc)).norm(), 1e-12)
            << "chain " << chain << " s " << s << " q " << qc;
      }
    }
  }
}

TEST(CustomHand, ScissorTurnsBAndCMirrorSymmetrically) {
  const Hand<Gripper> hand;
  Hand<Gripper>::LinkPoses poses;
  for (double q : {0.0, 0.9}) {
    hand.forward_kinematics(hand.joint_values(GripperDofs(0.7, q, q, q)), poses);
    for (int k : {1, 2, 3}) {  // B's links against C's
      const Vec3 b = poses[static_cast<std::size_t>(k)].translation();
      const Vec3 c = poses[static_cast<std::size_t>(k + 3)].translation();
      EXPECT_LT((b - Vec3(-c.x(), c.y(), c.z())).norm(), 1e-12) << k << " q " << q;
    }
  }
  // Open, B's tip leans outward along (sin s, cos s, 0): scissoring swings it toward +x.
  hand.forward_kinematics(hand.joint_values(GripperDofs(0.7, 0.0, 0.0, 0.0)), poses);
  EXPECT_GT(poses[b_tip].translation().x(), D::finger_x + 0.02);
}

TEST(CustomHand, EigengraspsScissorAndCloseTheFingersTogether) {
  const Hand<Gripper> hand;
  // Normalised columns: EG1 moves each finger by 1/sqrt(3) per unit amplitude.
  EXPECT_NEAR(hand.eigengrasp_basis()(Gripper::close_a, 1), 1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_EQ(hand.eigengrasp_basis()(Gripper::scissor, 1), 0.0);
  const Eigen::Vector2d amplitudes[] = {{0.0, 0.0}, {0.3, -0.5}, {-0.2, 0.9}, {0.8, 1.2}};
  for (const Eigen::Vector2d& a : amplitudes) {
    const GripperDofs q = eigengrasp_to_dofs(hand, a);
    EXPECT_NEAR(q[Gripper::scissor], 20.0 * D::deg + a[0], 1e-15);
    EXPECT_NEAR(q[Gripper::close_b], 0.8 + a[1] / std::sqrt(3.0), 1e-15);
  }
  // A posture off the subspace maps to its projection: equal closings are kept, the
  // fingers' mean closing sets EG1.
  const GripperDofs off(0.5, 0.6, 0.9, 1.2);
  const Eigen::Vector2d p = dofs_to_eigengrasp(hand, off);
  EXPECT_NEAR(p[0], 0.5 - 20.0 * D::deg, 1e-12);
  EXPECT_NEAR(p[1], std::sqrt(3.0) * (0.9 - 0.8), 1e-12);
}

TEST(CustomHand, DerivedVirtualContactsLieOnTheGrippingFaces) {
  // The policy lists no virtual contacts, so they come from its geometry: four on the palm's
  // working surface pushing along +z, and on every closing link the centre of its gripping
  // face (+y of the link frame: 9 mm for the proximal boxes, 8 mm for the distal pads)
  // pushing along +y; the fingertips add one more near the tip. The turrets, moved only by
  // the velocity-0 scissor DOF, have none.
  const Hand<Gripper> hand;
  const std::vector<VirtualContact> contacts = virtual_contacts(hand);
  ASSERT_EQ(contacts.size(), 4u + 3u * 3u);
  int palm = 0, tips = 0;
  for (const VirtualContact& v : contacts) {
    if (v.link == 0) {
      ++palm;
      EXPECT_NEAR(v.point.z(), 0.0, 1e-12);
      EXPECT_LT((v.normal - Vec3::UnitZ()).norm(), 1e-12);
      continue;
    }
    const bool distal = v.link == b_tip || v.link == c_tip || v.link == a_tip;
    EXPECT_TRUE(distal || v.link == 2 || v.link == 5 || v.link == a_proximal) << v.link;
    EXPECT_NEAR(v.point.y(), distal ? 0.008 : 0.009, 1e-7) << v.link;
    EXPECT_GT(v.normal.y(), 0.97) << v.link;
    tips += v.mu == 1.0 ? 1 : 0;
  }
  EXPECT_EQ(palm, 4);
  EXPECT_EQ(tips, 3);
}

// The example's grasp: the palm facing down from 0.2 m above, preshaped open, approached
// and closed.
struct GripperGrasp {
  HandState<Gripper> state;
  std::vector<Contact> contacts;
  GraspQuality quality;
  bool interpenetrates = false;
};

GripperGrasp grasp_from_above(const Hand<Gripper>& hand, const Object& object, double scissor) {
  HandScratch<Gripper> scratch;
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
  pose.translation() = object.center() + Vec3(0.0, 0.0, 0.2);
  const auto start = HandState<Gripper>::at(hand, pose, GripperDofs(scissor, 0.0, 0.0, 0.0));
  EXPECT_FALSE(in_collision(hand, start, object, scratch));
  const auto approached = approach_until_contact(hand, start, object, 0.2, scratch);
  EXPECT_TRUE(approached.contact);
  EXPECT_EQ(approached.link, 0);  // the open fingers lean clear: the palm lands first
  const auto closed = autograsp(hand, approached.state, object, scratch);
  GripperGrasp g;
  g.state = closed.state;
  g.contacts.assign(closed.contacts.begin(), closed.contacts.end());
  g.quality = hand_grasp_quality(hand, object, g.contacts, scratch);
  g.interpenetrates = in_collision(hand, g.state, object, scratch);
  return g;
}

std::vector<Contact> finger_contacts(const std::vector<Contact>& all) {
  std::vector<Contact> fingers;
  for (const Contact& c : all) {
    if (c.link != 0) fingers.push_back(c);
  }
  return fingers;
}

TEST(CustomHand, BoxGraspIsFormClosureWithoutInterpenetration) {
  const Hand<Gripper> hand;
  const Object box(make_box(Vec3(0.08, 0.05, 0.12)), "box");
  const GripperGrasp g = grasp_from_above(hand, box, 0.0);
  EXPECT_TRUE(g.quality.form_closure);
  EXPECT_GT(g.quality.epsilon, 0.1);
  EXPECT_FALSE(g.interpenetrates);
  // The three fingertips touch the box's long sides (inward normals +-y), the thumb
  // opposing B and C, and on their own already hold it in form closure.
  const std::vector<Contact> fingers = finger_contacts(g.contacts);
  ASSERT_EQ(fingers.size(), 3u);
  for (const Contact& c : fingers) {
    EXPECT_TRUE(c.link == b_tip || c.link == c_tip || c.link == a_tip);
    EXPECT_NEAR(std::abs(c.normal.y()), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(c.point.y()), 0.025, 1e-4);
  }
  HandScratch<Gripper> scratch;
  EXPECT_TRUE(hand_grasp_quality(hand, box, fingers, scratch).form_closure);
  // Symmetric closing: the three fingers stop at the same DOF value, the scissor untouched.
  EXPECT_EQ(g.state.dofs[Gripper::scissor], 0.0);
  EXPECT_NEAR(g.state.dofs[Gripper::close_a], g.state.dofs[Gripper::close_b], 1e-3);
  EXPECT_NEAR(g.state.dofs[Gripper::close_b], g.state.dofs[Gripper::close_c], 1e-9);
}

TEST(CustomHand, DistalLinksCurlOnAroundALyingCylinder) {
  const Hand<Gripper> hand;
  Pose lay = Pose::Identity();
  lay.linear() = Eigen::AngleAxisd(0.5 * std::numbers::pi, Vec3::UnitY()).toRotationMatrix();
  const Object lying(transformed(make_cylinder(0.035, 0.12, 48), lay), "lying cylinder");
  const GripperGrasp g = grasp_from_above(hand, lying, 0.0);
  EXPECT_TRUE(g.quality.form_closure);
  EXPECT_FALSE(g.interpenetrates);
  // The thumb's proximal link is stopped by the cylinder and held by the breakaway clutch
  // below its DOF, while the distal joint kept following it (0.5 q) and wrapped on.
  const double q = g.state.dofs[Gripper::close_a];
  EXPECT_LT(g.state.joints[a_proximal_joint], q - 0.1);
  EXPECT_NEAR(g.state.joints[a_distal_joint], D::distal_ratio * q, 1e-12);
  int proximal = 0, distal = 0;
  for (const Contact& c : g.contacts) {
    proximal += c.link == a_proximal ? 1 : 0;
    distal += c.link == a_tip ? 1 : 0;
  }
  EXPECT_GE(proximal, 1);
  EXPECT_GE(distal, 1);
  HandScratch<Gripper> scratch;
  EXPECT_TRUE(hand_grasp_quality(hand, lying, finger_contacts(g.contacts), scratch).form_closure);
}

TEST(CustomHand, ScissorPreshapeHoldsThroughAutograspOnABall) {
  // B and C scissored until their closing planes pass through the ball's centre; the
  // scissor DOF has velocity 0, so autograsp closes the fingers and leaves it exactly.
  const Hand<Gripper> hand;
  const Object ball(make_icosphere(0.04, 3), "ball");
  const double aim = std::atan2(D::finger_x, D::finger_y);
  const GripperGrasp g = grasp_from_above(hand, ball, aim);
  EXPECT_EQ(g.state.dofs[Gripper::scissor], aim);
  EXPECT_TRUE(g.quality.form_closure);
  EXPECT_FALSE(g.interpenetrates);
  // B and C mirror each other about the x = 0 plane.
  EXPECT_NEAR(g.state.dofs[Gripper::close_b], g.state.dofs[Gripper::close_c], 1e-6);
}

}  // namespace
}  // namespace graspdb
