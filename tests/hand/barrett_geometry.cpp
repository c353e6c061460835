// The Barrett hand's link shapes (the BH8-280 URDF's bodies), checked with the toolkit's GJK on
// the shapes' support functions (link_gap.hpp): open postures free of self-collision at every
// spread, and the fingers closing onto the palm (its pad's top at z = 2.6 mm, above the working
// surface z = 0, approach direction +z). How the shapes match the URDF's is
// tests/urdf/barrett_bodies.cpp's. What every
// hand must satisfy (chains contiguous in any posture, ...) is the hand battery's, run on
// every registered hand in registry.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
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

// The lowest z of link k's shapes at `poses` (palm frame).
double lowest_z(const BarrettHand& hand, const BarrettHand::LinkPoses& poses, int k) {
  double lowest = std::numeric_limits<double>::infinity();
  const auto [first, last] = hand.link_shapes(k);
  for (int s = first; s < last; ++s) {
    const PlacedShape& placed = hand.shapes()[static_cast<std::size_t>(s)];
    const Pose pose = poses[static_cast<std::size_t>(k)] * placed.offset;
    const Vec3 down = pose.linear().transpose() * -Vec3::UnitZ();
    lowest = std::min(lowest, std::visit([&](const auto& shape) { return (pose * shape.support(down)).z(); },
                                         placed.shape));
  }
  return lowest;
}

// The first finger closure at which distal link k touches the palm, by bisection.
double first_touch(const BarrettHand& hand, double spread, int k) {
  const auto gap = [&](double q) {
    return test::link_gap(hand, hand_battery::link_poses(hand, BarrettDofs(spread, q, q, q)), 0, k);
  };
  double open = 0.0, closed = hand.upper()[1];
  EXPECT_GT(gap(open), 0.0);
  EXPECT_LE(gap(closed), 0.0);
  for (int i = 0; i < 50; ++i) {
    const double middle = 0.5 * (open + closed);
    if (gap(middle) > 0.0) {
      open = middle;
    } else {
      closed = middle;
    }
  }
  return open;
}

// The palm's pad, the URDF's box 76 x 46 x 14 mm centred 72 mm up its base, 76.4 mm below the
// palm frame: its top face at z = 2.6 mm.
constexpr double pad_top = 0.0026, pad_half_x = 0.038, pad_half_y = 0.023;

TEST(BarrettGeometry, SpreadSidewaysTheFingersComeDownFlatOnThePad) {
  const BarrettHand hand;
  const double spread = std::numbers::pi / 2;
  for (const int k : {3, 6}) {
    const double touch = first_touch(hand, spread, k);
    // The whole link above the pad, its lowest point on it, over its footprint, short of the
    // 144 degree limit (at 134.810 deg for F1, 134.919 for F2, whose URDF medial zero differs by
    // 0.335 deg).
    const auto poses = hand_battery::link_poses(hand, BarrettDofs(spread, touch, touch, touch));
    EXPECT_NEAR(lowest_z(hand, poses, k), pad_top, 1e-9) << k;
    const Vec3 tip = poses[static_cast<std::size_t>(k)] * hand.fingertip(k == 3 ? 0 : 1);
    EXPECT_LT(std::abs(tip.x()), pad_half_x);
    EXPECT_LT(std::abs(tip.y()), pad_half_y);
    EXPECT_NEAR(touch, (k == 3 ? 134.810 : 134.919) * deg, 1e-3 * deg) << k;
  }
}

TEST(BarrettGeometry, TowardTheThumbTheFingersReachPastThePadAndTouchItsEdge) {
  // Spread 0 (or pi, mirrored in y) the fingers close along y and their tips pass the pad's
  // edge at |y| = 23 mm before the distal links touch it: at 141.696 deg (F1), 141.910 (F2).
  const BarrettHand hand;
  for (const double spread : {0.0, std::numbers::pi}) {
    for (const int k : {3, 6}) {
      const double touch = first_touch(hand, spread, k);
      const auto poses = hand_battery::link_poses(hand, BarrettDofs(spread, touch, touch, touch));
      const Vec3 tip = poses[static_cast<std::size_t>(k)] * hand.fingertip(k == 3 ? 0 : 1);
      EXPECT_GT(std::abs(tip.y()), pad_half_y) << spread << ' ' << k;
      EXPECT_LT(lowest_z(hand, poses, k), pad_top) << spread << ' ' << k;
      EXPECT_NEAR(touch, (k == 3 ? 141.696 : 141.910) * deg, 1e-3 * deg) << spread << ' ' << k;
    }
  }
}

TEST(BarrettGeometry, TheThumbComesDownOnTheFingersKnuckleBossWhateverTheSpread) {
  // The thumb does not spread: it touches the palm at one closure, 138.587 deg, its tip over the
  // boss between F1 and F2's knuckles (y 20.9 .. 43.2 mm, its top at z = 0.03 mm).
  const BarrettHand hand;
  const double touch = first_touch(hand, 0.0, 8);
  for (const double spread : {std::numbers::pi / 2, std::numbers::pi}) {
    EXPECT_EQ(first_touch(hand, spread, 8), touch) << spread;
  }
  const auto poses = hand_battery::link_poses(hand, BarrettDofs(0.0, touch, touch, touch));
  const Vec3 tip = poses[8] * hand.fingertip(2);
  EXPECT_GT(tip.y(), 0.0209);
  EXPECT_LT(tip.y(), 0.0432);
  EXPECT_NEAR(touch, 138.587 * deg, 1e-3 * deg);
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
