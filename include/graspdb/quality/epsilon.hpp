#pragma once
/// \file
/// The Ferrari-Canny epsilon quality (Ferrari and Canny, ICRA 1992; GraspIt!'s
/// `QualEpsilon`): the radius of the largest origin-centred ball inside the L1 grasp wrench
/// space, i.e. the smallest distance from the origin to a facet of the hull of the wrenches,
/// epsilon = min over unit d of max_i w_i . d. It is the magnitude of the weakest disturbance
/// wrench the grasp can resist with unit total normal force. 0 when the origin is not strictly
/// inside (GraspIt! reports -1 there; graspdb reports 0 and the status).
///
/// The fast path never builds the whole hull: the closure test (closure.hpp) rejects
/// non-closure grasps first, then an expanding polytope refines the hull only near the
/// origin until the nearest facet is certified by a support query (detail/
/// expanding_polytope.hpp). Its answer is Qhull's exact hull value (option `Qt`, no joggle)
/// to round-off; where it cannot certify its answer it falls back to Qhull.

#include <cstdint>
#include <span>

#include "graspdb/quality/detail/closure_test.hpp"
#include "graspdb/quality/detail/hull_epsilon.hpp"
#include "graspdb/quality/detail/screen.hpp"
#include "graspdb/quality/scratch.hpp"
#include "graspdb/quality/status.hpp"

namespace graspdb {

/// Which path produced an epsilon.
enum class EpsilonMethod : std::uint8_t {
  /// The input checks (degenerate set): no computation.
  checks,
  /// The closure test proved the origin outside: no hull at all.
  closure_test,
  /// The expanding polytope (the fast exact path).
  expanding_polytope,
  /// Qhull's full hull (the reference, or the fallback).
  qhull,
};

/// Epsilon with the reason for its value.
struct EpsilonResult {
  /// In wrench units (force; torque / torque scale), >= 0; 0 unless `status` is `ok`.
  double epsilon = 0.0;
  QualityStatus status = QualityStatus::too_few_wrenches;
  EpsilonMethod method = EpsilonMethod::checks;
};

/// Epsilon of the L1 GWS spanned by `wrenches`, by the fast exact path. Never throws, never
/// prints; degenerate input gives epsilon 0 and its status. Allocation-free once `scratch`
/// has grown to the problem size.
inline EpsilonResult epsilon_quality(std::span<const Wrench> wrenches,
                                     QualityScratch& scratch) noexcept {
  EpsilonResult result;
  QualityScratch::Buffers& b = scratch.buffers();
  const detail::ScreenedSet set = detail::screen_wrench_set(wrenches, b.residual);
  result.status = set.status;
  if (set.status != QualityStatus::ok) return result;
  if (detail::closure_verdict(detail::columns(wrenches), set.scale, b.nnls) ==
      detail::ClosureVerdict::not_closure) {
    result.status = QualityStatus::origin_outside;
    result.method = EpsilonMethod::closure_test;
    return result;
  }
  const detail::ExactEpsilon exact = detail::exact_epsilon(wrenches, set.scale, set.span, scratch);
  result.status = exact.status;
  result.epsilon = exact.epsilon;
  result.method = exact.method == detail::ExactMethod::qhull ? EpsilonMethod::qhull
                                                              : EpsilonMethod::expanding_polytope;
  return result;
}

/// Convenience overload with its own scratch (allocates).
inline double epsilon_quality(std::span<const Wrench> wrenches) {
  QualityScratch scratch;
  return epsilon_quality(wrenches, scratch).epsilon;
}

/// The reference path: epsilon from Qhull's whole hull (slow: about 4 ms for 32 wrenches).
/// Same checks, same closure margin and the same status as `epsilon_quality`.
inline EpsilonResult epsilon_quality_qhull(std::span<const Wrench> wrenches) noexcept {
  EpsilonResult result;
  detail::WrenchMatrix residual;
  const detail::ScreenedSet set = detail::screen_wrench_set(wrenches, residual);
  result.status = set.status;
  if (set.status != QualityStatus::ok) return result;
  const detail::HullMeasures m = detail::qhull_measures(wrenches, set.scale, false);
  result.status = m.status;
  result.epsilon = m.epsilon;
  result.method = EpsilonMethod::qhull;
  return result;
}

}  // namespace graspdb
