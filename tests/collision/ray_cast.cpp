// Specification of the ray cast: the tree finds the brute-force first hit on thousands of
// seeded rays; analytic hits on a box from outside and inside; watertightness (rays through
// shared vertices and edges hit); rays along slab boundaries; bounds, misses, zero
// directions and empty meshes.

#include "graspdb/collision/ray_cast.hpp"

#include <gtest/gtest.h>

#include <random>

#include "brute_force.hpp"
#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

TEST(RayCast, TreeFindsTheBruteForceFirstHitOnRandomRays) {
  for (const TriMesh& mesh : {make_torus(0.06, 0.02, 48, 24), make_icosphere(0.05, 3)}) {
    const AabbTree tree(mesh);
    std::mt19937_64 rng(501);
    int hits = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec3 origin = reference::random_pose(rng, tree.bounds().inflated(0.05)).translation();
      // Half the rays aim at a random point of the mesh's box, half go anywhere.
      const Vec3 target = reference::random_pose(rng, tree.bounds()).translation();
      const Vec3 direction = i % 2 == 0 ? Vec3(target - origin) : reference::random_unit(rng);
      const auto fast = ray_cast(tree, origin, direction);
      const auto brute = reference::ray_cast(tree, origin, direction);
      ASSERT_EQ(fast.has_value(), brute.has_value()) << "ray " << i;
      if (!fast) continue;
      ++hits;
      EXPECT_NEAR(fast->distance, brute->distance, 1e-12 * brute->distance);
      EXPECT_LT((fast->point - (origin + fast->distance * direction.normalized())).norm(), 1e-15);
    }
    EXPECT_GT(hits, 1000);
  }
}

// Box [-0.1, 0.1]^3. From (0.02, 0.03, 0.5) straight down: the top face at distance 0.4,
// outward normal +z. From the centre along +x: the face x = 0.1 at 0.1, normal +x.
TEST(RayCast, BoxHitsFromOutsideAndInside) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  const auto down = ray_cast(tree, Vec3(0.02, 0.03, 0.5), Vec3(0, 0, -3));
  ASSERT_TRUE(down);
  EXPECT_NEAR(down->distance, 0.4, 1e-15);
  EXPECT_LT((down->point - Vec3(0.02, 0.03, 0.1)).norm(), 1e-15);
  EXPECT_LT((down->outward_normal - Vec3(0, 0, 1)).norm(), 1e-15);
  const auto out = ray_cast(tree, Vec3::Zero(), Vec3(1, 0, 0));
  ASSERT_TRUE(out);
  EXPECT_NEAR(out->distance, 0.1, 1e-15);
  EXPECT_LT((out->outward_normal - Vec3(1, 0, 0)).norm(), 1e-15);
}

// A 40 x 40 grid of squares in the plane z = 0, two triangles each. Rays straight down
// through every grid vertex (shared by up to six triangles) and every edge midpoint (shared
// by two) must hit at distance 1: a non-watertight test lets some slip between triangles.
TEST(RayCast, RaysThroughSharedVerticesAndEdgesHit) {
  constexpr int n = 40;
  TriMesh grid;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) grid.vertices.emplace_back(0.0137 * i, 0.0113 * j, 0.0);
  const auto id = [](int i, int j) { return static_cast<std::uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      grid.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      grid.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  const AabbTree tree(grid);
  const auto hits_at_unit_distance = [&](const Vec3& target) {
    const auto hit = ray_cast(tree, target + Vec3(0, 0, 1), Vec3(0, 0, -1));
    return hit && hit->distance == 1.0;
  };
  int missed = 0;
  for (const Vec3& v : grid.vertices) missed += !hits_at_unit_distance(v);
  for (const Triangle& t : grid.triangles) {
    for (int k = 0; k < 3; ++k) {
      missed += !hits_at_unit_distance(0.5 * (grid.vertices[t[k]] + grid.vertices[t[(k + 1) % 3]]));
    }
  }
  EXPECT_EQ(missed, 0);
}

// Tilted rays through the torus's vertices and edge midpoints, each arriving along the
// outward normal of the tube there, cross the surface transversally and must hit.
TEST(RayCast, TiltedRaysThroughTorusVerticesAndEdgesHit) {
  const TriMesh mesh = make_torus(0.06, 0.02, 32, 16);
  const AabbTree tree(mesh);
  const auto outward = [](const Vec3& p) {
    const Vec3 ring = 0.06 * Vec3(p.x(), p.y(), 0.0).normalized();
    return Vec3((p - ring).normalized());
  };
  int missed = 0;
  for (const Vec3& v : mesh.vertices) {
    missed += !ray_cast(tree, v + 0.3 * outward(v), -outward(v)).has_value();
  }
  for (const Triangle& t : mesh.triangles) {
    const Vec3 m = 0.5 * (mesh.vertices[t[0]] + mesh.vertices[t[1]]);
    missed += !ray_cast(tree, m + 0.3 * outward(m), -outward(m)).has_value();
  }
  EXPECT_EQ(missed, 0);
}

// A ray running exactly in the plane x = 0.1 of a face, or along an edge, still hits the
// mesh: the slab test must not turn 0 * inf into a miss.
TEST(RayCast, RaysAlongBoxPlanesHit) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  EXPECT_TRUE(ray_cast(tree, Vec3(0.1, 0.0, 0.5), Vec3(0, 0, -1)).has_value());
  EXPECT_TRUE(ray_cast(tree, Vec3(0.1, 0.1, 0.5), Vec3(0, 0, -1)).has_value());
  EXPECT_TRUE(ray_cast(tree, Vec3(0.0, 0.5, 0.0), Vec3(0, -1, 0)).has_value());
}

TEST(RayCast, MissesBoundsAndDegenerateInputs) {
  const AabbTree tree(make_box(Vec3(0.2, 0.2, 0.2)));
  EXPECT_FALSE(ray_cast(tree, Vec3(0, 0, 0.5), Vec3(0, 0, 1)).has_value());
  EXPECT_FALSE(ray_cast(tree, Vec3(0, 0, 0.5), Vec3(0, 0, -1), 0.39).has_value());
  EXPECT_TRUE(ray_cast(tree, Vec3(0, 0, 0.5), Vec3(0, 0, -1), 0.41).has_value());
  EXPECT_FALSE(ray_cast(tree, Vec3(0, 0, 0.5), Vec3::Zero()).has_value());
  EXPECT_FALSE(ray_cast(tree, Vec3(0, 0, 0.5), Vec3(0, std::nan(""), 1)).has_value());
  EXPECT_FALSE(ray_cast(AabbTree{}, Vec3::Zero(), Vec3(1, 0, 0)).has_value());
}

TEST(RayCast, ZeroAreaTrianglesAreNeverHit) {
  TriMesh mesh;
  mesh.vertices = {Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0)};
  mesh.triangles = {{0, 1, 2}};
  EXPECT_FALSE(ray_cast(AabbTree(mesh), Vec3(0, 0, 1), Vec3(0, 0, -1)).has_value());
}

}  // namespace
}  // namespace graspdb
