// Specification of how a graspdb grasp becomes a moveit_msgs/Grasp (exchange/moveit_grasp.hpp):
// the palm's pose in the object frame, joint values named and ordered as the hand's joints,
// the approach along the hand's approach axis over the pre-grasp to grasp distance, the retreat
// back along it, epsilon as the quality; a grasp of the wrong size is refused by name.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "exchange/real_grasp.hpp"
#include "graspdb/exchange/moveit_grasp.hpp"
#include "graspdb/hand/hand_state.hpp"
#include "graspdb/hand/human.hpp"
#include "support/error_message.hpp"

namespace graspdb {
namespace {

TEST(MoveItGrasp, NamesTheBarrettJointsAsItsUrdfDoes) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  const MoveItGrasp m = moveit_grasp(hand, test::exchange_grasp(), "g", {}, "test");
  const std::vector<std::string> urdf{"finger_1_prox_joint", "finger_1_med_joint", "finger_1_dist_joint",
                                      "finger_2_prox_joint", "finger_2_med_joint", "finger_2_dist_joint",
                                      "finger_3_med_joint",  "finger_3_dist_joint"};
  EXPECT_EQ(m.grasp_posture.joint_names, urdf);
  EXPECT_EQ(m.pre_grasp_posture.joint_names, urdf);
}

TEST(MoveItGrasp, PosturesAreTheJointValuesInTheHandsJointOrder) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  const Grasp g = test::exchange_grasp();
  const MoveItGrasp m = moveit_grasp(hand, g, "g", {}, "test");
  EXPECT_EQ(m.grasp_posture.positions, g.grasp_joints);
  Hand<test::ExchangeHand>::Dofs pre;
  for (int d = 0; d < pre.size(); ++d) pre[d] = g.pregrasp_dofs[static_cast<std::size_t>(d)];
  const auto joints = hand.joint_values(pre);
  ASSERT_EQ(m.pre_grasp_posture.positions.size(), 8u);
  for (int j = 0; j < 8; ++j) EXPECT_EQ(m.pre_grasp_posture.positions[static_cast<std::size_t>(j)], joints[j]);
  // The real grasp closed the fingers from the open pre-grasp.
  EXPECT_GT(m.grasp_posture.positions[1], m.pre_grasp_posture.positions[1] + 0.1);
  EXPECT_EQ(m.grasp_posture.time_from_start, 0.5);
}

TEST(MoveItGrasp, ThePoseIsThePalmInTheObjectFrame) {
  const auto& hand = shared_hand<Human>();
  Grasp g;
  g.pregrasp_dofs.assign(20, 0.1);
  g.grasp_joints.assign(20, 0.2);
  g.grasp_pose.linear() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  g.grasp_pose.translation() = Vec3(0.1, -0.2, 0.3);
  MoveItOptions options;
  options.frame_id = "mug";
  const MoveItGrasp m = moveit_grasp(hand, g, "g", options, "test");
  HandState<Human> s;
  s.pose = g.grasp_pose;
  EXPECT_LT((m.grasp_pose.matrix() - palm_pose(hand, s).matrix()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(m.pose_frame_id, "mug");
  EXPECT_EQ(m.pre_grasp_approach.frame_id, "palm");
  // The human hand approaches along -y of its palm frame.
  EXPECT_EQ(m.pre_grasp_approach.direction, Vec3(0.0, -1.0, 0.0));
  EXPECT_EQ(m.grasp_posture.joint_names.front(), "index_abduction_joint");
  EXPECT_EQ(m.grasp_posture.joint_names.back(), "thumb_ip_joint");
}

TEST(MoveItGrasp, ApproachesAlongTheApproachAxisOverThePregraspDistance) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  const Grasp g = test::exchange_grasp();
  MoveItOptions options;
  options.hand_frame_id = "bh_base_link";
  const MoveItGrasp m = moveit_grasp(hand, g, "g", options, "test");
  // From 20 cm above the centre of a 4 cm ball: at most the 16 cm down to its top.
  const double travelled = (g.grasp_pose.translation() - g.pregrasp_pose.translation()).norm();
  EXPECT_GT(travelled, 0.01);
  EXPECT_LT(travelled, 0.161);
  EXPECT_EQ(m.pre_grasp_approach.desired_distance, travelled);
  EXPECT_EQ(m.pre_grasp_approach.min_distance, travelled);
  EXPECT_EQ(m.pre_grasp_approach.direction, Vec3::UnitZ());
  EXPECT_EQ(m.pre_grasp_approach.frame_id, "bh_base_link");
  // In the object frame the approach points down, toward the ball.
  EXPECT_LT((m.grasp_pose.linear() * m.pre_grasp_approach.direction - Vec3(0, 0, -1)).norm(), 1e-12);
  EXPECT_EQ(m.post_grasp_retreat.direction, -Vec3::UnitZ());
  EXPECT_EQ(m.post_grasp_retreat.desired_distance, travelled);
  EXPECT_EQ(m.post_place_retreat.direction, -Vec3::UnitZ());
  EXPECT_EQ(m.grasp_quality, g.epsilon);
  EXPECT_GT(m.grasp_quality, 0.0);
  EXPECT_EQ(m.max_contact_force, 0.0);
  EXPECT_TRUE(m.allowed_touch_objects.empty());
}

TEST(MoveItGrasp, AStandoffRaisesOnlyTheDesiredDistance) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  Grasp g = test::exchange_grasp();
  g.pregrasp_pose = g.grasp_pose;  // closed where it was placed, as the eigengrasp planner does
  MoveItOptions options;
  EXPECT_EQ(moveit_grasp(hand, g, "g", options, "test").pre_grasp_approach.desired_distance, 0.0);
  options.approach_standoff = 0.08;
  const MoveItGrasp m = moveit_grasp(hand, g, "g", options, "test");
  EXPECT_EQ(m.pre_grasp_approach.desired_distance, 0.08);
  EXPECT_EQ(m.pre_grasp_approach.min_distance, 0.0);
  EXPECT_EQ(m.post_grasp_retreat.desired_distance, 0.08);
  // A longer checked approach is kept.
  const Grasp far = test::exchange_grasp();
  const double travelled = (far.grasp_pose.translation() - far.pregrasp_pose.translation()).norm();
  options.approach_standoff = 0.5 * travelled;
  EXPECT_EQ(moveit_grasp(hand, far, "g", options, "test").pre_grasp_approach.desired_distance, travelled);
}

TEST(MoveItGrasp, RefusesAGraspOfAnotherSizeNamingTheKey) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  Grasp g = test::exchange_grasp();
  g.grasp_joints.pop_back();
  EXPECT_EQ(test::error_message([&] { moveit_grasp(hand, g, "g", {}, "r.json grasps.2"); }),
            "r.json grasps.2: grasp.joint_values: has 7 values, hand 'barrett-rubber' has 8");
  g = test::exchange_grasp();
  g.pregrasp_dofs.push_back(0.0);
  EXPECT_NE(test::error_message([&] { moveit_grasp(hand, g, "g", {}, "r.json"); }).find("pregrasp.dofs: has 5 values"),
            std::string::npos);
}

}  // namespace
}  // namespace graspdb
