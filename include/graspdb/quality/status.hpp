#pragma once
/// \file
/// Why a wrench set has the quality it has: every metric returns one of these next to its
/// number, so a caller can tell a weak grasp from a degenerate input without exceptions.

#include <cstdint>
#include <string_view>

namespace graspdb {

/// The outcome of a quality evaluation. Everything but `ok` gives epsilon 0 and no form
/// closure (except `hull_failed` from `grasp_quality`, see there); the degenerate cases
/// (`too_few_wrenches` .. `hull_failed`) also give volume 0.
enum class QualityStatus : std::uint8_t {
  /// Full-dimensional wrench space with the origin strictly inside: form closure.
  ok,
  /// Full-dimensional wrench space, but the origin is outside it or within the closure margin
  /// of its boundary (`closure_margin`): no form closure, epsilon 0, the volume is valid.
  origin_outside,
  /// Fewer than 7 wrenches: no 6-D hull exists.
  too_few_wrenches,
  /// A wrench has a NaN or infinite component.
  not_finite,
  /// The wrenches span fewer than 6 dimensions through the origin (all zero, duplicates of too
  /// few directions, two opposing point contacts): some wrench direction cannot be resisted.
  rank_deficient,
  /// The wrenches lie (within the closure margin) in a hyperplane: the hull is flat.
  flat_hull,
  /// Qhull could not build the hull (its error is swallowed, never printed). The fast
  /// epsilon does not need Qhull, so `grasp_quality` still reports it next to volume 0.
  hull_failed,
};

/// A short human-readable reason, e.g. for the CLI and logs.
constexpr std::string_view status_name(QualityStatus status) noexcept {
  switch (status) {
    case QualityStatus::ok: return "form closure";
    case QualityStatus::origin_outside: return "origin not strictly inside the wrench space";
    case QualityStatus::too_few_wrenches: return "fewer than 7 wrenches";
    case QualityStatus::not_finite: return "a wrench is NaN or infinite";
    case QualityStatus::rank_deficient: return "wrenches span fewer than 6 dimensions";
    case QualityStatus::flat_hull: return "wrenches lie in a hyperplane (flat hull)";
    case QualityStatus::hull_failed: return "convex hull failed";
  }
  return "unknown";
}

/// True for the statuses that make the wrench space itself unusable (volume 0).
constexpr bool is_degenerate(QualityStatus status) noexcept {
  return status != QualityStatus::ok && status != QualityStatus::origin_outside;
}

}  // namespace graspdb
