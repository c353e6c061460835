#pragma once
/// \file
/// What a URDF does not say about a hand and a grasp planner needs: the settings of
/// `graspdb hand-policy`'s `HAND.json`. Every field is optional; a missing one takes the
/// default derived from the hand's geometry (`hand_policy_source`, hand_policy_source.hpp):
///
/// - `palm_link`: the root link;
/// - `approach`: from the palm's centre toward the centroid of the fingertips with every DOF
///   at its closing limit (where the fingers meet);
/// - `friction`: 1.0, GraspIt!'s rubber against the object;
/// - `contact`: point contacts with friction (`point`), 8 cone edges;
/// - `contact_links`: every link;
/// - `eigengrasps`: `default_eigengrasps` of the DOFs (hand/default_eigengrasps.hpp);
/// - `closing`: per DOF, toward the limit at which its fingertips come nearer the palm's
///   centre, 0 for a DOF whose motion mostly swings them about it (a spread).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "graspdb/core/types.hpp"

namespace graspdb {

/// The contact model of a generated hand's links.
enum class ContactKind {
  /// Point contact with Coulomb friction (`PointWithFriction<edges>`).
  point,
  /// Soft finger: the point contact plus torsional friction (`SoftFinger<edges>`).
  soft,
};

/// An eigengrasp set given by the user: `vectors` (each one entry per DOF, in DOF order) and
/// their `origin` (one value per DOF: rad, or m for prismatic DOFs).
struct EigengraspTable {
  std::vector<std::vector<double>> vectors;
  std::vector<double> origin;
};

/// `HAND.json`: every field optional (see the file comment for the defaults).
struct HandPolicyConfig {
  /// The link that is the palm (the hand's base frame).
  std::optional<std::string> palm_link;
  /// The approach direction in the palm frame (any non-zero length).
  std::optional<Vec3> approach;
  /// The friction coefficient of every link against the object.
  std::optional<double> friction;
  ContactKind contact = ContactKind::point;
  /// Friction cone edges of the contact model (3 to 64).
  int edges = 8;
  /// The links whose contacts count in a grasp (by URDF link name); the others still collide.
  std::optional<std::vector<std::string>> contact_links;
  std::optional<EigengraspTable> eigengrasps;
  /// Autograsp's velocity factor per DOF, by the DOF's (independent joint's) name: > 0 closes
  /// toward the upper limit, < 0 toward the lower, 0 not at all (DofSpec::velocity).
  std::map<std::string, double> closing;
};

}  // namespace graspdb
