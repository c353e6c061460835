// The built-in Barrett (barrett.hpp: GraspIt!'s DH rows and breakaway coupling) against the real
// BH8-280's URDF (examples/data/hands/barrett-bh8-280/bhand_model.urdf, read through urdfdom):
// the map of barrett_urdf_map.hpp checked by both files' own forward kinematics, and the built-in
// link shapes checked against the URDF's collision bodies.
//
// Tolerances: the URDF writes pi/2 as 1.5708 (3.7e-6 rad short) and its lengths to 1 um, so a
// link frame 200 mm out along a finger may sit about 1 um and 1e-5 rad from the exact map; the
// checks allow 2 um and 2e-5 rad.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "graspdb/collision/shape_pair.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/urdf/barrett_urdf_map.hpp"
#include "graspdb/hand/urdf/read_urdf_hand.hpp"
#include "graspdb/hand/urdf/urdf_dofs.hpp"
#include "graspdb/hand/urdf/urdf_kinematics.hpp"

#include "support/angles.hpp"
#include "support/error_message.hpp"

namespace graspdb {
namespace {

using BarrettHand = Hand<Barrett<Metal>>;
using test::deg;

constexpr double frame_tolerance = 2e-6;     // m
constexpr double rotation_tolerance = 2e-5;  // rad
constexpr int samples = 1000;

// The URDF read once, with the URDF link of every built-in link and the URDF DOF of every
// built-in joint, both found by name.
struct BarrettUrdfFile {
  UrdfHand hand;
  UrdfDofs dofs;
  std::array<std::size_t, 9> link_of{};
  std::array<std::size_t, 8> dof_of_joint{};
};

const BarrettUrdfFile& barrett_urdf() {
  static const BarrettUrdfFile urdf = [] {
    BarrettUrdfFile u;
    u.hand = read_urdf_hand(std::filesystem::path(GRASPDB_EXAMPLES_DATA_DIR) /
                            "hands/barrett-bh8-280/bhand_model.urdf");
    u.dofs = urdf_dofs(u.hand);
    for (std::size_t k = 0; k < 9; ++k) {
      const auto at =
          std::find_if(u.hand.links.begin(), u.hand.links.end(),
                       [&](const UrdfLink& l) { return l.name == barrett_urdf_link_names[k]; });
      if (at == u.hand.links.end())
        throw std::runtime_error("no URDF link " + std::string(barrett_urdf_link_names[k]));
      u.link_of[k] = static_cast<std::size_t>(at - u.hand.links.begin());
    }
    const BarrettHand built_in;
    for (std::size_t j = 0; j < 8; ++j) {
      const auto joint =
          detail::urdf_joint_index(u.hand, std::string(built_in.joint(static_cast<int>(j)).name));
      if (!joint)
        throw std::runtime_error("no URDF joint " +
                                 std::string(built_in.joint(static_cast<int>(j)).name));
      const auto d = std::find(u.dofs.joint_of_dof.begin(), u.dofs.joint_of_dof.end(), *joint);
      u.dof_of_joint[j] = static_cast<std::size_t>(d - u.dofs.joint_of_dof.begin());
    }
    return u;
  }();
  return urdf;
}

// The URDF's link poses (base_link frame) at the URDF's values of the built-in's joints.
std::vector<Pose> barrett_urdf_poses(const BarrettJointValues& urdf_values) {
  const BarrettUrdfFile& u = barrett_urdf();
  std::vector<double> dof_values(u.dofs.size(), 0.0);
  for (std::size_t j = 0; j < 8; ++j)
    dof_values[u.dof_of_joint[j]] = urdf_values[static_cast<Eigen::Index>(j)];
  return urdf_link_poses(u.hand, u.dofs, dof_values);
}

double rotation_error(const Mat3& a, const Mat3& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

struct Disagreement {
  double translation = 0.0;
  double rotation = 0.0;
  double fingertip = 0.0;
};

// How far the built-in hand's link frames and fingertips at joint values `v` are from the URDF's
// at `urdf_values`, both in the URDF's base_link frame.
Disagreement disagreement(const BarrettHand& hand, const BarrettHand::JointValues& v,
                          const BarrettJointValues& urdf_values) {
  BarrettHand::LinkPoses built_in;
  hand.forward_kinematics(v, built_in);
  const std::vector<Pose> urdf = barrett_urdf_poses(urdf_values);
  const Pose palm_in_base = barrett_link_in_urdf(0);
  Disagreement worst;
  for (int k = 0; k < BarrettHand::link_count; ++k) {
    const Pose expected =
        urdf[barrett_urdf().link_of[static_cast<std::size_t>(k)]] * barrett_link_in_urdf(k);
    const Pose got = palm_in_base * built_in[static_cast<std::size_t>(k)];
    worst.translation =
        std::max(worst.translation, (got.translation() - expected.translation()).norm());
    worst.rotation = std::max(worst.rotation, rotation_error(got.linear(), expected.linear()));
  }
  for (int c = 0; c < BarrettHand::chain_count; ++c) {
    const int tip = hand.chain_tip(c);
    const Vec3 got = palm_in_base * built_in[static_cast<std::size_t>(tip)] * hand.fingertip(c);
    const Vec3 expected = urdf[barrett_urdf().link_of[static_cast<std::size_t>(tip)]] *
                          barrett_link_in_urdf(tip) * hand.fingertip(c);
    worst.fingertip = std::max(worst.fingertip, (got - expected).norm());
  }
  return worst;
}

// The same at the mapped values, `barrett_urdf_joint_values(v)`.
Disagreement disagreement(const BarrettHand& hand, const BarrettHand::JointValues& v) {
  return disagreement(hand, v, barrett_urdf_joint_values(v));
}

void expect_agreement(const Disagreement& d) {
  EXPECT_LT(d.translation, frame_tolerance);
  EXPECT_LT(d.rotation, rotation_tolerance);
  EXPECT_LT(d.fingertip, frame_tolerance);
}

TEST(BarrettUrdfOracle, LinkFramesAndFingertipsAgreeOverRandomDofVectors) {
  const BarrettHand hand;
  std::mt19937_64 rng(15);
  Disagreement worst;
  for (int i = 0; i < samples; ++i) {
    BarrettHand::Dofs q;
    for (int d = 0; d < BarrettHand::dof; ++d) {
      q[d] = std::uniform_real_distribution<double>(hand.lower()[d], hand.upper()[d])(rng);
    }
    const Disagreement d = disagreement(hand, hand.joint_values(q));
    expect_agreement(d);
    worst = {std::max(worst.translation, d.translation), std::max(worst.rotation, d.rotation),
             std::max(worst.fingertip, d.fingertip)};
  }
  RecordProperty("max_frame_error_um", std::to_string(1e6 * worst.translation));
  RecordProperty("max_fingertip_error_um", std::to_string(1e6 * worst.fingertip));
  // The map is not exact: the URDF's 1.5708 shows, far below the tolerance.
  EXPECT_GT(worst.fingertip, 1e-8);
}

TEST(BarrettUrdfOracle, AgreeWhenTheBreakawayLetsTheDistalLinksCloseOnAlone) {
  // A stopped proximal link holds its value while the distal one follows the DOF: distal joint
  // values anywhere in [0, 48 deg] whatever the proximal one.
  const BarrettHand hand;
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> spread(0.0, std::numbers::pi), proximal(0.0, 144.0 * deg),
      distal(0.0, 48.0 * deg);
  for (int i = 0; i < samples; ++i) {
    BarrettHand::JointValues v;
    v << spread(rng), proximal(rng), distal(rng), 0.0, proximal(rng), distal(rng), proximal(rng),
        distal(rng);
    v[3] = v[0];
    expect_agreement(disagreement(hand, v));
  }
}

TEST(BarrettUrdfOracle, TheCheckFailsForAWrongSignOrZero) {
  // The check above can fail: turn the URDF's F2 knuckle the other way, or shift its F1 medial
  // zero by a tenth of a degree, and the frames part by millimetres or a tenth of one.
  const BarrettHand hand;
  const BarrettHand::JointValues v = hand.joint_values(BarrettHand::Dofs(0.7, 1.1, 0.4, 0.9));
  const BarrettJointValues mapped = barrett_urdf_joint_values(v);
  ASSERT_LT(disagreement(hand, v, mapped).translation, frame_tolerance);
  BarrettJointValues spread_the_other_way = mapped;
  spread_the_other_way[3] = -mapped[3];
  EXPECT_GT(disagreement(hand, v, spread_the_other_way).translation, 0.05);
  BarrettJointValues medial_off = mapped;
  medial_off[1] += 0.1 * deg;
  EXPECT_GT(disagreement(hand, v, medial_off).fingertip, 1e-4);
}

TEST(BarrettUrdfOracle, ALinkOutsideTheHandIsRefused) {
  EXPECT_THAT(test::error_message([] { barrett_link_in_urdf(-1); }),
              testing::HasSubstr("-1 is not in [0, 9)"));
  EXPECT_THAT(test::error_message([] { barrett_link_in_urdf(9); }),
              testing::AllOf(testing::HasSubstr("barrett_link_in_urdf"),
                             testing::HasSubstr("9 is not in [0, 9)")));
}

TEST(BarrettUrdfOracle, LinkLengthsAgree) {
  // Measured on the URDF's own kinematics: the spread axes 25 mm either side of the palm centre,
  // the proximal axes 50 mm out from them (GraspIt!'s knuckle a = 50 mm) and the distal axes
  // 70.0003 mm (F1, thumb) and 70.00004 mm (F2) beyond (GraspIt!'s a = 70 mm).
  const BarrettUrdfFile& u = barrett_urdf();
  const BarrettHand hand;
  const std::vector<Pose> urdf = barrett_urdf_poses(
      barrett_urdf_joint_values(hand.joint_values(BarrettHand::Dofs(0.4, 0.6, 0.8, 1.0))));
  const auto at = [&](int k) { return urdf[u.link_of[static_cast<std::size_t>(k)]].translation(); };
  for (const int knuckle : {1, 4}) {
    EXPECT_NEAR(std::abs(at(knuckle).x()), 0.025, 1e-9);
    EXPECT_NEAR(at(knuckle).y(), 0.0, 1e-9);
  }
  // The URDF's medial link frame sits on the proximal axis, its distal link frame on the distal.
  const std::array<std::array<int, 3>, 3> chains{{{1, 2, 3}, {4, 5, 6}, {-1, 7, 8}}};
  const std::array<double, 3> medial_length{0.0700003150, 0.0700000437, 0.0700003150};
  for (std::size_t c = 0; c < 3; ++c) {
    const auto [knuckle, proximal, distal] = chains[c];
    if (knuckle > 0) {
      const Vec3 out = at(proximal) - at(knuckle);
      EXPECT_NEAR(std::hypot(out.x(), out.y()), 0.050, 1e-9) << c;
    }
    EXPECT_NEAR((at(distal) - at(proximal)).norm(), medial_length[c], 1e-9) << c;
    EXPECT_NEAR((at(distal) - at(proximal)).norm(), 0.070, 1e-6) << c;
  }
}

TEST(BarrettUrdfOracle, TheBuiltInsClosingRangeReachesPastTheUrdfsLimits) {
  const BarrettUrdfFile& u = barrett_urdf();
  const BarrettHand hand;
  const auto urdf_limits = [&](std::size_t j) {
    const UrdfJoint& joint = u.hand.joints[u.dofs.joint_of_dof[u.dof_of_joint[j]]];
    return std::array<double, 2>{joint.lower, joint.upper};
  };
  // Open, at either spread limit, every joint is within the URDF's limits (the spread to the
  // URDF's 3.14 written for pi).
  for (const double spread : {0.0, std::numbers::pi}) {
    const BarrettJointValues open =
        barrett_urdf_joint_values(hand.joint_values(BarrettHand::Dofs(spread, 0, 0, 0)));
    for (std::size_t j = 0; j < 8; ++j) {
      EXPECT_GE(open[static_cast<Eigen::Index>(j)], urdf_limits(j)[0] - 0.0016) << j;
      EXPECT_LE(open[static_cast<Eigen::Index>(j)], urdf_limits(j)[1] + 0.0016) << j;
    }
  }
  // Closed to 144 deg, the medial joints pass the URDF's -2.44 by 6.74 deg (F2: 6.41 deg), the
  // distal ones its -0.785 by 3.02 deg.
  const double q = hand.upper()[1];
  const BarrettJointValues closed =
      barrett_urdf_joint_values(hand.joint_values(BarrettHand::Dofs(0, q, q, q)));
  const double f1_zero = std::atan2(3.0, 69.936), f2_zero = std::atan2(3.4087, 69.917);
  EXPECT_NEAR(closed[1], -(q + 5.0 * deg - f1_zero), 1e-12);
  EXPECT_NEAR(closed[4], -(q + 5.0 * deg - f2_zero), 1e-12);
  EXPECT_NEAR(urdf_limits(1)[0] - closed[1], 6.742 * deg, 0.001 * deg);
  EXPECT_NEAR(urdf_limits(4)[0] - closed[4], 6.407 * deg, 0.001 * deg);
  EXPECT_NEAR(closed[2], -48.0 * deg, 1e-12);
  EXPECT_NEAR(urdf_limits(2)[0] - closed[2], 48.0 * deg - 0.785, 1e-12);
}

}  // namespace
}  // namespace graspdb
