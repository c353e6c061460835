#include "graspdb/geometry/trimesh.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace graspdb {
namespace {

TriMesh one_triangle() {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  mesh.triangles = {{0, 1, 2}};
  return mesh;
}

TEST(Validate, AcceptsWellFormedMesh) { EXPECT_NO_THROW(validate(one_triangle(), "tri")); }

TEST(Validate, RejectsIndexOutOfRangeNamingTriangle) {
  TriMesh mesh = one_triangle();
  mesh.triangles[0][2] = 3;
  try {
    validate(mesh, "tri.off");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "tri.off");
    EXPECT_EQ(e.location(), "triangle 0");
  }
}

TEST(Validate, RejectsNaNCoordinateNamingVertex) {
  TriMesh mesh = one_triangle();
  mesh.vertices[1].y() = std::numeric_limits<double>::quiet_NaN();
  try {
    validate(mesh, "tri.off");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.location(), "vertex 1");
  }
}

TEST(TriMesh, CornersFollowTheIndexTriple) {
  TriMesh mesh = one_triangle();
  mesh.triangles[0] = {2, 0, 1};
  const auto c = mesh.corners(0);
  EXPECT_EQ(c[0], Vec3(0, 1, 0));
  EXPECT_EQ(c[1], Vec3(0, 0, 0));
  EXPECT_EQ(c[2], Vec3(1, 0, 0));
}

}  // namespace
}  // namespace graspdb
