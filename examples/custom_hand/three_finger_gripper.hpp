#pragma once
/// \file
/// A three-finger adaptive gripper written as a graspdb hand policy: one struct of static
/// tables, no base class, nothing from graspdb's internals. Copy this header to make a hand
/// of your own. The gripper is shaped after the Robotiq 3-finger family, in metres:
///
/// - A thumb (finger A) on the -y side of the palm and two fingers (B at +x, C at -x) on the
///   +y side, opposing it. Every finger has a proximal and a distal link.
/// - 4 DOFs: `scissor` turns B and C about the palm normal in opposite directions (rigid, not
///   moved by autograsp: velocity 0), and `close_b`, `close_c`, `close_a` close one finger
///   each. The closing DOFs are underactuated: the distal joint follows half the proximal
///   one, and a breakaway clutch lets the distal link curl on around the object after the
///   proximal link is stopped, as the real gripper's linkage does.
/// - 2 eigengrasps: EG0 scissors B and C apart, EG1 closes the three fingers together.
///
/// Frames. The palm is the box below the working surface z = 0, the hand approaches along
/// +z (the approach frame is the palm frame). Each finger closes about a hinge axis lying in
/// the working surface. A DH row is `Rz(theta) Tz(d) Tx(a) Rx(alpha)`, and a link's frame is
/// the frame after its joint's row, so each phalanx lies along -x of its frame, from its own
/// hinge (x = -length) to the next one (x = 0); +y of the frame is the gripping side.
/// - The thumb's chain base sits on its hinge at (0, -48, 0) mm with x = -y_palm (outward),
///   y = +z_palm, z = -x_palm (the hinge axis), as GraspIt!'s Barrett thumb.
/// - B's and C's chain bases sit on their scissor axes at (+-25, 40, 0) mm, unrotated. The
///   scissor row turns about the palm normal (theta = -s + 90 deg for B, +s + 90 deg for C,
///   with s the scissor DOF), then reaches `hinge_offset` outward to the finger's hinge and
///   tips its z axis into the working surface (alpha = 90 deg). At s = 0 the hinges are at
///   (+-25, 48, 0) mm, parallel to the thumb's; at s = 90 deg B and C would face each other.
/// - Each proximal row has theta = q + 70 deg: at q = 0 (open) the fingers lean 20 deg
///   outward from the approach direction, and closing turns them inward over the palm.
///   Each distal row has theta = q / 2, so the finger curls as it closes.
///
/// Geometry: the palm and the proximal links are boxes, the distal links rounded boxes (a
/// box grown by a 2 mm margin: soft-edged fingertip pads), the scissor turrets capsules
/// sunk into the palm just below its surface. Links of one finger are never tested against
/// each other, links of different fingers always are, and the distal links also against the
/// palm (they are the ones that can fold onto it).

#include <array>
#include <numbers>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <graspdb/contact/point_with_friction.hpp>
#include <graspdb/contact/soft_finger.hpp>
#include <graspdb/core/types.hpp>
#include <graspdb/geometry/convex_shapes.hpp>
#include <graspdb/hand/concepts.hpp>
#include <graspdb/hand/material.hpp>
#include <graspdb/hand/spec.hpp>

namespace custom_hand {

/// The gripper's dimensions (m, rad), shared by its tables and by anyone checking them.
struct GripperDimensions {
  static constexpr double mm = 1e-3;
  static constexpr double deg = std::numbers::pi / 180.0;
  /// B's and C's scissor axes at (+-finger_x, finger_y, 0) in the palm frame.
  static constexpr double finger_x = 25.0 * mm;
  static constexpr double finger_y = 40.0 * mm;
  /// From a scissor axis out to its finger's hinge (the scissor row's DH `a`).
  static constexpr double hinge_offset = 8.0 * mm;
  /// The thumb's hinge at (0, -thumb_y, 0) in the palm frame.
  static constexpr double thumb_y = 48.0 * mm;
  /// Hinge to hinge, and distal hinge to fingertip (the DH `a` of the finger rows).
  static constexpr double proximal_length = 50.0 * mm;
  static constexpr double distal_length = 40.0 * mm;
  /// theta of a proximal joint at q = 0: the open fingers lean 20 deg outward.
  static constexpr double proximal_offset = 70.0 * deg;
  /// The distal joint value per unit of its closing DOF (the underactuated coupling).
  static constexpr double distal_ratio = 0.5;
  /// Closing range of each finger DOF and scissor range (rad).
  static constexpr double close_max = 1.6;
  static constexpr double scissor_max = 80.0 * deg;
};

namespace detail {

/// A box of half extents `half` centred at `centre` in a link frame, grown by `margin`
/// (all in mm, converted to metres).
inline graspdb::PlacedShape gripper_box(const graspdb::Vec3& half, const graspdb::Vec3& centre,
                                        double margin = 0.0) {
  graspdb::Pose offset = graspdb::Pose::Identity();
  offset.translation() = GripperDimensions::mm * centre;
  return {graspdb::Box(GripperDimensions::mm * half, GripperDimensions::mm * margin), offset};
}

/// The proximal and distal rows of a finger on `chain`, closed by `dof`.
constexpr std::array<graspdb::JointSpec, 2> gripper_finger(int chain, int dof) {
  using D = GripperDimensions;
  return {graspdb::JointSpec{chain, dof, 1.0, D::proximal_offset, 0.0, D::proximal_length, 0.0,
                             0.0, D::close_max},
          graspdb::JointSpec{chain, dof, D::distal_ratio, 0.0, 0.0, D::distal_length, 0.0, 0.0,
                             D::distal_ratio * D::close_max}};
}

/// The scissor row of B (`ratio` -1) or C (+1): turns about the palm normal, reaches out to
/// the hinge, tips z into the working surface. Its limits are on the joint value `ratio * s`.
constexpr graspdb::JointSpec gripper_scissor(int chain, double ratio) {
  using D = GripperDimensions;
  const double lo = ratio > 0.0 ? 0.0 : -D::scissor_max;
  const double hi = ratio > 0.0 ? D::scissor_max : 0.0;
  return {chain, 0, ratio, 90.0 * D::deg, 0.0, D::hinge_offset, 90.0 * D::deg, lo, hi};
}

}  // namespace detail

/// The three-finger adaptive gripper with finger and palm surfaces of material `M`
/// (`graspdb::Rubber` by default: mu 1.0; a soft material makes the fingertips soft
/// contacts). Models `graspdb::HandModel`; see the file comment for its frames.
template <graspdb::Material M = graspdb::Rubber>
struct ThreeFingerGripper {
  using material = M;
  using dimensions = GripperDimensions;
  /// How contacts push, with GraspIt!'s 8 cone edges: point contacts with friction, and soft
  /// fingers on the fingertips of a soft material.
  using contact_model = graspdb::PointWithFriction<8>;
  using soft_contact_model = graspdb::SoftFinger<8>;

  /// The name a registry or a database row would use.
  static constexpr std::string_view name = "three-finger-gripper";
  static constexpr int dof = 4;
  static constexpr int eigengrasp_dim = 2;
  static constexpr int joint_count = 8;
  static constexpr int chain_count = 3;
  static constexpr int link_count = 9;

  /// DOF indices, for readers of DOF vectors.
  static constexpr int scissor = 0, close_b = 1, close_c = 2, close_a = 3;

  /// Limits (rad), autograsp velocity (0: autograsp leaves it alone) and clutch type.
  static constexpr std::array<graspdb::DofSpec, dof> dofs{{
      {"scissor", 0.0, dimensions::scissor_max, 0.0, graspdb::DofKind::rigid},
      {"close_b", 0.0, dimensions::close_max, 1.0, graspdb::DofKind::breakaway},
      {"close_c", 0.0, dimensions::close_max, 1.0, graspdb::DofKind::breakaway},
      {"close_a", 0.0, dimensions::close_max, 1.0, graspdb::DofKind::breakaway},
  }};

  /// Chain by chain, root to tip: B (scissor, proximal, distal), C (the same), A (proximal,
  /// distal). B's scissor row has ratio -1 and C's +1, so one DOF turns them apart.
  /// Each joint is named for exports (`graspdb::named`), after its finger and link.
  static constexpr std::array<graspdb::JointSpec, joint_count> joints{{
      graspdb::named(detail::gripper_scissor(0, -1.0), "b_scissor_joint"),
      graspdb::named(detail::gripper_finger(0, close_b)[0], "b_proximal_joint"),
      graspdb::named(detail::gripper_finger(0, close_b)[1], "b_distal_joint"),
      graspdb::named(detail::gripper_scissor(1, 1.0), "c_scissor_joint"),
      graspdb::named(detail::gripper_finger(1, close_c)[0], "c_proximal_joint"),
      graspdb::named(detail::gripper_finger(1, close_c)[1], "c_distal_joint"),
      graspdb::named(detail::gripper_finger(2, close_a)[0], "a_proximal_joint"),
      graspdb::named(detail::gripper_finger(2, close_a)[1], "a_distal_joint"),
  }};

  /// Chain bases in the palm frame: translation (m) and row-major rotation. B and C are
  /// unrotated; the thumb's x = -y_palm, y = +z_palm, z = -x_palm.
  static constexpr std::array<double, 9> unrotated{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  static constexpr std::array<double, 9> thumb_base{0.0, 0.0, -1.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0};
  static constexpr std::array<graspdb::ChainSpec, chain_count> chains{{
      {{dimensions::finger_x, dimensions::finger_y, 0.0}, unrotated},
      {{-dimensions::finger_x, dimensions::finger_y, 0.0}, unrotated},
      {{0.0, -dimensions::thumb_y, 0.0}, thumb_base},
  }};

  /// The palm first, then each finger root to tip (each link after the links carrying it).
  static std::vector<graspdb::LinkSpec> links() {
    using graspdb::Vec3;
    const graspdb::LinkContact tip_contact =
        M::soft ? graspdb::LinkContact::soft : graspdb::LinkContact::point;
    // A scissor turret: a capsule of radius 10 mm along the palm normal (the link frame's y
    // axis) under the finger's hinge, spanning 29 mm to 1 mm below the working surface, so
    // that the proximal link reaches into it at every angle.
    const auto turret = [] {
      graspdb::Pose offset = graspdb::Pose::Identity();
      offset.linear() =
          Eigen::AngleAxisd(-0.5 * std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
      offset.translation() = Vec3(0.0, -15.0 * dimensions::mm, 0.0);
      return graspdb::PlacedShape{graspdb::Capsule(dimensions::mm * 10.0, dimensions::mm * 4.0),
                                  offset};
    };
    // Proximal: 18 x 20 mm section, from 2 mm behind its hinge to 2 mm past the next one.
    const auto proximal = [] {
      return detail::gripper_box(Vec3(27.0, 9.0, 10.0), Vec3(-25.0, 0.0, 0.0));
    };
    // Distal: a pad 40 x 16 x 20 mm with 2 mm rounded edges, ending at the fingertip.
    const auto distal = [] {
      return detail::gripper_box(Vec3(18.0, 6.0, 8.0), Vec3(-20.0, 0.0, 0.0), 2.0);
    };
    const auto link = [](std::string_view link_name, int chain, int joint,
                         graspdb::PlacedShape shape, graspdb::LinkContact contact,
                         bool folds_onto_palm) {
      return graspdb::LinkSpec{
          link_name, chain, joint, {shape}, contact, M::mu, folds_onto_palm};
    };
    constexpr auto point = graspdb::LinkContact::point;
    return {
        link("palm", -1, -1,
             detail::gripper_box(Vec3(45.0, 60.0, 30.0), Vec3(0.0, 0.0, -30.0)), point, false),
        link("b_turret", 0, 0, turret(), point, false),
        link("b_proximal", 0, 1, proximal(), point, false),
        link("b_distal", 0, 2, distal(), tip_contact, true),
        link("c_turret", 1, 3, turret(), point, false),
        link("c_proximal", 1, 4, proximal(), point, false),
        link("c_distal", 1, 5, distal(), tip_contact, true),
        link("a_proximal", 2, 6, proximal(), point, false),
        link("a_distal", 2, 7, distal(), tip_contact, true),
    };
  }

  /// EG0: scissor B and C apart; EG1: close all three fingers together (`Hand` normalises
  /// the columns, so EG1 moves each finger by 1/sqrt(3) per unit amplitude).
  static Eigen::Matrix<double, dof, eigengrasp_dim> eigengrasp_basis() {
    Eigen::Matrix<double, dof, eigengrasp_dim> e;
    e << 1.0, 0.0,  //
        0.0, 1.0,   //
        0.0, 1.0,   //
        0.0, 1.0;
    return e;
  }

  /// The middle of the working range: scissored 20 deg, fingers half closed.
  static Eigen::Matrix<double, dof, 1> eigengrasp_origin() {
    constexpr double half = 0.5 * dimensions::close_max;
    return Eigen::Matrix<double, dof, 1>(20.0 * dimensions::deg, half, half, half);
  }

  /// The palm centre on the working surface, facing +z (the identity).
  static graspdb::Pose approach_frame() { return graspdb::Pose::Identity(); }

  /// Optional: each finger's fingertip point in its distal link's frame (what
  /// `Hand::fingertip` returns; without it, the frame origin), here the middle of the pad's
  /// gripping face 6 mm short of its end: (-6, 8, 0) mm.
  static std::array<graspdb::Vec3, chain_count> fingertips() {
    const graspdb::Vec3 pad = dimensions::mm * graspdb::Vec3(-6.0, 8.0, 0.0);
    return {pad, pad, pad};
  }
};

static_assert(graspdb::HandModel<ThreeFingerGripper<>>);

}  // namespace custom_hand
