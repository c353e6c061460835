#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <variant>
#include <vector>

#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/hand/urdf/read_urdf_hand.hpp"
#include "graspdb/hand/urdf/urdf_dofs.hpp"
#include "graspdb/hand/urdf/urdf_kinematics.hpp"

namespace graspdb {
namespace {

const std::filesystem::path small_urdfs = std::filesystem::path(GRASPDB_TEST_DATA_DIR) / "urdf";

// mimic_chain.urdf: lead = q; middle = 2 q + 0.1 (limits [-2, 2]); last = -0.5 middle + 0.3
// = -q + 0.25 (prismatic along x, limits [0, 0.5]).
TEST(UrdfDofs, AMimicOfAMimicIsCoupledToTheRootDof) {
  const UrdfHand hand = read_urdf_hand(small_urdfs / "mimic_chain.urdf");
  const UrdfDofs dofs = urdf_dofs(hand);
  ASSERT_EQ(dofs.size(), 1u);
  ASSERT_EQ(hand.joints.size(), 3u);
  EXPECT_EQ(hand.joints[2].name, "last");
  ASSERT_TRUE(dofs.coupling_of_joint[2]);
  EXPECT_EQ(dofs.coupling_of_joint[2]->dof, 0u);
  EXPECT_DOUBLE_EQ(dofs.coupling_of_joint[2]->multiplier, -1.0);
  EXPECT_DOUBLE_EQ(dofs.coupling_of_joint[2]->offset, 0.25);
  EXPECT_DOUBLE_EQ(dofs.coupling_of_joint[1]->multiplier, 2.0);
  EXPECT_DOUBLE_EQ(dofs.coupling_of_joint[1]->offset, 0.1);
}

TEST(UrdfDofs, ADofRangeIsWhatEveryCoupledJointAllows) {
  const UrdfDofs dofs = urdf_dofs(read_urdf_hand(small_urdfs / "mimic_chain.urdf"));
  EXPECT_DOUBLE_EQ(dofs.lower[0], -0.25);
  EXPECT_DOUBLE_EQ(dofs.upper[0], 0.25);
}

TEST(UrdfKinematics, TheChainComposesRotationThenTranslation) {
  const UrdfHand hand = read_urdf_hand(small_urdfs / "mimic_chain.urdf");
  const UrdfDofs dofs = urdf_dofs(hand);
  const double q = 0.2;
  const std::vector<Pose> poses = urdf_link_poses(hand, dofs, std::vector<double>{q});
  // All origins are the identity and both revolute axes are z: link c is turned by
  // q + (2 q + 0.1) about z and moved by (-q + 0.25) along its own x.
  const double turn = 3 * q + 0.1;
  const Vec3 expected = (0.25 - q) * Vec3(std::cos(turn), std::sin(turn), 0.0);
  EXPECT_NEAR((poses[3].translation() - expected).norm(), 0.0, 1e-15);
  EXPECT_NEAR(Eigen::AngleAxisd(poses[3].linear()).angle(), turn, 1e-15);
}

TEST(UrdfKinematics, AWrongNumberOfDofValuesIsRefused) {
  const UrdfHand hand = read_urdf_hand(small_urdfs / "mimic_chain.urdf");
  EXPECT_THROW(urdf_link_poses(hand, urdf_dofs(hand), std::vector<double>{0.0, 0.0}), Error);
}

TEST(UrdfMeshes, ScaledHullVerticesLieInTheScaledBoundingBox) {
  const UrdfHand hand = read_urdf_hand(small_urdfs / "scaled_mesh.urdf");
  const auto& mesh = std::get<UrdfMesh>(hand.links[0].collisions[0].geometry);
  EXPECT_EQ(mesh.scale, Vec3(2, 0.5, 3));
  const TriMesh triangles = load_mesh(mesh.path);
  Vec3 low = Vec3::Constant(INFINITY), high = Vec3::Constant(-INFINITY);
  for (const Vec3& v : triangles.vertices) {
    low = low.cwiseMin(v.cwiseProduct(mesh.scale));
    high = high.cwiseMax(v.cwiseProduct(mesh.scale));
  }
  // Every body of the mesh is its own hull; together they keep the extreme points, so their
  // box is the scaled mesh's box.
  Vec3 hull_low = Vec3::Constant(INFINITY), hull_high = Vec3::Constant(-INFINITY);
  for (const UrdfCollision& c : hand.links[0].collisions) {
    for (const Vec3& v : std::get<UrdfMesh>(c.geometry).hull_vertices) {
      EXPECT_TRUE((v.array() >= low.array() - 1e-12).all() &&
                  (v.array() <= high.array() + 1e-12).all());
      hull_low = hull_low.cwiseMin(v);
      hull_high = hull_high.cwiseMax(v);
    }
  }
  EXPECT_NEAR((hull_low - low).norm(), 0.0, 1e-12);
  EXPECT_NEAR((hull_high - high).norm(), 0.0, 1e-12);
  EXPECT_TRUE((hand.links[0].collisions[0].origin.translation() - Vec3(0.01, 0, 0)).norm() < 1e-15);
}

TEST(UrdfMeshes, AFileUrlIsReadRelativeToTheUrdf) {
  const UrdfHand hand = read_urdf_hand(small_urdfs / "scaled_mesh.urdf");
  const auto& mesh = std::get<UrdfMesh>(hand.links[1].collisions[0].geometry);
  EXPECT_EQ(mesh.scale, Vec3::Ones());
  EXPECT_GE(mesh.hull_vertices.size(), 4u);
}

TEST(UrdfJoints, AContinuousJointKeepsTheLimitsItsFileGives) {
  const UrdfHand hand = read_urdf_hand(small_urdfs / "scaled_mesh.urdf");
  ASSERT_EQ(hand.joints[0].kind, UrdfJointKind::continuous);
  EXPECT_EQ(hand.joints[0].lower, -1.0);
  EXPECT_EQ(hand.joints[0].upper, 1.0);
}

TEST(UrdfJoints, AContinuousJointWithoutLimitsSpansAFullTurnAboutItsUnitAxis) {
  const UrdfHand hand = read_urdf_hand(small_urdfs / "continuous_without_limits.urdf");
  ASSERT_EQ(hand.joints.size(), 1u);
  EXPECT_EQ(hand.joints[0].lower, -std::numbers::pi);
  EXPECT_EQ(hand.joints[0].upper, std::numbers::pi);
  EXPECT_EQ(hand.joints[0].axis, Vec3(0, 0, 1));  // the file's (0, 0, 2), normalised
}

}  // namespace
}  // namespace graspdb
