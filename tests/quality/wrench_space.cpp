// Specification of the wrench-space helpers: the L-infinity (Minkowski) wrench space, the
// wrench scale, and grasp_quality's volume policy.

#include <gtest/gtest.h>

#include <vector>

#include "graspdb/quality/grasp_quality.hpp"
#include "graspdb/quality/wrench_space.hpp"
#include "quality_support.hpp"

namespace graspdb {
namespace {

std::vector<Wrench> closure_set(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  while (true) {
    auto w = testing::wrenches(PointWithFriction<4>{}, testing::sphere_grasp(rng, 3, 0.9));
    if (epsilon_quality(w) > 0.02) return w;
  }
}

TEST(WrenchSpace, ScaleIsTheLargestWrenchNorm) {
  std::vector<Wrench> w{Wrench::Ones(), 2.0 * Wrench::Unit(3), -Wrench::Unit(1)};
  EXPECT_DOUBLE_EQ(wrench_scale(w), std::sqrt(6.0));
  EXPECT_EQ(wrench_scale({}), 0.0);
}

TEST(WrenchSpace, MinkowskiSumHoldsOneWrenchPerContactSummed) {
  // 3 contacts of 4 wrenches: 4^3 sums, the first the sum of each contact's first wrench.
  const auto w = closure_set(1);
  const auto sums = minkowski_wrench_space(w, 4);
  ASSERT_EQ(sums.size(), 64u);
  EXPECT_LT((sums[0] - (w[0] + w[4] + w[8])).norm(), 1e-15);
  EXPECT_LT((sums[63] - (w[3] + w[7] + w[11])).norm(), 1e-15);
}

TEST(WrenchSpace, LInfinityEpsilonIsAtMostContactsTimesL1) {
  // The average of one wrench per contact lies in the hull of the union, so
  // (1/k) (+) conv(W_i) is inside conv(U W_i) and eps_inf <= k eps_1.
  const auto w = closure_set(2);
  const double e1 = epsilon_quality(w);
  const auto sums = minkowski_wrench_space(w, 4);
  const double einf = epsilon_quality(sums);
  EXPECT_GT(einf, 0.0);
  EXPECT_LE(einf, 3.0 * e1 * (1.0 + 1e-12));
  EXPECT_NEAR(einf, epsilon_quality_qhull(sums).epsilon, 1e-9 * einf);
}

TEST(WrenchSpace, MinkowskiSumRefusesOversizedOrRaggedInput) {
  const auto w = closure_set(3);
  EXPECT_THROW(minkowski_wrench_space(w, 5), Error);
  EXPECT_THROW(minkowski_wrench_space(w, 4, 63), Error);
  EXPECT_THROW(minkowski_wrench_space(w, 0), Error);
  EXPECT_TRUE(minkowski_wrench_space({}, 4).empty());
}

TEST(GraspQuality, VolumeIsComputedOnlyWhenThePolicyAsks) {
  const auto w = closure_set(5);
  QualityScratch scratch;
  const HullQuality hull = hull_quality(w);
  const GraspQuality skip = grasp_quality(w, scratch, VolumePolicy::skip);
  EXPECT_EQ(skip.volume, 0.0);
  EXPECT_NEAR(skip.epsilon, hull.epsilon, 1e-12);
  const GraspQuality closure = grasp_quality(w, scratch, VolumePolicy::if_form_closure);
  EXPECT_EQ(closure.volume, hull.volume);
  EXPECT_EQ(closure.epsilon, hull.epsilon);
  EXPECT_TRUE(closure.form_closure);
}

TEST(GraspQuality, NonClosureGraspsGetAVolumeOnlyWhenAlwaysAsked) {
  // The cross-polytope shifted by 1.5 e_0: the origin is outside a full-dimensional hull.
  std::vector<Wrench> w;
  for (int k = 0; k < 6; ++k) {
    w.push_back(Wrench::Unit(k) + 1.5 * Wrench::Unit(0));
    w.push_back(-Wrench::Unit(k) + 1.5 * Wrench::Unit(0));
  }
  QualityScratch scratch;
  const GraspQuality lazy = grasp_quality(w, scratch, VolumePolicy::if_form_closure);
  EXPECT_EQ(lazy.status, QualityStatus::origin_outside);
  EXPECT_EQ(lazy.volume, 0.0);
  const GraspQuality always = grasp_quality(w, scratch, VolumePolicy::always);
  EXPECT_EQ(always.status, QualityStatus::origin_outside);
  EXPECT_NEAR(always.volume, 64.0 / 720.0, 1e-15);
  EXPECT_EQ(always.epsilon, 0.0);
}

}  // namespace
}  // namespace graspdb
