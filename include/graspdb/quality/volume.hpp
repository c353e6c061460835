#pragma once
/// \file
/// The volume of the grasp wrench space (GraspIt!'s `QualVolume`: Qhull's `totvol` of the 6-D
/// hull), and epsilon and volume together from that one hull. Volume needs the whole hull,
/// about 4 ms for 32 wrenches on this machine: compute it only where it is needed.

#include <cstddef>
#include <span>

#include "graspdb/quality/detail/hull_epsilon.hpp"
#include "graspdb/quality/detail/screen.hpp"
#include "graspdb/quality/status.hpp"

namespace graspdb {

/// Epsilon, volume and closure of one Qhull hull.
struct HullQuality {
  /// As `epsilon_quality`, from the hull's facets.
  double epsilon = 0.0;
  /// 6-D volume in wrench units^6; 0 for degenerate sets, valid (non-zero) also when the
  /// origin is outside the wrench space, as in GraspIt!.
  double volume = 0.0;
  bool form_closure = false;
  QualityStatus status = QualityStatus::too_few_wrenches;
  /// Hull facets after triangulation (0 when no hull was built).
  std::size_t facets = 0;
};

/// Builds the hull of `wrenches` once and reads epsilon (the smallest facet offset) and, if
/// `with_volume`, the volume from it. Never throws, never prints; thread-safe (one Qhull
/// context per call).
inline HullQuality hull_quality(std::span<const Wrench> wrenches, bool with_volume = true) noexcept {
  HullQuality q;
  detail::WrenchMatrix residual;
  const detail::ScreenedSet set = detail::screen_wrench_set(wrenches, residual);
  q.status = set.status;
  if (set.status != QualityStatus::ok) return q;
  const detail::HullMeasures m = detail::qhull_measures(wrenches, set.scale, with_volume);
  q.status = m.status;
  q.epsilon = m.epsilon;
  q.volume = m.volume;
  q.facets = m.facets;
  q.form_closure = m.status == QualityStatus::ok;
  return q;
}

/// The 6-D volume of the L1 GWS spanned by `wrenches` (0 for degenerate sets).
inline double wrench_space_volume(std::span<const Wrench> wrenches) noexcept {
  return hull_quality(wrenches, true).volume;
}

}  // namespace graspdb
