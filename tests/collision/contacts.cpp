// Specification of the contact search and the shape-to-mesh distance: the tree finds the
// same contacts (field for field) as the brute-force scan and the same smallest gap on
// thousands of random poses; analytic placements give exact points, normals and gaps;
// margins, penetration, zero-area triangles, empty meshes and bad thresholds behave as
// documented.

#include "graspdb/collision/contacts.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "brute_force.hpp"
#include "graspdb/collision/closest_point.hpp"
#include "graspdb/collision/distance.hpp"
#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

void sort_by_triangle(std::vector<MeshContact>& c) {
  std::sort(c.begin(), c.end(),
            [](const auto& a, const auto& b) { return a.triangle < b.triangle; });
}

Pose at(const Vec3& p, const Mat3& r = Mat3::Identity()) {
  Pose pose = Pose::Identity();
  pose.linear() = r;
  pose.translation() = p;
  return pose;
}

TEST(FindContacts, TreeFindsExactlyTheBruteForceContacts) {
  const AabbTree tree(make_torus(0.06, 0.02, 32, 16));
  const Aabb region = tree.bounds().inflated(0.02);
  std::mt19937_64 rng(301);
  std::vector<MeshContact> found;
  std::size_t total = 0;
  for (const AnyShape& shape : reference::link_like_shapes()) {
    for (int i = 0; i < 250; ++i) {
      const Pose pose = reference::random_pose(rng, region);
      find_contacts(tree, shape, pose, 0.004, found);
      auto brute = std::visit(
          [&](const auto& s) { return reference::contacts(tree, s, pose, 0.004); }, shape);
      sort_by_triangle(found);
      sort_by_triangle(brute);
      ASSERT_EQ(found.size(), brute.size()) << "shape " << shape.index() << " pose " << i;
      for (std::size_t k = 0; k < found.size(); ++k) {
        EXPECT_EQ(found[k].triangle, brute[k].triangle);
        EXPECT_EQ(found[k].distance, brute[k].distance);
        EXPECT_EQ(found[k].object_point, brute[k].object_point);
        EXPECT_EQ(found[k].shape_point, brute[k].shape_point);
        EXPECT_EQ(found[k].normal, brute[k].normal);
      }
      total += found.size();
    }
  }
  EXPECT_GT(total, 5000u);
}

// A 0.2 m box: its top face is z = 0.1, split along x = y into triangles 10 (4, 5, 7) and
// 11 (4, 7, 6). A sphere of radius 0.01 centred at (0.05, -0.03, 0.113) is 3 mm above the
// face, over triangle 10 and 57 mm from the diagonal, so within 5 mm it meets only that
// triangle: foot (0.05, -0.03, 0.1), nearest sphere point 3 mm higher, inward normal -z.
TEST(FindContacts, SphereAboveABoxFaceTouchesOneTriangleAtTheFoot) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  std::vector<MeshContact> c;
  find_contacts(tree, Sphere(0.01), at({0.05, -0.03, 0.113}), 0.005, c);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].triangle, 10u);
  EXPECT_NEAR(c[0].distance, 0.003, 1e-15);
  EXPECT_LT((c[0].object_point - Vec3(0.05, -0.03, 0.1)).norm(), 1e-15);
  EXPECT_LT((c[0].shape_point - Vec3(0.05, -0.03, 0.103)).norm(), 1e-15);
  EXPECT_LT((c[0].normal - Vec3(0, 0, -1)).norm(), 1e-15);
}

// A capsule of radius 0.005 and half length 0.02 lying along x, its axis at z = 0.1 +
// 0.005 + 0.002: every point of its lower line is 2 mm above the face.
TEST(FindContacts, CapsuleLyingAboveAFaceHasTheAxisGap) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  const Mat3 along_x = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
  std::vector<MeshContact> c;
  find_contacts(tree, Capsule(0.005, 0.02), at({0.05, -0.04, 0.107}, along_x), 0.003, c);
  ASSERT_FALSE(c.empty());
  for (const MeshContact& k : c) {
    EXPECT_NEAR(k.distance, 0.002, 1e-14);
    EXPECT_NEAR(k.object_point.z(), 0.1, 1e-15);
    EXPECT_NEAR(k.shape_point.z(), 0.102, 1e-14);
  }
}

// A cube of half side 0.01 turned 45 degrees about y stands on an edge; the edge's height
// above its centre is 0.01 sqrt(2). Centre at 0.1 + 0.01 sqrt(2) + 0.001: a 1 mm gap.
TEST(FindContacts, CubeOnItsEdgeHasTheEdgeGap) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  const Mat3 tilted = Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitY()).toRotationMatrix();
  std::vector<MeshContact> c;
  find_contacts(tree, Box(Vec3(0.01, 0.01, 0.01)),
                at({0.04, -0.05, 0.1 + 0.01 * std::sqrt(2.0) + 0.001}, tilted), 0.002, c);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.001, 1e-14);
}

// The same sphere with a 5 mm margin overlaps the face by 2 mm: distance -0.002, the shape
// point 2 mm below the face.
TEST(FindContacts, OverlapIntoTheMarginGivesANegativeGap) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  std::vector<MeshContact> c;
  find_contacts(tree, Sphere(0.01, 0.005), at({0.05, -0.03, 0.113}), 0.0, c);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, -0.002, 1e-15);
  EXPECT_LT((c[0].shape_point - Vec3(0.05, -0.03, 0.098)).norm(), 1e-15);
}

// A flat box (half height 5 mm) centred 2 mm above the face: its core crosses the face by
// 3 mm, the depth MPR reports.
TEST(FindContacts, DeepPenetrationReportsTheMprDepth) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  std::vector<MeshContact> c;
  find_contacts(tree, Box(Vec3(0.02, 0.02, 0.005)), at({0.05, -0.03, 0.102}), 0.0, c);
  ASSERT_FALSE(c.empty());
  for (const MeshContact& k : c) {
    if (k.triangle != 10) continue;
    EXPECT_NEAR(k.distance, -0.003, 1e-9);
    EXPECT_NEAR(k.object_point.z(), 0.1, 1e-15);
    EXPECT_LT((k.normal - Vec3(0, 0, -1)).norm(), 1e-15);
  }
}

TEST(FindContacts, ZeroAreaTrianglesGiveNoContact) {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(0.05, 0, 0), Vec3(0.1, 0, 0)};
  mesh.triangles = {{0, 1, 2}, {1, 1, 1}};
  const AabbTree tree(mesh);
  std::vector<MeshContact> c;
  find_contacts(tree, Sphere(0.01), at({0.05, 0.011, 0}), 0.005, c);
  EXPECT_TRUE(c.empty());
}

TEST(FindContacts, EmptyMeshGivesNoContactAndClearsTheOutput) {
  std::vector<MeshContact> c(3);
  find_contacts(AabbTree{}, Box(Vec3(1, 1, 1)), Pose::Identity(), 0.01, c);
  EXPECT_TRUE(c.empty());
}

TEST(FindContacts, BadThresholdIsRefusedNamingIt) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  std::vector<MeshContact> c;
  for (double bad : {-1e-3, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      find_contacts(tree, Sphere(0.01), Pose::Identity(), bad, c);
      FAIL() << "no throw for " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.location(), "threshold");
    }
  }
}

// --- shape_distance -------------------------------------------------------------------

TEST(ShapeDistance, TreeFindsTheBruteForceSmallestGap) {
  const AabbTree tree(make_torus(0.06, 0.02, 32, 16));
  const Aabb region = tree.bounds().inflated(0.05);
  std::mt19937_64 rng(302);
  for (const AnyShape& shape : reference::link_like_shapes()) {
    for (int i = 0; i < 200; ++i) {
      const Pose pose = reference::random_pose(rng, region);
      const auto fast = shape_distance(tree, shape, pose);
      const auto brute = std::visit(
          [&](const auto& s) {
            return reference::distance(tree, s, pose, std::numeric_limits<double>::infinity());
          },
          shape);
      ASSERT_TRUE(fast && brute);
      EXPECT_NEAR(fast->distance, brute->distance, 1e-12 * std::abs(brute->distance));
    }
  }
}

TEST(ShapeDistance, SphereGapIsTheCentresSurfaceDistanceMinusRadius) {
  const AabbTree tree(make_icosphere(0.05, 3));
  std::mt19937_64 rng(303);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 c = 0.12 * reference::random_unit(rng) * (0.6 + 0.4 * (i % 5) / 4.0);
    const auto gap = shape_distance(tree, Sphere(0.004, 0.001), at(c));
    const auto surface = closest_point(tree, c);
    ASSERT_TRUE(gap && surface);
    EXPECT_NEAR(gap->distance, surface->distance - 0.005, 1e-15);
  }
}

TEST(ShapeDistance, MaxDistanceLimitsTheSearch) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  EXPECT_FALSE(shape_distance(tree, Sphere(0.01), at({0, 0, 0.2}), 0.08).has_value());
  const auto d = shape_distance(tree, Sphere(0.01), at({0, 0, 0.2}), 0.1);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->distance, 0.09, 1e-15);
  EXPECT_FALSE(shape_distance(AabbTree{}, Sphere(0.01), Pose::Identity()).has_value());
}

}  // namespace
}  // namespace graspdb
