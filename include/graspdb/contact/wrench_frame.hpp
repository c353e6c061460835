#pragma once
/// \file
/// Where torques are measured and how they are scaled, so that a contact force becomes a
/// 6-D wrench whose force and torque parts are commensurate.

#include "graspdb/core/types.hpp"

namespace graspdb {

/// The reference of every wrench: a force f applied at p (plus a moment `torsion` about the
/// unit normal n, from soft fingers) is the wrench
///   w = (f, ((p - center) x f + torsion n) / torque_scale).
/// `center` is the object's centre of mass and `torque_scale` r is, by GraspIt!'s convention,
/// the object's maximum radius from that centre (its largest centre-to-vertex distance, m),
/// so a unit force at the farthest point of the object gives a torque part of norm at most 1.
/// Dividing by r makes the qualities independent of the object's size and its units.
struct WrenchFrame {
  /// Centre of mass of the object, object frame (m).
  Vec3 center = Vec3::Zero();
  /// Torque scale r > 0 (m): the object's maximum radius from `center` in GraspIt!.
  double torque_scale = 1.0;
};

}  // namespace graspdb
