#pragma once
// A two-finger parallel jaw written with URDF-like rows (origin + axis, prismatic and fixed
// joints, an rpy chain base): the hand the prismatic tests and the hand battery close.
//
// Frames (m): the palm is a box under the working surface z = 0, the hand approaches along +z.
// Each finger slides on a prismatic joint toward the palm's centre line y = 0 and carries, by
// a fixed joint 10 mm up, a pad whose gripping face looks at the other finger. The left finger
// (+y) has its joint frame at (0, 75, 0) mm sliding along -y; the right finger's chain base is
// the left's turned half a turn about z (rpy yaw = pi), so the same rows place it at
// (0, -75, 0) mm sliding along +y. In each finger's link frame -y points inward.
//
// One breakaway DOF `grip` drives both fingers (each joint value is the finger's travel from
// open): a pad stopped by the object holds while the other runs on, so an off-centre object
// is gripped by both pads.
//
// (Its own namespace: in graspdb::test, argument-dependent lookup would meet the hand tests'
// helpers of the battery's names.)

#include <array>
#include <numbers>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "graspdb/contact/point_with_friction.hpp"
#include "graspdb/geometry/convex_shapes.hpp"
#include "graspdb/hand/concepts.hpp"
#include "graspdb/hand/spec.hpp"

namespace graspdb::test_hands {

struct ParallelJaw {
  using contact_model = PointWithFriction<8>;
  static constexpr std::string_view name = "parallel-jaw-test";
  static constexpr int dof = 1;
  static constexpr int eigengrasp_dim = 1;
  static constexpr int joint_count = 4;
  static constexpr int chain_count = 2;
  static constexpr int link_count = 5;

  /// The finger's joint frame off the centre line, its stroke, the pad's height above the
  /// finger frame, the pad's half thickness across the jaw (m).
  static constexpr double finger_y = 0.075;
  static constexpr double stroke = 0.06;
  static constexpr double pad_z = 0.01;
  static constexpr double pad_half_thickness = 0.005;
  /// Link indices.
  static constexpr int palm = 0, left_finger = 1, left_pad = 2, right_finger = 3, right_pad = 4;

  static constexpr std::array<DofSpec, dof> dofs{{
      {"grip", 0.0, stroke, 0.1, DofKind::breakaway},
  }};

  static constexpr std::array<JointSpec, joint_count> joints{{
      prismatic_joint("left_finger_joint", 0, 0, {.xyz = {0.0, finger_y, 0.0}}, {0.0, -1.0, 0.0},
                      {0.0, stroke}),
      fixed_joint("left_pad_joint", 0, {.xyz = {0.0, 0.0, pad_z}}),
      prismatic_joint("right_finger_joint", 1, 0, {.xyz = {0.0, finger_y, 0.0}}, {0.0, -1.0, 0.0},
                      {0.0, stroke}),
      fixed_joint("right_pad_joint", 1, {.xyz = {0.0, 0.0, pad_z}}),
  }};

  static constexpr std::array<ChainSpec, chain_count> chains{{
      chain_at(Origin{}),
      chain_at(Origin{.rpy = {0.0, 0.0, std::numbers::pi}}),
  }};

  static std::vector<LinkSpec> links() {
    const auto box = [](const Vec3& half, const Vec3& centre) {
      return PlacedShape{Box(half), origin_pose({.xyz = {centre.x(), centre.y(), centre.z()}})};
    };
    // The finger: a block sliding on the palm's surface, its inner face 3 mm behind the pad's.
    const PlacedShape block = box(Vec3(0.01, 0.006, 0.005), Vec3(0.0, 0.004, 0.005));
    // The pad: 60 mm tall from the block's top, its gripping face at y = -5 mm.
    const PlacedShape pad = box(Vec3(0.01, pad_half_thickness, 0.03), Vec3(0.0, 0.0, 0.03));
    return {
        {"palm", -1, -1, {box(Vec3(0.02, 0.09, 0.02), Vec3(0.0, 0.0, -0.02))}, LinkContact::point, 1.0, false},
        {"left_finger", 0, 0, {block}, LinkContact::point, 1.0, false},
        {"left_pad", 0, 1, {pad}, LinkContact::point, 1.0, false},
        {"right_finger", 1, 2, {block}, LinkContact::point, 1.0, false},
        {"right_pad", 1, 3, {pad}, LinkContact::point, 1.0, false},
    };
  }

  static Eigen::Matrix<double, dof, eigengrasp_dim> eigengrasp_basis() {
    return Eigen::Matrix<double, dof, eigengrasp_dim>::Ones();
  }
  /// Open.
  static Eigen::Matrix<double, dof, 1> eigengrasp_origin() { return Eigen::Matrix<double, dof, 1>::Zero(); }
  static Pose approach_frame() { return Pose::Identity(); }
  /// The middle of each pad's gripping face, in the pad's frame.
  static std::array<Vec3, chain_count> fingertips() {
    const Vec3 face(0.0, -pad_half_thickness, 0.03);
    return {face, face};
  }
};

static_assert(HandModel<ParallelJaw>);

}  // namespace graspdb::test_hands
