#pragma once
/// \file
/// The built-in Barrett hand (barrett.hpp: GraspIt!'s DH rows) as the real BH8-280's URDF
/// (`examples/data/hands/barrett-bh8-280/bhand_model.urdf`) states it: the URDF's joint
/// values for the built-in's, and the URDF link that each built-in link is. With
/// `barrett_link_in_urdf` (barrett.hpp), for every link k and joint values v,
///
///     urdf_pose[k](barrett_urdf_joint_values(v)) * barrett_link_in_urdf(k)
///         = barrett_link_in_urdf(0) * built_in_pose[k](v)
///
/// (both sides in the URDF's `base_link` frame), to the URDF's own rounding: it writes pi/2 as
/// 1.5708 and lengths to a micrometre, which moves a fingertip by about 1 um. The two hands'
/// links have the same lengths (the medial link 70.0003 mm in the URDF, 70 in GraspIt!'s).
/// Plain arithmetic: this header does not need urdfdom.

#include <array>
#include <cstddef>
#include <string_view>

#include "graspdb/core/types.hpp"
#include "graspdb/hand/barrett.hpp"

namespace graspdb {

/// The URDF link of each built-in Barrett link (`Barrett<M>::links()` order), spelt as in the
/// file (`finger_1_med_liink` carries an upstream typo).
inline constexpr std::array<std::string_view, 9> barrett_urdf_link_names{
    "base_link",          "finger_1_prox_link", "finger_1_med_liink",
    "finger_1_dist_link", "finger_2_prox_link", "finger_2_med_link",
    "finger_2_dist_link", "finger_3_med_link",  "finger_3_dist_link"};

/// Joint values of the built-in Barrett (`Hand<Barrett<M>>::JointValues`, rad).
using BarrettJointValues = Eigen::Matrix<double, 8, 1>;

/// The URDF's value of every joint for the built-in Barrett's joint values `v`, in the same
/// order (the built-in names its joints as the URDF does: `Hand::joint(j).name`). Each is
/// `-(theta - theta_0)`, with theta the built-in joint angle (`v + offset`) and theta_0 its
/// angle at the URDF's zero: 90 deg on the knuckles, `detail::barrett_urdf_medial_zero` on the
/// proximal joints and 40 deg on the distal ones; F2's knuckle joint turns the other way,
/// `+(theta - 90 deg)`. The built-in's closing range reaches past the URDF's limits: at
/// q = 144 deg the medial joint is at -2.558 rad (F2: -2.552; URDF limit -2.44) and the
/// distal one at -0.838 rad (-0.785).
inline BarrettJointValues barrett_urdf_joint_values(const BarrettJointValues& v) {
  // The joint table is the same in every material.
  constexpr const auto& joints = Barrett<Metal>::joints;
  constexpr std::array<int, 8> chain_of_joint{0, 0, 0, 1, 1, 1, 2, 2};
  constexpr std::array<int, 8> kind_of_joint{0, 1, 2, 0, 1, 2, 1, 2};  // knuckle, proximal, distal
  BarrettJointValues urdf;
  for (std::size_t j = 0; j < 8; ++j) {
    const double theta = v[static_cast<Eigen::Index>(j)] + joints[j].offset;
    const int chain = chain_of_joint[j];
    double zero = detail::barrett_urdf_distal_zero;
    if (kind_of_joint[j] == 0) zero = 90.0 * detail::barrett_deg;
    if (kind_of_joint[j] == 1) zero = detail::barrett_urdf_medial_zero(chain);
    const double sign = j == 3 ? 1.0 : -1.0;
    urdf[static_cast<Eigen::Index>(j)] = sign * (theta - zero);
  }
  return urdf;
}

}  // namespace graspdb
