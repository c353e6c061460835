#pragma once
/// \file
/// `autograsp`: close the hand until every finger is stopped (GraspIt!'s `Hand::autoGrasp`,
/// static mode, in `src/robot.cpp`). Every DOF with a non-zero velocity factor closes
/// toward its limit at a rate proportional to that factor; a link that touches the object
/// (or another link) stops every joint from its chain's base up to it. A rigid DOF stops with
/// any of its joints; a breakaway DOF (the Barrett fingers) keeps driving its free joints, so
/// a finger whose proximal link is blocked curls its distal link on. The closing ends when no
/// DOF can move (each is stopped or at its limit).
///
/// GraspIt! closes in fixed steps of 0.01 rad with a collision check per step and bisection
/// back to contact: hundreds of checks per closure. Here the closing is followed exactly as a
/// motion: between events (a link touching, a DOF reaching its limit) every joint moves at a
/// constant rate, so each link's points move at most sum_j |rate_j| reach(j, k) per unit
/// time, and conservative advancement (collision/advance.hpp) finds the first contact directly.
/// `graspdb/testing/autograsp_stepped.hpp` keeps GraspIt!'s fixed-step closure as the
/// reference the tests (and the hand battery, `graspdb/testing/hand_battery.hpp`) compare
/// against.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/grasp_contacts.hpp"
#include "graspdb/hand/hand_state.hpp"
#include "graspdb/hand/motion.hpp"

namespace graspdb {

/// Settings of the closing.
struct AutograspOptions {
  /// Links stop with every gap in (0, tolerance] (m).
  double tolerance = 5e-5;
  /// Contact search at the end (threshold and merging, m).
  ContactSearchOptions contacts;
  /// Stop links on link-link contact (finger on finger, fingertip on palm).
  bool self_collision = true;
  /// Closing rate multiplier (GraspIt!'s speedFactor); only the sign matters here: negative
  /// opens the hand instead (toward the other limits).
  double direction = 1.0;
};

/// The closed hand and its contacts.
template <HandModel H>
struct AutograspResult {
  HandState<H> state;
  /// The contacts with the object at the final posture, valid until `scratch` is next used
  /// (they live in `scratch.contacts`).
  std::span<const Contact> contacts;
  /// Events handled (contacts and limits), a measure of the work done.
  int events = 0;
};

namespace detail {

/// Stops every joint from link k's chain base up to link k's joint.
template <HandModel H>
void stop_chain_to(const Hand<H>& hand, int k, std::array<bool, Hand<H>::joint_count>& stopped) noexcept {
  if (k <= 0) return;
  const auto [first, last] = hand.chain_joints(hand.link(k).chain);
  for (int j = first; j <= hand.link(k).joint && j < last; ++j) stopped[static_cast<std::size_t>(j)] = true;
}

}  // namespace detail

/// Closes the hand from `state` on `object` (see the file comment). The start should be
/// collision-free; links already within the tolerance of the object stop at once.
template <HandModel H>
AutograspResult<H> autograsp(const Hand<H>& hand, const HandState<H>& state, const Object& object,
                             HandScratch<H>& scratch, const AutograspOptions& options = {}) {
  detail::check_hand_motion({options.tolerance, 1.0}, 0.0, "autograsp");
  constexpr int dofs = Hand<H>::dof;
  constexpr int joints = Hand<H>::joint_count;
  constexpr int links = Hand<H>::link_count;
  using Dofs = typename Hand<H>::Dofs;
  using JointValues = typename Hand<H>::JointValues;

  Dofs q = state.dofs;
  JointValues v = state.joints;
  std::array<bool, joints> stopped{};
  std::array<bool, dofs> moving{};
  Dofs rate = Dofs::Zero();
  const double sign = options.direction < 0.0 ? -1.0 : 1.0;
  for (int d = 0; d < dofs; ++d) {
    rate[d] = sign * hand.velocity()[d];
    const double target = rate[d] > 0.0 ? hand.upper()[d] : hand.lower()[d];
    moving[static_cast<std::size_t>(d)] = rate[d] != 0.0 && q[d] != target;
  }
  // Joints held by a breakaway clutch at the start stay held while closing.
  for (int j = 0; j < joints; ++j) {
    const JointSpec& s = hand.joint(j);
    if (hand.follows_dof(j) && std::abs(v[j] - s.ratio * q[s.dof]) > 1e-12) stopped[static_cast<std::size_t>(j)] = true;
  }
  const Pose palm = palm_pose(hand, state);
  typename Hand<H>::LinkPoses local;
  JointValues v_rate;
  const auto place = [&](double s) {
    hand.forward_kinematics(v + s * v_rate, local);
    for (int k = 0; k < links; ++k) {
      scratch.world_links[static_cast<std::size_t>(k)] = palm * local[static_cast<std::size_t>(k)];
    }
  };

  AutograspResult<H> result;
  constexpr int max_events = 4 * (joints + links) + 16;
  for (; result.events < max_events; ++result.events) {
    // Which DOFs move, and every joint's rate.
    for (int d = 0; d < dofs; ++d) {
      if (!moving[static_cast<std::size_t>(d)]) continue;
      bool any_free = false, any_stopped = false;
      for (int j = 0; j < joints; ++j) {
        if (hand.joint(j).dof != d) continue;
        (stopped[static_cast<std::size_t>(j)] ? any_stopped : any_free) = true;
      }
      const bool rigid = hand.dof_spec(d).kind == DofKind::rigid;
      if (!any_free || (rigid && any_stopped)) moving[static_cast<std::size_t>(d)] = false;
    }
    for (int j = 0; j < joints; ++j) {
      const JointSpec& s = hand.joint(j);
      v_rate[j] = hand.follows_dof(j) && moving[static_cast<std::size_t>(s.dof)] &&
                          !stopped[static_cast<std::size_t>(j)]
                      ? s.ratio * rate[s.dof]
                      : 0.0;
    }
    std::array<double, links> speed{};
    bool any = false;
    for (int k = 1; k < links; ++k) {
      double sp = 0.0;
      for (int j = 0; j < joints; ++j) sp += std::abs(v_rate[j]) * hand.reach(j, k);
      speed[static_cast<std::size_t>(k)] = sp;
      any = any || sp > 0.0;
    }
    if (!any) break;
    // The next DOF limit.
    double s_end = std::numeric_limits<double>::infinity();
    for (int d = 0; d < dofs; ++d) {
      if (!moving[static_cast<std::size_t>(d)]) continue;
      const double target = rate[d] > 0.0 ? hand.upper()[d] : hand.lower()[d];
      s_end = std::min(s_end, std::max(0.0, (target - q[d]) / rate[d]));
    }
    const detail::LinkAdvance r = detail::advance_links(
        hand, object, scratch, place, speed, s_end, options.tolerance, options.self_collision);
    for (int d = 0; d < dofs; ++d) {
      if (moving[static_cast<std::size_t>(d)]) q[d] += r.s * rate[d];
    }
    v += r.s * v_rate;
    if (r.contact()) {
      detail::stop_chain_to(hand, r.link, stopped);
      if (r.other >= 0) detail::stop_chain_to(hand, r.other, stopped);
      continue;
    }
    for (int d = 0; d < dofs; ++d) {
      if (!moving[static_cast<std::size_t>(d)]) continue;
      const double target = rate[d] > 0.0 ? hand.upper()[d] : hand.lower()[d];
      if ((target - q[d]) / rate[d] <= 1e-12) {
        q[d] = target;
        moving[static_cast<std::size_t>(d)] = false;
      }
    }
  }
  result.state.pose = state.pose;
  result.state.dofs = q;
  result.state.joints = v;
  // Joints that followed their DOF take its exact value (no drift from the summed steps).
  for (int j = 0; j < joints; ++j) {
    const JointSpec& s = hand.joint(j);
    if (!hand.follows_dof(j)) continue;
    if (!stopped[static_cast<std::size_t>(j)] || std::abs(v[j] - s.ratio * q[s.dof]) < 1e-12) {
      result.state.joints[j] = s.ratio * q[s.dof];
    }
  }
  place_links(hand, result.state, scratch);
  find_grasp_contacts(hand, object, scratch, options.contacts);
  result.contacts = scratch.contacts;
  return result;
}

}  // namespace graspdb
