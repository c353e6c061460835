#include "graspdb/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace graspdb {
namespace {

// xoshiro256** from the SplitMix64 seeding of 0, as computed by the reference algorithm
// (Vigna's C code), so the stream is stable across compilers and standard libraries.
TEST(Rng, FirstDrawsOfSeedZeroMatchTheReferenceAlgorithm) {
  // The reference: SplitMix64 from state 0 gives the four state words below.
  std::uint64_t s = 0;
  const auto splitmix = [&s] {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  };
  std::uint64_t st[4] = {splitmix(), splitmix(), splitmix(), splitmix()};
  EXPECT_EQ(st[0], 0xE220A8397B1DCDAFULL);  // SplitMix64's published first output for seed 0
  const auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
  Rng rng(0);
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t expected = rotl(st[1] * 5, 7) * 9;
    const std::uint64_t t = st[1] << 17;
    st[2] ^= st[0];
    st[3] ^= st[1];
    st[1] ^= st[2];
    st[0] ^= st[3];
    st[2] ^= t;
    st[3] = rotl(st[3], 45);
    ASSERT_EQ(rng(), expected) << "draw " << i;
  }
}

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a();
    EXPECT_EQ(x, b());
    differs = differs || x != c();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, DerivedStreamsDiffer) {
  Rng a = Rng::derived(7, 0), b = Rng::derived(7, 1), c = Rng::derived(8, 0);
  int equal = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a(), y = b(), z = c();
    equal += (x == y) + (x == z);
  }
  EXPECT_EQ(equal, 0);
  Rng again = Rng::derived(7, 1);
  Rng replay = Rng::derived(7, 1);
  EXPECT_EQ(again(), replay());
}

TEST(Rng, UniformHasTheMomentsOfTheUnitInterval) {
  Rng rng(1);
  constexpr int n = 200000;
  double sum = 0.0, sum2 = 0.0, lo = 1.0, hi = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    sum += u;
    sum2 += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12.0, 0.002);
}

TEST(Rng, NormalHasUnitVariance) {
  Rng rng(2);
  constexpr int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal(3.0, 2.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 3.0, 0.03);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 2.0, 0.03);
}

TEST(Rng, BelowCoversTheRangeEvenly) {
  Rng rng(3);
  std::vector<int> count(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const auto k = rng.below(7);
    ASSERT_LT(k, 7u);
    ++count[k];
  }
  for (int c : count) EXPECT_NEAR(c, 10000, 500);
}

}  // namespace
}  // namespace graspdb
