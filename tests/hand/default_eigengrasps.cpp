// Default eigengrasps from a DOF table (default_eigengrasps.hpp), the reach of an eigengrasp
// over the DOF limits (eigengrasp_reach.hpp) and the amplitude ranges `Hand` derives from it or
// takes from the policy; and the hand battery on the parallel jaw with default eigengrasps.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "graspdb/core/random.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/default_eigengrasps.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/eigengrasp_reach.hpp"
#include "graspdb/hand/human.hpp"
#include "graspdb/testing/hand_battery.hpp"
#include "hand/parallel_jaw.hpp"
#include "support/error_message.hpp"

namespace graspdb {
namespace {

// The parallel jaw with the default eigengrasps of its DOF table instead of its own.
struct JawWithDefaultEigengrasps : test_hands::ParallelJaw {
  static constexpr std::string_view name = "parallel-jaw-default-eigengrasps";
  static Eigen::Matrix<double, dof, eigengrasp_dim> eigengrasp_basis() { return default_eigengrasps(dofs).basis; }
  static Eigen::Matrix<double, dof, 1> eigengrasp_origin() { return default_eigengrasps(dofs).origin; }
};
static_assert(HandModel<JawWithDefaultEigengrasps>);

GRASPDB_HAND_BATTERY(JawDefaultEigengrasps, JawWithDefaultEigengrasps);

// Eigengrasp `e` of `g` divided, DOF by DOF, by the DOF's range: how far (as a fraction of its
// range) each DOF moves per unit amplitude.
Eigen::VectorXd range_scaled(const DefaultEigengrasps& g, int e, const std::vector<DofSpec>& dofs) {
  Eigen::VectorXd v = g.basis.col(e);
  for (std::size_t d = 0; d < dofs.size(); ++d) v[static_cast<Eigen::Index>(d)] /= dofs[d].upper - dofs[d].lower;
  return v;
}

// A random DOF table: revolute and prismatic ranges, closing either way or not at all.
std::vector<DofSpec> random_dof_table(Rng& rng) {
  std::vector<DofSpec> dofs(1 + rng.below(7));
  for (DofSpec& d : dofs) {
    const bool prismatic = rng.uniform() < 0.4;
    d.lower = prismatic ? rng.uniform(-0.02, 0.0) : rng.uniform(-1.0, 0.5);
    d.upper = d.lower + (prismatic ? rng.uniform(0.005, 0.1) : rng.uniform(0.2, 3.0));
    const double u = rng.uniform();
    d.velocity = u < 0.25 ? 0.0 : u < 0.5 ? -1.0 : (prismatic ? 0.1 : 1.0);
  }
  if (std::all_of(dofs.begin(), dofs.end(), [](const DofSpec& d) { return d.velocity == 0.0; })) dofs[0].velocity = 1.0;
  return dofs;
}

TEST(DefaultEigengrasps, OnePrismaticDofClosesAlongItsStrokeFromAQuarterClosed) {
  const std::vector<DofSpec> dofs{{"grip", 0.0, 0.06, 0.1}};
  const DefaultEigengrasps g = default_eigengrasps(dofs);
  ASSERT_EQ(g.basis.rows(), 1);
  ASSERT_EQ(g.basis.cols(), 1);
  EXPECT_EQ(g.basis(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(g.origin[0], 0.015);
}

TEST(DefaultEigengrasps, ANegativeVelocityClosesTowardTheLowerLimit) {
  const std::vector<DofSpec> dofs{{"j", -1.0, 0.5, -1.0}};
  const DefaultEigengrasps g = default_eigengrasps(dofs);
  EXPECT_EQ(g.basis(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(g.origin[0], 0.5 - 0.25 * 1.5);
}

TEST(DefaultEigengrasps, BarrettTableGivesTheFingersTogetherThenTheSpread) {
  const DefaultEigengrasps g = default_eigengrasps(Barrett<Rubber>::dofs);
  ASSERT_EQ(g.basis.rows(), 4);
  ASSERT_EQ(g.basis.cols(), 2);
  // GraspIt!'s two Barrett eigengrasps, normalised, in the other order.
  const Hand<Barrett<Rubber>> barrett;
  EXPECT_LT((g.basis.col(0) - barrett.eigengrasp_basis().col(1)).norm(), 1e-15) << g.basis;
  EXPECT_LT((g.basis.col(1) - barrett.eigengrasp_basis().col(0)).norm(), 1e-15) << g.basis;
  EXPECT_EQ(g.basis.col(0).dot(g.basis.col(1)), 0.0);
  const double finger = Barrett<Rubber>::dofs[1].upper;
  const Eigen::Vector4d origin(0.5 * std::numbers::pi, 0.25 * finger, 0.25 * finger, 0.25 * finger);
  EXPECT_LT((g.origin - origin).norm(), 1e-15) << g.origin.transpose();
}

TEST(DefaultEigengrasps, AMixedRadianAndMetreHandMovesEachDofByTheSameFractionOfItsRange) {
  // A revolute finger, a prismatic finger (closing toward its lower limit) and a revolute spread.
  const std::vector<DofSpec> dofs{{"hinge", 0.0, 0.5 * std::numbers::pi, 1.0},
                                  {"slide", -0.04, 0.0, -0.1},
                                  {"spread", -0.5, 0.5, 0.0}};
  const DefaultEigengrasps g = default_eigengrasps(dofs);
  ASSERT_EQ(g.basis.cols(), 2);
  const Eigen::VectorXd closing = range_scaled(g, 0, dofs);
  EXPECT_GT(closing[0], 0.0);
  EXPECT_NEAR(closing[1], -closing[0], 1e-12 * closing[0]);
  EXPECT_EQ(closing[2], 0.0);
  EXPECT_NEAR(g.basis.col(0).norm(), 1.0, 1e-15);
  EXPECT_EQ(g.basis.col(1), Eigen::Vector3d(0.0, 0.0, 1.0));
  // A quarter closed, the spread in the middle.
  EXPECT_DOUBLE_EQ(g.origin[0], 0.125 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(g.origin[1], -0.01);
  EXPECT_EQ(g.origin[2], 0.0);
  // Moving along the synergy until the hinge closes closes the slide too.
  const Eigen::Vector3d closed = g.origin + (0.75 / closing[0]) * g.basis.col(0);
  EXPECT_NEAR(closed[0], 0.5 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(closed[1], -0.04, 1e-12);
}

TEST(DefaultEigengrasps, WhenEveryDofClosesTheSecondContrastsTheFirstHalfWithTheSecond) {
  const std::vector<DofSpec> dofs{{"a", 0.0, 1.0, 1.0}, {"b", 0.0, 2.0, 1.0}, {"c", -0.04, 0.0, -0.1},
                                  {"d", 0.0, 0.5, 1.0}, {"e", 0.0, 1.0, 1.0}};
  const DefaultEigengrasps g = default_eigengrasps(dofs);
  ASSERT_EQ(g.basis.cols(), 2);
  // In range-scaled coordinates: the synergy closes all five, the contrast closes a and b,
  // opens d and e, and leaves the middle one, c, alone.
  const Eigen::VectorXd synergy = range_scaled(g, 0, dofs), contrast = range_scaled(g, 1, dofs);
  const double s = synergy[0], c = contrast[0];
  EXPECT_GT(s, 0.0);
  EXPECT_GT(c, 0.0);
  const Eigen::VectorXd expected_synergy = (Eigen::VectorXd(5) << 1, 1, -1, 1, 1).finished() * s;
  const Eigen::VectorXd expected_contrast = (Eigen::VectorXd(5) << 1, 1, 0, -1, -1).finished() * c;
  EXPECT_LT((synergy - expected_synergy).norm(), 1e-12 * s);
  EXPECT_LT((contrast - expected_contrast).norm(), 1e-12 * c);
  EXPECT_NEAR(synergy.dot(contrast), 0.0, 1e-12 * s * c);
}

TEST(DefaultEigengrasps, AnyTableGivesUnitIndependentColumnsAndAnOriginInsideTheLimits) {
  Rng rng(5);
  for (int table = 0; table < 200; ++table) {
    const std::vector<DofSpec> dofs = random_dof_table(rng);
    const DefaultEigengrasps g = default_eigengrasps(dofs);
    const auto n = static_cast<Eigen::Index>(dofs.size());
    ASSERT_EQ(g.basis.rows(), n);
    ASSERT_EQ(g.basis.cols(), n == 1 ? 1 : 2) << table;
    ASSERT_EQ(g.origin.size(), n);
    for (Eigen::Index e = 0; e < g.basis.cols(); ++e) EXPECT_NEAR(g.basis.col(e).norm(), 1.0, 1e-14);
    if (g.basis.cols() == 2) {
      EXPECT_NEAR(range_scaled(g, 0, dofs).dot(range_scaled(g, 1, dofs)), 0.0,
                  1e-12 * range_scaled(g, 0, dofs).norm() * range_scaled(g, 1, dofs).norm());
      EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(g.basis).rank(), 2) << table;
    }
    for (Eigen::Index d = 0; d < n; ++d) {
      const DofSpec& s = dofs[static_cast<std::size_t>(d)];
      EXPECT_GT(g.origin[d], s.lower) << table;
      EXPECT_LT(g.origin[d], s.upper) << table;
      // The synergy closes every DOF that has a velocity, toward the limit it closes to.
      EXPECT_EQ(g.basis(d, 0) > 0.0, s.velocity > 0.0) << table;
      EXPECT_EQ(g.basis(d, 0) < 0.0, s.velocity < 0.0) << table;
    }
  }
}

TEST(DefaultEigengrasps, RejectsTablesItCannotUse) {
  using test::error_message;
  EXPECT_NE(error_message([] { default_eigengrasps({}); }).find("no DOFs"), std::string::npos);
  const std::vector<DofSpec> reversed{{"knuckle", 1.0, 0.0, 1.0}};
  EXPECT_NE(error_message([&] { default_eigengrasps(reversed); }).find("dof 0 'knuckle'"), std::string::npos);
  const std::vector<DofSpec> nan{{"a", 0.0, 1.0, 1.0}, {"b", 0.0, std::nan(""), 1.0}};
  EXPECT_NE(error_message([&] { default_eigengrasps(nan); }).find("dof 1 'b'"), std::string::npos);
  // Nothing closes: no velocity, or a velocity only on a DOF without a range.
  const std::vector<DofSpec> still{{"a", 0.0, 1.0, 0.0}, {"b", 0.3, 0.3, 1.0}};
  EXPECT_NE(error_message([&] { default_eigengrasps(still); }).find("nothing closes"), std::string::npos);
}

TEST(EigengraspReach, APrismaticStrokeFromOpenReachesOverTheStroke) {
  const AmplitudeRange r = eigengrasp_reach(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1),
                                            Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 0.06));
  EXPECT_EQ(r.lower, 0.0);
  EXPECT_EQ(r.upper, 0.06);
}

TEST(EigengraspReach, IsTheHullOfTheAmplitudesWhereEachDofMeetsItsLimits) {
  // GraspIt!'s Barrett fingers together (1/sqrt(3) each) from 0.79 rad, one finger's range cut short.
  const double k = 1.0 / std::sqrt(3.0), top = 144.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d origin = Eigen::Vector3d::Constant(0.79), e = Eigen::Vector3d::Constant(k);
  const Eigen::Vector3d lower = Eigen::Vector3d::Zero(), upper(top, top, 1.5);
  const AmplitudeRange r = eigengrasp_reach(origin, e, lower, upper);
  EXPECT_DOUBLE_EQ(r.lower, -0.79 / k);
  EXPECT_DOUBLE_EQ(r.upper, (top - 0.79) / k);
}

TEST(EigengraspReach, BeyondItThePostureNoLongerChangesAndWithinItEveryDofSweepsItsRange) {
  Rng rng(17);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd lower(4), upper(4), origin(4), e(4);
    for (int d = 0; d < 4; ++d) {
      lower[d] = rng.uniform(-1.0, 0.0);
      upper[d] = lower[d] + rng.uniform(0.01, 2.0);
      origin[d] = rng.uniform(lower[d], upper[d]);
      e[d] = rng.uniform() < 0.2 ? 0.0 : rng.uniform(-1.0, 1.0);
    }
    if (e.isZero()) e[0] = 1.0;
    const AmplitudeRange r = eigengrasp_reach(origin, e, lower, upper);
    const auto posture = [&](double a) -> Eigen::VectorXd {
      return (origin + a * e).cwiseMax(lower).cwiseMin(upper);
    };
    ASSERT_LE(r.lower, 0.0);
    ASSERT_GE(r.upper, 0.0);
    ASSERT_LT(r.lower, r.upper);
    EXPECT_LT((posture(r.upper + 10.0) - posture(r.upper)).norm(), 1e-12) << trial;
    EXPECT_LT((posture(r.lower - 10.0) - posture(r.lower)).norm(), 1e-12) << trial;
    const double inside = 1e-6 * (r.upper - r.lower);
    EXPECT_GT((posture(r.upper - inside) - posture(r.upper)).norm(), 0.0) << trial;
    EXPECT_GT((posture(r.lower + inside) - posture(r.lower)).norm(), 0.0) << trial;
    for (int d = 0; d < 4; ++d) {
      if (e[d] == 0.0) continue;
      const double at_lower = posture(r.lower)[d], at_upper = posture(r.upper)[d];
      EXPECT_NEAR(std::min(at_lower, at_upper), lower[d], 1e-12) << trial;
      EXPECT_NEAR(std::max(at_lower, at_upper), upper[d], 1e-12) << trial;
    }
  }
}

TEST(EigengraspReach, IgnoresRoundingNoiseComponents) {
  const AmplitudeRange r = eigengrasp_reach(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(1.0, 4.88e-20),
                                            Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones());
  EXPECT_EQ(r.lower, -0.5);
  EXPECT_EQ(r.upper, 0.5);
}

TEST(HandAmplitudeRanges, AHandWithoutItsOwnSearchesEachEigengraspsReach) {
  const Hand<test_hands::ParallelJaw> jaw;
  EXPECT_EQ(jaw.amplitude_range(0).lower, 0.0);
  EXPECT_EQ(jaw.amplitude_range(0).upper, test_hands::ParallelJaw::stroke);
  const Hand<JawWithDefaultEigengrasps> defaults;
  EXPECT_DOUBLE_EQ(defaults.amplitude_range(0).lower, -0.015);
  EXPECT_DOUBLE_EQ(defaults.amplitude_range(0).upper, 0.045);
}

TEST(HandAmplitudeRanges, ThePaperHandsKeepGraspItsRange) {
  const Hand<Barrett<Rubber>> barrett;
  const Hand<Human> human;
  const Hand<HumanCgdb> cgdb;
  for (int e = 0; e < 2; ++e) {
    for (const AmplitudeRange& r : {barrett.amplitude_range(e), human.amplitude_range(e), cgdb.amplitude_range(e)}) {
      EXPECT_EQ(r.lower, -4.0);
      EXPECT_EQ(r.upper, 4.0);
    }
  }
}

struct JawWithAnOffsetAmplitudeRange : test_hands::ParallelJaw {
  static std::array<AmplitudeRange, eigengrasp_dim> eigengrasp_amplitude_ranges() { return {{{0.1, 0.2}}}; }
};
struct JawWithALockedEigengrasp : test_hands::ParallelJaw {
  static constexpr std::array<DofSpec, dof> dofs{{{"grip", 0.02, 0.02, 0.1, DofKind::breakaway}}};
};

TEST(HandAmplitudeRanges, BadRangesAreRefusedNamingTheEigengrasp) {
  const std::string offset = test::error_message([] { Hand<JawWithAnOffsetAmplitudeRange>{}; });
  EXPECT_NE(offset.find("eigengrasp 0"), std::string::npos) << offset;
  EXPECT_NE(offset.find("lower <= 0 <= upper"), std::string::npos) << offset;
  const std::string locked = test::error_message([] { Hand<JawWithALockedEigengrasp>{}; });
  EXPECT_NE(locked.find("eigengrasp 0"), std::string::npos) << locked;
  EXPECT_NE(locked.find("moves no DOF"), std::string::npos) << locked;
}

}  // namespace
}  // namespace graspdb
