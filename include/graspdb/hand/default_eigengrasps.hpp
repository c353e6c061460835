#pragma once
/// \file
/// Default eigengrasps for a hand that comes with none (a hand read from a URDF file), computed
/// from its DOF table alone, at run time or by a code generator writing a hand policy.
///
/// Units. A DOF is in rad or m, so an eigengrasp's components mix the two. Every default
/// eigengrasp is therefore built in range-scaled coordinates, each DOF measured as a fraction of
/// its own range `upper - lower`, and then mapped back: the component of DOF d is `w_d r_d`
/// with r_d its range and w_d a weight in {-1, 0, +1}. One unit of amplitude then moves every
/// DOF it touches by the same fraction of its range, whatever its unit. The columns are then
/// normalised to unit length as `Hand` expects; that norm mixes units, so it sets only the scale
/// of an amplitude, never which postures the eigengrasp reaches, and the planner searches each
/// amplitude over the interval that sweeps its DOFs across their ranges (`Hand::amplitude_range`,
/// eigengrasp_reach.hpp), so the scale does not matter to it either.
///
/// The set, in order:
/// 1. the closing synergy: every DOF with a non-zero `velocity` toward the limit autograsp
///    closes it to (`upper` for a positive velocity, `lower` for a negative one), each by the
///    same fraction of its range;
/// 2. when the hand has more than one DOF, one of:
///    - the spread, when some DOFs have zero velocity (autograsp never moves them: a Barrett
///      spread, a finger's abduction): all of them toward `upper`, each by the same fraction of
///      its range. For the Barrett hand's DOF table the set is GraspIt!'s own (fingers together,
///      spread) up to order. Autograsp cannot choose these DOFs, so the pre-grasp must;
///    - otherwise (every DOF closes) the contrast of the first half of the closing DOFs, in table
///      order, against the second half (a middle DOF of an odd count is left out): positive
///      amplitudes close the first half and open the second. Tables list DOFs finger by
///      finger, so this closes one side of the hand ahead of the other: for a gripper with one
///      DOF per finger it shifts the jaw sideways, for a hand it wraps around an off-centre
///      object. (Which DOFs are proximal or distal is not in a DOF table.)
///
/// The columns are orthogonal in range-scaled coordinates; in DOF units the spread is always
/// orthogonal to the synergy (they share no DOF), the contrast when the two halves' ranges are
/// equal. DOFs with an empty range (`lower == upper`) take no part.
///
/// The origin: each closing DOF `default_origin_closed_fraction` of its range from its open
/// limit toward its closing one (near open, as a pre-grasp is, yet inside the range so that
/// every eigengrasp moves the origin within the limits both ways, as GraspIt!'s origins do: the
/// Barrett fingers' is 31 % closed); each DOF autograsp leaves alone at the middle of its range.

#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "graspdb/core/error.hpp"
#include "graspdb/hand/spec.hpp"

namespace graspdb {

/// A default eigengrasp set: `basis` (dof x k, k = 1 or 2, unit columns) and `origin` (dof,
/// within the DOF limits), in the DOFs' own units (rad, m).
struct DefaultEigengrasps {
  Eigen::MatrixXd basis;
  Eigen::VectorXd origin;
};

/// How far a closing DOF's default origin lies from its open limit, as a fraction of its range.
inline constexpr double default_origin_closed_fraction = 0.25;

/// The default eigengrasps of a hand with DOF table `dofs` (see the file comment). Throws
/// `graspdb::Error` naming the DOF when a DOF's limits or velocity are not finite or its
/// `lower > upper`, and when no DOF with a range has a non-zero velocity (nothing to close).
inline DefaultEigengrasps default_eigengrasps(std::span<const DofSpec> dofs) {
  const auto n = static_cast<Eigen::Index>(dofs.size());
  if (n == 0) throw Error("default_eigengrasps", "dofs", "the hand has no DOFs");
  Eigen::VectorXd range(n), closes(n);
  std::vector<Eigen::Index> closing;
  Eigen::VectorXd spread = Eigen::VectorXd::Zero(n);
  DefaultEigengrasps out;
  out.origin.resize(n);
  for (Eigen::Index d = 0; d < n; ++d) {
    const DofSpec& s = dofs[static_cast<std::size_t>(d)];
    if (!(std::isfinite(s.lower) && std::isfinite(s.upper) && s.lower <= s.upper && std::isfinite(s.velocity))) {
      throw Error("default_eigengrasps", "dof " + std::to_string(d) + " '" + std::string(s.name) + "'",
                  "limits and velocity must be finite with lower <= upper");
    }
    range[d] = s.upper - s.lower;
    closes[d] = s.velocity > 0.0 ? 1.0 : s.velocity < 0.0 ? -1.0 : 0.0;
    const double open = closes[d] < 0.0 ? s.upper : s.lower;
    out.origin[d] = closes[d] == 0.0 ? s.lower + 0.5 * range[d]
                                     : open + closes[d] * default_origin_closed_fraction * range[d];
    if (range[d] == 0.0) continue;
    if (closes[d] != 0.0) closing.push_back(d);
    else spread[d] = range[d];
  }
  if (closing.empty()) {
    throw Error("default_eigengrasps", "dofs", "no DOF with a range has a non-zero velocity: nothing closes the hand");
  }
  const Eigen::VectorXd synergy = closes.cwiseProduct(range);
  Eigen::VectorXd second = spread;
  if (second.isZero() && closing.size() >= 2) {
    const std::size_t half = closing.size() / 2;
    for (std::size_t i = 0; i < half; ++i) {
      second[closing[i]] = synergy[closing[i]];
      second[closing[closing.size() - 1 - i]] = -synergy[closing[closing.size() - 1 - i]];
    }
  }
  out.basis.resize(n, second.isZero() ? 1 : 2);
  out.basis.col(0) = synergy.normalized();
  if (out.basis.cols() == 2) out.basis.col(1) = second.normalized();
  return out;
}

}  // namespace graspdb
