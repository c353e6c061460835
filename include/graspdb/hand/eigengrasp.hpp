#pragma once
/// \file
/// Eigengrasps (Ciocarlie et al. 2007): a low-dimensional linear subspace of hand postures.
/// With E the hand's basis (unit eigengrasps as columns) and o its origin, amplitudes `a`
/// give the posture `o + E a`, clamped into the DOF limits (GraspIt!'s rigid mode); a posture
/// maps back to the amplitudes of its least-squares projection onto the subspace.

#include "graspdb/hand/hand.hpp"

namespace graspdb {

/// The DOFs `origin + E a`, clamped into the DOF limits.
template <HandModel H>
typename Hand<H>::Dofs eigengrasp_to_dofs(const Hand<H>& hand,
                                          const typename Hand<H>::Amplitudes& a) noexcept {
  return hand.clamp(hand.eigengrasp_origin() + hand.eigengrasp_basis() * a);
}

/// The amplitudes whose posture is nearest to `q` in the least-squares sense:
/// `(E^T E)^-1 E^T (q - origin)` (GraspIt!'s projection `(E E^T)^-1 E` with E as rows).
/// For postures inside the DOF limits this inverts `eigengrasp_to_dofs` on the subspace.
/// `E^T E` is positive definite (`Hand` checks that the eigengrasps are independent), so a
/// plain Cholesky factorisation solves it.
template <HandModel H>
typename Hand<H>::Amplitudes dofs_to_eigengrasp(const Hand<H>& hand,
                                                const typename Hand<H>::Dofs& q) noexcept {
  const auto& e = hand.eigengrasp_basis();
  return (e.transpose() * e).llt().solve(e.transpose() * (q - hand.eigengrasp_origin()));
}

}  // namespace graspdb
