// The Barrett hand's link boxes, checked with the toolkit's GJK on the shapes' support
// functions (link_gap.hpp): open postures free of self-collision at every spread, and the
// fingers closing onto the palm's working surface (z = 0, approach direction +z). What every
// hand must satisfy (chains contiguous in any posture, ...) is the hand battery's, run on
// every registered hand in registry.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <variant>

#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/testing/hand_battery.hpp"
#include "link_gap.hpp"

#include "support/angles.hpp"

namespace graspdb {
namespace {

using BarrettHand = Hand<Barrett<Rubber>>;
using BarrettDofs = BarrettHand::Dofs;
using test::deg;
constexpr std::array<int, 3> distal_links{3, 6, 8};

TEST(BarrettGeometry, OpenPosturesAreFreeOfSelfCollision) {
  const BarrettHand hand;
  const double origin_fingers = hand.eigengrasp_origin()[1];
  std::vector<BarrettDofs> postures{hand.eigengrasp_origin()};
  for (const double spread : {0.0, std::numbers::pi / 2, std::numbers::pi}) {
    for (const double q : {0.0, origin_fingers}) postures.emplace_back(spread, q, q, q);
  }
  for (const BarrettDofs& q : postures) {
    const auto poses = hand_battery::link_poses(hand, q);
    for (const auto& [k, m] : hand.collision_pairs()) {
      EXPECT_GT(test::link_gap(hand, poses, k, m), 0.0)
          << "spread " << q[0] << " fingers " << q[1] << ": " << hand.link(k).name << " and "
          << hand.link(m).name;
    }
  }
}

// The lowest z of link k's box at `poses` (palm frame).
double lowest_z(const BarrettHand& hand, const BarrettHand::LinkPoses& poses, int k) {
  const PlacedShape& placed = hand.shapes()[static_cast<std::size_t>(hand.link_shapes(k).first)];
  const Pose pose = poses[static_cast<std::size_t>(k)] * placed.offset;
  const Vec3 down = pose.linear().transpose() * -Vec3::UnitZ();
  return (pose * std::get<Box>(placed.shape).support(down)).z();
}

TEST(BarrettGeometry, ClosingFingersComeDownOnTheWorkingSurface) {
  const BarrettHand hand;
  for (const double spread : {0.0, std::numbers::pi / 2, std::numbers::pi}) {
    for (const int k : distal_links) {
      // The first finger closure at which the distal link touches the palm, by bisection.
      const auto gap = [&](double q) {
        return test::link_gap(hand, hand_battery::link_poses(hand, BarrettDofs(spread, q, q, q)), 0, k);
      };
      double open = 0.0, closed = hand.upper()[1];
      ASSERT_GT(gap(open), 0.0);
      ASSERT_LE(gap(closed), 0.0);
      for (int i = 0; i < 50; ++i) {
        const double middle = 0.5 * (open + closed);
        if (gap(middle) > 0.0) {
          open = middle;
        } else {
          closed = middle;
        }
      }
      // It lands on the working surface, from above: the whole link on the z >= 0 side, at
      // 132.7 degrees, short of the 144 degree limit.
      const auto poses = hand_battery::link_poses(hand, BarrettDofs(spread, open, open, open));
      EXPECT_NEAR(lowest_z(hand, poses, k), 0.0, 1e-9) << spread << ' ' << k;
      EXPECT_GT(poses[static_cast<std::size_t>(k)].translation().z(), 0.009);
      EXPECT_NEAR(open, 132.735 * deg, 1e-3 * deg);
      // Over the palm's footprint, not beside it.
      const Vec3 tip = poses[static_cast<std::size_t>(k)].translation();
      EXPECT_LT(std::abs(tip.x()), 0.0445);
      EXPECT_LT(std::abs(tip.y()), 0.0445);
    }
  }
}

TEST(BarrettGeometry, AtTheDofLimitTheFingertipsLieBelowTheWorkingSurface) {
  // By hand: the finger plane starts 50 mm out at z = -1 mm, the proximal link turns up by
  // 144 + 5 degrees and the distal one by a further 144 / 3 + 40 = 88 degrees. GraspIt!'s
  // kinematics reach through the palm here; only the palm stops them (previous test).
  const double z = -1.0 + 70.0 * std::sin(149.0 * deg) + 55.0 * std::sin(237.0 * deg);
  EXPECT_NEAR(z, -11.074, 1e-3);
  const BarrettHand hand;
  for (const double spread : {0.0, std::numbers::pi}) {
    const auto poses = hand_battery::link_poses(hand, BarrettDofs(spread, hand.upper()[1], hand.upper()[2],
                                                   hand.upper()[3]));
    for (const int k : distal_links) {
      EXPECT_NEAR(poses[static_cast<std::size_t>(k)].translation().z(), 1e-3 * z, 1e-12);
      EXPECT_LT(test::link_gap(hand, poses, 0, k), 0.0);
    }
  }
}

}  // namespace
}  // namespace graspdb
