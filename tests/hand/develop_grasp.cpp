// Specification of the grasp pipeline `develop_grasp`: it is the composition approach,
// autograsp, contacts, quality (on the Barrett and the human hand); a start that
// interpenetrates the object is reported and never closed or rated; a start that misses the
// object closes on nothing, or stops after the approach when contact is required; the palm
// rule of the planners' energy; the result owns its contacts.

#include <gtest/gtest.h>

#include <span>
#include <vector>

#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/develop_grasp.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/grasp_quality.hpp"
#include "graspdb/hand/human.hpp"
#include "graspdb/hand/motion.hpp"
#include "graspdb/precompiled_hands.hpp"
#include "support.hpp"

namespace graspdb {
namespace {

using Barrett3 = Barrett<Rubber>;

/// The Barrett hand's approach frame at `position`, approaching along -z.
HandState<Barrett3> barrett_from_above(const Hand<Barrett3>& hand, const Vec3& position,
                                       const Eigen::Vector2d& eigen) {
  return HandState<Barrett3>::at(hand, test::approach_pose(position, -Vec3::UnitZ()),
                                 eigengrasp_to_dofs(hand, eigen));
}

/// The human palm facing a vertical cylinder from +x at distance `x` from its axis, the
/// fingers across the axis.
HandState<Human> human_facing(const Hand<Human>& hand, double x, const Eigen::Vector2d& eigen) {
  Mat3 r;
  r.col(2) = -Vec3::UnitX();
  r.col(1) = Vec3::UnitZ();
  r.col(0) = r.col(1).cross(r.col(2));
  Pose pose = Pose::Identity();
  pose.linear() = r;
  pose.translation() = Vec3(x, 0.0, 0.0);
  return HandState<Human>::at(hand, pose, eigengrasp_to_dofs(hand, eigen));
}

void expect_same_contacts(std::span<const Contact> a, std::span<const Contact> b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].point, b[i].point) << i;
    EXPECT_EQ(a[i].normal, b[i].normal) << i;
    EXPECT_EQ(a[i].frame, b[i].frame) << i;
    EXPECT_EQ(a[i].mu, b[i].mu) << i;
    EXPECT_EQ(a[i].link, b[i].link) << i;
  }
}

/// `develop_grasp` with its default options against the steps it composes, bit for bit.
template <HandModel H>
void expect_pipeline_is_the_composition(const Hand<H>& hand, const HandState<H>& start,
                                        const Object& object) {
  HandScratch<H> scratch;
  const DevelopedGrasp<H> g = develop_grasp(hand, start, object, scratch);
  const auto approached = approach_until_contact(hand, start, object, 0.5, scratch);
  const auto closed = autograsp(hand, approached.state, object, scratch);
  const std::vector<Contact> contacts(closed.contacts.begin(), closed.contacts.end());
  const GraspQuality q = hand_grasp_quality(hand, object, contacts, scratch, VolumePolicy::always);
  EXPECT_EQ(g.status, contacts.empty() ? DevelopStatus::no_contact : DevelopStatus::ok);
  EXPECT_EQ(g.approached, approached.state);
  EXPECT_EQ(g.approach_distance, approached.distance);
  EXPECT_EQ(g.approach_contact, approached.contact);
  EXPECT_EQ(g.closed, closed.state);
  expect_same_contacts(g.contacts, contacts);
  EXPECT_EQ(g.quality.epsilon, q.epsilon);
  EXPECT_EQ(g.quality.volume, q.volume);
  EXPECT_EQ(g.quality.form_closure, q.form_closure);
  EXPECT_EQ(g.quality.status, q.status);
}

TEST(DevelopGrasp, IsApproachAutograspContactsAndQualityOnTheBarrett) {
  const Hand<Barrett3> hand;
  const Object ball(make_icosphere(0.04, 3), "ball");
  for (const Vec3& p : {Vec3(0, 0, 0.2), Vec3(0.01, -0.02, 0.15), Vec3(0.03, 0.0, 0.12)}) {
    for (const Eigen::Vector2d& a : {Eigen::Vector2d(0.0, -2.0), Eigen::Vector2d(1.0, -1.0)}) {
      expect_pipeline_is_the_composition(hand, barrett_from_above(hand, p, a), ball);
    }
  }
}

TEST(DevelopGrasp, IsApproachAutograspContactsAndQualityOnTheHumanHand) {
  const Hand<Human> hand;
  const Object cylinder(make_cylinder(0.035, 0.2, 64), "cylinder");
  for (const Eigen::Vector2d& a : {Eigen::Vector2d(-3.0, -2.0), Eigen::Vector2d(-1.0, -2.0), Eigen::Vector2d(0.0, 0.0)}) {
    expect_pipeline_is_the_composition(hand, human_facing(hand, 0.2, a), cylinder);
  }
}

/// A start inside the object is reported, not moved, and scored nothing.
template <HandModel H>
void expect_flagged_and_unscored(const Hand<H>& hand, const HandState<H>& start, const Object& object) {
  HandScratch<H> scratch;
  ASSERT_TRUE(in_collision(hand, start, object, scratch, {false, false}));
  const DevelopedGrasp<H> g = develop_grasp(hand, start, object, scratch);
  EXPECT_EQ(g.status, DevelopStatus::start_in_collision);
  EXPECT_EQ(g.approached, start);
  EXPECT_EQ(g.closed, start);
  EXPECT_TRUE(g.contacts.empty());
  EXPECT_EQ(g.quality.epsilon, 0.0);
  EXPECT_EQ(g.quality.volume, 0.0);
  EXPECT_FALSE(g.quality.form_closure);
}

// The palm's working surface 1 cm inside a ball of radius 4 cm.
TEST(DevelopGrasp, AnInterpenetratingBarrettStartIsFlaggedAndUnscored) {
  const Hand<Barrett3> hand;
  const Object ball(make_icosphere(0.04, 3), "ball");
  expect_flagged_and_unscored(hand, barrett_from_above(hand, Vec3(0, 0, 0.03), {0.0, -2.0}), ball);
}

// The human palm's face 1.5 cm inside a cylinder of radius 3.5 cm.
TEST(DevelopGrasp, AnInterpenetratingHumanStartIsFlaggedAndUnscored) {
  const Hand<Human> hand;
  const Object cylinder(make_cylinder(0.035, 0.2, 64), "cylinder");
  expect_flagged_and_unscored(hand, human_facing(hand, 0.02, {-3.0, -2.0}), cylinder);
}

// From 0.3 m beside the ball, approaching along -z, the hand passes it by: with the default
// options it travels the whole approach and closes on nothing.
TEST(DevelopGrasp, AStartThatMissesTheObjectClosesOnNothing) {
  const Hand<Barrett3> hand;
  HandScratch<Barrett3> scratch;
  const Object ball(make_icosphere(0.04, 3), "ball");
  const auto start = barrett_from_above(hand, Vec3(0.3, 0, 0.2), {0.0, -2.0});
  DevelopOptions options;
  options.approach_distance = 0.1;
  const DevelopedGrasp<Barrett3> g = develop_grasp(hand, start, ball, scratch, options);
  EXPECT_EQ(g.status, DevelopStatus::no_contact);
  EXPECT_FALSE(g.approach_contact);
  EXPECT_NEAR(g.approach_distance, 0.1, 1e-15);
  EXPECT_NEAR((g.approached.pose.translation() - Vec3(0.3, 0, 0.1)).norm(), 0.0, 1e-12);
  EXPECT_NE(g.closed.dofs, g.approached.dofs);
  EXPECT_TRUE(g.contacts.empty());
  EXPECT_EQ(g.quality.epsilon, 0.0);
  EXPECT_FALSE(g.quality.form_closure);
  EXPECT_EQ(g.quality.status, QualityStatus::too_few_wrenches);
}

TEST(DevelopGrasp, AStartThatMissesTheObjectStopsAfterTheApproachWhenContactIsRequired) {
  const Hand<Barrett3> hand;
  HandScratch<Barrett3> scratch;
  const Object ball(make_icosphere(0.04, 3), "ball");
  const auto start = barrett_from_above(hand, Vec3(0.3, 0, 0.2), {0.0, -2.0});
  DevelopOptions options;
  options.approach_distance = 0.1;
  options.close_at = CloseAt::contact_else_stop;
  const DevelopedGrasp<Barrett3> g = develop_grasp(hand, start, ball, scratch, options);
  EXPECT_EQ(g.status, DevelopStatus::approach_missed);
  EXPECT_EQ(g.closed, g.approached);
  EXPECT_EQ(g.approached.dofs, start.dofs);
  EXPECT_NEAR((g.approached.pose.translation() - Vec3(0.3, 0, 0.1)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(g.contacts.empty());
  EXPECT_FALSE(g.quality.form_closure);
}

// Approaching 3 cm from 0.2 m above a bead of radius 5 mm touches nothing: the hand closes from
// the start.
TEST(DevelopGrasp, ThePalmRuleClosesFromTheStartUnlessThePalmTouched) {
  const Hand<Barrett3> hand;
  HandScratch<Barrett3> scratch;
  const Object bead(make_icosphere(0.005, 2), "bead");
  DevelopOptions options;
  options.approach_distance = 0.03;
  options.close_at = CloseAt::palm_contact_else_start;
  const auto far = barrett_from_above(hand, Vec3(0, 0, 0.2), {0.0, -2.0});
  const DevelopedGrasp<Barrett3> g = develop_grasp(hand, far, bead, scratch, options);
  EXPECT_FALSE(g.approach_contact);
  EXPECT_EQ(g.approached, far);
  // 2.5 cm above the bead's top, the palm's centre over it, the palm touches first: the
  // knuckles stand more than a centimetre off the approach axis and the open fingers reach out
  // beyond them. The hand closes where the palm touched.
  const auto near = barrett_from_above(hand, Vec3(0, 0, 0.03), {0.0, -2.0});
  const auto approach = approach_until_contact(hand, near, bead, 0.03, scratch);
  ASSERT_TRUE(approach.contact);
  ASSERT_EQ(approach.link, 0);
  const DevelopedGrasp<Barrett3> touching = develop_grasp(hand, near, bead, scratch, options);
  EXPECT_EQ(touching.approached, approach.state);
  EXPECT_EQ(touching.status, DevelopStatus::ok);
}

TEST(DevelopGrasp, TheResultOwnsItsContacts) {
  const Hand<Barrett3> hand;
  HandScratch<Barrett3> scratch;
  const Object ball(make_icosphere(0.04, 3), "ball");
  const DevelopedGrasp<Barrett3> first =
      develop_grasp(hand, barrett_from_above(hand, Vec3(0, 0, 0.2), {0.0, -2.0}), ball, scratch);
  ASSERT_FALSE(first.contacts.empty());
  const std::vector<Contact> kept = first.contacts;
  develop_grasp(hand, barrett_from_above(hand, Vec3(0.03, 0, 0.12), {1.0, -1.0}), ball, scratch);
  expect_same_contacts(first.contacts, kept);
  test::expect_contacts_on_surface(hand, ball, first.contacts);
}

}  // namespace
}  // namespace graspdb
