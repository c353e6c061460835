#pragma once
/// \file
/// Kinetic conservative advancement (after Mirtich's conservative advancement): the first
/// moment along a motion at which something comes within a tolerance of touching, found
/// without stepping through thin walls and without sampling the path.
///
/// A motion moves a configuration along a parameter s in [0, s_end] (metres of approach,
/// radians of closing, ...). What may touch is a list of *items* (a shape against a mesh, a
/// link against the object, a pair of links), each with a bound `speed[i]` on how fast its gap
/// can shrink per unit s. Each item keeps the gap it had when last measured; it cannot touch
/// before its points have moved that far, so the motion jumps straight to the first moment
/// some gap may have been used up, re-measures that one gap, and repeats. An item far from
/// everything is measured once; the one about to touch is measured a few times as it closes
/// in. The answer is the first s at which some gap is at most the tolerance, with every gap
/// still positive: contact to within the tolerance, never interpenetration, as long as the
/// speed bounds hold.
///
/// An item already within the tolerance at s = 0 stops the motion at once, unless the motion
/// opens it (GraspIt!'s `contactsPreventMotion`): then it may stay within the tolerance as
/// long as its gap keeps growing.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "graspdb/core/error.hpp"

namespace graspdb {

/// Where an advancement stopped.
struct AdvanceResult {
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  /// The parameter reached, in [0, s_end].
  double s = 0.0;
  /// The item that came within the tolerance, or `none` when the motion reached s_end free.
  std::size_t item = none;
  bool contact() const noexcept { return item != none; }
};

/// The working memory of `advance_to_contact`, per item: the last gap measured, the parameter
/// it was measured at, and whether the item is opening from within the tolerance. Reuse one
/// per thread: once grown, an advancement allocates nothing.
struct AdvanceScratch {
  std::vector<double> gap;
  std::vector<double> gap_at;
  std::vector<char> separating;
};

/// Advances a motion from s = 0 toward `s_end` until an item comes within `tolerance` (see
/// the file comment).
/// - `speed[i]` (>= 0): how much item i's gap can shrink per unit s; 0 leaves item i untested.
/// - `place(s)`: puts the configuration at parameter s.
/// - `gap(i, cap)`: a lower bound on item i's gap at the current configuration, and `cap`
///   when the true gap is at least `cap` (a cheaper query: the caller may stop searching
///   there); negative when the item interpenetrates.
/// Leaves the configuration placed at the result. Throws `Error` for a tolerance that is not
/// positive or an `s_end` that is not finite and non-negative.
template <class Place, class Gap>
  requires std::invocable<Place&, double> && std::is_invocable_r_v<double, Gap&, std::size_t, double>
AdvanceResult advance_to_contact(std::span<const double> speed, double s_end, double tolerance,
                                 Place&& place, Gap&& gap, AdvanceScratch& scratch) {
  if (!(std::isfinite(tolerance) && tolerance > 0.0)) {
    throw Error("advance_to_contact", "tolerance", "must be positive and finite, got " + std::to_string(tolerance));
  }
  if (!(std::isfinite(s_end) && s_end >= 0.0)) {
    throw Error("advance_to_contact", "s_end", "must be finite and non-negative, got " + std::to_string(s_end));
  }
  const std::size_t items = speed.size();
  scratch.gap.assign(items, 0.0);
  scratch.gap_at.assign(items, 0.0);
  scratch.separating.assign(items, 0);
  const auto tested = [&](std::size_t i) { return speed[i] > 0.0; };
  // Measures item i at s (the configuration must be placed there); true when within tolerance.
  // A gap answered at its cap says only that the gap is at least the cap, which at the end of
  // the motion (a motion of length 0) is the tolerance itself: not a contact.
  const auto measure = [&](std::size_t i, double s) {
    const double cap = speed[i] * (s_end - s) + tolerance;
    const double g = gap(i, cap);
    scratch.gap[i] = g;
    scratch.gap_at[i] = s;
    return g <= tolerance && g < cap;
  };
  place(0.0);
  for (std::size_t i = 0; i < items; ++i) {
    if (!tested(i) || !measure(i, 0.0)) continue;
    const double before = scratch.gap[i];
    const double probe = std::min(s_end, tolerance / speed[i]);
    place(probe);
    measure(i, probe);
    place(0.0);
    if (!(scratch.gap[i] > before)) return {0.0, i};
    scratch.separating[i] = 1;
  }
  const double margin = 0.5 * tolerance;
  double s = 0.0;
  std::size_t which = AdvanceResult::none;
  // Every iteration moves some point by at least margin, so this bounds motions of up to
  // 10^5 margins per item: a safety net, reported as a contact rather than a pass.
  constexpr int max_iterations = 100000;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    double next = s_end;
    which = AdvanceResult::none;
    for (std::size_t i = 0; i < items; ++i) {
      if (!tested(i)) continue;
      double room = scratch.gap[i] - margin;
      if (scratch.separating[i]) room = std::max(room, margin);
      const double t = scratch.gap_at[i] + room / speed[i];
      if (t < next) {
        next = t;
        which = i;
      }
    }
    s = std::max(s, next);
    if (which == AdvanceResult::none) {
      place(s_end);
      return {s_end, AdvanceResult::none};
    }
    place(s);
    const double before = scratch.gap[which];
    const bool within = measure(which, s);
    char& separating = scratch.separating[which];
    if (separating && (!within || scratch.gap[which] > before)) {
      separating = within;
      continue;
    }
    if (within) return {s, which};
  }
  return {s, which};
}

}  // namespace graspdb
