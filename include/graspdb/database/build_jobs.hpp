#pragma once
/// \file
/// The job list of a database build (`database/builder.hpp`): one job per (scaled model, hand),
/// its planner seed, and the deterministic split of the jobs into shards, so that a cluster
/// scheduler (a Slurm job array, say) can spread a build over machines and `graspdb merge`
/// combine the shard databases into the database a single build makes.
///
/// Determinism: a job's seed depends on the build seed, the model's name, the scale and the
/// hand's name only, never on ids, order, thread count or shard; the shard a job belongs to
/// depends on the sorted list of all jobs, never on which jobs are done.

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <vector>

#include "graspdb/core/fnv1a.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/core/random.hpp"

namespace graspdb {

/// Shard `index` of `count` (1-based): the jobs whose position in the sorted job list is
/// `index - 1` modulo `count`. The default, 1/1, is every job.
struct Shard {
  int index = 1;
  int count = 1;

  /// Whether the job at `position` (0-based, in `sort_jobs` order) belongs to this shard.
  bool contains(std::size_t position) const noexcept {
    return position % static_cast<std::size_t>(count) == static_cast<std::size_t>(index - 1);
  }

  friend bool operator==(const Shard&, const Shard&) = default;
};

/// Throws `Error` unless 1 <= index <= count.
inline void check_shard(const Shard& shard) {
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    throw Error("shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count), "",
                "needs 1 <= I <= N (shards are numbered 1 to N)");
  }
}

/// Parses "I/N" (decimal integers, 1 <= I <= N). Throws `Error` naming the text otherwise.
inline Shard parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  const auto fail = [&](const std::string& why) {
    return Error("shard '" + std::string(text) + "'", "", why);
  };
  if (slash == std::string_view::npos) throw fail("expected I/N, e.g. 1/4");
  Shard s;
  const auto parse = [&](std::string_view part, int& out) {
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    if (part.empty() || ec != std::errc() || ptr != part.data() + part.size()) {
      throw fail("expected I/N with integers I and N, e.g. 1/4");
    }
  };
  parse(text.substr(0, slash), s.index);
  parse(text.substr(slash + 1), s.count);
  if (s.count < 1 || s.index < 1 || s.index > s.count) {
    throw fail("needs 1 <= I <= N (shards are numbered 1 to N)");
  }
  return s;
}

/// The canonical text of a scale (shortest round-trip form: "0.75", "1", "1.25").
inline std::string scale_text(double scale) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, scale);
  return std::string(buffer, r.ptr);
}

/// The planner seed of the job (model `model`, `scale`, hand `hand`) of a build with `seed`:
/// an FNV-1a hash of the names and the scale's canonical text, mixed with the seed.
inline std::uint64_t job_seed(std::uint64_t seed, std::string_view model, double scale,
                              std::string_view hand) noexcept {
  std::uint64_t h = fnv1a_offset_basis;
  const auto mix = [&h](std::string_view s) {
    h = fnv1a(s, h);
    h = fnv1a("\xff", h);  // separator: ("ab", "c") and ("a", "bc") differ
  };
  mix(model);
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, scale);
  mix(std::string_view(buffer, static_cast<std::size_t>(r.ptr - buffer)));
  mix(hand);
  return Rng::derived(seed, h)();
}

/// What identifies a job across databases: the model's name, the scale and the hand's name.
struct JobKey {
  std::string model;
  double scale = 1.0;
  std::string hand;

  friend bool operator==(const JobKey&, const JobKey&) = default;
  friend bool operator<(const JobKey& a, const JobKey& b) {
    return std::tie(a.model, a.scale, a.hand) < std::tie(b.model, b.scale, b.hand);
  }
};

/// The positions of `keys` in shard order: indices into `keys` sorted by (model, scale, hand).
inline std::vector<std::size_t> sort_jobs(std::span<const JobKey> keys) {
  std::vector<std::size_t> order(keys.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  return order;
}

}  // namespace graspdb
