#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <variant>
#include <vector>

#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/grasp_quality.hpp"
#include "graspdb/hand/motion.hpp"
#include "graspdb/precompiled_hands.hpp"
#include "graspdb/testing/autograsp_stepped.hpp"
#include "support.hpp"

namespace graspdb {
namespace {

using Rubber3 = Barrett<Rubber>;
using Metal3 = Barrett<Metal>;

/// The Barrett hand with its finger clutches locked: the finger DOFs are rigid, so a blocked
/// proximal link stops its distal link too.
struct LockedBarrett : Barrett<Rubber> {
  static constexpr std::string_view name = "barrett-locked";
  static constexpr std::array<DofSpec, 4> dofs{{
      Barrett<Rubber>::dofs[0],
      {"f1", 0.0, Barrett<Rubber>::dofs[1].upper, 1.0, DofKind::rigid},
      {"f2", 0.0, Barrett<Rubber>::dofs[2].upper, 1.0, DofKind::rigid},
      {"f3", 0.0, Barrett<Rubber>::dofs[3].upper, 1.0, DofKind::rigid},
  }};
};

template <class H>
HandState<H> from_above(const Hand<H>& hand, double height, const Eigen::Vector2d& eigen) {
  return HandState<H>::at(hand, test::approach_pose(Vec3(0, 0, height), -Vec3::UnitZ()),
                          eigengrasp_to_dofs(hand, eigen));
}

template <class H>
struct Grasped {
  HandState<H> state;
  std::vector<Contact> contacts;
  GraspQuality quality;
};

template <class H>
Grasped<H> approach_and_close(const Hand<H>& hand, const HandState<H>& start, const Object& object) {
  HandScratch<H> scratch;
  const auto approached = approach_until_contact(hand, start, object, 0.5, scratch);
  EXPECT_TRUE(approached.contact);
  EXPECT_FALSE(approached.started_in_collision);
  const auto closed = autograsp(hand, approached.state, object, scratch);
  Grasped<H> g{closed.state, {closed.contacts.begin(), closed.contacts.end()}, {}};
  g.quality = hand_grasp_quality(hand, object, g.contacts, scratch);
  return g;
}

TEST(BarrettAutograsp, RubberGraspsASphereToFormClosure) {
  const Hand<Rubber3> hand;
  HandScratch<Rubber3> scratch;
  const Object ball(make_icosphere(0.04, 3), "ball");
  const auto g = approach_and_close(hand, from_above(hand, 0.2, {0.0, -2.0}), ball);
  EXPECT_TRUE(g.quality.form_closure);
  EXPECT_GT(g.quality.epsilon, 0.05);
  EXPECT_GT(g.quality.volume, 0.0);
  EXPECT_GE(g.contacts.size(), 3u);
  test::expect_contacts_on_surface(hand, ball, g.contacts);
  EXPECT_FALSE(in_collision(hand, g.state, ball, scratch));
  // Every finger stopped on the ball, short of its limit.
  for (int d = 1; d < 4; ++d) EXPECT_LT(g.state.dofs[d], hand.upper()[d]);
}

TEST(BarrettAutograsp, RubberGraspsABoxToFormClosure) {
  const Hand<Rubber3> hand;
  HandScratch<Rubber3> scratch;
  const Object box(make_box(Vec3(0.05, 0.06, 0.08)), "box");
  // Spread 0: F1 and F2 side by side against one face, the thumb against the opposite one.
  const auto g = approach_and_close(hand, from_above(hand, 0.25, {-1.13, -2.0}), box);
  EXPECT_TRUE(g.quality.form_closure);
  EXPECT_GT(g.quality.epsilon, 0.0);
  test::expect_contacts_on_surface(hand, box, g.contacts);
  EXPECT_FALSE(in_collision(hand, g.state, box, scratch));
}

TEST(BarrettAutograsp, MetalIsNoBetterThanRubberOnTheSamePose) {
  const Hand<Rubber3> rubber;
  const Hand<Metal3> metal;
  for (const Object& object : {Object(make_icosphere(0.04, 3), "ball"),
                               Object(make_box(Vec3(0.05, 0.06, 0.08)), "box")}) {
    const auto r = approach_and_close(rubber, from_above(rubber, 0.25, {-1.13, -2.0}), object);
    const auto m = approach_and_close(metal, from_above(metal, 0.25, {-1.13, -2.0}), object);
    // Same geometry, same closing: the same contacts, with less friction.
    ASSERT_EQ(r.contacts.size(), m.contacts.size()) << object.name();
    EXPECT_EQ(r.state.dofs, m.state.dofs);
    EXPECT_LE(m.quality.epsilon, r.quality.epsilon + 1e-12) << object.name();
    EXPECT_LT(m.quality.epsilon, r.quality.epsilon) << object.name();
  }
}

TEST(BarrettAutograsp, BreakawayLetsTheDistalLinkCloseOnAfterTheProximalIsBlocked) {
  // A small block just above F2's proximal link at the open posture stops that link early.
  const Hand<Rubber3> hand;
  const Hand<LockedBarrett> locked;
  HandScratch<Rubber3> scratch;
  HandScratch<LockedBarrett> locked_scratch;
  const auto open = Hand<Rubber3>::Dofs::Zero();
  const auto start = HandState<Rubber3>::at(hand, Pose::Identity(), open);
  const auto locked_start = HandState<LockedBarrett>::at(locked, Pose::Identity(), open);
  // F2's proximal link spans y from 36 to 128 mm at x = -25 mm, its inner face at z = 14 mm.
  const Object block(transformed(make_box(Vec3(0.02, 0.01, 0.01)),
                                 Pose(Eigen::Translation3d(-0.025, 0.085, 0.030))),
                     "block");
  ASSERT_FALSE(in_collision(hand, start, block, scratch));
  const auto free = autograsp(hand, start, block, scratch);
  const auto stuck = autograsp(locked, locked_start, block, locked_scratch);
  // F2's proximal joint (joint 4) stopped at the block in both hands, at the same angle.
  EXPECT_NEAR(free.state.joints[4], stuck.state.joints[4], 1e-9);
  EXPECT_LT(free.state.joints[4], 0.5);
  // With the clutch the DOF went on and the distal joint (joint 5) closed much further.
  EXPECT_GT(free.state.dofs[2], stuck.state.dofs[2] + 0.3);
  EXPECT_GT(free.state.joints[5], stuck.state.joints[5] + 0.1);
  EXPECT_NEAR(stuck.state.joints[5], stuck.state.joints[4] / 3.0, 1e-9);
  EXPECT_FALSE(in_collision(hand, free.state, block, scratch));
}

TEST(BarrettAutograsp, MatchesGraspItsFixedStepClosure) {
  const Hand<Rubber3> hand;
  HandScratch<Rubber3> scratch;
  const std::array<Object, 3> objects{Object(make_icosphere(0.04, 3), "ball"),
                                      Object(make_box(Vec3(0.05, 0.06, 0.08)), "box"),
                                      Object(make_cylinder(0.03, 0.15, 48), "cylinder")};
  const std::array<Eigen::Vector2d, 3> postures{Eigen::Vector2d(0.0, -2.0), Eigen::Vector2d(-1.13, -2.0),
                                                Eigen::Vector2d(0.4, -1.0)};
  for (const Object& object : objects) {
    for (const auto& eigen : postures) {
      const auto approached =
          approach_until_contact(hand, from_above(hand, 0.25, eigen), object, 0.5, scratch);
      const auto fast = autograsp(hand, approached.state, object, scratch);
      const std::vector<Contact> fast_contacts(fast.contacts.begin(), fast.contacts.end());
      const auto stepped = autograsp_stepped(hand, approached.state, object, scratch);
      // The same stops to within the contact tolerance: 1e-4 m of motion is at most 2e-3 rad
      // for links 5 cm or more from their joint axis.
      EXPECT_LT((fast.state.dofs - stepped.state.dofs).cwiseAbs().maxCoeff(), 3e-3) << object.name();
      EXPECT_LT((fast.state.joints - stepped.state.joints).cwiseAbs().maxCoeff(), 3e-3) << object.name();
      // The same links touch the object, up to links that stopped right at the threshold
      // in one closure: those are within half a millimetre in the other.
      std::array<bool, Hand<Rubber3>::link_count> fast_links{}, stepped_links{};
      for (const Contact& c : fast_contacts) fast_links[static_cast<std::size_t>(c.link)] = true;
      for (const Contact& c : stepped.contacts) stepped_links[static_cast<std::size_t>(c.link)] = true;
      place_links(hand, stepped.state, scratch);
      for (int k = 0; k < Hand<Rubber3>::link_count; ++k) {
        if (fast_links[static_cast<std::size_t>(k)] == stepped_links[static_cast<std::size_t>(k)]) continue;
        EXPECT_LT(detail::link_object_gap(hand, k, object, scratch, 1e-3), 5e-4) << object.name() << " link " << k;
      }
      // And far fewer events than GraspIt!'s steps.
      EXPECT_LT(fast.events, stepped.events) << object.name();
    }
  }
}

TEST(BarrettAutograsp, ClosingOnNothingStopsFingersOnEachOtherOrTheirLimits) {
  const Hand<Rubber3> hand;
  HandScratch<Rubber3> scratch;
  const Object far(transformed(make_box(Vec3(0.01, 0.01, 0.01)), Pose(Eigen::Translation3d(5.0, 0, 0))), "far");
  for (const double spread : {0.0, 1.0, std::numbers::pi}) {
    const auto start = HandState<Rubber3>::at(hand, Pose::Identity(), Hand<Rubber3>::Dofs(spread, 0, 0, 0));
    const auto closed = autograsp(hand, start, far, scratch);
    EXPECT_TRUE(closed.contacts.empty());
    EXPECT_FALSE(in_collision(hand, closed.state, far, scratch)) << spread;
    for (int d = 1; d < 4; ++d) EXPECT_GT(closed.state.dofs[d], 1.0) << spread;
  }
}

TEST(BarrettMotion, ApproachStopsWhereTheLowestPointMeetsAFlatTable) {
  const Hand<Rubber3> hand;
  HandScratch<Rubber3> scratch;
  const Object table(transformed(make_box(Vec3(0.6, 0.6, 0.02)), Pose(Eigen::Translation3d(0, 0, -0.01))), "table");
  for (const auto& eigen : {Eigen::Vector2d(0.0, -3.0), Eigen::Vector2d(0.5, 0.0)}) {
    const auto start = from_above(hand, 0.3, eigen);
    // The lowest point of the hand, from the shapes' support functions.
    place_links(hand, start, scratch);
    double lowest = 1e9;
    for (int s = 0; s < static_cast<int>(hand.shapes().size()); ++s) {
      const PlacedShape& p = hand.shapes()[static_cast<std::size_t>(s)];
      const Pose pose = scratch.world_links[static_cast<std::size_t>(hand.shape_link(s))] * p.offset;
      const Vec3 local = pose.linear().transpose() * -Vec3::UnitZ();
      const Vec3 deepest = std::visit([&](const auto& shape) { return Vec3(pose * shape.support(local)); }, p.shape);
      lowest = std::min(lowest, deepest.z());
    }
    const auto approached = approach_until_contact(hand, start, table, 0.5, scratch);
    ASSERT_TRUE(approached.contact);
    // Contact is declared at a gap bound of 5e-5 m, a true gap of at most 5e-5 / 0.7 m.
    EXPECT_GE(approached.distance, lowest - 5e-5 / detail::gap_bound_factor - 1e-9);
    EXPECT_LE(approached.distance, lowest - 2.5e-5 + 1e-9);
    EXPECT_FALSE(in_collision(hand, approached.state, table, scratch));
  }
}

TEST(BarrettMotion, ApproachThatMeetsNothingTravelsTheWholeDistance) {
  const Hand<Rubber3> hand;
  HandScratch<Rubber3> scratch;
  const Object ball(make_icosphere(0.04, 2), "ball");
  const auto start = HandState<Rubber3>::at(hand, test::approach_pose(Vec3(0, 0, 0.3), Vec3::UnitZ()),
                                            hand.eigengrasp_origin());
  const auto r = approach_until_contact(hand, start, ball, 0.2, scratch);
  EXPECT_FALSE(r.contact);
  EXPECT_DOUBLE_EQ(r.distance, 0.2);
  EXPECT_NEAR(r.state.pose.translation().z(), 0.5, 1e-12);
}

TEST(BarrettMotion, BackOffFreesThePalmByTheDepthItWasPushedIn) {
  const Hand<Rubber3> hand;
  HandScratch<Rubber3> scratch;
  const Object table(transformed(make_box(Vec3(0.6, 0.6, 0.02)), Pose(Eigen::Translation3d(0, 0, -0.01))), "table");
  // The palm's highest point, the top of the thumb's hinge (the URDF's prism of radius 16 mm,
  // 1 um added, about an axis 1.4 mm below the working surface), from the shapes' supports.
  double palm_top = -1e9;
  for (int s = hand.link_shapes(0).first; s < hand.link_shapes(0).second; ++s) {
    const PlacedShape& p = hand.shapes()[static_cast<std::size_t>(s)];
    const Vec3 up = p.offset.linear().transpose() * Vec3::UnitZ();
    palm_top = std::max(palm_top, std::visit([&](const auto& shape) { return (p.offset * shape.support(up)).z(); }, p.shape));
  }
  EXPECT_NEAR(palm_top, 0.016001 - 0.0014, 1e-12);
  // The palm's working surface 5 mm into the table, fingers raised out of the way.
  const auto start = HandState<Rubber3>::at(hand, test::approach_pose(Vec3(0, 0, -0.005), -Vec3::UnitZ()),
                                            Hand<Rubber3>::Dofs(0.0, 0.0, 0.0, 0.0));
  ASSERT_TRUE(in_collision(hand, start, table, scratch, {true, false}));
  const auto r = back_off_until_free(hand, start, table, 0.1, scratch, {true, false});
  ASSERT_TRUE(r.free);
  EXPECT_NEAR(r.distance, 0.005 + palm_top, 5e-5 + 1e-9);
  EXPECT_GE(r.distance, 0.005 + palm_top);
  EXPECT_FALSE(in_collision(hand, r.state, table, scratch, {true, false}));
}

TEST(BarrettMotion, OpenUntilFreeOpensOnlyTheBlockedFingersAndOnlyJustEnough) {
  const Hand<Rubber3> hand;
  HandScratch<Rubber3> scratch;
  const Object ball(make_icosphere(0.04, 3), "ball");
  // Fingers closed into the ball from a pose touching its top.
  const auto approached = approach_until_contact(hand, from_above(hand, 0.2, {0.0, -2.0}), ball, 0.3, scratch);
  auto closed = approached.state;
  closed.dofs = hand.clamp(Hand<Rubber3>::Dofs(closed.dofs[0], 1.6, 1.6, 1.6));
  closed.joints = hand.joint_values(closed.dofs);
  ASSERT_TRUE(in_collision(hand, closed, ball, scratch, {false, false}));
  const auto r = open_until_free(hand, closed, ball, scratch);
  ASSERT_TRUE(r.free);
  EXPECT_FALSE(in_collision(hand, r.state, ball, scratch, {false, false}));
  EXPECT_EQ(r.state.dofs[0], closed.dofs[0]);
  int opened = 0;
  for (int d = 1; d < 4; ++d) {
    // Finger d alone at its closed value, the others open: does it reach into the ball?
    auto alone = closed;
    for (int e = 1; e < 4; ++e) alone.dofs[e] = e == d ? closed.dofs[d] : 0.0;
    alone.joints = hand.joint_values(alone.dofs);
    if (!in_collision(hand, alone, ball, scratch, {false, false})) {
      EXPECT_EQ(r.state.dofs[d], closed.dofs[d]) << d;
      continue;
    }
    ++opened;
    EXPECT_LT(r.state.dofs[d], closed.dofs[d]);
    // Only just: a little further closed collides again.
    auto nudged = r.state;
    nudged.dofs[d] += 0.01;
    nudged.joints = hand.joint_values(nudged.dofs);
    EXPECT_TRUE(in_collision(hand, nudged, ball, scratch, {false, false})) << d;
  }
  EXPECT_GE(opened, 1);
}

TEST(BarrettCollision, AHandWhollyInsideAClosedObjectCollides) {
  const Hand<Rubber3> hand;
  HandScratch<Rubber3> scratch;
  const Object room(make_box(Vec3(1.0, 1.0, 1.0)), "room");
  const auto inside = HandState<Rubber3>::at(hand, Pose::Identity(), hand.eigengrasp_origin());
  EXPECT_TRUE(in_collision(hand, inside, room, scratch));
  // Far outside the same box there is nothing to hit.
  auto outside = inside;
  outside.pose.translation() = Vec3(2.0, 0.0, 0.0);
  EXPECT_FALSE(in_collision(hand, outside, room, scratch));
}

TEST(BarrettCollision, FingersCrossingEachOtherCollide) {
  const Hand<Rubber3> hand;
  HandScratch<Rubber3> scratch;
  const Object far(transformed(make_box(Vec3(0.01, 0.01, 0.01)), Pose(Eigen::Translation3d(5.0, 0, 0))), "far");
  // All fingers fully closed: the fingertips meet over the palm.
  const auto shut = HandState<Rubber3>::at(hand, Pose::Identity(), hand.upper());
  const auto hit = first_collision(hand, shut, far, scratch);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NE(hit->other, HandCollision::object);
  EXPECT_FALSE(in_collision(hand, shut, far, scratch, {false, false}));
}

}  // namespace
}  // namespace graspdb

namespace graspdb {
namespace {

TEST(GraspContacts, APalmFlatOnABoxPushesStraightDownAndAloneIsNoClosure) {
  // The palm's pad (its top face 2.6 mm above the working surface, 76 x 46 mm about the
  // palm centre) 0.05 mm above the top of a box that fits within it, clear of the knuckles and
  // the thumb's boss and hinge: every contact, rim edges included, pushes along -z, and the
  // coplanar set is reduced to the corners of its hull.
  const Hand<Barrett<Rubber>> hand;
  HandScratch<Barrett<Rubber>> scratch;
  const Object box(make_box(Vec3(0.04, 0.04, 0.12)), "box");
  auto state = HandState<Barrett<Rubber>>::at(hand, test::approach_pose(Vec3(0, 0, 0.06 + 0.0026 + 0.00005), -Vec3::UnitZ()),
                                              Hand<Barrett<Rubber>>::Dofs::Zero());
  place_links(hand, state, scratch);
  find_grasp_contacts(hand, box, scratch);
  std::vector<Contact> palm;
  for (const Contact& c : scratch.contacts) {
    if (c.link == 0) palm.push_back(c);
  }
  ASSERT_GE(palm.size(), 3u);
  EXPECT_LE(palm.size(), 8u);
  for (const Contact& c : palm) EXPECT_LT((c.normal - (-Vec3::UnitZ())).norm(), 1e-6);
  const auto q = hand_grasp_quality(hand, box, palm, scratch);
  EXPECT_FALSE(q.form_closure);
}

TEST(GraspContacts, CoplanarContactsKeepTheirHullCorners) {
  std::vector<Contact> contacts;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) contacts.push_back(make_contact(Vec3(0.01 * i, 0.01 * j, 0.0), -Vec3::UnitZ(), 1.0, 0));
  }
  contacts.push_back(make_contact(Vec3(0.02, 0.02, 0.05), Vec3::UnitX(), 1.0, 0));
  std::vector<std::size_t> order;
  detail::compact_coplanar(contacts, 0, order);
  // The 5 x 5 grid keeps its 4 corners; the lone contact with another normal stays.
  ASSERT_EQ(contacts.size(), 5u);
  int corners = 0;
  for (const Contact& c : contacts) {
    if (c.normal.z() < -0.5) {
      EXPECT_TRUE((c.point.x() == 0.0 || c.point.x() == 0.04) && (c.point.y() == 0.0 || c.point.y() == 0.04));
      ++corners;
    }
  }
  EXPECT_EQ(corners, 4);
}

}  // namespace
}  // namespace graspdb
