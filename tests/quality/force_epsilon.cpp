#include "graspdb/quality/force_epsilon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "graspdb/core/random.hpp"

namespace graspdb {
namespace {

TEST(ForceEpsilon, OctahedronHasInradiusOneOverSqrtThree) {
  const std::vector<Vec3> f{Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(),
                            Vec3::UnitZ(), -Vec3::UnitZ()};
  const auto e = force_space_epsilon(f);
  EXPECT_TRUE(e.inside);
  EXPECT_NEAR(e.epsilon, 1.0 / std::sqrt(3.0), 1e-12);
}

TEST(ForceEpsilon, CubeHasInradiusOne) {
  std::vector<Vec3> f;
  for (int i = 0; i < 8; ++i) f.emplace_back(i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0);
  EXPECT_NEAR(force_space_epsilon(f).epsilon, 1.0, 1e-12);
}

TEST(ForceEpsilon, OriginOutsideOrDegenerateGivesZero) {
  const std::vector<Vec3> shifted{Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(1, 1, 0), Vec3(1, 0, 1), Vec3(2, 1, 1)};
  EXPECT_FALSE(force_space_epsilon(shifted).inside);
  EXPECT_EQ(force_space_epsilon(shifted).epsilon, 0.0);
  const std::vector<Vec3> flat{Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(1, 1, 0)};
  EXPECT_FALSE(force_space_epsilon(flat).inside);
  EXPECT_FALSE(force_space_epsilon(std::vector<Vec3>{Vec3::UnitX()}).inside);
}

TEST(ForceEpsilon, MatchesBruteForceOverRandomSets) {
  // Brute force: every triple of points spanning a supporting plane with all points on one side.
  Rng rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec3> f;
    for (int i = 0; i < 12; ++i) f.emplace_back(rng.normal(0.1, 1), rng.normal(), rng.normal());
    double best = std::numeric_limits<double>::infinity();
    bool outside = false;
    for (std::size_t a = 0; a < f.size(); ++a)
      for (std::size_t b = a + 1; b < f.size(); ++b)
        for (std::size_t c = b + 1; c < f.size(); ++c) {
          Vec3 n = (f[b] - f[a]).cross(f[c] - f[a]);
          if (n.norm() < 1e-12) continue;
          n.normalize();
          double lo = 1e300, hi = -1e300;
          for (const Vec3& p : f) {
            lo = std::min(lo, n.dot(p - f[a]));
            hi = std::max(hi, n.dot(p - f[a]));
          }
          if (hi <= 1e-12) {  // all on the -n side: n is outward
            const double d = n.dot(f[a]);
            if (d < 0) outside = true;
            best = std::min(best, d);
          } else if (lo >= -1e-12) {
            const double d = -n.dot(f[a]);
            if (d < 0) outside = true;
            best = std::min(best, d);
          }
        }
    const auto e = force_space_epsilon(f);
    if (outside) {
      EXPECT_FALSE(e.inside) << trial;
    } else {
      ASSERT_TRUE(e.inside) << trial;
      EXPECT_NEAR(e.epsilon, best, 1e-9) << trial;
    }
  }
}

}  // namespace
}  // namespace graspdb
