#pragma once
/// \file
/// The hand's motions around an object, the steps of both planners and of the database
/// planner's static test (GraspIt!'s `Hand::approachToContact`, the database planner's
/// back-off, `snapChainToContacts`): approach along the approach direction until
/// contact, back off against it until free, open the fingers until free. Each is a free
/// function over a const hand and object and a reusable scratch, safe from many threads.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include "graspdb/collision/advance.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/hand/collision.hpp"

namespace graspdb {

/// Tolerances of the hand motions.
struct HandMotionOptions {
  /// Contact is reached with every gap in (0, tolerance] (m): GraspIt!'s 0.5 x its 0.1 mm
  /// contact threshold. Free positions found by back-off or opening are within this much
  /// motion of a colliding one.
  double tolerance = 5e-5;
  /// Back-off probes every `step` metres (GraspIt!'s database planner: 10 mm) before
  /// bisecting to the tolerance; opening probes in eighths of each DOF's range.
  double step = 0.01;
};

/// Where `approach_until_contact` ended.
template <HandModel H>
struct ApproachResult {
  HandState<H> state;
  /// Distance travelled along the approach direction (m).
  double distance = 0.0;
  /// A link came within the tolerance of the object (else the full distance was free).
  bool contact = false;
  /// The link that touched (when `contact`).
  int link = -1;
  /// The hand already interpenetrated the object at the start; it was not moved.
  bool started_in_collision = false;
};

/// Where `back_off_until_free` or `open_until_free` ended.
template <HandModel H>
struct FreeResult {
  HandState<H> state;
  /// The hand (or the part tested) is collision-free at `state`.
  bool free = false;
  /// Distance backed off (m); 0 for opening.
  double distance = 0.0;
};

namespace detail {

inline void check_hand_motion(const HandMotionOptions& options, double distance, const char* what) {
  if (!(std::isfinite(options.tolerance) && options.tolerance > 0.0)) {
    throw Error(what, "tolerance", "must be positive and finite");
  }
  if (!(std::isfinite(options.step) && options.step > 0.0)) {
    throw Error(what, "step", "must be positive and finite");
  }
  if (!(std::isfinite(distance) && distance >= 0.0)) {
    throw Error(what, "distance", "must be finite and non-negative, got " + std::to_string(distance));
  }
}

/// Where a motion of the hand's links stopped: the parameter reached, and the link that
/// touched and what it touched (`object` or another link).
struct LinkAdvance {
  static constexpr int none = -2;
  static constexpr int object = -1;
  double s = 0.0;
  /// The link that touched, or `none` when the motion reached its end free.
  int link = none;
  int other = object;
  bool contact() const noexcept { return link != none; }
};

/// Advances the hand's links by `place(s)` (which must set `scratch.world_links` for
/// parameter s) from 0 toward `s_end`, link k's points moving at most `speed[k]` per unit s
/// (0: k does not move), until a moving link comes within `tolerance` of the object or, with
/// `self`, a tested link pair with a moving link comes within `tolerance` of itself
/// (collision/advance.hpp; the object gaps are `link_object_gap`'s lower bounds). Leaves
/// `scratch.world_links` at the result.
template <HandModel H, class Place>
LinkAdvance advance_links(const Hand<H>& hand, const Object& object, HandScratch<H>& scratch,
                          Place&& place, const std::array<double, Hand<H>::link_count>& speed,
                          double s_end, double tolerance, bool self) {
  constexpr std::size_t links = Hand<H>::link_count;
  const auto pairs = hand.collision_pairs();
  scratch.advance_speed.resize(links + pairs.size());
  for (std::size_t k = 0; k < links; ++k) scratch.advance_speed[k] = speed[k];
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto [a, b] = pairs[p];
    scratch.advance_speed[links + p] =
        self ? speed[static_cast<std::size_t>(a)] + speed[static_cast<std::size_t>(b)] : 0.0;
  }
  const auto gap = [&](std::size_t i, double cap) {
    if (i < links) return link_object_gap(hand, static_cast<int>(i), object, scratch, cap);
    const auto [a, b] = pairs[i - links];
    return link_pair_gap(hand, a, b, scratch, cap);
  };
  const AdvanceResult r = advance_to_contact(std::span<const double>(scratch.advance_speed), s_end,
                                             tolerance, place, gap, scratch.advance);
  if (!r.contact()) return {r.s, LinkAdvance::none, LinkAdvance::object};
  if (r.item < links) return {r.s, static_cast<int>(r.item), LinkAdvance::object};
  const auto [a, b] = pairs[r.item - links];
  const int mover = speed[static_cast<std::size_t>(b)] > 0.0 ? b : a;
  return {r.s, mover, mover == a ? b : a};
}

template <HandModel H>
HandState<H> translated(const HandState<H>& state, const Vec3& offset) noexcept {
  HandState<H> moved = state;
  moved.pose.translation() += offset;
  return moved;
}

}  // namespace detail

/// Moves the hand along its approach direction by up to `distance` metres until a link comes
/// within `options.tolerance` of the object (GraspIt!'s `approachToContact`). A hand that
/// starts interpenetrating the object stays where it is (`started_in_collision`).
template <HandModel H>
ApproachResult<H> approach_until_contact(const Hand<H>& hand, const HandState<H>& state,
                                         const Object& object, double distance,
                                         HandScratch<H>& scratch,
                                         const HandMotionOptions& options = {}) {
  detail::check_hand_motion(options, distance, "approach_until_contact");
  ApproachResult<H> result;
  result.state = state;
  if (first_collision(hand, state, object, scratch, {false, false})) {
    result.started_in_collision = true;
    result.contact = true;
    return result;
  }
  const typename Hand<H>::LinkPoses start = scratch.world_links;
  const Vec3 direction = state.pose.linear().col(2);
  std::array<double, Hand<H>::link_count> speed;
  speed.fill(1.0);
  const auto place = [&](double s) {
    for (std::size_t k = 0; k < start.size(); ++k) {
      scratch.world_links[k] = start[k];
      scratch.world_links[k].translation() += s * direction;
    }
  };
  const detail::LinkAdvance r =
      detail::advance_links(hand, object, scratch, place, speed, distance, options.tolerance, false);
  result.distance = r.s;
  result.contact = r.contact();
  result.link = r.contact() ? r.link : -1;
  result.state = detail::translated(state, r.s * direction);
  return result;
}

/// Moves the hand back against its approach direction, by steps of `options.step` and then
/// bisection, to the nearest position at most `distance` metres back where it is free of the
/// object (only the palm when `scope.palm_only`; self-collisions are not tested, a rigid
/// motion cannot change them). Not free when even `distance` back collides.
template <HandModel H>
FreeResult<H> back_off_until_free(const Hand<H>& hand, const HandState<H>& state,
                                  const Object& object, double distance, HandScratch<H>& scratch,
                                  CollisionScope scope = {}, const HandMotionOptions& options = {}) {
  detail::check_hand_motion(options, distance, "back_off_until_free");
  scope.self = false;
  const Vec3 back = -state.pose.linear().col(2);
  const auto collides = [&](double d) {
    return in_collision(hand, detail::translated(state, d * back), object, scratch, scope);
  };
  FreeResult<H> result;
  if (!collides(0.0)) {
    result.state = state;
    result.free = true;
    return result;
  }
  double hit = 0.0, free = -1.0;
  for (double d = std::min(options.step, distance);; d = std::min(d + options.step, distance)) {
    if (!collides(d)) {
      free = d;
      break;
    }
    hit = d;
    if (d >= distance) break;
  }
  if (free < 0.0) {
    result.state = detail::translated(state, distance * back);
    result.distance = distance;
    return result;
  }
  while (free - hit > options.tolerance) {
    const double mid = 0.5 * (hit + free);
    (collides(mid) ? hit : free) = mid;
  }
  result.state = detail::translated(state, free * back);
  result.free = true;
  result.distance = free;
  return result;
}

/// Opens every finger chain that interpenetrates the object, moving the DOFs that close it
/// (non-zero velocity) back toward their open limits, just far enough to come free (to within
/// `options.tolerance` of motion; GraspIt!'s `snapChainToContacts`). Joints held by a
/// breakaway clutch re-engage once their DOF opens past them. Other chains are left as they
/// are. `free` tells whether every chain came free of the object.
template <HandModel H>
FreeResult<H> open_until_free(const Hand<H>& hand, const HandState<H>& state,
                              const Object& object, HandScratch<H>& scratch,
                              const HandMotionOptions& options = {}) {
  detail::check_hand_motion(options, 0.0, "open_until_free");
  using Dofs = typename Hand<H>::Dofs;
  FreeResult<H> result;
  result.state = state;
  result.free = true;
  for (int c = 0; c < Hand<H>::chain_count; ++c) {
    const HandState<H> base = result.state;
    const auto [first, last] = hand.chain_joints(c);
    Dofs opening = Dofs::Zero();  // signed open range of each DOF driving this chain
    for (int j = first; j < last; ++j) {
      if (!hand.follows_dof(j)) continue;
      const int d = hand.joint(j).dof;
      const double v = hand.velocity()[d];
      if (v > 0.0) opening[d] = hand.lower()[d] - base.dofs[d];
      if (v < 0.0) opening[d] = hand.upper()[d] - base.dofs[d];
    }
    if (opening.isZero(0.0)) continue;
    const auto at = [&](double t) {
      HandState<H> s = base;
      s.dofs = base.dofs + t * opening;
      for (int j = 0; j < Hand<H>::joint_count; ++j) {
        const JointSpec& spec = hand.joint(j);
        if (!hand.follows_dof(j) || opening[spec.dof] == 0.0) continue;
        const double follow = spec.ratio * s.dofs[spec.dof];
        const bool shrinking = spec.ratio * opening[spec.dof] < 0.0;
        s.joints[j] = shrinking ? std::min(base.joints[j], follow) : std::max(base.joints[j], follow);
      }
      return s;
    };
    const auto chain_collides = [&](double t) {
      place_links(hand, at(t), scratch);
      for (int k = 1; k < Hand<H>::link_count; ++k) {
        if (hand.link(k).chain == c && detail::link_hits_object(hand, k, object, scratch)) return true;
      }
      return false;
    };
    if (!chain_collides(0.0)) continue;
    double hit = 0.0, free = -1.0;
    for (int probe = 1; probe <= 8; ++probe) {
      if (!chain_collides(probe / 8.0)) {
        free = probe / 8.0;
        break;
      }
      hit = probe / 8.0;
    }
    if (free < 0.0) {
      result.state = at(1.0);
      result.free = false;
      continue;
    }
    // Bisect until the chain's points move less than the tolerance across the interval.
    double reach = 0.0;
    for (int k = 1; k < Hand<H>::link_count; ++k) {
      double motion = 0.0;
      for (int j = first; j < last; ++j) {
        if (hand.follows_dof(j)) motion += std::abs(hand.joint(j).ratio * opening[hand.joint(j).dof]) * hand.reach(j, k);
      }
      reach = std::max(reach, motion);
    }
    while ((free - hit) * reach > options.tolerance && free - hit > 1e-12) {
      const double mid = 0.5 * (hit + free);
      (chain_collides(mid) ? hit : free) = mid;
    }
    result.state = at(free);
  }
  return result;
}

}  // namespace graspdb
