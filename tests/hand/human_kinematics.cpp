// The 20-DOF human hand's tables and kinematics against values derived by hand from GraspIt!'s
// models/robots/HumanHand/HumanHand20DOF.xml with plain trigonometry, never through Hand's own
// DH code; DOF limits, velocities and clamping; both eigengrasp sets.

#include "graspdb/hand/human.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/hand.hpp"

#include "support/angles.hpp"

namespace graspdb {
namespace {

using HumanHand = Hand<Human>;
using Dofs = HumanHand::Dofs;
using test::deg;
constexpr double mm = 1e-3;

// The XML's finger tables (mm): base translation, flexion a1..a3, and the distal body's
// length (the fingertip lies 1 mm behind the DIP joint minus that length along the phalanx).
struct FingerTable {
  Vec3 base;
  std::array<double, 3> a;
  double distal_length;
};
const std::array<FingerTable, 4> fingers{{
    {{-140.06, 11.20, 36.42}, {-43.19, -29.56, -25.35}, 30.3},
    {{-145.66, 11.20, 8.40}, {-46.20, -30.99, -29.20}, 28.6},
    {{-145.66, 5.60, -19.61}, {-39.12, -28.31, -24.48}, 29.5},
    {{-134.46, -8.40, -42.02}, {-29.91, -21.10, -23.16}, 29.8},
}};

// A finger's link frame origins (m) and fingertip, by hand: T(p) Rx(-90) Rz(q0) Rx(90) is
// Ry(q0), so the finger plane is spanned by X = (cos q0, 0, -sin q0) and Y = +y_palm, and
// after flexions q1..qi the i-th segment of length a_i points along
// cos(q1 + .. + qi) X + sin(q1 + .. + qi) Y.
struct FingerPoints {
  std::array<Vec3, 3> frames;
  Vec3 tip;
};
FingerPoints finger_points(int c, const Dofs& q) {
  const FingerTable& f = fingers[static_cast<std::size_t>(c)];
  const double abduction = q[4 * c];
  const Vec3 x(std::cos(abduction), 0.0, -std::sin(abduction));
  const Vec3 y = Vec3::UnitY();
  FingerPoints out;
  Vec3 p = f.base;
  double angle = 0.0;
  for (int i = 0; i < 3; ++i) {
    angle += q[4 * c + 1 + i];
    p += f.a[static_cast<std::size_t>(i)] * (std::cos(angle) * x + std::sin(angle) * y);
    out.frames[static_cast<std::size_t>(i)] = mm * p;
  }
  const double tip_x = -f.a[2] + 1.0 - f.distal_length;
  out.tip = mm * (p + tip_x * (std::cos(angle) * x + std::sin(angle) * y));
  return out;
}

// GraspIt!'s thumb rotationMatrix, the nine numbers read column-major.
Mat3 thumb_base_rotation() {
  Mat3 r;
  r.col(0) = Vec3(-0.1486, -0.9003, 0.4089);
  r.col(1) = Vec3(0.2665, 0.3618, 0.8933);
  r.col(2) = Vec3(-0.9522, 0.2418, 0.1862);
  return r;
}

// The thumb's frame origins and tip by hand, axis by axis: a revolute joint turns the
// previous frame's x, y about its z by theta; alpha then turns y, z about the new x.
struct ThumbPoints {
  Vec3 thumb1, thumb2, thumb3, tip;
};
ThumbPoints thumb_points(const Dofs& q) {
  const Mat3 b = thumb_base_rotation();
  const Vec3 base(-50.62, -11.51, 18.93);
  Vec3 x = b.col(0), y = b.col(1), z = b.col(2);
  const auto turn = [&](double theta, double alpha) {
    const Vec3 nx = std::cos(theta) * x + std::sin(theta) * y;
    const Vec3 ny = -std::sin(theta) * x + std::cos(theta) * y;
    x = nx;
    y = std::cos(alpha) * ny + std::sin(alpha) * z;
    z = -std::sin(alpha) * ny + std::cos(alpha) * z;
  };
  turn(q[16], 90.0 * deg);                 // j16: a = 0
  turn(q[17] + 49.5 * deg, 44.0 * deg);    // j17: a = 52.1193
  const Vec3 p1 = base + 52.1193 * x;
  turn(q[18] + 5.0 * deg, 0.0);            // j18: a = 40.7638
  const Vec3 p2 = p1 + 40.7638 * x;
  turn(q[19] + 85.0 * deg, 90.0 * deg);    // j19: a = 0; thumb3 lies along the new z
  return {mm * p1, mm * p2, mm * p2, mm * (p2 + 33.2 * z)};
}

// The link index of chain c's i-th phalanx (palm is 0).
int link_of(int c, int i) { return 1 + 3 * c + i; }

void expect_matches_hand_derivation(const HumanHand& hand, const Dofs& q) {
  HumanHand::LinkPoses poses;
  hand.forward_kinematics(hand.joint_values(q), poses);
  const auto tips = Human::fingertips();
  for (int c = 0; c < 4; ++c) {
    const FingerPoints expected = finger_points(c, q);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT((poses[link_of(c, i)].translation() - expected.frames[i]).norm(), 1e-12)
          << "chain " << c << " link " << i;
    }
    EXPECT_LT((poses[link_of(c, 2)] * tips[c] - expected.tip).norm(), 1e-12) << "chain " << c;
  }
  // The hand uses the nearest rotation to GraspIt!'s four-digit matrix: 1e-4 at most per
  // entry, so within 2e-5 m over the thumb's 0.13 m.
  const ThumbPoints thumb = thumb_points(q);
  EXPECT_LT((poses[13].translation() - thumb.thumb1).norm(), 2e-5);
  EXPECT_LT((poses[14].translation() - thumb.thumb2).norm(), 2e-5);
  EXPECT_LT((poses[15].translation() - thumb.thumb3).norm(), 2e-5);
  EXPECT_LT((poses[15] * tips[4] - thumb.tip).norm(), 2e-5);
}

TEST(HumanKinematics, LinkFramesAndFingertipsMatchTheDhTablesAtTheEigengraspOrigin) {
  const HumanHand hand;
  expect_matches_hand_derivation(hand, hand.eigengrasp_origin());
}

TEST(HumanKinematics, LinkFramesAndFingertipsMatchTheDhTablesAtTheDofLimits) {
  const HumanHand hand;
  expect_matches_hand_derivation(hand, hand.lower());
  expect_matches_hand_derivation(hand, hand.upper());
  expect_matches_hand_derivation(hand, Dofs::Zero());
  // Mixed: abductions at one limit, flexions at the other.
  Dofs mixed = hand.upper();
  for (int c = 0; c < 4; ++c) mixed[4 * c] = hand.lower()[4 * c];
  expect_matches_hand_derivation(hand, mixed);
}

TEST(HumanKinematics, StraightIndexFingerReachesAlongMinusX) {
  const HumanHand hand;
  HumanHand::LinkPoses poses;
  hand.forward_kinematics(hand.joint_values(Dofs::Zero()), poses);
  // 43.19 + 29.56 + 25.35 mm of segments, then 30.3 - 25.35 - 1 mm of fingertip beyond.
  const Vec3 tip = poses[3] * Human::fingertips()[0];
  EXPECT_NEAR(tip.x(), -0.14006 - 0.09810 - 0.00395, 1e-12);
  EXPECT_NEAR(tip.y(), 0.01120, 1e-12);
  EXPECT_NEAR(tip.z(), 0.03642, 1e-12);
  // Flexing the MCP by 90 degrees turns the whole finger toward -y, onto the palm's side.
  Dofs bent = Dofs::Zero();
  bent[1] = 90.0 * deg;
  hand.forward_kinematics(hand.joint_values(bent), poses);
  EXPECT_NEAR(poses[3].translation().y(), 0.01120 - 0.09810, 1e-12);
  EXPECT_NEAR(poses[3].translation().x(), -0.14006, 1e-12);
}

TEST(HumanKinematics, ThumbBaseIsGraspItSMatrixReadColumnMajor) {
  const ChainSpec& thumb = Human::chains[4];
  const Mat3 r = rotation_from(thumb.rotation);
  EXPECT_LT((r * r.transpose() - Mat3::Identity()).norm(), 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  EXPECT_LT((r - thumb_base_rotation()).cwiseAbs().maxCoeff(), 1e-4);
  // Read row-major instead, the matrix would differ by far more than that.
  EXPECT_GT((r - thumb_base_rotation().transpose()).cwiseAbs().maxCoeff(), 0.5);
  EXPECT_EQ(thumb.translation[0], -0.05062);
  EXPECT_EQ(thumb.translation[1], -0.01151);
  EXPECT_EQ(thumb.translation[2], 0.01893);
}

TEST(HumanDofs, LimitsAreTheJointLimits) {
  const HumanHand hand;
  const std::array<double, 4> abduction{20.0, 10.0, 20.0, 30.0};
  for (int c = 0; c < 4; ++c) {
    EXPECT_NEAR(hand.lower()[4 * c], -abduction[c] * deg, 1e-15);
    EXPECT_NEAR(hand.upper()[4 * c], abduction[c] * deg, 1e-15);
    for (int i = 1; i < 4; ++i) {
      EXPECT_NEAR(hand.lower()[4 * c + i], -10.0 * deg, 1e-15);
      EXPECT_NEAR(hand.upper()[4 * c + i], 90.0 * deg, 1e-15);
    }
  }
  const std::array<std::array<double, 2>, 4> thumb{{{-10, 70}, {-50, 25}, {0, 90}, {0, 100}}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(hand.lower()[16 + i], thumb[i][0] * deg, 1e-15);
    EXPECT_NEAR(hand.upper()[16 + i], thumb[i][1] * deg, 1e-15);
  }
  // One joint per DOF, ratio 1: joint values are the DOFs.
  const Dofs q = hand.eigengrasp_origin();
  EXPECT_EQ(hand.joint_values(q), q);
  for (int j = 0; j < HumanHand::joint_count; ++j) EXPECT_EQ(hand.joint(j).dof, j);
}

TEST(HumanDofs, ClampingHoldsEachDofInItsLimits) {
  const HumanHand hand;
  Dofs q = Dofs::Constant(10.0);
  q[0] = -10.0;
  q[5] = 0.3;
  const Dofs c = hand.clamp(q);
  EXPECT_EQ(c[0], hand.lower()[0]);
  EXPECT_EQ(c[1], hand.upper()[1]);
  EXPECT_EQ(c[5], 0.3);
  EXPECT_EQ(c[19], 100.0 * deg);
  EXPECT_EQ(hand.clamp(hand.lower() - Dofs::Constant(1.0)), hand.lower());
}

TEST(HumanDofs, AutograspMovesTheFlexionsOnly) {
  const HumanHand hand;
  for (int d = 0; d < HumanHand::dof; ++d) {
    const bool still = d == 0 || d == 4 || d == 8 || d == 12 || d == 16 || d == 17;
    EXPECT_EQ(hand.velocity()[d], still ? 0.0 : 1.0) << d;
    EXPECT_EQ(hand.dof_spec(d).kind, DofKind::rigid) << d;
  }
}

TEST(HumanEigengrasps, SantelloBasisIsNormalisedOnLoad) {
  const HumanHand hand;
  const auto raw = human_santello_eigengrasps();
  EXPECT_NEAR(raw.col(0).norm(), 3.24, 0.005);
  EXPECT_NEAR(raw.col(1).norm(), 3.22, 0.005);
  for (int e = 0; e < 2; ++e) {
    EXPECT_LT((hand.eigengrasp_basis().col(e) - raw.col(e) / raw.col(e).norm()).norm(), 1e-15);
  }
  // Inside the limits, so the origin is kept as written.
  EXPECT_EQ(hand.eigengrasp_origin(), human_santello_origin());
  EXPECT_EQ(hand.eigengrasp_origin()[17], -0.7897);
}

TEST(HumanEigengrasps, ALargeAmplitudeDrivesDofsOntoTheirLimits) {
  const HumanHand hand;
  const Dofs q = eigengrasp_to_dofs(hand, HumanHand::Amplitudes(4.0, 0.0));
  EXPECT_EQ(q[0], hand.lower()[0]);
}

TEST(HumanEigengrasps, CgdbSetIsTheFileSUnitVectors) {
  const Hand<HumanCgdb> hand;
  const auto raw = human_cgdb_eigengrasps();
  for (int e = 0; e < 2; ++e) {
    EXPECT_NEAR(raw.col(e).norm(), 1.0, 1e-4) << e;
    EXPECT_LT((hand.eigengrasp_basis().col(e) - raw.col(e).normalized()).norm(), 1e-15);
  }
  EXPECT_EQ(hand.eigengrasp_origin(), human_cgdb_origin());
  EXPECT_EQ(hand.eigengrasp_origin()[12], -0.29755);
  // The same hand otherwise.
  EXPECT_EQ(hand.lower(), HumanHand().lower());
  EXPECT_EQ(hand.shapes().size(), HumanHand().shapes().size());
}

TEST(HumanModel, NamesLinksAndMaterials) {
  EXPECT_EQ(HumanHand::name(), "human");
  EXPECT_EQ(Hand<HumanCgdb>::name(), "human-cgdb");
  const HumanHand hand;
  const std::array<std::string_view, 16> names{
      "palm",  "index1", "index2", "index3", "mid1",   "mid2",   "mid3",   "ring1",
      "ring2", "ring3",  "pinky1", "pinky2", "pinky3", "thumb1", "thumb2", "thumb3"};
  const std::array<int, 16> joints{-1, 1, 2, 3, 5, 6, 7, 9, 10, 11, 13, 14, 15, 17, 18, 19};
  for (int k = 0; k < HumanHand::link_count; ++k) {
    const LinkSpec& l = hand.link(k);
    EXPECT_EQ(l.name, names[k]);
    EXPECT_EQ(l.joint, joints[k]);
    const bool distal = k > 0 && (k % 3) == 0;
    const bool proximal = k > 0 && (k % 3) == 1;
    EXPECT_EQ(l.contact, distal ? LinkContact::soft : LinkContact::point) << l.name;
    EXPECT_EQ(l.mu, distal ? 1.0 : 0.4) << l.name;
    EXPECT_EQ(l.collides_with_palm, k > 0 && !proximal) << l.name;
  }
  for (int c = 0; c < 5; ++c) EXPECT_EQ(hand.chain_tip(c), 3 + 3 * c);
  // 10 links fold onto the palm; 10 chain pairs of 3 x 3 links.
  EXPECT_EQ(hand.collision_pairs().size(), 10u + 90u);
}

TEST(HumanModel, ApproachFrameFacesOutOfThePalm) {
  const HumanHand hand;
  const Pose& f = hand.approach_frame();
  EXPECT_LT((f.translation() - Vec3(-0.130, -0.015, 0.0)).norm(), 1e-15);
  EXPECT_EQ(Vec3(f.linear().col(0)), Vec3::UnitX());
  EXPECT_EQ(Vec3(f.linear().col(1)), Vec3::UnitZ());
  EXPECT_EQ(hand.approach_direction(), -Vec3::UnitY());
  EXPECT_NEAR(f.linear().determinant(), 1.0, 1e-15);
}

}  // namespace
}  // namespace graspdb
