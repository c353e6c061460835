// Joints written as URDF-like origin + axis rows beside GraspIt!'s DH rows (spec.hpp), the
// rotation helpers a table is written with (placement.hpp), and fixed joints.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "graspdb/contact/point_with_friction.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/geometry/convex_shapes.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/placement.hpp"
#include "graspdb/hand/spec.hpp"
#include "hand/parallel_jaw.hpp"
#include "support/error_message.hpp"

namespace graspdb {
namespace {

constexpr double pi = std::numbers::pi;

// One DH row's numbers: theta = value + offset, then Tz(d) Tx(a) Rx(alpha).
struct DhRow {
  JointKind kind;
  int dof;
  double ratio, offset, d, a, alpha, lower, upper;
};

// A chain of every kind of DH row: a twist, a plain hinge, a twisted prismatic slide, a
// coupled hinge (DOF 1 again, at half rate).
constexpr std::array<DhRow, 4> frame_test_rows{{
    {JointKind::revolute, 0, 1.0, 0.3, 0.01, 0.02, pi / 2, -1.0, 1.0},
    {JointKind::revolute, 1, 1.0, -0.2, 0.0, 0.05, 0.0, 0.0, 1.5},
    {JointKind::prismatic, 2, 1.0, 0.4, 0.005, 0.01, -pi / 2, 0.0, 0.03},
    {JointKind::revolute, 1, 0.5, 0.0, 0.002, 0.03, 0.7, 0.0, 0.75},
}};

// The parts both spellings of the test arm share.
struct FrameTestArmBase {
  using contact_model = PointWithFriction<8>;
  static constexpr int dof = 3;
  static constexpr int eigengrasp_dim = 1;
  static constexpr int chain_count = 1;
  static constexpr int link_count = 5;
  static constexpr std::array<DofSpec, dof> dofs{{
      {"a", -1.0, 1.0, 1.0, DofKind::rigid},
      {"b", 0.0, 1.5, 1.0, DofKind::rigid},
      {"c", 0.0, 0.03, 1.0, DofKind::rigid},
  }};
  static std::vector<LinkSpec> links_on(const std::array<int, 4>& joint) {
    const auto ball = [](double x) {
      Pose offset = Pose::Identity();
      offset.translation() = Vec3(x, 0.002, -0.001);
      return PlacedShape{Sphere(0.004), offset};
    };
    std::vector<LinkSpec> out{{"palm", -1, -1, {ball(0.0)}, LinkContact::point, 0.5, false}};
    for (int k = 0; k < 4; ++k) {
      out.push_back({"link", 0, joint[static_cast<std::size_t>(k)], {ball(-0.01 * k)}, LinkContact::point, 0.5, false});
    }
    return out;
  }
  static Eigen::Matrix<double, dof, eigengrasp_dim> eigengrasp_basis() {
    return Eigen::Matrix<double, dof, eigengrasp_dim>::Ones();
  }
  static Eigen::Matrix<double, dof, 1> eigengrasp_origin() { return Eigen::Matrix<double, dof, 1>::Zero(); }
  static Pose approach_frame() { return Pose::Identity(); }
};

// The arm as GraspIt! writes it: one DH row per joint, the chain base a row-major rotation
// (a quarter turn about x), each link on its joint.
struct DhArm : FrameTestArmBase {
  static constexpr std::string_view name = "dh-arm-test";
  static constexpr int joint_count = 4;
  static constexpr std::array<JointSpec, joint_count> joints = [] {
    std::array<JointSpec, joint_count> out{};
    for (std::size_t j = 0; j < out.size(); ++j) {
      const DhRow& r = frame_test_rows[j];
      out[j] = JointSpec{0, r.dof, r.ratio, r.offset, r.d, r.a, r.alpha, r.lower, r.upper, r.kind};
    }
    return out;
  }();
  static constexpr std::array<ChainSpec, chain_count> chains{{
      {{0.01, -0.02, 0.03}, {1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0}},
  }};
  static std::vector<LinkSpec> links() { return links_on({0, 1, 2, 3}); }
};

// The same arm as a URDF writes it: each DH row becomes a moving joint whose frame is turned
// by rpy (pi/2, 0, offset), so that its axis is the frame's y, and a fixed joint at
// xyz (a, d, 0), rpy (alpha - pi/2, 0, 0) carrying the link. In formulas, Rz(offset) Rx(pi/2)
// Rot_y(v) = Rz(v + offset) Rx(pi/2), and Rx(pi/2) [Rx(alpha - pi/2), (a, d, 0)] is the DH
// tail [Rx(alpha), (a, 0, d)]. The chain base is the same quarter turn as roll-pitch-yaw.
struct UrdfArm : FrameTestArmBase {
  static constexpr std::string_view name = "urdf-arm-test";
  static constexpr int joint_count = 8;
  static constexpr std::array<JointSpec, joint_count> joints = [] {
    std::array<JointSpec, joint_count> out{};
    for (std::size_t j = 0; j < frame_test_rows.size(); ++j) {
      const DhRow& r = frame_test_rows[j];
      const Origin turned{.rpy = {pi / 2, 0.0, r.offset}};
      const std::array<double, 3> y{0.0, 1.0, 0.0};
      out[2 * j] = r.kind == JointKind::revolute
                       ? revolute_joint("moving", 0, r.dof, turned, y, {r.lower, r.upper}, r.ratio)
                       : prismatic_joint("moving", 0, r.dof, turned, y, {r.lower, r.upper}, r.ratio);
      out[2 * j + 1] = fixed_joint("carrying", 0, {.xyz = {r.a, r.d, 0.0}, .rpy = {r.alpha - pi / 2, 0.0, 0.0}});
    }
    return out;
  }();
  static constexpr std::array<ChainSpec, chain_count> chains{{
      chain_at({.xyz = {0.01, -0.02, 0.03}, .rpy = {pi / 2, 0.0, 0.0}}),
  }};
  static std::vector<LinkSpec> links() { return links_on({1, 3, 5, 7}); }
};

double max_difference(const Pose& a, const Pose& b) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff(); }

template <HandModel H>
typename Hand<H>::Dofs random_dofs(const Hand<H>& hand, Rng& rng) {
  typename Hand<H>::Dofs q;
  for (int d = 0; d < Hand<H>::dof; ++d) q[d] = rng.uniform(hand.lower()[d], hand.upper()[d]);
  return q;
}

TEST(JointFrames, OriginAxisRowsGiveTheDhRowsLinkPoses) {
  const Hand<DhArm> dh;
  const Hand<UrdfArm> urdf;
  EXPECT_EQ(dh.lower(), urdf.lower());
  EXPECT_EQ(dh.upper(), urdf.upper());
  Hand<DhArm>::LinkPoses dh_poses;
  Hand<UrdfArm>::LinkPoses urdf_poses;
  Rng rng(15);
  double worst = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const Hand<DhArm>::Dofs q = random_dofs(dh, rng);
    dh.forward_kinematics(dh.joint_values(q), dh_poses);
    urdf.forward_kinematics(urdf.joint_values(q), urdf_poses);
    for (int k = 0; k < DhArm::link_count; ++k) {
      worst = std::max(worst, max_difference(dh_poses[static_cast<std::size_t>(k)],
                                             urdf_poses[static_cast<std::size_t>(k)]));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(JointFrames, DhRowIsExactlyRzTzTxRx) {
  // A DH row keeps its old arithmetic bit for bit: Rz(theta) times the tail Tz(d) Tx(a) Rx(alpha).
  const Hand<DhArm> hand;
  for (const double value : {-0.7, 0.0, 0.25, 1.3}) {
    const JointSpec& s = hand.joint(0);
    Pose rz = Pose::Identity();
    rz.linear() = Eigen::AngleAxisd(value + s.offset, Vec3::UnitZ()).toRotationMatrix();
    Pose tail = Pose::Identity();
    tail.translation() = Vec3(s.a, 0.0, s.d);
    tail.linear() = Eigen::AngleAxisd(s.alpha, Vec3::UnitX()).toRotationMatrix();
    EXPECT_EQ((rz * tail).matrix(), hand.joint_transform(0, value).matrix()) << value;
    EXPECT_EQ(hand.joint_origin(0).matrix(), Pose::Identity().matrix());
    EXPECT_EQ(hand.joint_axis(0), Vec3::UnitZ());
  }
}

TEST(JointFrames, ReachBoundsEveryLinkPointsSpeedForAnyAxis) {
  // reach(j, k) bounds how far link k's points move per unit of joint j (turning about the
  // frame's y axis, sliding along it), over postures drawn at random.
  const Hand<UrdfArm> hand;
  Hand<UrdfArm>::LinkPoses before, after;
  Rng rng(16);
  constexpr double step = 1e-7;
  for (int i = 0; i < 200; ++i) {
    const Hand<UrdfArm>::JointValues v = hand.joint_values(random_dofs(hand, rng));
    hand.forward_kinematics(v, before);
    for (int j = 0; j < UrdfArm::joint_count; ++j) {
      if (!hand.follows_dof(j)) continue;
      Hand<UrdfArm>::JointValues moved = v;
      moved[j] += step;
      hand.forward_kinematics(moved, after);
      for (int k = 1; k < UrdfArm::link_count; ++k) {
        const PlacedShape& shape = hand.shapes()[static_cast<std::size_t>(hand.link_shapes(k).first)];
        // A point on the ball bounding the shape, in a random direction.
        const Vec3 direction = Vec3(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)).normalized();
        const Vec3 p = shape.offset.translation() + 0.004 * direction;
        const double moved_by = (after[static_cast<std::size_t>(k)] * p - before[static_cast<std::size_t>(k)] * p).norm();
        EXPECT_LE(moved_by, hand.reach(j, k) * step * (1.0 + 1e-6) + 1e-15) << "joint " << j << " link " << k;
        if (!hand.moves(j, k)) {
          EXPECT_EQ(moved_by, 0.0) << "joint " << j << " link " << k;
        }
      }
    }
  }
}

// --- rotations as a table writes them ---------------------------------------------------

TEST(JointFrames, RollPitchYawTurnsAboutFixedXThenYThenZ) {
  // URDF's convention: R = Rz(yaw) Ry(pitch) Rx(roll).
  EXPECT_LT((rpy_rotation({pi / 2, 0.0, 0.0}) * Vec3::UnitY() - Vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((rpy_rotation({0.0, pi / 2, 0.0}) * Vec3::UnitZ() - Vec3::UnitX()).norm(), 1e-15);
  EXPECT_LT((rpy_rotation({0.0, 0.0, pi / 2}) * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-15);
  // Roll first: x stays under the roll, the pitch tips it down to -z... then yaw leaves -z.
  EXPECT_LT((rpy_rotation({0.3, pi / 2, 0.7}) * Vec3::UnitX() + Vec3::UnitZ()).norm(), 1e-15);
  Rng rng(17);
  for (int i = 0; i < 100; ++i) {
    const std::array<double, 3> rpy{rng.uniform(-pi, pi), rng.uniform(-pi / 2, pi / 2), rng.uniform(-pi, pi)};
    const Vec3 v(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    const Vec3 one_at_a_time = Eigen::AngleAxisd(rpy[2], Vec3::UnitZ()) *
                               (Eigen::AngleAxisd(rpy[1], Vec3::UnitY()) * (Eigen::AngleAxisd(rpy[0], Vec3::UnitX()) * v));
    const Mat3 r = rpy_rotation(rpy);
    EXPECT_LT((r * v - one_at_a_time).norm(), 1e-15);
    EXPECT_LT((r * r.transpose() - Mat3::Identity()).norm(), 4e-15);
    // Eigen's z-y-x Euler angles of it give back the same rotation.
    const Vec3 zyx = r.eulerAngles(2, 1, 0);
    EXPECT_LT((rpy_rotation({zyx[2], zyx[1], zyx[0]}) - r).norm(), 1e-14);
  }
}

TEST(JointFrames, AxisAngleIsEigensWithTheAxisNormalised) {
  Rng rng(18);
  for (int i = 0; i < 100; ++i) {
    const std::array<double, 3> axis{rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)};
    const double angle = rng.uniform(-pi, pi);
    const Mat3 r = axis_angle_rotation({axis, angle});
    const Vec3 u = to_vec3(axis).normalized();
    EXPECT_LT((r - Eigen::AngleAxisd(angle, u).toRotationMatrix()).norm(), 1e-15);
    EXPECT_LT((r * u - u).norm(), 1e-15);  // the axis stays
    const Vec3 across = u.unitOrthogonal();
    EXPECT_NEAR((r * across).dot(across), std::cos(angle), 1e-15);
  }
  EXPECT_EQ(axis_angle_rotation({{0.0, 0.0, 0.0}, 0.0}), Mat3::Identity());
  const Pose placed = axis_angle_pose({0.1, 0.2, 0.3}, {{0.0, 0.0, 2.0}, pi / 2});
  EXPECT_LT((placed * Vec3::UnitX() - Vec3(0.1, 1.2, 0.3)).norm(), 1e-15);
}

TEST(JointFrames, ChainBasesComposeTheirRotationForms) {
  const std::array<double, 3> xyz{0.01, -0.02, 0.03};
  const Pose rpy_base = chain_base_pose(chain_at({.xyz = xyz, .rpy = {0.1, -0.4, 2.0}}));
  EXPECT_LT((rpy_base.linear() - rpy_rotation({0.1, -0.4, 2.0})).norm(), 1e-15);
  EXPECT_EQ(rpy_base.translation(), to_vec3(xyz));
  EXPECT_EQ(origin_pose({xyz, {0.1, -0.4, 2.0}}).matrix(), rpy_base.matrix());
  const Pose turned = chain_base_pose(chain_at(xyz, {{1.0, 1.0, 0.0}, 0.5}));
  EXPECT_LT((turned.linear() - Eigen::AngleAxisd(0.5, Vec3(1.0, 1.0, 0.0).normalized()).toRotationMatrix()).norm(), 1e-15);
  // A row-major rotation alone is taken exactly; the forms compose left to right.
  const ChainSpec row_major{xyz, {0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0}};
  EXPECT_EQ(chain_base_pose(row_major).linear(), rotation_from(row_major.rotation));
  ChainSpec all = row_major;
  all.rpy = {0.2, 0.0, 0.0};
  all.axis_angle = {{0.0, 1.0, 0.0}, 0.3};
  EXPECT_LT((chain_base_pose(all).linear() - rotation_from(row_major.rotation) * rpy_rotation(all.rpy) *
                                                 axis_angle_rotation(all.axis_angle)).norm(),
            1e-15);
}

// --- fixed joints ------------------------------------------------------------------------

TEST(JointFrames, FixedJointCarriesItsLinkRigidly) {
  using test_hands::ParallelJaw;
  const Hand<ParallelJaw> hand;
  Hand<ParallelJaw>::LinkPoses poses;
  Pose up = Pose::Identity();
  up.translation() = Vec3(0.0, 0.0, ParallelJaw::pad_z);
  Rng rng(19);
  for (int i = 0; i < 100; ++i) {
    const Hand<ParallelJaw>::Dofs q = random_dofs(hand, rng);
    const auto v = hand.joint_values(q);
    EXPECT_EQ(v[1], 0.0);
    EXPECT_EQ(v[3], 0.0);
    hand.forward_kinematics(v, poses);
    EXPECT_LT(max_difference(poses[ParallelJaw::left_pad], poses[ParallelJaw::left_finger] * up), 1e-15);
    EXPECT_LT(max_difference(poses[ParallelJaw::right_pad], poses[ParallelJaw::right_finger] * up), 1e-15);
  }
  // It moves nothing; the pad moves with the finger's slide at unit speed.
  EXPECT_FALSE(hand.follows_dof(1));
  EXPECT_FALSE(hand.moves(1, ParallelJaw::left_pad));
  EXPECT_EQ(hand.reach(1, ParallelJaw::left_pad), 0.0);
  EXPECT_TRUE(hand.moves(0, ParallelJaw::left_pad));
  EXPECT_EQ(hand.reach(0, ParallelJaw::left_pad), 1.0);
}

// The jaw with a fixed joint that names a DOF, and with a moving joint of no axis.
struct FixedWithDof : test_hands::ParallelJaw {
  static constexpr std::array<JointSpec, joint_count> joints = [] {
    std::array<JointSpec, joint_count> out = test_hands::ParallelJaw::joints;
    out[1].dof = 0;
    return out;
  }();
};
struct ZeroAxis : test_hands::ParallelJaw {
  static constexpr std::array<JointSpec, joint_count> joints = [] {
    std::array<JointSpec, joint_count> out = test_hands::ParallelJaw::joints;
    out[2].axis = {0.0, 0.0, 0.0};
    return out;
  }();
};

TEST(JointFrames, FixedJointWithADofIsRefused) {
  const std::string message = test::error_message([] { const Hand<FixedWithDof> hand; });
  EXPECT_NE(message.find("parallel-jaw-test"), std::string::npos) << message;
  EXPECT_NE(message.find("joint 1"), std::string::npos) << message;
  EXPECT_NE(message.find("dof must be -1"), std::string::npos) << message;
}

TEST(JointFrames, ZeroAxisIsRefused) {
  const std::string message = test::error_message([] { const Hand<ZeroAxis> hand; });
  EXPECT_NE(message.find("joint 2"), std::string::npos) << message;
  EXPECT_NE(message.find("axis has zero length"), std::string::npos) << message;
}

}  // namespace
}  // namespace graspdb
