// Specification of the motion queries against analytic contact parameters: spheres and a
// capsule translating onto a face (head-on and slanted), a hinged box link rotating onto a
// floor, per-shape paths, a thin wall that bisection would step through; back-off along a
// line and along a rotation; starting in contact, free paths, empty inputs, bad options.

#include "graspdb/collision/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

Pose at(const Vec3& p) {
  Pose pose = Pose::Identity();
  pose.translation() = p;
  return pose;
}

std::vector<PlacedShape> one(AnyShape shape, const Pose& offset = Pose::Identity()) {
  std::vector<PlacedShape> set;
  set.push_back({std::move(shape), offset});
  return set;
}

// Sphere of radius 0.01 centred 0.1 above the floor, moved 0.2 straight down: it touches
// after 0.09, t* = 0.45. The answer leaves a gap of at most the tolerance: t in
// [t* - tol / 0.2, t*], and the sphere is free there.
TEST(ApproachUntilContact, SphereTowardAFaceStopsWithinTheTolerance) {
  const AabbTree floor = floor_tree();
  const auto set = one(Sphere(0.01));
  const MotionResult r = approach_until_contact(floor, set, at({0.05, 0.02, 0.1}), {0, 0, -0.2});
  EXPECT_TRUE(r.contact);
  EXPECT_EQ(r.shape, 0u);
  EXPECT_LE(r.t, 0.45);
  EXPECT_GE(r.t, 0.45 - tol / 0.2);
  EXPECT_FALSE(intersects(floor, set[0].shape, at({0.05, 0.02, 0.1 - 0.2 * r.t})));
}

// The same sphere moving 0.2 at 60 degrees from the normal descends 0.1 per unit t: it
// touches at t* = 0.09 / 0.1 = 0.9, and a gap of tol is 2 tol of travel, so t >= t* - 2 tol / 0.2.
TEST(ApproachUntilContact, SlantedApproachStopsWithinTheTolerance) {
  const AabbTree floor = floor_tree();
  const auto set = one(Sphere(0.01));
  const Vec3 move = 0.2 * Vec3(std::sin(std::numbers::pi / 3), 0, -std::cos(std::numbers::pi / 3));
  const MotionResult r = approach_until_contact(floor, set, at({-0.1, 0.0, 0.1}), move);
  EXPECT_TRUE(r.contact);
  EXPECT_LE(r.t, 0.9);
  EXPECT_GE(r.t, 0.9 - 2 * tol / 0.2);
}

// A capsule (radius 0.005, half length 0.03) lying along x, its axis 0.05 above the floor,
// dropped 0.1: it touches after 0.045, t* = 0.45.
TEST(ApproachUntilContact, CapsuleLyingFlatStopsWithinTheTolerance) {
  const AabbTree floor = floor_tree();
  Pose along_x = Pose::Identity();
  along_x.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
  const auto set = one(Capsule(0.005, 0.03), along_x);
  const MotionResult r = approach_until_contact(floor, set, at({0.1, 0.1, 0.05}), {0, 0, -0.1});
  EXPECT_TRUE(r.contact);
  EXPECT_LE(r.t, 0.45);
  EXPECT_GE(r.t, 0.45 - tol / 0.1);
}

// A box link of half extents (0.05, 0.005, 0.005) hinged at one end, the hinge 0.03 above
// the floor, swings down about +y by t pi / 2. Its lowest corner, (0.1, -0.005) from the
// hinge in the link's x-z plane, sits at height 0.03 - 0.1 sin(th) - 0.005 cos(th): contact
// at sin(th + phi) = 0.03 / L with L = |(0.1, 0.005)|, phi = atan2(0.005, 0.1). Near there
// the corner descends (0.1 cos th - 0.005 sin th) per radian, so a gap of tol is that many
// radians short.
TEST(ApproachUntilContact, BoxRotatingAboutAnAxisStopsWithinTheTolerance) {
  const AabbTree floor = floor_tree();
  Pose offset = Pose::Identity();
  offset.translation() = Vec3(0.05, 0, 0);
  const auto set = one(Box(Vec3(0.05, 0.005, 0.005)), offset);
  const auto swing = [](double t) {
    Pose p = Pose::Identity();
    p.translation() = Vec3(0, 0, 0.03);
    p.linear() = Eigen::AngleAxisd(t * std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
    return p;
  };
  const double length = std::hypot(0.1, 0.005), phi = std::atan2(0.005, 0.1);
  const double contact_angle = std::asin(0.03 / length) - phi;
  const double t_star = contact_angle / (std::numbers::pi / 2);
  const double rate = 0.1 * std::cos(contact_angle) - 0.005 * std::sin(contact_angle);
  const MotionResult r = approach_until_contact(floor, set, swing);
  EXPECT_TRUE(r.contact);
  EXPECT_LE(r.t, t_star);
  EXPECT_LE((t_star - r.t) * (std::numbers::pi / 2) * rate, 1.05 * tol);
  EXPECT_FALSE(intersects(floor, set[0].shape, swing(r.t) * offset));
}

// Two spheres on their own paths: sphere 0 (0.05 up) descends 0.1 per unit t and touches at
// t = 0.4; sphere 1 (0.025 up) descends 0.05 and touches at 0.3, first.
TEST(ApproachUntilContact, PerShapePathsReportTheFirstShapeToTouch) {
  const AabbTree floor = floor_tree();
  std::vector<PlacedShape> set;
  set.push_back({Sphere(0.01), Pose::Identity()});
  set.push_back({Sphere(0.01), Pose::Identity()});
  const auto paths = [](double t, std::size_t i) {
    return i == 0 ? at({-0.1, 0, 0.05 - 0.1 * t}) : at({0.1, 0, 0.025 - 0.05 * t});
  };
  const MotionResult r = approach_until_contact(floor, set, paths);
  EXPECT_TRUE(r.contact);
  EXPECT_EQ(r.shape, 1u);
  EXPECT_LE(r.t, 0.3);
  EXPECT_GE(r.t, 0.3 - tol / 0.05);
}

// A 1 mm plate and a 2 mm sphere sweeping 1 m across it: contact at t* = 0.5 - 0.0005 -
// 0.002. Sampling the path at the 1e-4 tolerance alone would take 10^4 tests; stepping by
// less than the wall would be needed not to jump it.
TEST(ApproachUntilContact, DoesNotStepThroughAThinWall) {
  const AabbTree plate(make_box(Vec3(0.2, 0.2, 0.001)));
  const auto set = one(Sphere(0.002));
  const MotionResult r = approach_until_contact(plate, set, at({0, 0, 0.5}), {0, 0, -1.0});
  EXPECT_TRUE(r.contact);
  EXPECT_LE(r.t, 0.4975);
  EXPECT_GE(r.t, 0.4975 - tol);
}

TEST(ApproachUntilContact, FreePathRunsToTheEnd) {
  const AabbTree floor = floor_tree();
  const auto set = one(Box(Vec3(0.01, 0.01, 0.01)));
  const MotionResult r = approach_until_contact(floor, set, at({0, 0, 0.05}), {0, 0, 0.3});
  EXPECT_FALSE(r.contact);
  EXPECT_EQ(r.t, 1.0);
  EXPECT_EQ(r.shape, MotionResult::none);
}

TEST(ApproachUntilContact, StartingInContactStopsAtOnce) {
  const AabbTree floor = floor_tree();
  std::vector<PlacedShape> set;
  set.push_back({Sphere(0.01), at({0, 0, 0.2})});
  set.push_back({Sphere(0.01), at({0, 0, 0.005})});
  const MotionResult r = approach_until_contact(floor, set, Pose::Identity(), {0, 0, -0.1});
  EXPECT_TRUE(r.contact);
  EXPECT_EQ(r.t, 0.0);
  EXPECT_EQ(r.shape, 1u);
}

TEST(ApproachUntilContact, EmptySetOrMeshMovesFreely) {
  const AabbTree floor = floor_tree();
  EXPECT_EQ(approach_until_contact(floor, {}, at({0, 0, 0.1}), {0, 0, -1}).t, 1.0);
  const auto set = one(Sphere(0.01));
  const MotionResult r = approach_until_contact(AabbTree{}, set, Pose::Identity(), {0, 0, -1});
  EXPECT_FALSE(r.contact);
  EXPECT_EQ(r.t, 1.0);
}

TEST(ApproachUntilContact, BadOptionsAreRefusedNamingTheField) {
  const AabbTree floor = floor_tree();
  const auto set = one(Sphere(0.01));
  MotionOptions options;
  options.tolerance = 0.0;
  try {
    approach_until_contact(floor, set, at({0, 0, 0.1}), {0, 0, -1}, options);
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.location(), "tolerance");
  }
  options.tolerance = 1e-4;
  options.back_off_step = -1.0;
  EXPECT_THROW(back_off_until_free(floor, set, at({0, 0, 0}), {0, 0, 1}, options), Error);
}

// --- back off ----------------------------------------------------------------------------

// A sphere of radius 0.01 sunk 5 mm into the floor (centre at 0.005), backed off 0.1
// upwards: it comes free after 5 mm, t_free = 0.05. The answer is free and within the
// tolerance of it.
TEST(BackOffUntilFree, SphereSunkIntoAFaceComesFreeWithinTheTolerance) {
  const AabbTree floor = floor_tree();
  const auto set = one(Sphere(0.01));
  const MotionResult r = back_off_until_free(floor, set, at({0.1, 0, 0.005}), {0, 0, 0.1});
  EXPECT_FALSE(r.contact);
  EXPECT_EQ(r.shape, 0u);
  EXPECT_GE(r.t, 0.05);
  EXPECT_LE(r.t, 0.05 + tol / 0.1);
  EXPECT_FALSE(intersects(floor, set[0].shape, at({0.1, 0, 0.005 + 0.1 * r.t})));
}

// The hinged link of the rotation test, swung 0.5 rad (past contact) and swung back to 0:
// it comes free when the angle drops below the contact angle.
TEST(BackOffUntilFree, RotatingBackFreesAtTheContactAngle) {
  const AabbTree floor = floor_tree();
  Pose offset = Pose::Identity();
  offset.translation() = Vec3(0.05, 0, 0);
  const auto set = one(Box(Vec3(0.05, 0.005, 0.005)), offset);
  const auto unswing = [](double t) {
    Pose p = Pose::Identity();
    p.translation() = Vec3(0, 0, 0.03);
    p.linear() = Eigen::AngleAxisd(0.5 * (1.0 - t), Vec3::UnitY()).toRotationMatrix();
    return p;
  };
  const double contact_angle = std::asin(0.03 / std::hypot(0.1, 0.005)) - std::atan2(0.005, 0.1);
  const double t_free = 1.0 - contact_angle / 0.5;
  const MotionResult r = back_off_until_free(floor, set, unswing);
  EXPECT_FALSE(r.contact);
  EXPECT_GE(r.t, t_free);
  // The link's far end (0.1 from the hinge) moves 0.05 per unit t.
  EXPECT_LE((r.t - t_free) * 0.5 * 0.1, 1.05 * tol);
}

TEST(BackOffUntilFree, AlreadyFreeNeedsNoStep) {
  const AabbTree floor = floor_tree();
  const auto set = one(Sphere(0.01));
  const MotionResult r = back_off_until_free(floor, set, at({0, 0, 0.05}), {0, 0, 0.1});
  EXPECT_EQ(r.t, 0.0);
  EXPECT_FALSE(r.contact);
  EXPECT_EQ(r.shape, MotionResult::none);
}

TEST(BackOffUntilFree, PathThatNeverFreesEndsInContact) {
  const AabbTree floor = floor_tree();
  const auto set = one(Sphere(0.01));
  const MotionResult r = back_off_until_free(floor, set, at({0, 0, 0.005}), {0.1, 0, 0});
  EXPECT_TRUE(r.contact);
  EXPECT_EQ(r.t, 1.0);
  EXPECT_EQ(r.shape, 0u);
}

}  // namespace
}  // namespace graspdb
