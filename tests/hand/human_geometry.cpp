// The human hand's link geometry, checked with the toolkit's GJK on the shapes' support
// functions (link_gap.hpp): both eigengrasp origins are free of self-collision, the straight
// fingers clear each other, and the palm's palmar face is the approach plane the fingers
// close onto. What every hand must satisfy (open postures free of self-collision, chains
// contiguous in any posture, ...) is the hand battery's, run on every registered hand in
// registry.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <variant>

#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/human.hpp"
#include "graspdb/testing/hand_battery.hpp"
#include "link_gap.hpp"

namespace graspdb {
namespace {

using HumanHand = Hand<Human>;
using Dofs = HumanHand::Dofs;

template <class H>
void expect_no_self_collision(const Hand<H>& hand, const typename Hand<H>::Dofs& q,
                              const char* posture) {
  const auto poses = hand_battery::link_poses(hand, q);
  for (const auto& [k, m] : hand.collision_pairs()) {
    EXPECT_GT(test::link_gap(hand, poses, k, m), 0.0)
        << posture << ": " << hand.link(k).name << " and " << hand.link(m).name;
  }
}

TEST(HumanGeometry, EigengraspOriginsAreFreeOfSelfCollision) {
  const HumanHand hand;
  expect_no_self_collision(hand, hand.eigengrasp_origin(), "Santello origin");
  const Hand<HumanCgdb> cgdb;
  expect_no_self_collision(cgdb, cgdb.eigengrasp_origin(), "CGDB origin");
}

TEST(HumanGeometry, StraightFingersClearTheirNeighboursByHalfAMillimetre) {
  const HumanHand hand;
  const auto poses = hand_battery::link_poses(hand, Dofs::Zero());
  // The tightest pairs, index-middle and ring-pinky proximal phalanges, side by side.
  EXPECT_GT(test::link_gap(hand, poses, 1, 4), 5e-4);
  EXPECT_GT(test::link_gap(hand, poses, 7, 10), 5e-4);
  EXPECT_LT(test::link_gap(hand, poses, 1, 4), 1e-3);
}

// The palm's vertices extreme along `d` (within 1e-12 m).
std::vector<Vec3> palm_face(const HumanHand& hand, const Vec3& d) {
  const auto& palm = std::get<ConvexPolytope>(hand.shapes()[0].shape);
  double best = -std::numeric_limits<double>::infinity();
  for (const Vec3& v : palm.vertices()) best = std::max(best, v.dot(d));
  std::vector<Vec3> face;
  for (const Vec3& v : palm.vertices()) {
    if (v.dot(d) > best - 1e-12) face.push_back(v);
  }
  return face;
}

TEST(HumanGeometry, PalmarFaceIsTheApproachPlane) {
  const HumanHand hand;
  ASSERT_EQ(hand.link_shapes(0).second - hand.link_shapes(0).first, 1);
  ASSERT_TRUE(hand.shapes()[0].offset.isApprox(Pose::Identity()));
  const Vec3 approach = hand.approach_direction();
  const std::vector<Vec3> face = palm_face(hand, approach);
  // A face of six corners (the knuckle-line outline), whose normal is the approach direction.
  ASSERT_EQ(face.size(), 6u);
  const Vec3 normal = (face[1] - face[0]).cross(face[2] - face[0]).normalized();
  EXPECT_NEAR(std::abs(normal.dot(approach)), 1.0, 1e-12);
  for (const Vec3& v : face) EXPECT_NEAR((v - face[0]).dot(approach), 0.0, 1e-15);
  // The approach frame's origin lies on it, inside its outline (x and z within the corners).
  const Vec3 origin = hand.approach_frame().translation();
  EXPECT_NEAR((origin - face[0]).dot(approach), 0.0, 1e-15);
  double x0 = 1.0, x1 = -1.0, z0 = 1.0, z1 = -1.0;
  for (const Vec3& v : face) {
    x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x());
    z0 = std::min(z0, v.z()), z1 = std::max(z1, v.z());
  }
  EXPECT_GT(origin.x(), x0);
  EXPECT_LT(origin.x(), x1);
  EXPECT_GT(origin.z(), z0);
  EXPECT_LT(origin.z(), z1);
  // The bounding box GraspIt!'s palm body has along x: -161.7 to 0.9 mm.
  EXPECT_NEAR(x0, -0.16166, 1e-12);
  EXPECT_NEAR(x1, 0.0009, 1e-12);
}

TEST(HumanGeometry, FingersCloseOntoThePalmarFace) {
  const HumanHand hand;
  // Every flexion at its upper limit, abductions straight: a fist.
  Dofs fist = Dofs::Zero();
  for (int d = 0; d < 16; ++d) {
    if (hand.velocity()[d] > 0.0) fist[d] = hand.upper()[d];
  }
  const auto open = hand_battery::link_poses(hand, Dofs::Zero());
  const auto closed = hand_battery::link_poses(hand, fist);
  const double face_y = hand.approach_frame().translation().y();
  for (int c = 0; c < 4; ++c) {
    const int tip = hand.chain_tip(c);
    EXPECT_GT(test::link_gap(hand, open, 0, tip), 0.02) << c;
    EXPECT_LE(test::link_gap(hand, closed, 0, tip), 0.0) << c;
    // The fingertip has come through the face from the palmar side (-y), by less than
    // 15 mm, within the palm's outline.
    const Vec3 p = closed[static_cast<std::size_t>(tip)] * Human::fingertips()[c];
    EXPECT_GT(p.y(), face_y) << c;
    EXPECT_LT(p.y(), face_y + 0.015) << c;
    EXPECT_GT(p.x(), -0.1446) << c;
    EXPECT_LT(p.x(), 0.0) << c;
  }
}

}  // namespace
}  // namespace graspdb
