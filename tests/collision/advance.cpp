// Specification of conservative advancement against analytic contact parameters: spheres and
// a capsule translating onto a face (head-on and slanted), a hinged box link rotating onto a
// floor, items on their own paths, a thin wall that sampling would step through; an item
// already within the tolerance stops the motion only when the motion closes it; what is
// measured (never a motionless item, a far item once); free paths, no items, bad input.

#include "graspdb/collision/advance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <vector>

#include "graspdb/collision/distance.hpp"
#include "graspdb/collision/intersect.hpp"
#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

constexpr double tol = 1e-4;

// A 1 m x 1 m slab, 0.2 m thick, its top face the plane z = 0.
AabbTree floor_tree() {
  TriMesh slab = make_box(Vec3(1.0, 1.0, 0.2));
  for (Vec3& v : slab.vertices) v.z() -= 0.1;
  return AabbTree(slab, "floor");
}

Pose translated_to(const Vec3& p) {
  Pose pose = Pose::Identity();
  pose.translation() = p;
  return pose;
}

// One item: a shape moving along `path(t)`, its points at most `speed` per unit t.
struct Mover {
  AnyShape shape;
  std::function<Pose(double)> path;
  double speed = 0.0;
};

// A motion of movers against a mesh, its gaps exact, counting each item's measurements.
struct Motion {
  const AabbTree& tree;
  std::vector<Mover> movers;
  std::vector<Pose> poses = std::vector<Pose>(movers.size(), Pose::Identity());
  std::vector<int> measured = std::vector<int>(movers.size(), 0);
  double placed_at = -1.0;
  AdvanceScratch scratch{};

  AdvanceResult run(double t_end = 1.0, double tolerance = tol) {
    std::vector<double> speed;
    for (const Mover& m : movers) speed.push_back(m.speed);
    const auto place = [&](double t) {
      placed_at = t;
      for (std::size_t i = 0; i < movers.size(); ++i) poses[i] = movers[i].path(t);
    };
    const auto gap = [&](std::size_t i, double cap) {
      ++measured[i];
      return shape_distance_lower_bound(tree, movers[i].shape, poses[i], cap, 1.0);
    };
    return advance_to_contact(speed, t_end, tolerance, place, gap, scratch);
  }
};

std::function<Pose(double)> line(const Vec3& start, const Vec3& move, const Pose& offset = Pose::Identity()) {
  return [=](double t) { return translated_to(start + t * move) * offset; };
}

// Sphere of radius 0.01 centred 0.1 above the floor, moved 0.2 straight down: it touches
// after 0.09, t* = 0.45. The answer leaves a gap of at most the tolerance: t in
// [t* - tol / 0.2, t*], and the sphere is free there.
TEST(AdvanceToContact, SphereTowardAFaceStopsWithinTheTolerance) {
  const AabbTree floor = floor_tree();
  Motion motion{floor, {{Sphere(0.01), line({0.05, 0.02, 0.1}, {0, 0, -0.2}), 0.2}}};
  const AdvanceResult r = motion.run();
  EXPECT_TRUE(r.contact());
  EXPECT_EQ(r.item, 0u);
  EXPECT_LE(r.s, 0.45);
  EXPECT_GE(r.s, 0.45 - tol / 0.2);
  EXPECT_FALSE(intersects(floor, Sphere(0.01), translated_to({0.05, 0.02, 0.1 - 0.2 * r.s})));
}

// The same sphere moving 0.2 at 60 degrees from the normal descends 0.1 per unit t: it
// touches at t* = 0.09 / 0.1 = 0.9, and a gap of tol is tol / 0.1 of t short of it.
TEST(AdvanceToContact, SlantedApproachStopsWithinTheTolerance) {
  const AabbTree floor = floor_tree();
  const Vec3 move = 0.2 * Vec3(std::sin(std::numbers::pi / 3), 0, -std::cos(std::numbers::pi / 3));
  Motion motion{floor, {{Sphere(0.01), line({-0.1, 0.0, 0.1}, move), 0.2}}};
  const AdvanceResult r = motion.run();
  EXPECT_TRUE(r.contact());
  EXPECT_LE(r.s, 0.9);
  EXPECT_GE(r.s, 0.9 - tol / 0.1);
}

// A capsule (radius 0.005, half length 0.03) lying along x, its axis 0.05 above the floor,
// dropped 0.1: it touches after 0.045, t* = 0.45.
TEST(AdvanceToContact, CapsuleLyingFlatStopsWithinTheTolerance) {
  const AabbTree floor = floor_tree();
  Pose along_x = Pose::Identity();
  along_x.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
  Motion motion{floor, {{Capsule(0.005, 0.03), line({0.1, 0.1, 0.05}, {0, 0, -0.1}, along_x), 0.1}}};
  const AdvanceResult r = motion.run();
  EXPECT_TRUE(r.contact());
  EXPECT_LE(r.s, 0.45);
  EXPECT_GE(r.s, 0.45 - tol / 0.1);
}

// A box link of half extents (0.05, 0.005, 0.005) hinged at one end, the hinge 0.03 above
// the floor, swings down about +y by t pi / 2; no point of it is farther than |(0.1, 0.005)|
// from the axis, which bounds its speed. Its lowest corner, (0.1, -0.005) from the hinge in
// the link's x-z plane, sits at height 0.03 - 0.1 sin(th) - 0.005 cos(th): contact at
// sin(th + phi) = 0.03 / L with L = |(0.1, 0.005)|, phi = atan2(0.005, 0.1). Near there the
// corner descends (0.1 cos th - 0.005 sin th) per radian, so a gap of tol is that many
// radians short.
TEST(AdvanceToContact, BoxRotatingAboutAnAxisStopsWithinTheTolerance) {
  const AabbTree floor = floor_tree();
  Pose offset = Pose::Identity();
  offset.translation() = Vec3(0.05, 0, 0);
  const auto swing = [](double t) {
    Pose p = Pose::Identity();
    p.translation() = Vec3(0, 0, 0.03);
    p.linear() = Eigen::AngleAxisd(t * std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
    return p;
  };
  const double length = std::hypot(0.1, 0.005), phi = std::atan2(0.005, 0.1);
  Motion motion{floor,
                {{Box(Vec3(0.05, 0.005, 0.005)), [&](double t) { return swing(t) * offset; },
                  std::numbers::pi / 2 * length}}};
  const double contact_angle = std::asin(0.03 / length) - phi;
  const double t_star = contact_angle / (std::numbers::pi / 2);
  const double rate = 0.1 * std::cos(contact_angle) - 0.005 * std::sin(contact_angle);
  const AdvanceResult r = motion.run();
  EXPECT_TRUE(r.contact());
  EXPECT_LE(r.s, t_star);
  EXPECT_LE((t_star - r.s) * (std::numbers::pi / 2) * rate, 1.05 * tol);
  EXPECT_FALSE(intersects(floor, Box(Vec3(0.05, 0.005, 0.005)), swing(r.s) * offset));
}

// Two spheres on their own paths: sphere 0 (0.05 up) descends 0.1 per unit t and touches at
// t = 0.4; sphere 1 (0.025 up) descends 0.05 and touches at 0.3, first.
TEST(AdvanceToContact, ItemsOnTheirOwnPathsReportTheFirstToTouch) {
  const AabbTree floor = floor_tree();
  Motion motion{floor,
                {{Sphere(0.01), line({-0.1, 0, 0.05}, {0, 0, -0.1}), 0.1},
                 {Sphere(0.01), line({0.1, 0, 0.025}, {0, 0, -0.05}), 0.05}}};
  const AdvanceResult r = motion.run();
  EXPECT_TRUE(r.contact());
  EXPECT_EQ(r.item, 1u);
  EXPECT_LE(r.s, 0.3);
  EXPECT_GE(r.s, 0.3 - tol / 0.05);
}

// A 1 mm plate and a 2 mm sphere sweeping 1 m across it: contact at t* = 0.5 - 0.0005 -
// 0.002. Sampling the path at the 1e-4 tolerance alone would take 10^4 tests; stepping by
// more than the wall would jump it.
TEST(AdvanceToContact, DoesNotStepThroughAThinWall) {
  const AabbTree plate(make_box(Vec3(0.2, 0.2, 0.001)));
  Motion motion{plate, {{Sphere(0.002), line({0, 0, 0.5}, {0, 0, -1.0}), 1.0}}};
  const AdvanceResult r = motion.run();
  EXPECT_TRUE(r.contact());
  EXPECT_LE(r.s, 0.4975);
  EXPECT_GE(r.s, 0.4975 - tol);
}

TEST(AdvanceToContact, FreePathRunsToTheEnd) {
  const AabbTree floor = floor_tree();
  Motion motion{floor, {{Box(Vec3(0.01, 0.01, 0.01)), line({0, 0, 0.05}, {0, 0, 0.3}), 0.3}}};
  const AdvanceResult r = motion.run(0.8);
  EXPECT_FALSE(r.contact());
  EXPECT_EQ(r.s, 0.8);
  EXPECT_EQ(r.item, AdvanceResult::none);
}

TEST(AdvanceToContact, LeavesTheConfigurationPlacedAtTheResult) {
  const AabbTree floor = floor_tree();
  Motion touching{floor, {{Sphere(0.01), line({0, 0, 0.1}, {0, 0, -0.2}), 0.2}}};
  const AdvanceResult hit = touching.run();
  EXPECT_TRUE(hit.contact());
  EXPECT_EQ(touching.placed_at, hit.s);
  Motion free{floor, {{Sphere(0.01), line({0, 0, 0.1}, {0, 0, 0.2}), 0.2}}};
  EXPECT_EQ(free.run().s, 1.0);
  EXPECT_EQ(free.placed_at, 1.0);
}

// Sphere 1 starts sunk 5 mm into the floor and moves further in: the motion stops at once.
TEST(AdvanceToContact, AnItemWithinTheToleranceThatTheMotionClosesStopsItAtOnce) {
  const AabbTree floor = floor_tree();
  Motion motion{floor,
                {{Sphere(0.01), line({0, 0, 0.2}, {0, 0, -0.1}), 0.1},
                 {Sphere(0.01), line({0.2, 0, 0.005}, {0, 0, -0.1}), 0.1}}};
  const AdvanceResult r = motion.run();
  EXPECT_TRUE(r.contact());
  EXPECT_EQ(r.s, 0.0);
  EXPECT_EQ(r.item, 1u);
}

// A sphere resting on the floor (a gap of half the tolerance) lifted off it: the contact it
// starts in does not hold the motion back (GraspIt!'s contactsPreventMotion).
TEST(AdvanceToContact, AnItemWithinTheToleranceThatTheMotionOpensLetsItRun) {
  const AabbTree floor = floor_tree();
  Motion motion{floor, {{Sphere(0.01), line({0, 0, 0.01 + 0.5 * tol}, {0, 0, 0.1}), 0.1}}};
  const AdvanceResult r = motion.run();
  EXPECT_FALSE(r.contact());
  EXPECT_EQ(r.s, 1.0);
}

// An item of speed 0 cannot close its gap: it is never measured, even sunk into the floor.
TEST(AdvanceToContact, AMotionlessItemIsNeverMeasured) {
  const AabbTree floor = floor_tree();
  Motion motion{floor,
                {{Sphere(0.01), line({0, 0, 0.0}, {0, 0, 0}), 0.0},
                 {Sphere(0.01), line({0.2, 0, 0.1}, {0, 0, 0.1}), 0.1}}};
  const AdvanceResult r = motion.run();
  EXPECT_FALSE(r.contact());
  EXPECT_EQ(motion.measured[0], 0);
}

// A sphere 0.5 m above the floor moving 0.1 sideways can never use up its gap: one
// measurement settles it.
TEST(AdvanceToContact, AnItemFarFromEverythingIsMeasuredOnce) {
  const AabbTree floor = floor_tree();
  Motion motion{floor, {{Sphere(0.01), line({0, 0, 0.5}, {0.1, 0, 0}), 0.1}}};
  EXPECT_FALSE(motion.run().contact());
  EXPECT_EQ(motion.measured[0], 1);
}

// A motion of length 0 measures each gap with a cap of the tolerance itself: a sphere far from
// the floor is free, one resting within the tolerance touches.
TEST(AdvanceToContact, AMotionOfLengthZeroTouchesOnlyWhatIsWithinTheTolerance) {
  const AabbTree floor = floor_tree();
  Motion far{floor, {{Sphere(0.01), line({0, 0, 0.2}, {0, 0, -0.1}), 0.1}}};
  const AdvanceResult free = far.run(0.0);
  EXPECT_FALSE(free.contact());
  EXPECT_EQ(free.s, 0.0);
  Motion resting{floor, {{Sphere(0.01), line({0, 0, 0.01 + 0.5 * tol}, {0, 0, -0.1}), 0.1}}};
  const AdvanceResult touching = resting.run(0.0);
  EXPECT_TRUE(touching.contact());
  EXPECT_EQ(touching.s, 0.0);
}

TEST(AdvanceToContact, NoItemsRunToTheEnd) {
  const AabbTree floor = floor_tree();
  Motion motion{floor, {}};
  const AdvanceResult r = motion.run(0.3);
  EXPECT_FALSE(r.contact());
  EXPECT_EQ(r.s, 0.3);
}

TEST(AdvanceToContact, BadInputIsRefusedNamingTheField) {
  const AabbTree floor = floor_tree();
  Motion motion{floor, {{Sphere(0.01), line({0, 0, 0.1}, {0, 0, -0.1}), 0.1}}};
  try {
    motion.run(1.0, 0.0);
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.location(), "tolerance");
  }
  try {
    motion.run(-1.0);
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.location(), "s_end");
  }
}

}  // namespace
}  // namespace graspdb
