// Specification of degenerate input: too few wrenches, NaN and infinity, zero wrenches,
// duplicates, sets in a hyperplane, and the origin on the boundary. Every metric returns 0
// (epsilon, volume, closure) with a status that says why, never throws and never prints.

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "graspdb/quality/grasp_quality.hpp"
#include "quality_support.hpp"

namespace graspdb {
namespace {

// Runs every entry point and checks that all agree on the status and report zeros.
void expect_degenerate(const std::vector<Wrench>& w, QualityStatus status) {
  QualityScratch scratch;
  const EpsilonResult fast = epsilon_quality(w, scratch);
  EXPECT_EQ(fast.status, status) << status_name(fast.status);
  EXPECT_EQ(fast.epsilon, 0.0);
  EXPECT_EQ(epsilon_quality_qhull(w).status, status);
  const ClosureResult closure = form_closure(w, scratch);
  EXPECT_FALSE(closure.form_closure);
  EXPECT_EQ(closure.status, status);
  const HullQuality hull = hull_quality(w);
  EXPECT_EQ(hull.status, status);
  EXPECT_EQ(hull.volume, 0.0);
  EXPECT_EQ(hull.facets, 0u);
  for (const VolumePolicy policy :
       {VolumePolicy::skip, VolumePolicy::if_form_closure, VolumePolicy::always}) {
    const GraspQuality q = grasp_quality(w, scratch, policy);
    EXPECT_EQ(q.status, status);
    EXPECT_EQ(q.epsilon, 0.0);
    EXPECT_EQ(q.volume, 0.0);
  }
}

std::vector<Wrench> good_set() {
  std::mt19937_64 rng(1);
  while (true) {
    auto w = testing::wrenches(PointWithFriction<8>{}, testing::sphere_grasp(rng, 4, 0.8));
    if (epsilon_quality(w) > 0.05) return w;
  }
}

TEST(Degenerate, EntryPointsNeverThrow) {
  static_assert(noexcept(epsilon_quality(std::span<const Wrench>{}, std::declval<QualityScratch&>())));
  static_assert(noexcept(form_closure(std::span<const Wrench>{}, std::declval<QualityScratch&>())));
  static_assert(noexcept(hull_quality(std::span<const Wrench>{})));
  static_assert(noexcept(grasp_quality(std::span<const Wrench>{}, std::declval<QualityScratch&>())));
  static_assert(noexcept(epsilon_quality_qhull(std::span<const Wrench>{})));
}

TEST(Degenerate, EmptyAndFewerThanSevenWrenchesHaveNoHull) {
  expect_degenerate({}, QualityStatus::too_few_wrenches);
  auto w = good_set();
  w.resize(6);
  expect_degenerate(w, QualityStatus::too_few_wrenches);
}

TEST(Degenerate, NanOrInfinityIsReportedNotPropagated) {
  auto w = good_set();
  w[3][2] = std::numeric_limits<double>::quiet_NaN();
  expect_degenerate(w, QualityStatus::not_finite);
  w = good_set();
  w.back()[5] = -std::numeric_limits<double>::infinity();
  expect_degenerate(w, QualityStatus::not_finite);
}

TEST(Degenerate, ContactWithAZeroNormalGivesNotFinite) {
  std::vector<Contact> contacts{make_contact(Vec3(1, 0, 0), Vec3(-1, 0, 0), 0.5),
                                make_contact(Vec3(-1, 0, 0), Vec3::Zero(), 0.5)};
  expect_degenerate(testing::wrenches(PointWithFriction<8>{}, contacts), QualityStatus::not_finite);
}

TEST(Degenerate, AllZeroWrenchesAreRankDeficient) {
  expect_degenerate(std::vector<Wrench>(20, Wrench::Zero()), QualityStatus::rank_deficient);
}

TEST(Degenerate, ManyCopiesOfSixWrenchesSpanNoVolume) {
  // Six distinct points span at most a 5-D flat, however often they are repeated.
  const auto base = good_set();
  std::vector<Wrench> w;
  for (int copy = 0; copy < 5; ++copy) w.insert(w.end(), base.begin(), base.begin() + 6);
  QualityScratch scratch;
  const QualityStatus status = epsilon_quality(w, scratch).status;
  EXPECT_TRUE(status == QualityStatus::flat_hull || status == QualityStatus::rank_deficient);
  expect_degenerate(w, status);
}

TEST(Degenerate, WrenchesInAHyperplaneAwayFromTheOriginHaveAFlatHull) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> gauss;
  std::vector<Wrench> w(30);
  for (Wrench& x : w) {
    for (int k = 0; k < 5; ++k) x[k] = gauss(rng);
    x[5] = 0.7;
  }
  expect_degenerate(w, QualityStatus::flat_hull);
}

TEST(Degenerate, WrenchesInAHyperplaneThroughTheOriginAreRankDeficient) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss;
  std::vector<Wrench> w(30);
  for (Wrench& x : w) {
    for (int k = 0; k < 5; ++k) x[k] = gauss(rng);
    x[5] = 0.0;
  }
  expect_degenerate(w, QualityStatus::rank_deficient);
}

TEST(Degenerate, ThicknessBelowTheClosureMarginCountsAsFlat) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> gauss;
  std::vector<Wrench> w(30);
  for (Wrench& x : w) {
    for (int k = 0; k < 5; ++k) x[k] = gauss(rng);
    x[5] = 0.7 + 1e-13 * gauss(rng);
  }
  expect_degenerate(w, QualityStatus::flat_hull);
}

TEST(Degenerate, QhullErrorsAreSilentAndBecomeAStatus) {
  // A flat set handed to Qhull directly (the metrics never do that) makes it fail.
  std::vector<Wrench> flat(10, Wrench::Zero());
  for (int i = 0; i < 10; ++i) flat[static_cast<std::size_t>(i)][0] = i;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const detail::QhullHull hull(flat, true);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_FALSE(hull.ok());
}

TEST(Degenerate, WhereQhullFailsTheFastPathStillAnswers) {
  // Near-duplicate wrenches (copies jittered by 1e-13) occasionally defeat Qhull's merging.
  std::mt19937_64 rng(9);
  QualityScratch scratch;
  int failures = 0;
  for (int i = 0; i < 3000 && failures < 3; ++i) {
    const auto w = testing::random_set(rng, testing::Family::duplicates);
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    const HullQuality hull = hull_quality(w);
    EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    if (hull.status != QualityStatus::hull_failed) continue;
    ++failures;
    EXPECT_EQ(hull.epsilon, 0.0);
    const EpsilonResult fast = epsilon_quality(w, scratch);
    EXPECT_TRUE(fast.status == QualityStatus::ok || fast.status == QualityStatus::origin_outside);
    const GraspQuality q = grasp_quality(w, scratch, VolumePolicy::always);
    EXPECT_EQ(q.epsilon, fast.epsilon);
    // A hull Qhull built only with wide merges keeps its volume; one it could not build at
    // all leaves the volume 0 and says so.
    EXPECT_EQ(q.volume, hull.volume);
    EXPECT_EQ(q.status, hull.volume > 0.0 ? fast.status : QualityStatus::hull_failed);
  }
  EXPECT_GT(failures, 0);
}

TEST(Degenerate, DuplicatesDoNotChangeTheHull) {
  const auto w = good_set();
  auto doubled = w;
  doubled.insert(doubled.end(), w.begin(), w.end());
  QualityScratch scratch;
  EXPECT_NEAR(epsilon_quality(doubled, scratch).epsilon, epsilon_quality(w, scratch).epsilon,
              1e-14);
  EXPECT_NEAR(wrench_space_volume(doubled), wrench_space_volume(w), 1e-12);
}

TEST(Degenerate, OriginExactlyOnAFacetIsNotClosure) {
  // The cross-polytope shifted by e_0 has its facets with s_0 = -1 through the origin.
  std::vector<Wrench> w;
  for (int k = 0; k < 6; ++k) {
    w.push_back(Wrench::Unit(k) + Wrench::Unit(0));
    w.push_back(-Wrench::Unit(k) + Wrench::Unit(0));
  }
  QualityScratch scratch;
  EXPECT_EQ(epsilon_quality(w, scratch).status, QualityStatus::origin_outside);
  EXPECT_EQ(epsilon_quality(w, scratch).epsilon, 0.0);
  EXPECT_EQ(epsilon_quality_qhull(w).status, QualityStatus::origin_outside);
  EXPECT_FALSE(is_form_closure(w, scratch));
  EXPECT_NEAR(wrench_space_volume(w), 64.0 / 720.0, 1e-15);
}

TEST(Degenerate, EveryStatusHasADistinctName) {
  const QualityStatus all[] = {QualityStatus::ok,             QualityStatus::origin_outside,
                               QualityStatus::too_few_wrenches, QualityStatus::not_finite,
                               QualityStatus::rank_deficient, QualityStatus::flat_hull,
                               QualityStatus::hull_failed};
  for (const QualityStatus a : all) {
    EXPECT_FALSE(status_name(a).empty());
    for (const QualityStatus b : all) {
      if (a != b) {
        EXPECT_NE(status_name(a), status_name(b));
      }
    }
  }
  EXPECT_FALSE(is_degenerate(QualityStatus::ok));
  EXPECT_FALSE(is_degenerate(QualityStatus::origin_outside));
  EXPECT_TRUE(is_degenerate(QualityStatus::flat_hull));
}

}  // namespace
}  // namespace graspdb
