#pragma once
/// \file
/// The epsilon quality of a 3-D force-only grasp space: the radius of the largest ball about
/// the origin inside the convex hull of a set of force vectors (GraspIt!'s potential quality
/// energy builds this from the virtual contacts' friction cones, forces only). The hull comes
/// from Qhull in 3-D (fast for the few hundred points it is given); fewer than 4 points, a flat
/// set or an origin outside the hull give epsilon 0 and `inside == false`.

#include <algorithm>
#include <limits>
#include <span>

#include "graspdb/core/types.hpp"
#include "graspdb/quality/detail/qhull.hpp"

namespace graspdb {

/// The outcome of `force_space_epsilon`.
struct ForceEpsilon {
  /// Distance from the origin to the nearest facet when the origin is inside, else 0.
  double epsilon = 0.0;
  /// The origin lies strictly inside the hull.
  bool inside = false;
};

/// Epsilon of the hull of `forces` (any units; the result is in the same units).
inline ForceEpsilon force_space_epsilon(std::span<const Vec3> forces) noexcept {
  ForceEpsilon out;
  if (forces.size() < 4) return out;
  const detail::QhullHull hull(forces.front().data(), 3, forces.size(), false);
  if (!hull.ok()) return out;
  double nearest = std::numeric_limits<double>::infinity();
  hull.for_each_facet([&](const double*, double offset) { nearest = std::min(nearest, -offset); });
  if (nearest > 0.0 && nearest < std::numeric_limits<double>::infinity()) {
    out.epsilon = nearest;
    out.inside = true;
  }
  return out;
}

}  // namespace graspdb
