#pragma once
/// \file
/// Form closure: the origin strictly inside the grasp wrench space, so that the grasp can
/// resist every disturbance wrench. "Strictly" means epsilon > closure_margin x the largest
/// wrench norm (wrench_space.hpp): exactly the grasps whose `epsilon_quality` is positive.
///
/// The test builds no hull. A greedy simplex checks that the wrenches span 6 dimensions, and
/// non-negative least squares decides whether -sum w_i lies in the cone of the w_i (then a
/// strictly positive combination of the w_i vanishes and they positively span R^6); either
/// answer comes with a bound on epsilon that must clear the margin (detail/closure_test.hpp).
/// Only when neither does (the origin within round-off of the boundary, or an extremely thin
/// wrench space) is epsilon computed exactly to decide.

#include <span>

#include "graspdb/quality/detail/closure_test.hpp"
#include "graspdb/quality/detail/hull_epsilon.hpp"
#include "graspdb/quality/detail/screen.hpp"
#include "graspdb/quality/scratch.hpp"
#include "graspdb/quality/status.hpp"

namespace graspdb {

/// The closure decision with its reason.
struct ClosureResult {
  bool form_closure = false;
  /// `ok` for form closure, otherwise why not.
  QualityStatus status = QualityStatus::too_few_wrenches;
};

/// Form closure of the L1 GWS spanned by `wrenches`. Never throws, never prints; allocation-
/// free once `scratch` has grown.
inline ClosureResult form_closure(std::span<const Wrench> wrenches,
                                  QualityScratch& scratch) noexcept {
  ClosureResult result;
  QualityScratch::Buffers& b = scratch.buffers();
  const detail::ScreenedSet set = detail::screen_wrench_set(wrenches, b.residual);
  result.status = set.status;
  if (set.status != QualityStatus::ok) return result;
  switch (detail::closure_verdict(detail::columns(wrenches), set.scale, b.nnls)) {
    case detail::ClosureVerdict::closure:
      result.form_closure = true;
      result.status = QualityStatus::ok;
      return result;
    case detail::ClosureVerdict::not_closure:
      result.status = QualityStatus::origin_outside;
      return result;
    case detail::ClosureVerdict::uncertain:
      break;
  }
  result.status = detail::exact_epsilon(wrenches, set.scale, set.span, scratch).status;
  result.form_closure = result.status == QualityStatus::ok;
  return result;
}

/// True when the grasp is form closure (see `form_closure`).
inline bool is_form_closure(std::span<const Wrench> wrenches, QualityScratch& scratch) noexcept {
  return form_closure(wrenches, scratch).form_closure;
}

/// Convenience overload with its own scratch (allocates).
inline bool is_form_closure(std::span<const Wrench> wrenches) {
  QualityScratch scratch;
  return is_form_closure(wrenches, scratch);
}

}  // namespace graspdb
