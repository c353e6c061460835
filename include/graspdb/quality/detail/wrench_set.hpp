#pragma once
/// \file
/// The checks every metric runs first, and the column view of a wrench span.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

#include "graspdb/core/types.hpp"
#include "graspdb/quality/status.hpp"

namespace graspdb::detail {

static_assert(sizeof(Wrench) == 6 * sizeof(double), "wrench spans are read as 6 x n matrices");

using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using WrenchColumns = Eigen::Map<const WrenchMatrix>;

/// The wrenches as the columns of a 6 x n matrix, without copying.
inline WrenchColumns columns(std::span<const Wrench> w) noexcept {
  return WrenchColumns(w.empty() ? nullptr : w.data()->data(), 6,
                       static_cast<Eigen::Index>(w.size()));
}

struct WrenchSetCheck {
  /// `ok` when the set may be full-dimensional; otherwise the degenerate status.
  QualityStatus status = QualityStatus::ok;
  /// The largest wrench norm.
  double scale = 0.0;
};

/// At least 7 finite wrenches, not all zero.
inline WrenchSetCheck check_wrench_set(std::span<const Wrench> wrenches) noexcept {
  WrenchSetCheck check;
  if (wrenches.size() < 7) {
    check.status = QualityStatus::too_few_wrenches;
    return check;
  }
  for (const Wrench& w : wrenches) {
    if (!w.allFinite()) {
      check.status = QualityStatus::not_finite;
      return check;
    }
    check.scale = std::max(check.scale, w.squaredNorm());
  }
  check.scale = std::sqrt(check.scale);
  if (!std::isfinite(check.scale)) {
    check.status = QualityStatus::not_finite;
  } else if (!(check.scale > 0.0)) {
    check.status = QualityStatus::rank_deficient;
  }
  return check;
}

}  // namespace graspdb::detail
