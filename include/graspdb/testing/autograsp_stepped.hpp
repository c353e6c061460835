#pragma once
/// \file
/// GraspIt!'s autograsp as GraspIt! runs it: the DOFs step by velocity x 0.01 rad at most 500
/// times; a step whose moved links collide is bisected back until the links are within the
/// tolerance of contact; after every step each moving link within the contact threshold
/// stops the joints from its chain base up to it (`Hand::autoGrasp` in GraspIt!'s
/// `src/robot.cpp`). It costs a collision check per step and a dozen per contact, so
/// `autograsp` (graspdb/hand/autograsp.hpp) is the one to use; this one is the reference it is
/// tested against (the hand battery, hand_battery.hpp, compares the two on every hand), with
/// the same stopping rules and result type.

#include <array>
#include <cmath>
#include <cstddef>

#include "graspdb/hand/autograsp.hpp"

namespace graspdb {

/// GraspIt!'s fixed-step closing constants.
struct SteppedAutograspOptions {
  /// DOF step per iteration, times the DOF's velocity factor (rad): AUTO_GRASP_TIME_STEP.
  double step = 0.01;
  /// Iteration cap (GraspIt!'s failsafe).
  int max_iterations = 500;
  /// Bisection stops when the moving links' points move less than this (m).
  double tolerance = 5e-5;
  /// A link within this gap of the object (or a tested link) is in contact (m).
  double threshold = 1e-4;
  ContactSearchOptions contacts;
  bool self_collision = true;
};

/// Closes the hand in GraspIt!'s fixed steps; `events` counts the iterations.
template <HandModel H>
AutograspResult<H> autograsp_stepped(const Hand<H>& hand, const HandState<H>& state,
                                     const Object& object, HandScratch<H>& scratch,
                                     const SteppedAutograspOptions& options = {}) {
  constexpr int dofs = Hand<H>::dof;
  constexpr int joints = Hand<H>::joint_count;
  constexpr int links = Hand<H>::link_count;
  using Dofs = typename Hand<H>::Dofs;
  HandState<H> current = state;
  std::array<bool, joints> stopped{};
  std::array<bool, dofs> moving{};
  for (int d = 0; d < dofs; ++d) {
    moving[static_cast<std::size_t>(d)] = hand.velocity()[d] != 0.0 &&
                                          current.dofs[d] != (hand.velocity()[d] > 0.0 ? hand.upper()[d] : hand.lower()[d]);
  }
  const auto moves_link = [&](const std::array<bool, joints>& active, int k) {
    for (int j = 0; j < joints; ++j) {
      if (active[static_cast<std::size_t>(j)] && hand.moves(j, k)) return true;
    }
    return false;
  };
  const auto collides = [&](const HandState<H>& s, const std::array<bool, joints>& active) {
    place_links(hand, s, scratch);
    for (int k = 1; k < links; ++k) {
      if (moves_link(active, k) && detail::link_hits_object(hand, k, object, scratch)) return true;
    }
    if (options.self_collision) {
      for (const auto& [k, m] : hand.collision_pairs()) {
        if ((moves_link(active, k) || moves_link(active, m)) && detail::links_overlap(hand, k, m, scratch)) {
          return true;
        }
      }
    }
    return false;
  };
  AutograspResult<H> result;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    std::array<bool, joints> active{};
    bool any = false;
    for (int d = 0; d < dofs; ++d) {
      if (!moving[static_cast<std::size_t>(d)]) continue;
      bool any_free = false, any_stopped = false;
      for (int j = 0; j < joints; ++j) {
        if (hand.joint(j).dof == d) (stopped[static_cast<std::size_t>(j)] ? any_stopped : any_free) = true;
      }
      if (!any_free || (hand.dof_spec(d).kind == DofKind::rigid && any_stopped)) {
        moving[static_cast<std::size_t>(d)] = false;
        continue;
      }
      for (int j = 0; j < joints; ++j) {
        if (hand.joint(j).dof == d && !stopped[static_cast<std::size_t>(j)]) active[static_cast<std::size_t>(j)] = any = true;
      }
    }
    if (!any) break;
    result.events = iteration + 1;
    Dofs dq = Dofs::Zero();
    for (int d = 0; d < dofs; ++d) {
      if (!moving[static_cast<std::size_t>(d)]) continue;
      const double v = hand.velocity()[d];
      const double target = v > 0.0 ? hand.upper()[d] : hand.lower()[d];
      dq[d] = v > 0.0 ? std::min(v * options.step, target - current.dofs[d])
                      : std::max(v * options.step, target - current.dofs[d]);
    }
    const auto at = [&](double t) {
      HandState<H> s = current;
      s.dofs = current.dofs + t * dq;
      for (int j = 0; j < joints; ++j) {
        if (active[static_cast<std::size_t>(j)]) s.joints[j] = current.joints[j] + t * hand.joint(j).ratio * dq[hand.joint(j).dof];
      }
      return s;
    };
    double motion = 0.0;  // bound on any moving point's travel over the whole step
    for (int k = 1; k < links; ++k) {
      double m = 0.0;
      for (int j = 0; j < joints; ++j) {
        if (active[static_cast<std::size_t>(j)]) m += std::abs(hand.joint(j).ratio * dq[hand.joint(j).dof]) * hand.reach(j, k);
      }
      motion = std::max(motion, m);
    }
    double free = 1.0;
    if (collides(at(1.0), active)) {
      double lo = 0.0, hi = 1.0;
      while ((hi - lo) * motion > options.tolerance) {
        const double mid = 0.5 * (lo + hi);
        (collides(at(mid), active) ? hi : lo) = mid;
      }
      free = lo;
    }
    current = at(free);
    for (int d = 0; d < dofs; ++d) {
      const double v = hand.velocity()[d];
      const double target = v > 0.0 ? hand.upper()[d] : hand.lower()[d];
      if (moving[static_cast<std::size_t>(d)] && std::abs(target - current.dofs[d]) <= 1e-12) {
        current.dofs[d] = target;
        moving[static_cast<std::size_t>(d)] = false;
      }
    }
    // Contacts stop their chains.
    place_links(hand, current, scratch);
    for (int k = 1; k < links; ++k) {
      if (!moves_link(active, k)) continue;
      if (detail::link_object_gap(hand, k, object, scratch, 2.0 * options.threshold) <= options.threshold) {
        detail::stop_chain_to(hand, k, stopped);
      }
    }
    if (options.self_collision) {
      for (const auto& [k, m] : hand.collision_pairs()) {
        if (!(moves_link(active, k) || moves_link(active, m))) continue;
        if (detail::link_pair_gap(hand, k, m, scratch, 2.0 * options.threshold) <= options.threshold) {
          if (moves_link(active, k)) detail::stop_chain_to(hand, k, stopped);
          if (moves_link(active, m)) detail::stop_chain_to(hand, m, stopped);
        }
      }
    }
  }
  result.state = current;
  place_links(hand, current, scratch);
  find_grasp_contacts(hand, object, scratch, options.contacts);
  result.contacts = scratch.contacts;
  return result;
}

}  // namespace graspdb
