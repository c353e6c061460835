// Specification of the form-closure test: it decides without a hull, agrees with epsilon > 0,
// says why a grasp is not form closure, and lets epsilon skip the hull for those grasps.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "graspdb/quality/closure.hpp"
#include "graspdb/quality/detail/closure_test.hpp"
#include "graspdb/quality/epsilon.hpp"
#include "quality_support.hpp"

namespace graspdb {
namespace {

TEST(Closure, AgreesWithEpsilonOnRandomGrasps) {
  std::mt19937_64 rng(1);
  QualityScratch scratch;
  int closures = 0;
  for (int i = 0; i < 2000; ++i) {
    const int contacts = 2 + static_cast<int>(rng() % 4);
    const auto w = testing::wrenches(PointWithFriction<8>{},
                                     testing::sphere_grasp(rng, contacts, testing::uniform(rng, 0.1, 1.0)));
    const bool closure = is_form_closure(w, scratch);
    EXPECT_EQ(closure, epsilon_quality(w, scratch).epsilon > 0.0) << i;
    closures += closure;
  }
  // Both outcomes are well represented.
  EXPECT_GT(closures, 300);
  EXPECT_LT(closures, 1700);
}

TEST(Closure, CertifiesRealisticGraspsWithoutTheExactFallback) {
  // On grasps away from the closure boundary the NNLS certificates decide on their own.
  std::mt19937_64 rng(2);
  detail::NnlsScratch nnls;
  int uncertain = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto w = testing::wrenches(PointWithFriction<8>{}, testing::sphere_grasp(rng, 4, 0.7));
    QualityScratch scratch;
    if (is_degenerate(epsilon_quality(w, scratch).status)) continue;
    uncertain += detail::closure_verdict(detail::columns(w), wrench_scale(w), nnls) ==
                 detail::ClosureVerdict::uncertain;
  }
  EXPECT_LT(uncertain, 10);
}

TEST(Closure, NonClosureGraspsAreRejectedBeforeAnyHull) {
  std::mt19937_64 rng(3);
  QualityScratch scratch;
  int rejected = 0;
  for (int i = 0; i < 300; ++i) {
    const auto w = testing::wrenches(PointWithFriction<8>{}, testing::sphere_grasp(rng, 3, 0.3));
    const EpsilonResult e = epsilon_quality(w, scratch);
    if (e.status != QualityStatus::origin_outside) continue;
    ++rejected;
    EXPECT_EQ(e.method, EpsilonMethod::closure_test);
  }
  EXPECT_GT(rejected, 50);
}

TEST(Closure, ExplainsWhyAGraspIsNotFormClosure) {
  QualityScratch scratch;
  const Vec3 p(0.0, 0.0, 1.0);
  const std::vector<Contact> pair{make_contact(p, -p, 0.5), make_contact(-p, p, 0.5)};
  EXPECT_EQ(form_closure(testing::wrenches(PointWithFriction<8>{}, pair), scratch).status,
            QualityStatus::rank_deficient);
  // Three contacts on the upper cap of the unit sphere, z = 0.8: the normals have n_z = -0.8
  // and friction adds at most 0.3 * 0.6 to f_z, so every force has f_z < 0 and the direction
  // d = (0, 0, 1, 0, 0, 0) separates the origin from the wrenches.
  std::vector<Contact> top;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0943951023931953 * i;
    const Vec3 q(0.6 * std::cos(a), 0.6 * std::sin(a), 0.8);
    top.push_back(make_contact(q, -q, 0.3));
  }
  const ClosureResult r = form_closure(testing::wrenches(PointWithFriction<8>{}, top), scratch);
  EXPECT_FALSE(r.form_closure);
  EXPECT_EQ(r.status, QualityStatus::origin_outside);
  std::vector<Wrench> few(5, Wrench::Ones());
  EXPECT_EQ(form_closure(few, scratch).status, QualityStatus::too_few_wrenches);
}

TEST(Closure, OriginWithinTheMarginOfTheBoundaryIsNotClosure) {
  // Move a closure grasp so that its nearest facet passes 1e-12 scale from the origin: below
  // closure_margin = 1e-10 scale, where rounding decides the side, so the answer is "no"
  // consistently; at 1e-8 scale it is "yes".
  std::mt19937_64 rng(4);
  QualityScratch scratch;
  int checked = 0;
  while (checked < 20) {
    auto w = testing::wrenches(PointWithFriction<8>{}, testing::sphere_grasp(rng, 4, 0.8));
    const testing::NearestFacet f = testing::qhull_nearest_facet(w);
    if (!f.found || f.distance < 0.01) continue;
    const double scale = wrench_scale(w);
    for (const double delta : {1e-12, 1e-8}) {
      auto moved = w;
      for (Wrench& x : moved) x -= (f.distance - delta * scale) * f.normal;
      const bool expected = delta > closure_margin;
      EXPECT_EQ(is_form_closure(moved, scratch), expected) << delta;
      EXPECT_EQ(epsilon_quality(moved, scratch).epsilon > 0.0, expected) << delta;
    }
    ++checked;
  }
}

}  // namespace
}  // namespace graspdb
