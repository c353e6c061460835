#pragma once
/// \file
/// Epsilon and volume from one full Qhull hull, and the exact epsilon that tries the
/// expanding polytope first and falls back to that hull.

#include <algorithm>
#include <limits>
#include <span>

#include "graspdb/quality/detail/qhull.hpp"
#include "graspdb/quality/scratch.hpp"
#include "graspdb/quality/wrench_space.hpp"

namespace graspdb::detail {

struct HullMeasures {
  /// `ok`, `origin_outside` or `hull_failed` (then `volume` may still hold the volume of a
  /// hull Qhull could build only with wide merges).
  QualityStatus status = QualityStatus::hull_failed;
  double epsilon = 0.0;
  double volume = 0.0;
  std::size_t facets = 0;
};

/// The hull of a full-dimensional set (see `affine_span`) of largest norm `scale`.
inline HullMeasures qhull_measures(std::span<const Wrench> wrenches, double scale,
                                   bool with_volume) noexcept {
  HullMeasures m;
  const QhullHull hull(wrenches, with_volume);
  if (hull.ok() && hull.wide()) m.volume = with_volume ? hull.volume() : 0.0;
  if (!hull.ok() || hull.wide()) return m;
  double nearest = std::numeric_limits<double>::infinity();
  hull.for_each_facet([&](const double*, double offset) {
    nearest = std::min(nearest, -offset);
    ++m.facets;
  });
  m.volume = with_volume ? hull.volume() : 0.0;
  if (nearest > closure_margin * scale) {
    m.status = QualityStatus::ok;
    m.epsilon = nearest;
  } else {
    m.status = QualityStatus::origin_outside;
  }
  return m;
}

enum class ExactMethod { expanding_polytope, qhull };

struct ExactEpsilon {
  /// `ok`, `origin_outside` or `hull_failed`.
  QualityStatus status = QualityStatus::hull_failed;
  double epsilon = 0.0;
  ExactMethod method = ExactMethod::expanding_polytope;
};

/// Exact epsilon of a full-dimensional set from its greedy simplex `span`.
inline ExactEpsilon exact_epsilon(std::span<const Wrench> wrenches, double scale,
                                  const AffineSpan& span, QualityScratch& scratch) noexcept {
  ExactEpsilon e;
  const PolytopeResult r = scratch.buffers().polytope.run(columns(wrenches), scale, span);
  if (r.outcome == PolytopeOutcome::converged) {
    e.status = QualityStatus::ok;
    e.epsilon = r.epsilon;
    return e;
  }
  if (r.outcome == PolytopeOutcome::origin_outside) {
    e.status = QualityStatus::origin_outside;
    return e;
  }
  e.method = ExactMethod::qhull;
  const HullMeasures m = qhull_measures(wrenches, scale, false);
  e.status = m.status;
  e.epsilon = m.epsilon;
  return e;
}

}  // namespace graspdb::detail
