// Specification of the closest surface point query: the tree finds the brute-force nearest
// distance on thousands of seeded points near and far, inside and outside; analytic cases on
// a box; the distance bound, empty meshes and zero-area triangles.

#include "graspdb/collision/closest_point.hpp"

#include <gtest/gtest.h>

#include <random>

#include "brute_force.hpp"
#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

TEST(ClosestPoint, TreeFindsTheBruteForceDistanceOnRandomPoints) {
  for (const TriMesh& mesh : {make_torus(0.06, 0.02, 48, 24), make_icosphere(0.05, 3)}) {
    const AabbTree tree(mesh);
    std::mt19937_64 rng(401);
    for (int i = 0; i < 3000; ++i) {
      const Aabb region = tree.bounds().inflated(i % 3 == 0 ? 0.3 : 0.01);
      const Vec3 p = reference::random_pose(rng, region).translation();
      const auto fast = closest_point(tree, p);
      const auto brute = reference::closest_point(tree, p);
      ASSERT_TRUE(fast && brute);
      EXPECT_NEAR(fast->distance, brute->distance, 1e-12 * brute->distance);
      EXPECT_NEAR((fast->point - p).norm(), fast->distance, 1e-15);
      // The point lies on the triangle reported.
      const auto [a, b, c] = mesh.corners(fast->triangle);
      EXPECT_LT((detail::closest_point_on_triangle(fast->point, a, b, c) - fast->point).norm(),
                1e-15);
    }
  }
}

// Box [-0.1, 0.1]^3: a point 0.05 above the top face's interior projects onto it; a point
// beyond a corner goes to the corner; a point inside goes to the nearest face.
TEST(ClosestPoint, BoxFaceCornerAndInsideCases) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  const auto above = closest_point(tree, Vec3(0.03, -0.02, 0.15));
  ASSERT_TRUE(above);
  EXPECT_NEAR(above->distance, 0.05, 1e-15);
  EXPECT_LT((above->point - Vec3(0.03, -0.02, 0.1)).norm(), 1e-15);
  const auto corner = closest_point(tree, Vec3(0.2, 0.2, 0.2));
  ASSERT_TRUE(corner);
  EXPECT_NEAR(corner->distance, 0.1 * std::sqrt(3.0), 1e-15);
  EXPECT_LT((corner->point - Vec3(0.1, 0.1, 0.1)).norm(), 1e-15);
  const auto inside = closest_point(tree, Vec3(0.0, 0.08, 0.0));
  ASSERT_TRUE(inside);
  EXPECT_NEAR(inside->distance, 0.02, 1e-15);
  EXPECT_NEAR(inside->point.y(), 0.1, 1e-15);
}

TEST(ClosestPoint, MaxDistanceLimitsTheSearch) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  EXPECT_FALSE(closest_point(tree, Vec3(0, 0, 0.3), 0.15).has_value());
  EXPECT_TRUE(closest_point(tree, Vec3(0, 0, 0.3), 0.25).has_value());
}

TEST(ClosestPoint, EmptyMeshHasNoClosestPoint) {
  EXPECT_FALSE(closest_point(AabbTree{}, Vec3::Zero()).has_value());
}

// A segment-shaped zero-area triangle from (0,0,0) to (0.1,0,0): the nearest point of
// (0.04, 0.03, 0) is its foot (0.04, 0, 0).
TEST(ClosestPoint, ZeroAreaTriangleActsAsItsSegment) {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.05, 0, 0)};
  mesh.triangles = {{0, 1, 2}};
  const auto p = closest_point(AabbTree(mesh), Vec3(0.04, 0.03, 0));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->distance, 0.03, 1e-15);
  EXPECT_LT((p->point - Vec3(0.04, 0, 0)).norm(), 1e-15);
}

}  // namespace
}  // namespace graspdb
