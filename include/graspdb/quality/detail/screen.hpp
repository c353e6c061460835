#pragma once
/// \file
/// The screening every metric runs before it scores a wrench set, so that epsilon, closure,
/// volume and the Qhull reference refuse the same sets with the same status.

#include <span>

#include "graspdb/quality/detail/affine_span.hpp"
#include "graspdb/quality/detail/wrench_set.hpp"
#include "graspdb/quality/status.hpp"
#include "graspdb/quality/wrench_space.hpp"

namespace graspdb::detail {

struct ScreenedSet {
  /// `ok` when the set can be scored; otherwise why it scores 0.
  QualityStatus status = QualityStatus::ok;
  /// The largest wrench norm: every tolerance is relative to it.
  double scale = 0.0;
  /// The greedy start simplex, valid when `status` is `ok`.
  AffineSpan span;
};

/// At least 7 finite wrenches, not all zero, spanning 6 dimensions by more than
/// `closure_margin * scale`. `residual` is scratch (6 x n).
inline ScreenedSet screen_wrench_set(std::span<const Wrench> wrenches,
                                     WrenchMatrix& residual) noexcept {
  ScreenedSet screened;
  const WrenchSetCheck check = check_wrench_set(wrenches);
  screened.status = check.status;
  screened.scale = check.scale;
  if (check.status != QualityStatus::ok) return screened;
  screened.span = affine_span(columns(wrenches), closure_margin * check.scale, residual);
  screened.status = screened.span.status;
  return screened;
}

}  // namespace graspdb::detail
