#include "graspdb/hand/barrett.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/hand_state.hpp"

#include "support/angles.hpp"

namespace graspdb {
namespace {

using BarrettHand = Hand<Barrett<Rubber>>;
using test::deg;

// Positions of the F2 link frames derived by hand from the DH table of GraspIt!'s
// models/robots/Barrett/Barrett.xml:
// chain base (-25, 0, -1) mm; at spread s the knuckle axis turns the finger plane about +z_palm;
// in that plane the finger starts at radius 50 mm and bends up by the summed joint angles.
Vec3 f2_frame(double spread, double q, int link) {
  const Vec3 base(-0.025, 0.0, -0.001);
  // Knuckle x axis: Rz(spread + 90 deg) applied to x_palm, i.e. (-sin s, cos s, 0).
  const Vec3 out(-std::sin(spread), std::cos(spread), 0.0);
  const Vec3 up = Vec3::UnitZ();
  Vec3 p = base + 0.050 * out;
  if (link == 0) return p;
  const double a1 = q + 5.0 * deg;
  p += 0.070 * (std::cos(a1) * out + std::sin(a1) * up);
  if (link == 1) return p;
  const double a2 = a1 + q / 3.0 + 40.0 * deg;
  return p + 0.055 * (std::cos(a2) * out + std::sin(a2) * up);
}

// The thumb plane is fixed: it starts at (0, -50, -1) mm, points along -y and bends up.
Vec3 f3_frame(double q, int link) {
  const Vec3 out = -Vec3::UnitY();
  const Vec3 up = Vec3::UnitZ();
  Vec3 p(0.0, -0.050, -0.001);
  const double a1 = q + 5.0 * deg;
  p += 0.070 * (std::cos(a1) * out + std::sin(a1) * up);
  if (link == 0) return p;
  const double a2 = a1 + q / 3.0 + 40.0 * deg;
  return p + 0.055 * (std::cos(a2) * out + std::sin(a2) * up);
}

BarrettHand::LinkPoses poses_at(const BarrettHand& hand, const BarrettHand::Dofs& q) {
  BarrettHand::LinkPoses poses;
  hand.forward_kinematics(hand.joint_values(q), poses);
  return poses;
}

TEST(BarrettKinematics, LinkFramesMatchTheDhTableAtTheEigengraspOrigin) {
  const BarrettHand hand;
  const auto q = hand.eigengrasp_origin();
  const auto poses = poses_at(hand, q);
  for (int link = 0; link < 3; ++link) {
    EXPECT_LT((poses[4 + link].translation() - f2_frame(q[0], q[2], link)).norm(), 1e-12) << link;
  }
  for (int link = 0; link < 2; ++link) {
    EXPECT_LT((poses[7 + link].translation() - f3_frame(q[3], link)).norm(), 1e-12) << link;
  }
}

TEST(BarrettKinematics, FingertipsAtTheDofLimits) {
  const BarrettHand hand;
  for (const double spread : {0.0, std::numbers::pi}) {
    for (const double q : {0.0, 144.0 * deg}) {
      const auto poses = poses_at(hand, BarrettHand::Dofs(spread, q, q, q));
      EXPECT_LT((poses[6].translation() - f2_frame(spread, q, 2)).norm(), 1e-12);
      EXPECT_LT((poses[8].translation() - f3_frame(q, 1)).norm(), 1e-12);
      // F1 mirrors F2 through the plane x = 0.
      const Vec3 mirrored = poses[6].translation().cwiseProduct(Vec3(-1.0, 1.0, 1.0));
      EXPECT_LT((poses[3].translation() - mirrored).norm(), 1e-12);
    }
  }
  // Open and unspread, the F2 fingertip lies 50 + 70 cos 5 + 55 cos 45 mm out along +y.
  const auto open = poses_at(hand, BarrettHand::Dofs::Zero());
  EXPECT_NEAR(open[6].translation().y(),
              0.050 + 0.070 * std::cos(5.0 * deg) + 0.055 * std::cos(45.0 * deg), 1e-12);
}

TEST(BarrettKinematics, DistalJointFollowsAThirdOfTheDofPlusForty) {
  const BarrettHand hand;
  const auto v = hand.joint_values(BarrettHand::Dofs(0.3, 0.9, 1.2, 0.6));
  EXPECT_DOUBLE_EQ(v[1], 0.9);
  EXPECT_NEAR(v[2], 0.3, 1e-15);
  EXPECT_DOUBLE_EQ(v[0], 0.3);
  EXPECT_DOUBLE_EQ(v[3], 0.3);
  EXPECT_NEAR(v[7], 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(hand.joint(2).offset, 40.0 * deg);
}

TEST(BarrettKinematics, DofLimitsAndClamping) {
  const BarrettHand hand;
  EXPECT_EQ(hand.lower(), BarrettHand::Dofs::Zero());
  EXPECT_NEAR(hand.upper()[0], std::numbers::pi, 1e-15);
  EXPECT_NEAR(hand.upper()[1], 2.5132741228718345, 1e-15);
  const auto c = hand.clamp(BarrettHand::Dofs(-1.0, 3.0, 1.0, 2.6));
  EXPECT_EQ(c[0], 0.0);
  EXPECT_EQ(c[1], hand.upper()[1]);
  EXPECT_EQ(c[2], 1.0);
  EXPECT_EQ(c[3], hand.upper()[3]);
  // Autograsp closes the fingers and leaves the spread alone.
  EXPECT_EQ(hand.velocity(), BarrettHand::Dofs(0.0, 1.0, 1.0, 1.0));
}

TEST(BarrettEigengrasps, OriginAndBasisAreGraspItS) {
  const BarrettHand hand;
  EXPECT_EQ(hand.eigengrasp_origin(), BarrettHand::Dofs(1.13, 0.79, 0.79, 0.79));
  const auto q = eigengrasp_to_dofs(hand, BarrettHand::Amplitudes(0.2, std::sqrt(3.0) * 0.1));
  EXPECT_NEAR(q[0], 1.33, 1e-12);
  for (int d = 1; d < 4; ++d) EXPECT_NEAR(q[d], 0.89, 1e-12);
}

TEST(BarrettEigengrasps, AHugeClosingAmplitudeClosesEveryFingerFully) {
  const BarrettHand hand;
  const auto q = eigengrasp_to_dofs(hand, BarrettHand::Amplitudes(0.0, 40.0));
  for (int d = 1; d < 4; ++d) EXPECT_EQ(q[d], hand.upper()[d]);
}

TEST(BarrettEigengrasps, ProjectionIsLeastSquares) {
  const BarrettHand hand;
  const BarrettHand::Dofs q(0.5, 0.2, 0.8, 1.1);  // fingers unequal: off the subspace
  const auto a = dofs_to_eigengrasp(hand, q);
  EXPECT_NEAR(a[0], 0.5 - 1.13, 1e-12);
  EXPECT_NEAR(a[1], std::sqrt(3.0) * ((0.2 + 0.8 + 1.1) / 3.0 - 0.79), 1e-12);
}

TEST(BarrettModel, NamesAndMaterials) {
  EXPECT_EQ(Hand<Barrett<Metal>>::name(), "barrett-metal");
  EXPECT_EQ(Hand<Barrett<Rubber>>::name(), "barrett-rubber");
  const Hand<Barrett<Metal>> metal;
  for (const auto& link : metal.links()) EXPECT_EQ(link.mu, 0.4);
  const BarrettHand rubber;
  for (const auto& link : rubber.links()) EXPECT_EQ(link.mu, 1.0);
  EXPECT_EQ(rubber.chain_tip(0), 3);
  EXPECT_EQ(rubber.chain_tip(2), 8);
}

TEST(HandStateDistance, IsGraspItS) {
  const BarrettHand hand;
  auto a = HandState<Barrett<Rubber>>::at(hand, Pose::Identity(), hand.eigengrasp_origin());
  auto b = a;
  b.pose.translation() = Vec3(0.03, 0.0, 0.04);
  EXPECT_NEAR(state_distance(a, b, 0.1), 0.5, 1e-12);
  b.pose = Pose(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()));
  EXPECT_NEAR(state_distance(a, b, 0.1), 0.25, 1e-12);
  EXPECT_EQ(state_distance(a, a, 0.1), 0.0);
}

}  // namespace
}  // namespace graspdb
