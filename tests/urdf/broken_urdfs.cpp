#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <variant>

#include "graspdb/core/error.hpp"
#include "graspdb/hand/urdf/read_urdf_hand.hpp"
#include "support/error_message.hpp"

namespace graspdb {
namespace {

const std::filesystem::path broken_urdfs = std::filesystem::path(GRASPDB_TEST_DATA_DIR) / "urdf";

/// The message of the `Error` that `read_urdf_hand` throws for tests/data/urdf/`file`.
std::string refusal_of(const std::string& file) {
  return test::error_message([&] { read_urdf_hand(broken_urdfs / file); });
}

/// True when `message` names the file and contains every one of `parts`.
::testing::AssertionResult names(const std::string& message, const std::string& file,
                                 std::initializer_list<std::string> parts) {
  if (message.find(file) == std::string::npos) {
    return ::testing::AssertionFailure() << "'" << message << "' does not name " << file;
  }
  for (const std::string& part : parts) {
    if (message.find(part) == std::string::npos) {
      return ::testing::AssertionFailure() << "'" << message << "' lacks '" << part << "'";
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(BrokenUrdfs, TextThatIsNotXmlIsRefusedAsNotUrdf) {
  EXPECT_TRUE(names(refusal_of("not_xml.urdf"), "not_xml.urdf", {"not a URDF file"}));
}

TEST(BrokenUrdfs, XmlWithoutARobotIsRefusedAsNotUrdf) {
  EXPECT_TRUE(names(refusal_of("not_urdf.urdf"), "not_urdf.urdf", {"not a URDF file", "robot"}));
}

TEST(BrokenUrdfs, AMissingFileIsRefusedByName) {
  EXPECT_TRUE(names(refusal_of("absent.urdf"), "absent.urdf", {}));
}

TEST(BrokenUrdfs, AJointToAMissingLinkNamesTheJointAndTheLink) {
  EXPECT_TRUE(names(refusal_of("missing_link.urdf"), "missing_link.urdf",
                    {"joint 'knuckle'", "child link 'ghost'"}));
}

TEST(BrokenUrdfs, ALinkWithTwoParentsNamesTheLinkAndBothJoints) {
  EXPECT_TRUE(names(refusal_of("two_parents.urdf"), "two_parents.urdf",
                    {"link 'b'", "two parents", "'j2'", "'j3'"}));
}

TEST(BrokenUrdfs, ALoopThroughEveryLinkIsAKinematicLoop) {
  EXPECT_TRUE(
      names(refusal_of("loop_without_root.urdf"), "loop_without_root.urdf", {"kinematic loop"}));
}

TEST(BrokenUrdfs, ALoopApartFromTheRootNamesALinkInIt) {
  EXPECT_TRUE(names(refusal_of("loop_apart_from_root.urdf"), "loop_apart_from_root.urdf",
                    {"link 'a'", "kinematic loop", "root link 'palm'"}));
}

TEST(BrokenUrdfs, ALinkCutOffFromTheTreeIsASecondRoot) {
  EXPECT_TRUE(names(refusal_of("two_roots.urdf"), "two_roots.urdf",
                    {"link 'stray'", "no parent joint", "link 'palm'"}));
}

TEST(BrokenUrdfs, AFloatingJointIsRefusedByName) {
  EXPECT_TRUE(names(refusal_of("floating_joint.urdf"), "floating_joint.urdf",
                    {"joint 'free'", "floating"}));
}

TEST(BrokenUrdfs, APlanarJointIsRefusedByName) {
  EXPECT_TRUE(
      names(refusal_of("planar_joint.urdf"), "planar_joint.urdf", {"joint 'slide'", "planar"}));
}

TEST(BrokenUrdfs, AMimicOfAnUnknownJointNamesBoth) {
  EXPECT_TRUE(names(refusal_of("mimic_unknown.urdf"), "mimic_unknown.urdf",
                    {"joint 'follower'", "mimics unknown joint 'leader'"}));
}

TEST(BrokenUrdfs, AMimicChainThatLoopsIsRefused) {
  EXPECT_TRUE(
      names(refusal_of("mimic_loop.urdf"), "mimic_loop.urdf", {"joint '", "mimic chain loops"}));
}

TEST(BrokenUrdfs, AJointThatMimicsItselfIsRefused) {
  EXPECT_TRUE(
      names(refusal_of("self_mimic.urdf"), "self_mimic.urdf", {"joint 'echo'", "mimics itself"}));
}

TEST(BrokenUrdfs, AMimicOfAFixedJointIsRefused) {
  EXPECT_TRUE(names(refusal_of("mimic_of_fixed.urdf"), "mimic_of_fixed.urdf",
                    {"joint 'j2'", "mimics fixed joint 'weld'"}));
}

TEST(BrokenUrdfs, MimicLimitsThatLeaveADofNoValueNameBothJoints) {
  EXPECT_TRUE(names(refusal_of("empty_dof_range.urdf"), "empty_dof_range.urdf",
                    {"DOF 'lead'", "'follow'", "within their limits"}));
}

TEST(BrokenUrdfs, AnElementUrdfdomRefusesIsNamedWithUrdfdomsReason) {
  EXPECT_TRUE(names(refusal_of("revolute_without_limits.urdf"), "revolute_without_limits.urdf",
                    {"joint 'hinge': malformed", "does not specify limits"}));
}

TEST(BrokenUrdfs, AMissingMeshNamesTheLinkAndTheMeshPath) {
  EXPECT_TRUE(names(refusal_of("missing_mesh.urdf"), "missing_mesh.urdf",
                    {"link 'palm': collision 1", "meshes/absent.obj", "cannot read mesh"}));
}

TEST(BrokenUrdfs, AnUnreadableMeshNamesTheMeshPath) {
  EXPECT_TRUE(names(refusal_of("unreadable_mesh.urdf"), "unreadable_mesh.urdf",
                    {"link 'palm': collision 1", "not_a_mesh.obj", "cannot read mesh"}));
}

TEST(BrokenUrdfs, AnUnknownPackageIsNamed) {
  EXPECT_TRUE(names(refusal_of("package_mesh.urdf"), "package_mesh.urdf",
                    {"link 'palm': collision 1", "cannot resolve package 'barrett_hand'"}));
}

TEST(BrokenUrdfs, AGivenPackageFolderResolvesThePackageUrl) {
  UrdfReadOptions options;
  options.packages["barrett_hand"] =
      std::filesystem::path(GRASPDB_EXAMPLES_DATA_DIR) / "hands" / "barrett-bh8-280";
  const UrdfHand hand = read_urdf_hand(broken_urdfs / "package_mesh.urdf", options);
  EXPECT_EQ(
      std::get<UrdfMesh>(hand.links[0].collisions[0].geometry).path,
      (options.packages["barrett_hand"] / "meshes/collision/base_link_cylinder.obj").string());
}

TEST(BrokenUrdfs, AHandWithoutAMovableJointIsRefused) {
  EXPECT_TRUE(names(refusal_of("no_movable_joint.urdf"), "no_movable_joint.urdf",
                    {"robot 'no_movable'", "no movable joint"}));
}

TEST(BrokenUrdfs, ANonFiniteOriginNamesTheJoint) {
  EXPECT_TRUE(names(refusal_of("non_finite_origin.urdf"), "non_finite_origin.urdf",
                    {"joint 'j1'", "[nan]"}));
}

TEST(BrokenUrdfs, AZeroAxisNamesTheJoint) {
  EXPECT_TRUE(names(refusal_of("zero_axis.urdf"), "zero_axis.urdf", {"joint 'j1'", "axis"}));
}

}  // namespace
}  // namespace graspdb
