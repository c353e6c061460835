#pragma once
/// \file
/// Is the hand, placed by a `HandState`, interpenetrating the object or itself? Contact within
/// the contact threshold is not a collision (a grasp touches its object); overlap is. Tests
/// are ordered cheapest first: each link shape's box against the object's box (a hand clear
/// of the object costs a few box tests), then the mesh query, and for a closed object a
/// containment test of shapes that could lie wholly inside it (the surface queries cannot see
/// those). Self-collision covers the link pairs `Hand::collision_pairs()` lists.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <variant>

#include "graspdb/collision/distance.hpp"
#include "graspdb/collision/inside.hpp"
#include "graspdb/collision/intersect.hpp"
#include "graspdb/collision/shape_pair.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/hand_state.hpp"
#include "graspdb/hand/scratch.hpp"

namespace graspdb {

/// Which collisions a check looks for.
struct CollisionScope {
  /// Only the palm against the object (the database planner's first back-off).
  bool palm_only = false;
  /// Link against link (finger-finger, fingertip-palm) as well as link against object.
  bool self = true;
};

/// A collision found: link `link` against the object (`other == object`) or against link
/// `other`.
struct HandCollision {
  static constexpr int object = -1;
  int link = 0;
  int other = object;
};

/// Computes the link poses of `state` into `scratch.palm_links` and `scratch.world_links`.
template <HandModel H>
void place_links(const Hand<H>& hand, const HandState<H>& state, HandScratch<H>& scratch) noexcept {
  hand.forward_kinematics(state.joints, scratch.palm_links);
  const Pose palm = palm_pose(hand, state);
  for (int k = 0; k < Hand<H>::link_count; ++k) {
    scratch.world_links[static_cast<std::size_t>(k)] = palm * scratch.palm_links[static_cast<std::size_t>(k)];
  }
}

namespace detail {

/// Whether link k, at its pose in `scratch.world_links`, interpenetrates the object.
template <HandModel H>
bool link_hits_object(const Hand<H>& hand, int k, const Object& object,
                      const HandScratch<H>& scratch) noexcept {
  const Aabb object_box = object.tree().bounds();
  const bool closed = object.properties().watertight;
  const auto [first, last] = hand.link_shapes(k);
  for (int s = first; s < last; ++s) {
    const PlacedShape& placed = hand.shapes()[static_cast<std::size_t>(s)];
    const Pose pose = scratch.world_links[static_cast<std::size_t>(k)] * placed.offset;
    const Aabb box = world_bounds(placed.shape, pose);
    if (!box.overlaps(object_box)) continue;
    if (intersects(object.tree(), placed.shape, pose)) return true;
    if (closed && object_box.contains(box.lo) && object_box.contains(box.hi)) {
      const Vec3 center = std::visit([](const auto& shape) { return shape_center(shape); }, placed.shape);
      if (contains(object.tree(), pose * center)) return true;
    }
  }
  return false;
}

/// How much of the true gap the object gaps are guaranteed to be: a lower bound within this
/// factor is far cheaper than the exact distance when a long link lies along a finely
/// tessellated surface. A contact found at a bound of at most the tolerance t is then a true
/// gap of at most t / factor (7e-5 m for the default 5e-5), inside the contact threshold.
inline constexpr double gap_bound_factor = 0.7;

/// A lower bound (m) on the gap between link k at its pose in `scratch.world_links` and the
/// object: at least `gap_bound_factor` times the true gap, or `cap` when the gap is at least
/// `cap`.
template <HandModel H>
double link_object_gap(const Hand<H>& hand, int k, const Object& object,
                       const HandScratch<H>& scratch, double cap) noexcept {
  double gap = cap;
  const auto [first, last] = hand.link_shapes(k);
  for (int s = first; s < last; ++s) {
    const PlacedShape& placed = hand.shapes()[static_cast<std::size_t>(s)];
    const Pose pose = scratch.world_links[static_cast<std::size_t>(k)] * placed.offset;
    gap = std::min(gap, shape_distance_lower_bound(object.tree(), placed.shape, pose,
                                                   cap / gap_bound_factor, gap_bound_factor));
  }
  return gap;
}

/// The gap (m) between links k and m at their poses in `scratch.world_links`, or `cap` when
/// larger (bounding balls first).
template <HandModel H>
double link_pair_gap(const Hand<H>& hand, int k, int m, const HandScratch<H>& scratch,
                     double cap) noexcept {
  const Pose& pk = scratch.world_links[static_cast<std::size_t>(k)];
  const Pose& pm = scratch.world_links[static_cast<std::size_t>(m)];
  const double apart = (pk.translation() - pm.translation()).norm() - hand.link_radius(k) -
                       hand.link_radius(m);
  if (apart >= cap) return cap;
  double gap = cap;
  const auto [fk, lk] = hand.link_shapes(k);
  const auto [fm, lm] = hand.link_shapes(m);
  for (int a = fk; a < lk; ++a) {
    const PlacedShape& sa = hand.shapes()[static_cast<std::size_t>(a)];
    for (int b = fm; b < lm; ++b) {
      const PlacedShape& sb = hand.shapes()[static_cast<std::size_t>(b)];
      gap = std::min(gap, shape_gap(sa.shape, pk * sa.offset, sb.shape, pm * sb.offset, gap));
    }
  }
  return gap;
}

/// Whether links k and m, at their poses in `scratch.world_links`, interpenetrate.
template <HandModel H>
bool links_overlap(const Hand<H>& hand, int k, int m, const HandScratch<H>& scratch) noexcept {
  return link_pair_gap(hand, k, m, scratch, 0.0) < 0.0;
}

}  // namespace detail

/// The first collision of the hand at `state` with `object` (then, if `scope.self`, with
/// itself), or nullopt. Uses and overwrites `scratch`'s link poses. Safe from many threads,
/// each with its own scratch; allocates nothing.
template <HandModel H>
std::optional<HandCollision> first_collision(const Hand<H>& hand, const HandState<H>& state,
                                             const Object& object, HandScratch<H>& scratch,
                                             CollisionScope scope = {}) noexcept {
  place_links(hand, state, scratch);
  const int links = scope.palm_only ? 1 : Hand<H>::link_count;
  for (int k = 0; k < links; ++k) {
    if (detail::link_hits_object(hand, k, object, scratch)) return HandCollision{k, HandCollision::object};
  }
  if (scope.self && !scope.palm_only) {
    for (const auto& [k, m] : hand.collision_pairs()) {
      if (detail::links_overlap(hand, k, m, scratch)) return HandCollision{k, m};
    }
  }
  return std::nullopt;
}

/// Whether any link interpenetrates the object or, unless `scope.self` is false, another link.
template <HandModel H>
bool in_collision(const Hand<H>& hand, const HandState<H>& state, const Object& object,
                  HandScratch<H>& scratch, CollisionScope scope = {}) noexcept {
  return first_collision(hand, state, object, scratch, scope).has_value();
}

}  // namespace graspdb
