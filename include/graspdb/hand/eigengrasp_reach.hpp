#pragma once
/// \file
/// How far an eigengrasp's amplitude needs to go: the amplitudes over which the clamped posture
/// `clamp(origin + a e)` changes. Along the eigengrasp, DOF d leaves its range at the two
/// amplitudes `(lower_d - origin_d) / e_d` and `(upper_d - origin_d) / e_d`; the reach is the
/// smallest interval holding those of every DOF the eigengrasp moves. Across it each of those
/// DOFs sweeps its whole range, and beyond it nothing moves any more (every DOF is clamped), so
/// a search over the reach wastes no amplitude on clamped postures and misses none. The reach
/// is in amplitude units whatever the DOFs' units: a 60 mm prismatic stroke along a unit
/// eigengrasp gives [0, 0.06] from an open origin, a Barrett finger's 144 degrees [0, 2.51].

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "graspdb/hand/spec.hpp"

namespace graspdb {

/// Components of an eigengrasp below this fraction of its largest are rounding noise (GraspIt!'s
/// eigengrasp files carry some, such as 4.88e-20): they would stretch the reach to ~1e19.
inline constexpr double eigengrasp_reach_negligible = 1e-9;

/// The reach of eigengrasp `e` (any length) from `origin` within the DOF box [`lower`, `upper`]
/// (see the file comment), always holding 0. Empty ({0, 0}) when `e` moves no DOF whose range
/// is not empty.
inline AmplitudeRange eigengrasp_reach(const Eigen::Ref<const Eigen::VectorXd>& origin,
                                       const Eigen::Ref<const Eigen::VectorXd>& e,
                                       const Eigen::Ref<const Eigen::VectorXd>& lower,
                                       const Eigen::Ref<const Eigen::VectorXd>& upper) noexcept {
  AmplitudeRange reach;
  const double negligible = eigengrasp_reach_negligible * e.cwiseAbs().maxCoeff();
  for (Eigen::Index d = 0; d < e.size(); ++d) {
    if (!(std::abs(e[d]) > negligible)) continue;
    const double to_lower = (lower[d] - origin[d]) / e[d], to_upper = (upper[d] - origin[d]) / e[d];
    reach.lower = std::min({reach.lower, to_lower, to_upper});
    reach.upper = std::max({reach.upper, to_lower, to_upper});
  }
  return reach;
}

}  // namespace graspdb
