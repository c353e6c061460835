#include "graspdb/planner/eigengrasp_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "graspdb/collision/closest_point.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/precompiled_hands.hpp"
#include "hand/parallel_jaw.hpp"

namespace graspdb {
namespace {

using Policy = Barrett<Rubber>;

// A clock that moves on by one second each time it is read, from any thread. What the planner
// sees of time then depends only on how often it looks, so a time limit's bound is checked
// exactly and without measuring wall time: a deadline L seconds after the clock's first
// reading has passed from read L + 1 on, and an evaluation that starts only after a check
// that the deadline has not passed needs one of the L - 1 reads before it.
struct TickingClock {
  std::shared_ptr<std::atomic<std::int64_t>> reads = std::make_shared<std::atomic<std::int64_t>>(0);
  double operator()() const { return static_cast<double>(++*reads); }
};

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

TEST_F(BarrettOnABall, ADeadlineThatNeverComesChangesNothing) {
  EigengraspPlannerOptions o;
  o.grasps = 3;
  o.time_limit = 1e15;  // on the deadline's clock, like the deadline
  o.seed = 7;
  o.polish_options.max_evaluations = 12;
  const TickingClock clock;
  const auto r = plan_eigengrasp(*hand_, *ball_, o, Deadline(1e15, clock));
  EXPECT_EQ(r.status, PlannerStatus::found);
  EXPECT_EQ(r.evaluations, result_->evaluations);
  EXPECT_EQ(r.polish_evaluations, result_->polish_evaluations);
  ASSERT_EQ(r.grasps.size(), result_->grasps.size());
  for (std::size_t i = 0; i < r.grasps.size(); ++i) {
    EXPECT_EQ(r.grasps[i].pregrasp_pose.matrix(), result_->grasps[i].pregrasp_pose.matrix());
    EXPECT_EQ(r.grasps[i].epsilon, result_->grasps[i].epsilon);
  }
  // The run's seconds are the clock's: every read of it is one second.
  EXPECT_GT(r.seconds, 0.0);
  EXPECT_LE(r.seconds, static_cast<double>(*clock.reads));
}

TEST_F(BarrettOnABall, PolishingStartsNoEvaluationAfterTheDeadline) {
  const SearchSpace<Policy> space(*hand_, *ball_);
  const Grasp& g = result_->grasps.front();
  for (const double limit : {0.0, 1.0, 5.0}) {
    const TickingClock clock;
    const PolishResult p = polish_grasp(*hand_, *ball_, space, g, {}, Deadline(limit, clock));
    EXPECT_LE(p.evaluations, std::max(0.0, limit - 1.0)) << limit;
    EXPECT_GE(p.grasp.epsilon, g.epsilon);
    // Past the deadline the best pre-grasp is not developed again: the grasp stays as it was.
    EXPECT_FALSE(p.improved);
  }
}

// Every annealing step (parent or child), child development and polish evaluation asks the
// deadline first, so the evaluations are at most the reads before it passed; and once it has
// passed, the planner winds down in a few reads per child and per grasp. The deadline falls in
// the parent's first batch, in the polish of the two grasps the ball's first batches yield,
// and in the children of a later batch.
TEST(EigengraspPlanner, NoEvaluationStartsAfterTheDeadlineAtAnyThreadCount) {
  const Hand<Policy> hand;
  const Object ball(make_icosphere(0.04, 2), "ball");
  struct Case {
    double limit;
    int grasps;
  };
  for (const int threads : {1, 2}) {
    for (const Case c : {Case{150.0, 1000}, Case{1425.0, 2}, Case{3000.0, 1000}}) {
      EigengraspPlannerOptions o;
      o.grasps = c.grasps;
      o.time_limit = 1e15;  // the deadline decides
      o.seed = 5;
      o.threads = threads;
      o.polish_options.max_evaluations = 8;
      const TickingClock clock;
      const auto r = plan_eigengrasp(hand, ball, o, Deadline(c.limit, clock));
      const std::string what = std::to_string(threads) + " threads, limit " + std::to_string(c.limit);
      if (c.grasps == 1000) {
        EXPECT_EQ(r.status, PlannerStatus::time_limit) << what;
      }
      EXPECT_GT(r.evaluations, 0) << what;
      EXPECT_LE(r.evaluations + r.polish_evaluations, static_cast<std::int64_t>(c.limit) - 1) << what;
      const auto winding_down = 2 * o.children_per_batch + static_cast<int>(r.grasps.size()) + 8;
      EXPECT_LE(*clock.reads, static_cast<std::int64_t>(c.limit) + winding_down) << what;
    }
  }
}

TEST(EigengraspPlanner, ALimitOfZeroEvaluatesNothing) {
  const Hand<Policy> hand;
  const Object ball(make_icosphere(0.04, 1), "ball");
  EigengraspPlannerOptions o;
  const auto passed = plan_eigengrasp(hand, ball, o, Deadline(0.0));
  EXPECT_EQ(passed.status, PlannerStatus::time_limit);
  EXPECT_EQ(passed.evaluations, 0);
  EXPECT_TRUE(passed.grasps.empty());
  o.time_limit = 0.0;
  const auto zero = plan_eigengrasp(hand, ball, o);
  EXPECT_EQ(zero.status, PlannerStatus::time_limit);
  EXPECT_EQ(zero.evaluations, 0);
}

// The options' time limit counts on the deadline's clock from the planner's start.
TEST(EigengraspPlanner, AnUngraspableObjectEndsAtTheTimeLimitWithNoGrasps) {
  const Hand<Policy> hand;
  const Object huge(make_box(Vec3(3.0, 3.0, 3.0)), "huge");
  EigengraspPlannerOptions o;
  o.grasps = 1;
  o.time_limit = 400;
  const TickingClock clock;
  const auto r = plan_eigengrasp(hand, huge, o, Deadline(std::numeric_limits<double>::infinity(), clock));
  EXPECT_TRUE(r.grasps.empty());
  EXPECT_EQ(r.status, PlannerStatus::time_limit);
  EXPECT_GE(r.seconds, 400.0);
  EXPECT_LE(r.evaluations, 400);
}

TEST(EigengraspPlanner, RejectsBadOptions) {
  const Hand<Policy> hand;
  const Object ball(make_icosphere(0.04, 1), "ball");
  EigengraspPlannerOptions o;
  o.threads = 0;
  EXPECT_THROW(plan_eigengrasp(hand, ball, o), Error);
}

// --- amplitude ranges: the parallel jaw (one prismatic DOF, a 0.06 m stroke) -------------------

using test_hands::ParallelJaw;

// The jaw searched over GraspIt!'s fixed [-4, 4], as every hand was before amplitude ranges.
struct JawOverGraspItsRange : ParallelJaw {
  static std::array<AmplitudeRange, eigengrasp_dim> eigengrasp_amplitude_ranges() { return {{{-4.0, 4.0}}}; }
};

TEST(EigengraspSearchSpace, AmplitudesSpanEachEigengraspsRange) {
  const Object cube(make_box(Vec3(0.04, 0.04, 0.04)), "cube");
  const Hand<ParallelJaw> jaw;
  const SearchSpace<ParallelJaw> jaw_space(jaw, cube);
  const AnnealingVariable& stroke = jaw_space.variables()[0];
  EXPECT_EQ(stroke.lower, 0.0);
  EXPECT_EQ(stroke.upper, ParallelJaw::stroke);
  EXPECT_EQ(stroke.max_jump, 0.25 * ParallelJaw::stroke);
  // The Barrett hand keeps GraspIt!'s [-4, 4] with jumps of 2.
  const Hand<Policy> barrett;
  const SearchSpace<Policy> barrett_space(barrett, cube);
  for (int e = 0; e < 2; ++e) {
    const AnnealingVariable& v = barrett_space.variables()[static_cast<std::size_t>(e)];
    EXPECT_EQ(v.lower, -4.0);
    EXPECT_EQ(v.upper, 4.0);
    EXPECT_EQ(v.max_jump, 2.0);
  }
}

// The parent's annealing over the jaw's space (GraspIt!'s default schedule, every state legal,
// one energy everywhere, so every candidate is taken): the strokes of its pre-grasps, checking
// on the way that every amplitude stays within the hand's amplitude range.
template <HandModel Jaw = ParallelJaw>
std::vector<double> jaw_annealing_strokes(std::uint64_t seed, int steps) {
  const Object cube(make_box(Vec3(0.04, 0.04, 0.04)), "cube");
  const Hand<Jaw> jaw;
  const SearchSpace<Jaw> space(jaw, cube);
  using Vector = typename SearchSpace<Jaw>::Vector;
  SimulatedAnnealing<SearchSpace<Jaw>::dim> annealing(AnnealingSchedule::graspit_default(), space.variables(),
                                                       Vector::Zero(), seed);
  std::vector<double> strokes;
  for (int step = 0; step < steps; ++step) {
    annealing.step([](const Vector&) { return 0.0; }, [](const Vector&) { return true; });
    const double a = SearchSpace<Jaw>::amplitudes(annealing.state())[0];
    EXPECT_GE(a, jaw.amplitude_range(0).lower) << step;
    EXPECT_LE(a, jaw.amplitude_range(0).upper) << step;
    strokes.push_back(space.state(annealing.state()).dofs[0]);
  }
  return strokes;
}

// How many of `strokes` sit at either end of the jaw's stroke.
int strokes_at_an_end(const std::vector<double>& strokes) {
  return static_cast<int>(std::count_if(strokes.begin(), strokes.end(), [](double s) {
    return s == 0.0 || s == ParallelJaw::stroke;
  }));
}

TEST(EigengraspSearchSpace, TheJawsSampledStrokesSpanItsStrokeWithinTheBounds) {
  const std::vector<double> strokes = jaw_annealing_strokes(11, 2000);
  // Every quarter of the stroke is visited, and few states sit at either end.
  std::array<int, 4> quarters{};
  for (const double s : strokes) {
    ++quarters[static_cast<std::size_t>(std::min(3, static_cast<int>(4.0 * s / ParallelJaw::stroke)))];
  }
  for (const int q : quarters) EXPECT_GT(q, 100) << quarters[0] << ' ' << quarters[1] << ' ' << quarters[2] << ' ' << quarters[3];
  EXPECT_LT(strokes_at_an_end(strokes), 100);
  // Over GraspIt!'s [-4, 4] nearly every state clamps the jaw fully open or fully closed.
  EXPECT_GT(strokes_at_an_end(jaw_annealing_strokes<JawOverGraspItsRange>(11, 2000)), 1900);
}

TEST(EigengraspSearchSpace, TheJawsSampledStrokesFollowTheSeed) {
  EXPECT_EQ(jaw_annealing_strokes(3, 300), jaw_annealing_strokes(3, 300));
  EXPECT_NE(jaw_annealing_strokes(3, 300), jaw_annealing_strokes(4, 300));
}

// The planner on the jaw and a 40 mm cube, for a budget of 30,000 clock reads (about as many
// grasp evaluations; it needs about 2,300 for 8 grasps): the grasps it finds grip the cube with
// both pads, from pre-grasps whose strokes differ and lie within the stroke. (Over GraspIt!'s
// [-4, 4] 54 of the 57 pre-grasps it finds in the whole budget are fully open.)
class JawOnACube : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    jaw_ = std::make_unique<Hand<ParallelJaw>>();
    cube_ = std::make_unique<Object>(make_box(Vec3(0.04, 0.04, 0.04)), "cube");
    EigengraspPlannerOptions o;
    o.grasps = 8;
    o.time_limit = 1e15;
    o.seed = 3;
    o.polish_options.max_evaluations = 8;
    const TickingClock clock;
    result_ = std::make_unique<EigengraspPlannerResult>(plan_eigengrasp(*jaw_, *cube_, o, Deadline(30000.0, clock)));
  }
  static void TearDownTestSuite() {
    result_.reset();
    cube_.reset();
    jaw_.reset();
  }
  static std::unique_ptr<Hand<ParallelJaw>> jaw_;
  static std::unique_ptr<Object> cube_;
  static std::unique_ptr<EigengraspPlannerResult> result_;
};
std::unique_ptr<Hand<ParallelJaw>> JawOnACube::jaw_;
std::unique_ptr<Object> JawOnACube::cube_;
std::unique_ptr<EigengraspPlannerResult> JawOnACube::result_;

TEST_F(JawOnACube, FindsGraspsFromPregraspsOfDifferentStrokes) {
  const auto& grasps = result_->grasps;
  EXPECT_EQ(result_->status, PlannerStatus::found);
  ASSERT_EQ(grasps.size(), 8u);
  double lowest = ParallelJaw::stroke, highest = 0.0;
  for (const Grasp& g : grasps) {
    ASSERT_EQ(g.pregrasp_eigen.size(), 1u);
    EXPECT_GE(g.pregrasp_eigen[0], 0.0);
    EXPECT_LE(g.pregrasp_eigen[0], ParallelJaw::stroke);
    EXPECT_EQ(g.pregrasp_dofs[0], g.pregrasp_eigen[0]);
    lowest = std::min(lowest, g.pregrasp_dofs[0]);
    highest = std::max(highest, g.pregrasp_dofs[0]);
  }
  EXPECT_GT(highest - lowest, 0.01) << lowest << " to " << highest;
}

TEST_F(JawOnACube, EveryGraspHoldsTheCubeBetweenBothPadsWithoutPenetrating) {
  for (const Grasp& g : result_->grasps) {
    EXPECT_GT(g.epsilon, 0.0);
    bool left = false, right = false;
    for (const Contact& c : g.contacts) {
      left = left || c.link == ParallelJaw::left_pad;
      right = right || c.link == ParallelJaw::right_pad;
      EXPECT_LT(closest_point(cube_->tree(), c.point)->distance, 1e-6);
    }
    EXPECT_TRUE(left && right) << g.contacts.size() << " contacts";
    // The pads are parallel planes touching the cube, so their gap lies between its edge and
    // its space diagonal; each finger's joint value is its travel in from the open jaw.
    const double open_face = ParallelJaw::finger_y - ParallelJaw::pad_half_thickness;
    const double gap = 2.0 * open_face - g.grasp_joints[0] - g.grasp_joints[2];
    EXPECT_GE(gap, 0.04 - 1e-4);
    EXPECT_LE(gap, 0.04 * std::sqrt(3.0));
    HandScratch<ParallelJaw> scratch;
    HandState<ParallelJaw> closed;
    closed.pose = g.grasp_pose;
    closed.dofs[0] = g.grasp_dofs[0];
    for (int j = 0; j < closed.joints.size(); ++j) closed.joints[j] = g.grasp_joints[static_cast<std::size_t>(j)];
    EXPECT_FALSE(in_collision(*jaw_, closed, *cube_, scratch));
  }
}

}  // namespace
}  // namespace graspdb
