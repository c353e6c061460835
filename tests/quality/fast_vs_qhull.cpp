// Specification of the fast exact epsilon: on tens of thousands of seeded random wrench sets,
// realistic and near-degenerate, it equals Qhull's exact hull value (option Qt, no joggle) to
// 1e-9 relative, with an absolute floor of 1e-13 x the wrench scale for epsilons that are
// themselves at round-off level (the near-boundary family puts the origin 1e-13 from a facet,
// where neither method can be relatively accurate). Form closure agrees with epsilon > 0.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstdio>

#include "graspdb/quality/closure.hpp"
#include "graspdb/quality/epsilon.hpp"
#include "quality_support.hpp"

namespace graspdb {
namespace {

using testing::Family;

int set_count() {
  // GRASPDB_AGREEMENT_SETS overrides the default for longer runs.
  if (const char* text = std::getenv("GRASPDB_AGREEMENT_SETS")) return std::atoi(text);
  return 20000;
}

TEST(FastEpsilon, EqualsQhullOnTensOfThousandsOfRandomAndNearDegenerateSets) {
  std::mt19937_64 rng(20240611);
  QualityScratch scratch;
  const int families = static_cast<int>(Family::count);
  std::array<int, 16> compared{}, closures{}, fallbacks{}, skipped{};
  double max_relative = 0.0, max_absolute = 0.0;
  const int sets = set_count();
  for (int i = 0; i < sets; ++i) {
    const auto family = static_cast<Family>(i % families);
    const std::vector<Wrench> w = testing::random_set(rng, family);
    const EpsilonResult fast = epsilon_quality(w, scratch);
    const EpsilonResult reference = epsilon_quality_qhull(w);
    const double scale = wrench_scale(w);
    const int f = static_cast<int>(family);
    if (fast.method == EpsilonMethod::qhull) ++fallbacks[static_cast<std::size_t>(f)];
    if (reference.status == QualityStatus::hull_failed) {
      ++skipped[static_cast<std::size_t>(f)];
      continue;
    }
    ++compared[static_cast<std::size_t>(f)];
    const double margin = closure_margin * scale;
    const bool ill_posed = std::max(fast.epsilon, reference.epsilon) < 2.0 * margin &&
                           std::max(fast.epsilon, reference.epsilon) > 0.0;
    if (!ill_posed) {
      ASSERT_EQ(fast.status, reference.status)
          << testing::family_name(family) << " set " << i << ": fast " << fast.epsilon
          << ", Qhull " << reference.epsilon << ", scale " << scale;
    }
    const double difference = std::abs(fast.epsilon - reference.epsilon);
    EXPECT_LE(difference, 1e-9 * reference.epsilon + 1e-13 * scale)
        << testing::family_name(family) << " set " << i << ": fast " << fast.epsilon
        << ", Qhull " << reference.epsilon << ", scale " << scale;
    max_absolute = std::max(max_absolute, difference / scale);
    if (reference.epsilon > 1e-6 * scale) {
      max_relative = std::max(max_relative, difference / reference.epsilon);
    }
    if (reference.status == QualityStatus::ok) ++closures[static_cast<std::size_t>(f)];
    EXPECT_EQ(is_form_closure(w, scratch), fast.status == QualityStatus::ok)
        << testing::family_name(family) << " set " << i;
  }
  for (int f = 0; f < families; ++f) {
    const auto k = static_cast<std::size_t>(f);
    std::printf("%-16s compared %5d  closure %5d  fast fell back to Qhull %3d  Qhull failed %3d\n",
                testing::family_name(static_cast<Family>(f)), compared[k], closures[k],
                fallbacks[k], skipped[k]);
  }
  std::printf("max relative difference (epsilon > 1e-6 scale) %.3g, max |difference| / scale %.3g\n",
              max_relative, max_absolute);
  EXPECT_LE(max_relative, 1e-9);
}

}  // namespace
}  // namespace graspdb
