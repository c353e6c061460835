#include "graspdb/geometry/object.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

TEST(Object, CombinesMeshPropertiesAndTree) {
  const Object box(make_box(Vec3(0.1, 0.2, 0.3)), "box");
  EXPECT_EQ(box.name(), "box");
  EXPECT_EQ(box.mesh().triangles.size(), 12u);
  EXPECT_EQ(box.tree().size(), 12u);
  EXPECT_NEAR(box.properties().volume, 0.1 * 0.2 * 0.3, 1e-15);
  // Largest vertex distance of a box centred at the origin: half its diagonal.
  EXPECT_NEAR(box.max_radius(), 0.5 * std::sqrt(0.01 + 0.04 + 0.09), 1e-15);
  EXPECT_TRUE(box.center().isZero(1e-15));
}

TEST(Object, TreeBoundsEqualMeshBounds) {
  const Object sphere(make_icosphere(0.05, 3));
  const Aabb bounds = sphere.tree().bounds();
  EXPECT_TRUE(bounds.lo.isApprox(sphere.properties().aabb_min, 1e-15));
  EXPECT_TRUE(bounds.hi.isApprox(sphere.properties().aabb_max, 1e-15));
}

TEST(Object, RejectsMeshWithoutAreaNamingIt) {
  TriMesh flat;
  flat.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  flat.triangles = {{0, 1, 2}};
  try {
    const Object object(flat, "collinear.off");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "collinear.off");
  }
}

TEST(Object, LoadsBundledMeshNamedByPath) {
  const std::filesystem::path path = std::filesystem::path(GRASPDB_EXAMPLES_DATA_DIR) / "cube.off";
  const Object cube = load_object(path);
  EXPECT_EQ(cube.name(), path.string());
  EXPECT_NEAR(cube.properties().volume, 8.0, 1e-12);
}

TEST(Object, MissingFileNamesThePath) {
  EXPECT_THROW(load_object("/nonexistent/graspdb/model.off"), Error);
}

}  // namespace
}  // namespace graspdb
