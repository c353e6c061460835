#pragma once
/// \file
/// The toolkit's vocabulary types. Everything is `double` in SI units (metres, radians,
/// newtons); poses are rigid transforms `Eigen::Isometry3d` mapping a local frame into its
/// parent frame.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace graspdb {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
/// A rigid transform: `pose * p` maps a point from the local frame to the parent frame.
using Pose = Eigen::Isometry3d;
/// A wrench (force; torque divided by the torque scale), as used by the quality metrics.
using Wrench = Eigen::Matrix<double, 6, 1>;

}  // namespace graspdb
