#pragma once
/// \file
/// The engine of the hand's motions: kinetic conservative advancement. A motion moves the
/// links along a parameter s in [0, s_end] (metres of approach, or radians of closing) with a
/// known bound on how fast each link's points move per unit s. Each link (and each link pair
/// tested for self-collision) keeps the gap it had when last measured; it cannot touch
/// anything before its points have moved that far, so the motion jumps straight to the first
/// moment some gap may have been used up, re-measures that one gap, and repeats. A link far
/// from everything is measured once; the one about to touch is measured a few times as it
/// closes in. The result is the first s at which some gap is at most the tolerance, with
/// every gap still positive: contact to within the tolerance, never interpenetration (for
/// motions whose speed bounds hold, as those of hand.hpp's `reach` do).

#include <array>
#include <cstddef>
#include <limits>
#include <optional>

#include "graspdb/collision/distance.hpp"
#include "graspdb/collision/shape_pair.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/scratch.hpp"

namespace graspdb::detail {

/// Where an advancement stopped.
struct AdvanceResult {
  static constexpr int none = -2;
  static constexpr int object = -1;
  /// The parameter reached.
  double s = 0.0;
  /// The link that touched, or `none` when the motion reached s_end free.
  int link = none;
  /// What it touched: `object` or another link.
  int other = object;
  bool contact() const noexcept { return link != none; }
};

/// How much of the true gap the object gaps are guaranteed to be: a lower bound within this
/// factor is far cheaper than the exact distance when a long link lies along a finely
/// tessellated surface. A contact found at a bound of at most the tolerance t is then a true
/// gap of at most t / factor (7e-5 m for the default 5e-5), inside the contact threshold.
inline constexpr double gap_bound_factor = 0.7;

/// A lower bound (m) on the gap between link k at its pose in `scratch.world_links` and the
/// object: at least `gap_bound_factor` times the true gap, or `cap` when the gap is at least
/// `cap`.
template <HandModel H>
double link_object_gap(const Hand<H>& hand, int k, const Object& object,
                       const HandScratch<H>& scratch, double cap) noexcept {
  double gap = cap;
  const auto [first, last] = hand.link_shapes(k);
  for (int s = first; s < last; ++s) {
    const PlacedShape& placed = hand.shapes()[static_cast<std::size_t>(s)];
    const Pose pose = scratch.world_links[static_cast<std::size_t>(k)] * placed.offset;
    gap = std::min(gap, shape_distance_lower_bound(object.tree(), placed.shape, pose,
                                                   cap / gap_bound_factor, gap_bound_factor));
  }
  return gap;
}

/// Advances `place(s)` (which must set `scratch.world_links` for parameter s) from 0 toward
/// `s_end`, link k's points moving at most `speed[k]` per unit s (0: k does not move). Stops
/// at the first s where a moving link comes within `tolerance` of the object or, with
/// `self`, a tested link pair (at least one moving) comes within `tolerance`; a gap already
/// within tolerance at s = 0 stops it at once. Leaves `scratch.world_links` at the result.
template <HandModel H, class Place>
AdvanceResult advance_to_contact(const Hand<H>& hand, const Object& object,
                                 HandScratch<H>& scratch, Place&& place,
                                 const std::array<double, Hand<H>::link_count>& speed,
                                 double s_end, double tolerance, bool self) {
  constexpr int links = Hand<H>::link_count;
  const auto pairs = hand.collision_pairs();
  scratch.pair_gap.resize(pairs.size());
  scratch.pair_gap_at.resize(pairs.size());
  const auto pair_speed = [&](std::size_t p) {
    return speed[static_cast<std::size_t>(pairs[p].first)] +
           speed[static_cast<std::size_t>(pairs[p].second)];
  };
  const auto pair_tested = [&](std::size_t p) { return self && pair_speed(p) > 0.0; };
  place(0.0);
  // Measures gap i (links first, then pairs) at s; true when it is within tolerance.
  const auto measure = [&](int i, double s) {
    if (i < links) {
      const double sp = speed[static_cast<std::size_t>(i)];
      const double g = link_object_gap(hand, i, object, scratch, sp * (s_end - s) + tolerance);
      scratch.gap[static_cast<std::size_t>(i)] = g;
      scratch.gap_at[static_cast<std::size_t>(i)] = s;
      return g <= tolerance;
    }
    const auto p = static_cast<std::size_t>(i - links);
    const double g = link_pair_gap(hand, pairs[p].first, pairs[p].second, scratch,
                                   pair_speed(p) * (s_end - s) + tolerance);
    scratch.pair_gap[p] = g;
    scratch.pair_gap_at[p] = s;
    return g <= tolerance;
  };
  const auto gap_of = [&](int i) {
    return i < links ? scratch.gap[static_cast<std::size_t>(i)]
                     : scratch.pair_gap[static_cast<std::size_t>(i - links)];
  };
  const auto speed_of = [&](int i) {
    return i < links ? speed[static_cast<std::size_t>(i)] : pair_speed(static_cast<std::size_t>(i - links));
  };
  const auto touched = [&](int i, double s) {
    if (i < links) return AdvanceResult{s, i, AdvanceResult::object};
    const auto& pair = pairs[static_cast<std::size_t>(i - links)];
    const int mover = speed[static_cast<std::size_t>(pair.second)] > 0.0 ? pair.second : pair.first;
    return AdvanceResult{s, mover, mover == pair.first ? pair.second : pair.first};
  };
  // A gap already within tolerance stops the motion at once unless the motion opens it
  // (GraspIt!'s contactsPreventMotion): then it is marked as separating and may stay within
  // tolerance as long as it keeps growing.
  const int items = links + static_cast<int>(pairs.size());
  scratch.separating.assign(static_cast<std::size_t>(items), 0);
  const auto tested = [&](int i) {
    return i < links ? speed[static_cast<std::size_t>(i)] > 0.0
                     : pair_tested(static_cast<std::size_t>(i - links));
  };
  for (int i = 0; i < items; ++i) {
    if (!tested(i) || !measure(i, 0.0)) continue;
    const double before = gap_of(i);
    const double probe = std::min(s_end, tolerance / speed_of(i));
    place(probe);
    measure(i, probe);
    place(0.0);
    if (!(gap_of(i) > before)) return touched(i, 0.0);
    scratch.separating[static_cast<std::size_t>(i)] = 1;
  }
  const double margin = 0.5 * tolerance;
  double s = 0.0;
  int which = AdvanceResult::none;
  // Every iteration moves some point by at least margin, so this bounds motions of up to
  // 10^5 margins per link: a safety net, reported as a contact rather than a pass.
  constexpr int max_iterations = 100000;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    double next = s_end;
    which = AdvanceResult::none;
    for (int i = 0; i < items; ++i) {
      if (!tested(i)) continue;
      const double at = i < links ? scratch.gap_at[static_cast<std::size_t>(i)]
                                  : scratch.pair_gap_at[static_cast<std::size_t>(i - links)];
      double room = gap_of(i) - margin;
      if (scratch.separating[static_cast<std::size_t>(i)]) room = std::max(room, margin);
      const double t = at + room / speed_of(i);
      if (t < next) {
        next = t;
        which = i;
      }
    }
    s = std::max(s, next);
    if (which == AdvanceResult::none) {
      place(s_end);
      return {s_end, AdvanceResult::none, AdvanceResult::object};
    }
    place(s);
    const double before = gap_of(which);
    const bool within = measure(which, s);
    auto& separating = scratch.separating[static_cast<std::size_t>(which)];
    if (separating && (!within || gap_of(which) > before)) {
      separating = within;
      continue;
    }
    if (within) return touched(which, s);
  }
  return touched(which, s);
}

}  // namespace graspdb::detail
