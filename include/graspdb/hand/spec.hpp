#pragma once
/// \file
/// The plain data a hand policy is written in: its DOFs, its joints (as Denavit-Hartenberg
/// rows or as URDF-like origin + axis rows), its finger chains and its links. A hand policy
/// (see concepts.hpp) lists these as static tables; `Hand<H>` (hand.hpp) turns them into the
/// precomputed model the algorithms run on. The vocabulary is GraspIt!'s: a DOF is what a
/// motor drives (or what an eigengrasp sets); each moving joint follows one DOF,
/// `value = ratio * q`, a revolute joint turns by `theta = value + offset` and a prismatic
/// one slides by `value`; a fixed joint follows no DOF.

#include <array>
#include <string_view>
#include <vector>

#include "graspdb/collision/shape_set.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/hand/placement.hpp"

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
  /// `lower` when negative, and not at all when zero (GraspIt!'s defaultVelocity). Its size is
  /// a rate in the DOF's own units: GraspIt!'s fixed-step closure moves the DOF by 0.01 x
  /// velocity a step, so a prismatic DOF (metres) takes a factor near 0.1 for 1 mm steps.
  double velocity = 0.0;
  DofKind kind = DofKind::rigid;
};

/// The amplitudes an eigengrasp is searched over, `lower <= 0 <= upper` (amplitude 0 is the
/// eigengrasp origin). A hand policy may name its own per eigengrasp (GraspIt!'s `<Limits>` in
/// an eigengrasp file); otherwise `Hand` derives them from the DOF limits (eigengrasp_reach.hpp).
struct AmplitudeRange {
  double lower = 0.0;
  double upper = 0.0;
};

/// How a joint moves: turning about its axis, sliding along it, or not at all (a URDF fixed
/// joint, kept so that a URDF's links stay as written).
enum class JointKind { revolute, prismatic, fixed };

/// One joint, after the previous joint of its chain (or the chain's base). Its transform is
///
///     T(value) = O * M(value) * Tz(d) Tx(a) Rx(alpha)
///
/// with O the joint frame `origin` in the frame before it, and M the motion about the unit
/// `axis` (given in the joint frame O): a turn by `value + offset` for a revolute joint; a
/// slide by `value` along the axis after a constant turn by `offset` for a prismatic one;
/// the constant turn by `offset` for a fixed one. The frame after the joint is its link's.
///
/// Two ways to write it, which may be mixed in one table:
/// - a DH row `Rz(theta) Tz(d) Tx(a) Rx(alpha)` (metres, radians), the origin left at the
///   identity and the axis at z: `JointSpec{chain, dof, ratio, offset, d, a, alpha, lower,
///   upper}` as GraspIt! writes it;
/// - a URDF joint, `d`, `a`, `alpha` left at 0: `origin` is the URDF `<origin>` and `axis`
///   its `<axis>`, so the frame after the joint is the URDF child link's frame
///   (`revolute_joint`, `prismatic_joint`, `fixed_joint` below).
///
/// Limits are on the joint value `ratio * q` (rad, or m for a prismatic joint). A fixed
/// joint follows no DOF: its `dof` is -1 and its value always 0. `name` is the joint's name
/// where the hand is described elsewhere (its URDF, a MoveIt configuration): exports name the
/// joint values by it. The origin and axis come last, so a DH row reads as before.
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
  Origin origin{};
  /// Any non-zero length; `Hand` normalises it.
  std::array<double, 3> axis{0.0, 0.0, 1.0};
};

/// A joint's limits on its value (rad or m).
struct JointLimits {
  double lower = 0.0;
  double upper = 0.0;
};

/// A URDF `revolute` (or `continuous`, with wide limits) joint `name` on `chain`, following
/// `dof` as `ratio * q`: placed by `origin`, turning by `ratio * q + offset` about `axis`
/// (joint frame), as a URDF `<mimic multiplier="ratio" offset="offset">` does.
constexpr JointSpec revolute_joint(std::string_view name, int chain, int dof, Origin origin,
                                   std::array<double, 3> axis, JointLimits limits,
                                   double ratio = 1.0, double offset = 0.0) noexcept {
  JointSpec j;
  j.chain = chain;
  j.dof = dof;
  j.ratio = ratio;
  j.offset = offset;
  j.lower = limits.lower;
  j.upper = limits.upper;
  j.kind = JointKind::revolute;
  j.name = name;
  j.origin = origin;
  j.axis = axis;
  return j;
}

/// A URDF `prismatic` joint: as `revolute_joint`, sliding by `ratio * q` along `axis` (limits
/// in m; a mimic's offset slide belongs in `origin`).
constexpr JointSpec prismatic_joint(std::string_view name, int chain, int dof, Origin origin,
                                    std::array<double, 3> axis, JointLimits limits,
                                    double ratio = 1.0) noexcept {
  JointSpec j = revolute_joint(name, chain, dof, origin, axis, limits, ratio);
  j.kind = JointKind::prismatic;
  return j;
}

/// A URDF `fixed` joint: its link rides rigidly at `origin` after the previous one.
constexpr JointSpec fixed_joint(std::string_view name, int chain, Origin origin) noexcept {
  JointSpec j;
  j.chain = chain;
  j.dof = -1;
  j.kind = JointKind::fixed;
  j.name = name;
  j.origin = origin;
  return j;
}

/// `joint` with its `name` set: names a row written positionally, `named(JointSpec{...}, "j")`.
constexpr JointSpec named(JointSpec joint, std::string_view name) noexcept {
  joint.name = name;
  return joint;
}

/// A finger chain: its base in the palm frame, as a translation (m) and a rotation
/// R = `rotation` (row-major) * Rpy(`rpy`) * `axis_angle` (placement.hpp). Write the one form
/// that reads best and leave the others at the identity (`chain_at` for xyz + rpy).
struct ChainSpec {
  std::array<double, 3> translation{0.0, 0.0, 0.0};
  std::array<double, 9> rotation{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  /// Roll, pitch, yaw (rad): URDF's R = Rz(yaw) Ry(pitch) Rx(roll).
  std::array<double, 3> rpy{0.0, 0.0, 0.0};
  AxisAngle axis_angle{};
};

/// A chain base placed as a URDF origin: at `origin.xyz`, turned by `origin.rpy`.
constexpr ChainSpec chain_at(const Origin& origin) noexcept {
  ChainSpec c;
  c.translation = origin.xyz;
  c.rpy = origin.rpy;
  return c;
}

/// A chain base at `xyz` (m), turned by `rotation`.
constexpr ChainSpec chain_at(const std::array<double, 3>& xyz, const AxisAngle& rotation) noexcept {
  ChainSpec c;
  c.translation = xyz;
  c.axis_angle = rotation;
  return c;
}

/// Which of its hand's contact models a link's contacts follow: the hand's `contact_model`
/// (for the shipped hands a point contact with Coulomb friction), or its
/// `soft_contact_model` (a soft finger: the same plus torsional friction about the normal).
enum class LinkContact { point, soft };

/// One rigid body of the hand: the palm (`joint = -1`, `chain = -1`) or the link carried by
/// joint `joint` (an index into the hand's joint table; the link frame is the frame after that
/// joint's transform). Its geometry is a set of convex shapes placed in the link frame.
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
  /// Whether its contacts with the object count in a grasp (its wrenches, its contact list).
  /// A link that does not still collides: it stops the hand, but holds nothing.
  bool counts_in_grasp = true;
};

/// The rotation matrix of a row-major `ChainSpec::rotation`.
inline Mat3 rotation_from(const std::array<double, 9>& row_major) noexcept {
  Mat3 r;
  r << row_major[0], row_major[1], row_major[2], row_major[3], row_major[4], row_major[5],
      row_major[6], row_major[7], row_major[8];
  return r;
}

/// The chain base that `chain` describes, in the palm frame: its three rotation forms
/// composed (a chain written with the row-major rotation alone gets exactly that matrix).
inline Pose chain_base_pose(const ChainSpec& chain) noexcept {
  Pose base = Pose::Identity();
  base.translation() = to_vec3(chain.translation);
  base.linear() = rotation_from(chain.rotation);
  if (chain.rpy != std::array<double, 3>{0.0, 0.0, 0.0}) base.linear() = base.linear() * rpy_rotation(chain.rpy);
  if (chain.axis_angle.angle != 0.0) base.linear() = base.linear() * axis_angle_rotation(chain.axis_angle);
  return base;
}

}  // namespace graspdb
