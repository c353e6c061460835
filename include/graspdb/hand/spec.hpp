#pragma once
/// \file
/// The plain data a hand policy is written in: its DOFs, its joints as Denavit-Hartenberg
/// rows, its finger chains and its links. A hand policy (see concepts.hpp) lists these as
/// static tables; `Hand<H>` (hand.hpp) turns them into the precomputed model the algorithms
/// run on. The vocabulary is GraspIt!'s: a DOF is what a motor drives (or what an
/// eigengrasp sets); each joint follows one DOF, `value = ratio * q`, and a revolute joint
/// turns by `theta = value + offset`.

#include <array>
#include <string_view>
#include <vector>

#include "graspdb/collision/shape_set.hpp"
#include "graspdb/core/types.hpp"

namespace graspdb {

/// How a DOF reacts when one of its joints is stopped by a contact (GraspIt!'s DOF types).
enum class DofKind {
  /// The whole DOF stops as soon as any of its joints is stopped.
  rigid,
  /// Closing, stopped joints hold their value and the others keep following the DOF (the
  /// Barrett finger clutch); opening, any stopped joint stops the DOF.
  breakaway,
};

/// One degree of freedom.
struct DofSpec {
  std::string_view name;
  /// Limits on the DOF value (rad for revolute DOFs, m for prismatic ones).
  double lower = 0.0;
  double upper = 0.0;
  /// Autograsp's closing velocity factor: the DOF moves toward `upper` when positive,
  /// `lower` when negative, and not at all when zero (GraspIt!'s defaultVelocity).
  double velocity = 0.0;
  DofKind kind = DofKind::rigid;
};

enum class JointKind { revolute, prismatic };

/// One joint: a DH row `Rz(theta) Tz(d) Tx(a) Rx(alpha)` (metres, radians) after the previous
/// joint of its chain (or the chain's base), with `theta = ratio * q + offset` for a revolute
/// joint and `d = d + ratio * q` for a prismatic one (then `offset` is added to theta as a
/// constant). Limits are on the joint value `ratio * q`. `name` is the joint's name where the
/// hand is described elsewhere (its URDF, a MoveIt configuration): exports name the joint
/// values by it. It comes last, so a row written without it still reads as before.
struct JointSpec {
  int chain = 0;
  int dof = 0;
  double ratio = 1.0;
  double offset = 0.0;
  double d = 0.0;
  double a = 0.0;
  double alpha = 0.0;
  double lower = 0.0;
  double upper = 0.0;
  JointKind kind = JointKind::revolute;
  std::string_view name{};
};

/// `joint` with its `name` set: names a row written positionally, `named(JointSpec{...}, "j")`.
constexpr JointSpec named(JointSpec joint, std::string_view name) noexcept {
  joint.name = name;
  return joint;
}

/// A finger chain: its base in the palm frame, as a translation (m) and a row-major rotation.
struct ChainSpec {
  std::array<double, 3> translation{0.0, 0.0, 0.0};
  std::array<double, 9> rotation{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
};

/// Which of its hand's contact models a link's contacts follow: the hand's `contact_model`
/// (for the shipped hands a point contact with Coulomb friction), or its
/// `soft_contact_model` (a soft finger: the same plus torsional friction about the normal).
enum class LinkContact { point, soft };

/// One rigid body of the hand: the palm (`joint = -1`, `chain = -1`) or the link carried by
/// joint `joint` (an index into the hand's joint table; the link frame is the frame after that
/// joint's DH transform). Its geometry is a set of convex shapes placed in the link frame.
struct LinkSpec {
  std::string_view name;
  int chain = -1;
  int joint = -1;
  std::vector<PlacedShape> shapes;
  LinkContact contact = LinkContact::point;
  /// Friction coefficient of this link against the object.
  double mu = 0.0;
  /// Whether the link is tested against the palm. Links at a finger's root necessarily
  /// touch the palm (their boxes stand for rounded bodies hinged at its edge), so a hand
  /// tests only the links that can fold onto it, as the fingertips do. Links of one chain
  /// are never tested against each other; links of different chains always are.
  bool collides_with_palm = false;
};

/// The rotation matrix of a row-major `ChainSpec::rotation`.
inline Mat3 rotation_from(const std::array<double, 9>& row_major) noexcept {
  Mat3 r;
  r << row_major[0], row_major[1], row_major[2], row_major[3], row_major[4], row_major[5],
      row_major[6], row_major[7], row_major[8];
  return r;
}

}  // namespace graspdb
