#pragma once
/// \file
/// The toolkit's one random number generator: xoshiro256** (Blackman and Vigna), seeded
/// through SplitMix64. Its output, and every draw below, depends only on the seed, never
/// on the standard library (std:: distributions differ between implementations), so a
/// seed reproduces a run on any platform. Not thread-safe: give each thread its own `Rng`,
/// derived with `Rng::derived(seed, stream)` so streams never overlap in practice.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace graspdb {

/// A seeded 64-bit generator with the draws the toolkit needs. Models
/// std::uniform_random_bit_generator, so it also works with <random> and <algorithm>.
class Rng {
 public:
  using result_type = std::uint64_t;

  explicit Rng(std::uint64_t seed = 0) noexcept { reseed(seed); }

  /// A generator for stream `stream` of run `seed` (a worker, a job, a model): the pair is
  /// mixed so that neighbouring seeds and streams give unrelated sequences.
  static Rng derived(std::uint64_t seed, std::uint64_t stream) noexcept {
    std::uint64_t s = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 1));
    return Rng(splitmix(s) ^ splitmix(s));
  }

  void reseed(std::uint64_t seed) noexcept {
    std::uint64_t s = seed;
    for (auto& word : state_) word = splitmix(s);
  }

  static constexpr result_type min() noexcept { return 0; }
  static constexpr result_type max() noexcept { return std::numeric_limits<result_type>::max(); }

  /// The next raw 64-bit draw.
  result_type operator()() noexcept {
    const std::uint64_t result = std::rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = std::rotl(state_[3], 45);
    return result;
  }

  /// Uniform in [0, 1), with 53 random bits.
  double uniform() noexcept { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }

  /// Uniform integer in [0, n) for n > 0 (Lemire's multiply-shift, bias below 2^-64 n).
  std::uint64_t below(std::uint64_t n) noexcept {
    __extension__ using Wide = unsigned __int128;
    return static_cast<std::uint64_t>((static_cast<Wide>((*this)()) * n) >> 64);
  }

  /// Standard normal by the Box-Muller transform (one of the pair; no hidden state, so a
  /// copy of the generator replays exactly).
  double normal() noexcept {
    const double u = 1.0 - uniform();  // (0, 1]
    const double v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
  }

  /// Normal with mean `mean` and standard deviation `sd`.
  double normal(double mean, double sd) noexcept { return mean + sd * normal(); }

 private:
  static std::uint64_t splitmix(std::uint64_t& s) noexcept {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  std::uint64_t state_[4];
};

}  // namespace graspdb
