#pragma once
/// \file
/// How a URDF hand maps onto graspdb's hand model: a palm and serial finger chains, every
/// movable joint a joint of one chain and every link that carries geometry a rigid body.
///
/// The mapping folds fixed joints away: a link attached by a fixed joint rides on the nearest
/// link above it that a movable joint carries (its *host*), its collision shapes moved into
/// the host's frame, and a movable joint below a fixed one takes the fixed joint's origin into
/// its own. Links fixed to the palm (a base plate, a tool-centre marker) become palm pieces.
/// What is left is one palm with any number of movable joints leaving it, each starting a
/// chain of movable joints, one after the other: a link carrying two movable joints below the
/// palm is refused (graspdb's fingers are serial chains). Host links without geometry keep
/// their joint (it still moves the links after it) but are no body of the hand.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/hand/urdf/urdf_hand.hpp"

namespace graspdb {

/// One rigid body of the mapped hand: a host link and every link folded into it.
struct UrdfBody {
  /// The host link (index into `UrdfHand::links`).
  std::size_t link = 0;
  /// The movable joint that carries it (index into `UrdfHand::joints`); none for the palm.
  std::optional<std::size_t> joint;
  /// Its chain (index into `UrdfHandLayout::chains`); none for the palm.
  std::optional<std::size_t> chain;
  /// Each folded link (the host first) with its pose in the host's frame.
  std::vector<std::size_t> links;
  std::vector<Pose> link_poses;

  /// Whether any of its links has a collision shape.
  bool has_geometry(const UrdfHand& hand) const {
    for (const std::size_t l : links) {
      if (!hand.links[l].collisions.empty()) return true;
    }
    return false;
  }
};

/// A URDF hand as a palm and serial chains.
struct UrdfHandLayout {
  /// `bodies[0]` is the palm; every other body follows the body its joint hangs from.
  std::vector<UrdfBody> bodies;
  /// Per chain, its movable joints from the palm outward.
  std::vector<std::vector<std::size_t>> chains;
  /// Per movable joint, its origin in the frame of the body it hangs from (the URDF origin
  /// with the fixed joints above it, up to that body, folded in); identity for fixed joints.
  std::vector<Pose> joint_origins;
  /// Per link, the body it belongs to (index into `bodies`).
  std::vector<std::size_t> body_of_link;
};

namespace detail {

inline std::optional<std::size_t> urdf_link_index(const UrdfHand& hand, const std::string& name) {
  for (std::size_t l = 0; l < hand.links.size(); ++l) {
    if (hand.links[l].name == name) return l;
  }
  return std::nullopt;
}

/// The joint whose child is link `l` (links[0], the root, has none).
inline const UrdfJoint& urdf_parent_joint(const UrdfHand& hand, std::size_t l) { return hand.joints[l - 1]; }

}  // namespace detail

/// Maps `hand` onto a palm (the link named `palm_link`, the root when empty) and chains.
/// Throws `Error` naming `hand.source` and the element when the palm is unknown or moved by a
/// joint, when a link below the palm carries more than one movable joint, when a chain has no
/// body with geometry, and when the palm has none of its own or no chain leaves it.
inline UrdfHandLayout layout_urdf_hand(const UrdfHand& hand, const std::string& palm_link = "") {
  const std::size_t link_count = hand.links.size();
  std::size_t palm = 0;
  if (!palm_link.empty()) {
    const std::optional<std::size_t> found = detail::urdf_link_index(hand, palm_link);
    if (!found) throw Error(hand.source, "palm link '" + palm_link + "'", "no such link");
    palm = *found;
  }
  // The palm is rigid with the root: every joint above it must be fixed.
  for (std::size_t at = palm; at != 0;) {
    const UrdfJoint& joint = detail::urdf_parent_joint(hand, at);
    if (is_movable(joint.kind)) {
      throw Error(hand.source, "palm link '" + hand.links[palm].name + "'",
                  std::string("is moved by ") + urdf_joint_kind_name(joint.kind) + " joint '" +
                      joint.name + "': the palm must be the root link or fixed to it");
    }
    at = joint.parent;
  }

  UrdfHandLayout layout;
  layout.joint_origins.assign(hand.joints.size(), Pose::Identity());
  layout.body_of_link.assign(link_count, 0);
  // Each link's pose in its host's frame, and its host; links come after their parents.
  std::vector<Pose> in_host(link_count, Pose::Identity());
  std::vector<std::size_t> host(link_count, 0);
  std::vector<std::size_t> body_of_host(link_count, 0);
  std::vector<std::size_t> movable_children(link_count, 0);
  layout.bodies.push_back(UrdfBody{0, std::nullopt, std::nullopt, {}, {}});
  // Links above the palm (rigid with it): their pose in the palm's frame.
  Pose root_in_palm = Pose::Identity();
  for (std::size_t at = palm; at != 0;) {
    const UrdfJoint& joint = detail::urdf_parent_joint(hand, at);
    root_in_palm = root_in_palm * joint.origin.inverse();
    at = joint.parent;
  }
  in_host[0] = root_in_palm;
  layout.bodies[0].link = palm;
  for (std::size_t l = 0; l < link_count; ++l) {
    if (l > 0) {
      const UrdfJoint& joint = detail::urdf_parent_joint(hand, l);
      const std::size_t parent = joint.parent;
      if (is_movable(joint.kind)) {
        const std::size_t parent_body = body_of_host[host[parent]];
        if (layout.bodies[parent_body].joint && ++movable_children[host[parent]] > 1) {
          throw Error(hand.source, "link '" + hand.links[host[parent]].name + "'",
                      "carries more than one movable joint (joint '" + joint.name +
                          "' is another): graspdb's fingers are serial chains from the palm");
        }
        layout.joint_origins[l - 1] = in_host[parent] * joint.origin;
        UrdfBody body{l, l - 1, std::nullopt, {}, {}};
        if (const auto chain = layout.bodies[parent_body].chain) {
          body.chain = chain;
          layout.chains[*chain].push_back(l - 1);
        } else {
          body.chain = layout.chains.size();
          layout.chains.push_back({l - 1});
        }
        host[l] = l;
        in_host[l] = Pose::Identity();
        body_of_host[l] = layout.bodies.size();
        layout.bodies.push_back(std::move(body));
      } else {
        host[l] = host[parent];
        in_host[l] = in_host[parent] * joint.origin;
      }
    }
    const std::size_t b = body_of_host[host[l]];
    layout.body_of_link[l] = b;
    layout.bodies[b].links.push_back(l);
    layout.bodies[b].link_poses.push_back(in_host[l]);
  }
  if (!layout.bodies[0].has_geometry(hand)) {
    throw Error(hand.source, "palm link '" + hand.links[palm].name + "'",
                "has no collision geometry (nor has any link fixed to it)");
  }
  if (layout.chains.empty()) {
    throw Error(hand.source, "palm link '" + hand.links[palm].name + "'", "no movable joint leaves it");
  }
  for (std::size_t c = 0; c < layout.chains.size(); ++c) {
    bool has_body = false;
    for (const UrdfBody& body : layout.bodies) has_body |= body.chain == c && body.has_geometry(hand);
    if (!has_body) {
      throw Error(hand.source, "joint '" + hand.joints[layout.chains[c].front()].name + "'",
                  "no link after it has collision geometry: a finger needs a body");
    }
  }
  return layout;
}

}  // namespace graspdb
