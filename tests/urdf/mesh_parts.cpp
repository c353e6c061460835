// A collision mesh of several bodies becomes one hull per body (hand/urdf/detail/mesh_parts.hpp):
// the BH8-280's palm OBJ holds the palm and the thumb's hinge.

#include "graspdb/hand/urdf/detail/mesh_parts.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "graspdb/geometry/primitives.hpp"
#include "graspdb/hand/urdf/read_urdf_hand.hpp"

namespace graspdb {
namespace {

/// `b` appended to `a` as a separate body shifted by `offset`.
TriMesh with_body(TriMesh a, const TriMesh& b, const Vec3& offset) {
  const auto base = static_cast<std::uint32_t>(a.vertices.size());
  for (const Vec3& v : b.vertices) a.vertices.push_back(v + offset);
  for (const Triangle& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return a;
}

TEST(MeshParts, TwoSeparateCubesAreTwoParts) {
  const TriMesh cube = make_box(Vec3(0.02, 0.02, 0.02));
  const auto parts = detail::mesh_part_vertices(with_body(cube, cube, Vec3(0.1, 0.0, 0.0)));
  ASSERT_EQ(parts.size(), 2u);
  for (const auto& part : parts) EXPECT_EQ(part.size(), 8u);
  EXPECT_LT(parts[0][0].x(), 0.05);
  EXPECT_GT(parts[1][0].x(), 0.05);
}

TEST(MeshParts, CornersAtOnePlaceJoinTheirTriangles) {
  // Every triangle with its own three corners (as an STL stores them): still one body.
  const TriMesh cube = make_box(Vec3(0.02, 0.02, 0.02));
  TriMesh soup;
  for (std::size_t t = 0; t < cube.triangles.size(); ++t) {
    const auto base = static_cast<std::uint32_t>(soup.vertices.size());
    for (const Vec3& c : cube.corners(t)) soup.vertices.push_back(c);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  const auto parts = detail::mesh_part_vertices(soup);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].size(), 8u);
}

TEST(MeshParts, TheBarrettPalmMeshIsThePalmAndTheThumbHinge) {
  const UrdfHand hand = read_urdf_hand(GRASPDB_EXAMPLES_DATA_DIR "/hands/barrett-bh8-280/bhand_model.urdf");
  int meshes = 0;
  for (const UrdfCollision& c : hand.links[0].collisions) meshes += std::holds_alternative<UrdfMesh>(c.geometry);
  EXPECT_EQ(meshes, 2);
}

}  // namespace
}  // namespace graspdb
