#include "graspdb/planner/eigengrasp_planner.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "graspdb/collision/closest_point.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace graspdb {
namespace {

using Policy = Barrett<Rubber>;

class BarrettOnABall : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    hand_ = std::make_unique<Hand<Policy>>();
    ball_ = std::make_unique<Object>(make_icosphere(0.04, 2), "ball");
    EigengraspPlannerOptions o;
    o.grasps = 3;
    o.time_limit = 300;
    o.seed = 7;
    o.polish_options.max_evaluations = 12;
    result_ = std::make_unique<EigengraspPlannerResult>(plan_eigengrasp(*hand_, *ball_, o));
  }
  static void TearDownTestSuite() {
    result_.reset();
    ball_.reset();
    hand_.reset();
  }
  static HandState<Policy> pregrasp_state(const Grasp& g) {
    typename Hand<Policy>::Amplitudes a;
    for (int e = 0; e < a.size(); ++e) a[e] = g.pregrasp_eigen[static_cast<std::size_t>(e)];
    return HandState<Policy>::at(*hand_, g.pregrasp_pose, eigengrasp_to_dofs(*hand_, a));
  }
  static std::unique_ptr<Hand<Policy>> hand_;
  static std::unique_ptr<Object> ball_;
  static std::unique_ptr<EigengraspPlannerResult> result_;
};
std::unique_ptr<Hand<Policy>> BarrettOnABall::hand_;
std::unique_ptr<Object> BarrettOnABall::ball_;
std::unique_ptr<EigengraspPlannerResult> BarrettOnABall::result_;

TEST_F(BarrettOnABall, FindsTheRequestedNumberOfGrasps) {
  EXPECT_EQ(result_->status, PlannerStatus::found);
  EXPECT_EQ(result_->grasps.size(), 3u);
  EXPECT_GT(result_->evaluations, 0);
  EXPECT_GE(result_->refinements, 3);
  EXPECT_GE(result_->seeds, result_->refinements > 0 ? 1 : 0);
}

TEST_F(BarrettOnABall, EveryGraspIsFormClosureCollisionFreeWithContactsOnTheSurface) {
  HandScratch<Policy> scratch;
  for (const Grasp& g : result_->grasps) {
    EXPECT_EQ(g.hand, "barrett-rubber");
    EXPECT_GT(g.epsilon, 0.0);
    EXPECT_GT(g.volume, 0.0);
    EXPECT_GE(g.contacts.size(), 2u);
    HandState<Policy> closed;
    closed.pose = g.grasp_pose;
    for (int d = 0; d < closed.dofs.size(); ++d) closed.dofs[d] = g.grasp_dofs[static_cast<std::size_t>(d)];
    for (int j = 0; j < closed.joints.size(); ++j) closed.joints[j] = g.grasp_joints[static_cast<std::size_t>(j)];
    EXPECT_FALSE(in_collision(*hand_, closed, *ball_, scratch));
    EXPECT_FALSE(in_collision(*hand_, pregrasp_state(g), *ball_, scratch));
    const auto q = hand_grasp_quality(*hand_, *ball_, g.contacts, scratch, VolumePolicy::always);
    EXPECT_TRUE(q.form_closure);
    EXPECT_NEAR(q.epsilon, g.epsilon, 1e-12);
    for (const Contact& c : g.contacts) {
      EXPECT_LT(closest_point(ball_->tree(), c.point)->distance, 1e-6);
    }
  }
  // Sorted best first.
  for (std::size_t i = 1; i < result_->grasps.size(); ++i) {
    EXPECT_GE(result_->grasps[i - 1].epsilon, result_->grasps[i].epsilon);
  }
}

TEST_F(BarrettOnABall, ReevaluatingAStoredPregraspReproducesItsGrasp) {
  HandScratch<Policy> scratch;
  const AutograspEnergy<Policy> develop(ChildQuality::epsilon);
  for (const Grasp& g : result_->grasps) {
    const auto outcome = develop.develop(*hand_, *ball_, pregrasp_state(g), scratch, true);
    EXPECT_EQ(outcome.closed.pose.matrix(), g.grasp_pose.matrix());
    for (int d = 0; d < outcome.closed.dofs.size(); ++d) {
      EXPECT_EQ(outcome.closed.dofs[d], g.grasp_dofs[static_cast<std::size_t>(d)]);
    }
    EXPECT_EQ(outcome.contacts.size(), g.contacts.size());
    EXPECT_NEAR(outcome.quality.epsilon, g.epsilon, 1e-12);
    EXPECT_NEAR(outcome.quality.volume, g.volume, 1e-9 * g.volume);
  }
}

TEST_F(BarrettOnABall, RejectionDistanceKeepsPregraspsApart) {
  const auto& grasps = result_->grasps;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    for (std::size_t j = i + 1; j < grasps.size(); ++j) {
      EXPECT_GE(state_distance(pregrasp_state(grasps[i]), pregrasp_state(grasps[j]), ball_->max_radius()),
                0.3 - 1e-12);
    }
  }
}

TEST_F(BarrettOnABall, PolishingNeverLowersEpsilon) {
  EXPECT_GE(result_->epsilon_after_polish, result_->epsilon_before_polish);
  const SearchSpace<Policy> space(*hand_, *ball_);
  for (const Grasp& g : result_->grasps) {
    PolishOptions o;
    o.max_evaluations = 15;
    o.algorithm = nlopt::LN_SBPLX;
    const PolishResult p = polish_grasp(*hand_, *ball_, space, g, o);
    EXPECT_GE(p.grasp.epsilon, g.epsilon);
    EXPECT_LE(p.evaluations, 16);
    if (!p.improved) {
      EXPECT_EQ(p.grasp.epsilon, g.epsilon);
    }
  }
}

TEST(EigengraspPlanner, SameSeedSameGraspsAtAnyThreadCount) {
  const Hand<Policy> hand;
  const Object box(make_box(Vec3(0.05, 0.06, 0.07)), "box");
  EigengraspPlannerOptions o;
  o.grasps = 2;
  o.seed = 3;
  o.polish = false;
  o.threads = 1;
  const auto a = plan_eigengrasp(hand, box, o);
  o.threads = 2;
  const auto b = plan_eigengrasp(hand, box, o);
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  EXPECT_EQ(a.evaluations, b.evaluations);
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_EQ(a.grasps[i].pregrasp_pose.matrix(), b.grasps[i].pregrasp_pose.matrix());
    EXPECT_EQ(a.grasps[i].grasp_dofs, b.grasps[i].grasp_dofs);
    EXPECT_EQ(a.grasps[i].epsilon, b.grasps[i].epsilon);
  }
  o.seed = 4;
  const auto c = plan_eigengrasp(hand, box, o);
  ASSERT_FALSE(c.grasps.empty());
  EXPECT_NE(c.grasps[0].pregrasp_pose.matrix(), a.grasps[0].pregrasp_pose.matrix());
}

TEST(EigengraspPlanner, AnUngraspableObjectEndsAtTheTimeLimitWithNoGrasps) {
  const Hand<Policy> hand;
  const Object huge(make_box(Vec3(3.0, 3.0, 3.0)), "huge");
  EigengraspPlannerOptions o;
  o.grasps = 1;
  o.time_limit = 1.5;
  const auto r = plan_eigengrasp(hand, huge, o);
  EXPECT_TRUE(r.grasps.empty());
  EXPECT_EQ(r.status, PlannerStatus::time_limit);
  EXPECT_GE(r.seconds, 1.5);
  EXPECT_LT(r.seconds, 60.0);  // a batch overruns the limit by at most its own length
}

TEST(EigengraspPlanner, RejectsBadOptions) {
  const Hand<Policy> hand;
  const Object ball(make_icosphere(0.04, 1), "ball");
  EigengraspPlannerOptions o;
  o.threads = 0;
  EXPECT_THROW(plan_eigengrasp(hand, ball, o), Error);
}

}  // namespace
}  // namespace graspdb
