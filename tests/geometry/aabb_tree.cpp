// Specification of the AABB tree's structure: every triangle lands in exactly one leaf with
// its corners, normal and source index; every box contains what is below it; the depth is
// bounded even for degenerate inputs; empty and invalid meshes are handled.

#include "graspdb/geometry/aabb_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

// Walks the tree: calls leaf(node) for each leaf and checks that every inner node's box is
// exactly the union of its children's.
void walk(const AabbTree& tree, std::uint32_t index, int depth, int& deepest,
          const std::function<void(const AabbTree::Node&)>& leaf) {
  const AabbTree::Node& node = tree.nodes()[index];
  deepest = std::max(deepest, depth);
  if (node.is_leaf()) {
    leaf(node);
    return;
  }
  Aabb both = tree.nodes()[node.index].box;
  both.extend(tree.nodes()[node.index + 1].box);
  EXPECT_EQ(both.lo, node.box.lo);
  EXPECT_EQ(both.hi, node.box.hi);
  walk(tree, node.index, depth + 1, deepest, leaf);
  walk(tree, node.index + 1, depth + 1, deepest, leaf);
}

void expect_well_formed(const TriMesh& mesh, const AabbTree& tree) {
  ASSERT_EQ(tree.size(), mesh.triangles.size());
  std::vector<int> seen(mesh.triangles.size(), 0);
  std::vector<int> slot(tree.size(), 0);
  int deepest = 0;
  walk(tree, 0, 0, deepest, [&](const AabbTree::Node& node) {
    for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
      ++slot[i];
      const AabbTree::LeafTriangle& t = tree.triangles()[i];
      ++seen[t.id];
      const auto [a, b, c] = mesh.corners(t.id);
      EXPECT_EQ(t.a, a);
      EXPECT_EQ(t.b, b);
      EXPECT_EQ(t.c, c);
      EXPECT_TRUE(node.box.contains(a) && node.box.contains(b) && node.box.contains(c));
    }
  });
  EXPECT_EQ(deepest, tree.depth());
  EXPECT_LE(tree.depth(), AabbTree::max_depth);
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
  EXPECT_TRUE(std::all_of(slot.begin(), slot.end(), [](int s) { return s == 1; }));
}

TEST(AabbTree, TorusTreeHoldsEveryTriangleOnceInsideItsBoxes) {
  const TriMesh mesh = make_torus(0.1, 0.03, 64, 32);
  const AabbTree tree(mesh);
  expect_well_formed(mesh, tree);
  // 4096 triangles in leaves of at most 4: a balanced-enough tree is far from 60 deep.
  EXPECT_LE(tree.depth(), 24);
}

TEST(AabbTree, LeavesRespectTheLeafSize) {
  const TriMesh mesh = make_icosphere(0.05, 3);
  for (std::uint32_t leaf : {1u, 2u, 8u}) {
    const AabbTree tree(mesh, "icosphere", {leaf, 16});
    expect_well_formed(mesh, tree);
    for (const AabbTree::Node& node : tree.nodes()) {
      if (node.is_leaf()) {
        EXPECT_LE(node.count, leaf);
      }
    }
  }
}

TEST(AabbTree, NormalsAreUnitOutwardFaceNormals) {
  const TriMesh mesh = make_icosphere(0.05, 2);
  const AabbTree tree(mesh);
  for (const AabbTree::LeafTriangle& t : tree.triangles()) {
    EXPECT_NEAR(t.normal.norm(), 1.0, 1e-15);
    // An icosphere is star-shaped about its centre: outward normals point away from it.
    EXPECT_GT(t.normal.dot(t.a + t.b + t.c), 0.0);
    EXPECT_NEAR(t.normal.dot(t.b - t.a), 0.0, 1e-15);
    EXPECT_NEAR(t.normal.dot(t.c - t.a), 0.0, 1e-15);
  }
}

TEST(AabbTree, ZeroAreaTrianglesGetAZeroNormal) {
  TriMesh mesh = make_box(Vec3(0.1, 0.1, 0.1));
  const auto v = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back(Vec3(0, 0, 0));
  mesh.vertices.push_back(Vec3(0.01, 0, 0));
  mesh.vertices.push_back(Vec3(0.02, 0, 0));
  mesh.triangles.push_back({v, v + 1, v + 2});  // collinear
  mesh.triangles.push_back({v, v, v});          // a point
  const AabbTree tree(mesh);
  expect_well_formed(mesh, tree);
  for (const AabbTree::LeafTriangle& t : tree.triangles()) {
    if (t.id >= 12) {
      EXPECT_EQ(t.normal, Vec3::Zero());
    } else {
      EXPECT_NEAR(t.normal.norm(), 1.0, 1e-15);
    }
  }
}

TEST(AabbTree, IdenticalTrianglesStopAtTheDepthLimit) {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  mesh.triangles.assign(5000, Triangle{0, 1, 2});
  const AabbTree tree(mesh);
  expect_well_formed(mesh, tree);
}

TEST(AabbTree, RandomTriangleSoupIsWellFormed) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TriMesh mesh;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 c(u(rng), u(rng), u(rng));
    const auto v = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int k = 0; k < 3; ++k) mesh.vertices.push_back(c + 0.05 * Vec3(u(rng), u(rng), u(rng)));
    mesh.triangles.push_back({v, v + 1, v + 2});
  }
  expect_well_formed(mesh, AabbTree(mesh));
}

TEST(AabbTree, EmptyMeshGivesAnEmptyTree) {
  const AabbTree tree{TriMesh{}};
  EXPECT_TRUE(tree.empty());
  EXPECT_EQ(tree.size(), 0u);
  EXPECT_TRUE(tree.nodes().empty());
  EXPECT_TRUE(tree.bounds().is_empty());
  EXPECT_TRUE(AabbTree().empty());
}

TEST(AabbTree, BoundsAreTheMeshBox) {
  const AabbTree tree(make_box(Vec3(0.2, 0.4, 0.6)));
  EXPECT_EQ(tree.bounds().lo, Vec3(-0.1, -0.2, -0.3));
  EXPECT_EQ(tree.bounds().hi, Vec3(0.1, 0.2, 0.3));
}

TEST(AabbTree, InvalidMeshIsRefusedNamingTheInputAndTriangle) {
  TriMesh mesh = make_box(Vec3(1, 1, 1));
  mesh.triangles[3][1] = 99;
  try {
    const AabbTree tree(mesh, "mug.off");
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "mug.off");
    EXPECT_EQ(e.location(), "triangle 3");
  }
  TriMesh nan = make_box(Vec3(1, 1, 1));
  nan.vertices[2].y() = std::nan("");
  EXPECT_THROW(AabbTree{nan}, Error);
}

}  // namespace
}  // namespace graspdb
