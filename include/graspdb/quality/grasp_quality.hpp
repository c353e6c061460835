#pragma once
/// \file
/// The two numbers the database stores for a grasp, epsilon and volume, computed the cheap
/// way: the closure test first, the volume's hull only when the policy asks for it.

#include <cstdint>
#include <span>

#include "graspdb/quality/closure.hpp"
#include "graspdb/quality/epsilon.hpp"
#include "graspdb/quality/volume.hpp"

namespace graspdb {

/// When to pay for the volume (a full Qhull hull).
enum class VolumePolicy : std::uint8_t {
  /// Never: volume 0, epsilon by the fast path.
  skip,
  /// Only for form-closure grasps (the database keeps only those).
  if_form_closure,
  /// Always, as GraspIt! does (non-closure grasps have a volume too).
  always,
};

/// Epsilon, volume and closure of one grasp.
struct GraspQuality {
  double epsilon = 0.0;
  double volume = 0.0;
  bool form_closure = false;
  QualityStatus status = QualityStatus::too_few_wrenches;
};

/// Epsilon by the fast path; when the volume is wanted, epsilon and volume from one Qhull
/// hull instead (the hull is being built anyway; its epsilon equals the fast one to
/// round-off). If that hull fails, epsilon still comes from the fast path and the volume is 0
/// with status `hull_failed`; a hull Qhull can build only with wide merges (near-coplanar
/// contact sets) gives its volume, and epsilon again from the fast path. Never throws, never prints.
inline GraspQuality grasp_quality(std::span<const Wrench> wrenches, QualityScratch& scratch,
                                  VolumePolicy policy = VolumePolicy::if_form_closure) noexcept {
  GraspQuality q;
  bool want_volume = policy == VolumePolicy::always;
  if (policy == VolumePolicy::if_form_closure) {
    const ClosureResult closure = form_closure(wrenches, scratch);
    q.status = closure.status;
    if (!closure.form_closure) return q;
    want_volume = true;
  }
  double wide_volume = 0.0;
  if (want_volume) {
    const HullQuality hull = hull_quality(wrenches, true);
    if (hull.status != QualityStatus::hull_failed) {
      q.epsilon = hull.epsilon;
      q.volume = hull.volume;
      q.form_closure = hull.form_closure;
      q.status = hull.status;
      return q;
    }
    wide_volume = hull.volume;  // a hull built only with wide merges: its volume holds
  }
  const EpsilonResult e = epsilon_quality(wrenches, scratch);
  q.epsilon = e.epsilon;
  q.form_closure = e.status == QualityStatus::ok;
  q.volume = wide_volume;
  q.status = want_volume && wide_volume == 0.0 && !is_degenerate(e.status) ? QualityStatus::hull_failed
                                                                            : e.status;
  return q;
}

}  // namespace graspdb
