// Specification of the shape-vs-mesh intersection test: the tree answers exactly as the
// brute-force scan on thousands of random poses for every shape model and narrowphase; the
// three narrowphases agree wherever the true gap is clear of zero; margins count; empty
// meshes, zero-area triangles and shapes inside a closed mesh behave as documented.

#include "graspdb/collision/intersect.hpp"

#include <gtest/gtest.h>

#include <random>

#include "brute_force.hpp"
#include "graspdb/collision/distance.hpp"
#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

class IntersectVsBruteForce : public ::testing::TestWithParam<Narrowphase> {};

TEST_P(IntersectVsBruteForce, TreeAnswersAsTheScanOnRandomPoses) {
  const AabbTree tree(make_torus(0.06, 0.02, 32, 16));
  const Aabb region = tree.bounds().inflated(0.02);
  std::mt19937_64 rng(101);
  int hits = 0, total = 0;
  for (const AnyShape& shape : reference::link_like_shapes()) {
    for (int i = 0; i < 300; ++i) {
      const Pose pose = reference::random_pose(rng, region);
      const bool tree_says = intersects(tree, shape, pose, GetParam());
      const bool scan_says = std::visit(
          [&](const auto& s) { return reference::intersects(tree, s, pose, GetParam()); }, shape);
      ASSERT_EQ(tree_says, scan_says) << "shape " << shape.index() << " pose " << i;
      hits += tree_says;
      ++total;
    }
  }
  // A meaningful mix of touching and free poses.
  EXPECT_GT(hits, total / 10);
  EXPECT_LT(hits, total * 9 / 10);
}

INSTANTIATE_TEST_SUITE_P(EveryNarrowphase, IntersectVsBruteForce,
                         ::testing::Values(Narrowphase::gjk, Narrowphase::ccd_gjk,
                                           Narrowphase::ccd_mpr));

// The gap comes from the toolkit's GJK distance, independent of libccd's two tests.
TEST(Intersect, NarrowphasesAgreeWheneverTheGapIsClearOfZero) {
  const AabbTree tree(make_icosphere(0.05, 3));
  const Aabb region = tree.bounds().inflated(0.03);
  std::mt19937_64 rng(102);
  int checked = 0;
  for (const AnyShape& shape : reference::link_like_shapes()) {
    for (int i = 0; i < 300; ++i) {
      const Pose pose = reference::random_pose(rng, region);
      const auto near = shape_distance(tree, shape, pose);
      ASSERT_TRUE(near.has_value());
      if (std::abs(near->distance) < 1e-6) continue;
      const bool touching = near->distance < 0.0;
      EXPECT_EQ(intersects(tree, shape, pose, Narrowphase::gjk), touching);
      EXPECT_EQ(intersects(tree, shape, pose, Narrowphase::ccd_gjk), touching);
      EXPECT_EQ(intersects(tree, shape, pose, Narrowphase::ccd_mpr), touching);
      ++checked;
    }
  }
  EXPECT_GT(checked, 2900);
}

TEST(Intersect, EmptyMeshTouchesNothing) {
  const AabbTree tree;
  for (const AnyShape& shape : reference::link_like_shapes()) {
    EXPECT_FALSE(intersects(tree, shape, Pose::Identity()));
  }
}

// The face z = 0.1 of a 0.2 m box; a sphere of radius 0.01 centred 0.015 above it has a
// gap of 5 mm: a 4 mm margin keeps it free, a 6 mm margin makes it touch.
TEST(Intersect, MarginInflatesTheShape) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  Pose pose = Pose::Identity();
  pose.translation() = Vec3(0.03, -0.02, 0.1 + 0.015);
  for (Narrowphase m : {Narrowphase::gjk, Narrowphase::ccd_gjk, Narrowphase::ccd_mpr}) {
    EXPECT_FALSE(intersects(tree, Sphere(0.01, 0.004), pose, m));
    EXPECT_TRUE(intersects(tree, Sphere(0.01, 0.006), pose, m));
    EXPECT_FALSE(intersects(tree, Box(Vec3(0.01, 0.01, 0.01), 0.004), pose, m));
    EXPECT_TRUE(intersects(tree, Box(Vec3(0.01, 0.01, 0.01), 0.006), pose, m));
  }
}

TEST(Intersect, ShapeInsideAClosedMeshDoesNotTouchItsSurface) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  EXPECT_FALSE(intersects(tree, Box(Vec3(0.05, 0.05, 0.05)), Pose::Identity()));
  EXPECT_TRUE(intersects(tree, Box(Vec3(0.05, 0.05, 0.11)), Pose::Identity()));
}

// A mesh made only of zero-area triangles: a segment from (0,0,0) to (0.1,0,0) and a point.
TEST(Intersect, ZeroAreaTrianglesStillBlock) {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(0.05, 0, 0), Vec3(0.1, 0, 0), Vec3(0.3, 0.3, 0.3)};
  mesh.triangles = {{0, 1, 2}, {3, 3, 3}};
  const AabbTree tree(mesh);
  Pose on_segment = Pose::Identity(), beside = Pose::Identity(), on_point = Pose::Identity();
  on_segment.translation() = Vec3(0.07, 0.004, 0);
  beside.translation() = Vec3(0.07, 0.02, 0);
  on_point.translation() = Vec3(0.3, 0.3, 0.305);
  for (Narrowphase m : {Narrowphase::gjk, Narrowphase::ccd_gjk, Narrowphase::ccd_mpr}) {
    EXPECT_TRUE(intersects(tree, Box(Vec3(0.005, 0.005, 0.005)), on_segment, m));
    EXPECT_FALSE(intersects(tree, Box(Vec3(0.005, 0.005, 0.005)), beside, m));
    EXPECT_TRUE(intersects(tree, Sphere(0.006), on_point, m));
  }
}

TEST(Intersect, VariantOverloadAnswersAsTheTypedCall) {
  const AabbTree tree(make_torus(0.06, 0.02, 32, 16));
  std::mt19937_64 rng(103);
  const Box box(Vec3(0.01, 0.02, 0.005));
  for (int i = 0; i < 200; ++i) {
    const Pose pose = reference::random_pose(rng, tree.bounds());
    EXPECT_EQ(intersects(tree, AnyShape(box), pose), intersects(tree, box, pose));
  }
}

}  // namespace
}  // namespace graspdb
