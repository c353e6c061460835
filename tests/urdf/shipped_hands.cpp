#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/hand/urdf/read_urdf_hand.hpp"
#include "graspdb/hand/urdf/urdf_dofs.hpp"
#include "graspdb/hand/urdf/urdf_kinematics.hpp"

namespace graspdb {
namespace {

const std::filesystem::path shipped_hands =
    std::filesystem::path(GRASPDB_EXAMPLES_DATA_DIR) / "hands";

UrdfHand read_shipped(const std::string& relative) {
  return read_urdf_hand(shipped_hands / relative);
}

std::size_t count_joints(const UrdfHand& hand, UrdfJointKind kind) {
  return static_cast<std::size_t>(std::count_if(
      hand.joints.begin(), hand.joints.end(), [&](const UrdfJoint& j) { return j.kind == kind; }));
}

std::size_t count_collisions(const UrdfHand& hand) {
  std::size_t count = 0;
  for (const UrdfLink& link : hand.links) count += link.collisions.size();
  return count;
}

template <typename Shape>
std::size_t count_shapes(const UrdfHand& hand) {
  std::size_t count = 0;
  for (const UrdfLink& link : hand.links) {
    for (const UrdfCollision& c : link.collisions)
      count += std::holds_alternative<Shape>(c.geometry);
  }
  return count;
}

const UrdfLink& link_named(const UrdfHand& hand, const std::string& name) {
  for (const UrdfLink& link : hand.links) {
    if (link.name == name) return link;
  }
  throw std::runtime_error("no link " + name);
}

std::size_t link_index(const UrdfHand& hand, const std::string& name) {
  return static_cast<std::size_t>(&link_named(hand, name) - hand.links.data());
}

const UrdfJoint& joint_named(const UrdfHand& hand, const std::string& name) {
  for (const UrdfJoint& joint : hand.joints) {
    if (joint.name == name) return joint;
  }
  throw std::runtime_error("no joint " + name);
}

// Counts below are those of the files (links, <collision> elements by geometry, joint types),
// a mesh of several bodies counted once per body.

TEST(ShippedUrdfHands, BarrettHasEightRevoluteJointsNoMimicAndThreeChains) {
  const UrdfHand hand = read_shipped("barrett-bh8-280/bhand_model.urdf");
  EXPECT_EQ(hand.links.size(), 9u);
  EXPECT_EQ(hand.joints.size(), 8u);
  EXPECT_EQ(count_joints(hand, UrdfJointKind::revolute), 8u);
  // 32 <collision> elements; the palm's OBJ holds two bodies (the palm, the thumb's hinge),
  // each its own hull.
  EXPECT_EQ(count_collisions(hand), 33u);
  EXPECT_EQ(count_shapes<UrdfBox>(hand), 29u);
  EXPECT_EQ(count_shapes<UrdfMesh>(hand), 4u);
  EXPECT_EQ(hand.links[0].name, "base_link");
  for (const UrdfJoint& joint : hand.joints) EXPECT_FALSE(joint.mimic) << joint.name;
  const UrdfDofs dofs = urdf_dofs(hand);
  EXPECT_EQ(dofs.size(), 8u);
  std::size_t chains = 0;
  for (const UrdfJoint& joint : hand.joints) chains += joint.parent == 0;
  EXPECT_EQ(chains, 3u);
  EXPECT_EQ(link_named(hand, "finger_1_med_liink").collisions.size(), 4u);  // name as written
}

TEST(ShippedUrdfHands, FrankaHasTwoPrismaticJointsOneMimickingAndOneFixed) {
  const UrdfHand hand = read_shipped("franka-hand/franka_hand.urdf");
  EXPECT_EQ(hand.links.size(), 4u);
  EXPECT_EQ(count_joints(hand, UrdfJointKind::prismatic), 2u);
  EXPECT_EQ(count_joints(hand, UrdfJointKind::fixed), 1u);
  EXPECT_EQ(count_collisions(hand), 10u);
  EXPECT_EQ(count_shapes<UrdfBox>(hand), 9u);
  EXPECT_EQ(count_shapes<UrdfCylinder>(hand), 1u);
  EXPECT_EQ(hand.links[0].name, "panda_hand");
  const UrdfDofs dofs = urdf_dofs(hand);
  ASSERT_EQ(dofs.size(), 1u);
  EXPECT_EQ(hand.joints[dofs.joint_of_dof[0]].name, "panda_finger_joint1");
}

TEST(ShippedUrdfHands, FrankaFingerLimitsAndMimicMultiplier) {
  const UrdfHand hand = read_shipped("franka-hand/franka_hand.urdf");
  const UrdfJoint& first = joint_named(hand, "panda_finger_joint1");
  const UrdfJoint& second = joint_named(hand, "panda_finger_joint2");
  EXPECT_EQ(first.lower, 0.0);
  EXPECT_EQ(first.upper, 0.04);
  EXPECT_EQ(second.upper, 0.04);
  EXPECT_TRUE((first.axis - Vec3(0, 1, 0)).norm() < 1e-15);
  EXPECT_TRUE((second.axis - Vec3(0, -1, 0)).norm() < 1e-15);
  ASSERT_TRUE(second.mimic);
  EXPECT_EQ(second.mimic->joint, "panda_finger_joint1");
  EXPECT_EQ(second.mimic->multiplier, 1.0);
  EXPECT_EQ(second.mimic->offset, 0.0);
  const UrdfDofs dofs = urdf_dofs(hand);
  const std::size_t j2 = static_cast<std::size_t>(&second - hand.joints.data());
  ASSERT_TRUE(dofs.coupling_of_joint[j2]);
  EXPECT_EQ(dofs.coupling_of_joint[j2]->dof, 0u);
  EXPECT_EQ(dofs.coupling_of_joint[j2]->multiplier, 1.0);
  EXPECT_EQ(dofs.lower[0], 0.0);
  EXPECT_EQ(dofs.upper[0], 0.04);
}

TEST(ShippedUrdfHands, FrankaFingersOpenSymmetricallyAlongY) {
  const UrdfHand hand = read_shipped("franka-hand/franka_hand.urdf");
  const UrdfDofs dofs = urdf_dofs(hand);
  const std::vector<double> q{0.03};
  const std::vector<Pose> poses = urdf_link_poses(hand, dofs, q);
  const Vec3 left = poses[link_index(hand, "panda_leftfinger")].translation();
  const Vec3 right = poses[link_index(hand, "panda_rightfinger")].translation();
  EXPECT_NEAR((left - Vec3(0, 0.03, 0.0584)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((right - Vec3(0, -0.03, 0.0584)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((poses[link_index(hand, "panda_hand_tcp")].translation() - Vec3(0, 0, 0.1034)).norm(),
              0.0, 1e-15);
}

TEST(ShippedUrdfHands, AllegroHasSixteenRevoluteDofs) {
  const UrdfHand hand = read_shipped("allegro-right/allegro_hand_right.urdf");
  EXPECT_EQ(hand.links.size(), 23u);
  EXPECT_EQ(count_joints(hand, UrdfJointKind::revolute), 16u);
  EXPECT_EQ(count_joints(hand, UrdfJointKind::fixed), 6u);
  EXPECT_EQ(count_shapes<UrdfBox>(hand), 19u);
  EXPECT_EQ(count_shapes<UrdfMesh>(hand), 4u);
  EXPECT_EQ(urdf_dofs(hand).size(), 16u);
}

TEST(ShippedUrdfHands, LeapHasSixteenRevoluteDofs) {
  const UrdfHand hand = read_shipped("leap-right/leap_hand_right.urdf");
  EXPECT_EQ(hand.links.size(), 22u);
  EXPECT_EQ(count_joints(hand, UrdfJointKind::revolute), 16u);
  EXPECT_EQ(count_joints(hand, UrdfJointKind::fixed), 5u);
  EXPECT_EQ(count_shapes<UrdfBox>(hand), 67u);
  EXPECT_EQ(count_shapes<UrdfMesh>(hand), 4u);
  EXPECT_EQ(urdf_dofs(hand).size(), 16u);
}

TEST(ShippedUrdfHands, TreeOrderPutsEveryParentBeforeItsChild) {
  for (const char* file :
       {"barrett-bh8-280/bhand_model.urdf", "franka-hand/franka_hand.urdf",
        "allegro-right/allegro_hand_right.urdf", "leap-right/leap_hand_right.urdf"}) {
    const UrdfHand hand = read_shipped(file);
    ASSERT_EQ(hand.joints.size() + 1, hand.links.size()) << file;
    for (std::size_t j = 0; j < hand.joints.size(); ++j) {
      EXPECT_EQ(hand.joints[j].child, j + 1) << file;
      EXPECT_LT(hand.joints[j].parent, hand.joints[j].child) << file;
      EXPECT_NEAR(hand.joints[j].axis.norm(), 1.0, 1e-15) << file;
    }
  }
}

// The knuckles (where each proximal link meets its medial link) as the file places them in
// base_link's frame, at zero: fingers 1 and 2 at x = +-25 mm, y = +50 mm, the thumb (finger 3)
// at y = -50 mm, all 75.4 mm above the base. GraspIt!'s Barrett has the same layout
// (proximal axes at (+-25, +50), thumb at y = -50, graspit.md), 76.4 mm lower.
TEST(ShippedUrdfHands, BarrettFingerBasesAtZeroFromTheForwardKinematics) {
  const UrdfHand hand = read_shipped("barrett-bh8-280/bhand_model.urdf");
  const UrdfDofs dofs = urdf_dofs(hand);
  const std::vector<double> zero(dofs.size(), 0.0);
  const std::vector<Pose> poses = urdf_link_poses(hand, dofs, zero);
  const auto at = [&](const char* link) { return poses[link_index(hand, link)].translation(); };
  EXPECT_NEAR((at("finger_1_med_liink") - Vec3(0.025, 0.050, 0.0754)).norm(), 0.0, 1e-5);
  EXPECT_NEAR((at("finger_2_med_link") - Vec3(-0.025, 0.050, 0.0754)).norm(), 0.0, 1e-5);
  EXPECT_NEAR((at("finger_3_med_link") - Vec3(0.0, -0.050, 0.0754)).norm(), 0.0, 1e-12);
  // The spread joints turn fingers 1 and 2 about vertical axes through (+-25, 0) mm.
  EXPECT_NEAR((at("finger_1_prox_link") - Vec3(0.025, 0.0, 0.0415)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((at("finger_2_prox_link") - Vec3(-0.025, 0.0, 0.0415)).norm(), 0.0, 1e-12);
}

TEST(ShippedUrdfHands, MeshHullVerticesLieInTheMeshBoundingBox) {
  for (const char* file :
       {"barrett-bh8-280/bhand_model.urdf", "allegro-right/allegro_hand_right.urdf",
        "leap-right/leap_hand_right.urdf"}) {
    const UrdfHand hand = read_shipped(file);
    for (const UrdfLink& link : hand.links) {
      for (const UrdfCollision& c : link.collisions) {
        const auto* mesh = std::get_if<UrdfMesh>(&c.geometry);
        if (!mesh) continue;
        const TriMesh triangles = load_mesh(mesh->path);
        Vec3 low = Vec3::Constant(INFINITY), high = Vec3::Constant(-INFINITY);
        for (const Vec3& v : triangles.vertices) {
          low = low.cwiseMin(v);
          high = high.cwiseMax(v);
        }
        ASSERT_GE(mesh->hull_vertices.size(), 4u) << mesh->path;
        EXPECT_LE(mesh->hull_vertices.size(), triangles.vertices.size()) << mesh->path;
        for (const Vec3& v : mesh->hull_vertices) {
          EXPECT_TRUE((v.array() >= low.array() - 1e-12).all() &&
                      (v.array() <= high.array() + 1e-12).all())
              << mesh->path;
        }
      }
    }
  }
}

}  // namespace
}  // namespace graspdb
