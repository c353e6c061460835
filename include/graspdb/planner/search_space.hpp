#pragma once
/// \file
/// The eigengrasp planner's search space (GraspIt!'s POSE_EIGEN + SPACE_AXIS_ANGLE state): the
/// eigengrasp amplitudes, each over its `Hand::amplitude_range` with jumps of up to a quarter
/// of it (GraspIt!'s [-4, 4] with jumps of 2, which the Barrett and human hands keep; a hand
/// without ranges of its own searches each eigengrasp's reach over the DOF limits, so a 60 mm
/// prismatic stroke is searched over [0, 0.06] and not clamped open by [-4, 4]), then the
/// approach frame's placement relative to the object's centre, translation (tx, ty, tz) and rotation by angle
/// alpha in [0, pi] about the axis (sin theta cos phi, sin theta sin phi, cos theta), theta in
/// [0, pi], phi in [-pi, pi) circular. GraspIt!'s translation range, +-250 mm with jumps of
/// 150 mm, suits objects of a hand's size; here the half-range is the object's maximum radius
/// plus the hand's reach (the farthest link point from the approach frame at the eigengrasp
/// origin), jumps 0.6 of it, so the search covers small and large models alike.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/hand_state.hpp"
#include "graspdb/planner/annealing.hpp"

namespace graspdb {

template <HandModel H>
class SearchSpace {
 public:
  static constexpr int eigen_dim = Hand<H>::eigengrasp_dim;
  static constexpr int dim = eigen_dim + 6;
  using Vector = Eigen::Matrix<double, dim, 1>;
  using Amplitudes = typename Hand<H>::Amplitudes;

  SearchSpace(const Hand<H>& hand, const Object& object)
      : hand_(&hand), center_(object.center()) {
    typename Hand<H>::LinkPoses poses;
    hand.forward_kinematics(hand.joint_values(hand.eigengrasp_origin()), poses);
    const Pose to_approach = hand.approach_frame().inverse(Eigen::Isometry);
    double reach = 0.0;
    for (int k = 0; k < Hand<H>::link_count; ++k) {
      reach = std::max(reach, (to_approach * poses[static_cast<std::size_t>(k)].translation()).norm() +
                                  hand.link_radius(k));
    }
    half_range_ = object.max_radius() + reach;
    for (int e = 0; e < eigen_dim; ++e) {
      const AmplitudeRange& r = hand.amplitude_range(e);
      variables_[static_cast<std::size_t>(e)] = {r.lower, r.upper, 0.25 * (r.upper - r.lower), false};
    }
    for (int t = 0; t < 3; ++t) {
      variables_[static_cast<std::size_t>(eigen_dim + t)] = {-half_range_, half_range_, 0.6 * half_range_, false};
    }
    const double pi = std::numbers::pi;
    variables_[static_cast<std::size_t>(eigen_dim + 3)] = {0.0, pi, pi / 5.0, false};
    variables_[static_cast<std::size_t>(eigen_dim + 4)] = {-pi, pi, pi / 2.0, true};
    variables_[static_cast<std::size_t>(eigen_dim + 5)] = {0.0, pi, pi / 2.0, false};
  }

  /// The variables, amplitudes first, then tx, ty, tz, theta, phi, alpha.
  const std::array<AnnealingVariable, dim>& variables() const noexcept { return variables_; }
  /// The translation half-range (m).
  double half_range() const noexcept { return half_range_; }

  static Amplitudes amplitudes(const Vector& v) noexcept { return v.template head<eigen_dim>(); }

  /// The approach frame placed by `v` in the object frame.
  Pose pose(const Vector& v) const noexcept {
    const double theta = v[eigen_dim + 3], phi = v[eigen_dim + 4], alpha = v[eigen_dim + 5];
    const Vec3 axis(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(alpha, axis).toRotationMatrix();
    p.translation() = center_ + v.template segment<3>(eigen_dim);
    return p;
  }

  /// The hand state of `v`: its pose and the clamped eigengrasp posture.
  HandState<H> state(const Vector& v) const noexcept {
    return HandState<H>::at(*hand_, pose(v), eigengrasp_to_dofs(*hand_, amplitudes(v)));
  }

  /// The search vector of a pose and amplitudes (the inverse of `pose`, angles in range).
  Vector vector_of(const Pose& pose, const Amplitudes& a) const noexcept {
    Vector v;
    v.template head<eigen_dim>() = a;
    v.template segment<3>(eigen_dim) = pose.translation() - center_;
    const Eigen::AngleAxisd aa(pose.linear());
    Vec3 axis = aa.axis();
    double alpha = aa.angle();
    if (alpha > std::numbers::pi) {
      alpha = 2.0 * std::numbers::pi - alpha;
      axis = -axis;
    }
    v[eigen_dim + 3] = std::acos(std::clamp(axis.z(), -1.0, 1.0));
    v[eigen_dim + 4] = std::atan2(axis.y(), axis.x());
    v[eigen_dim + 5] = alpha;
    return v;
  }

 private:
  const Hand<H>* hand_;
  Vec3 center_;
  double half_range_ = 0.0;
  std::array<AnnealingVariable, dim> variables_{};
};

}  // namespace graspdb
