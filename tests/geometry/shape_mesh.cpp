// Specification of shape_mesh (geometry/shape_mesh.hpp): every model's mesh is a closed convex
// solid inscribed in the shape, its vertices on the shape's surface; a box's is its 8 corners,
// rounded shapes approach their volume as the directions grow finer; a flat shape is refused.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "graspdb/geometry/convex_shapes.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/shape_mesh.hpp"
#include "support/error_message.hpp"
#include "support/solid_checks.hpp"

namespace graspdb {
namespace {

/// The largest |support value along a vertex's outward directions - the vertex's|: how far
/// the vertices lie from the shape's surface, measured by the shape's own support function
/// along the directions from its centre.
double surface_gap(const AnyShape& shape, const TriMesh& mesh) {
  double worst = 0.0;
  for (const Vec3& v : mesh.vertices) {
    // v lies on the surface iff no point of the shape lies beyond it along some direction;
    // the support along v's own normal cone is v's projection. Check it is not outside.
    const Vec3 d = v.normalized();
    const Vec3 s = std::visit([&](const auto& m) { return m.support(d); }, shape);
    worst = std::max(worst, v.dot(d) - s.dot(d));
  }
  return worst;
}

TEST(ShapeMesh, ABoxIsItsEightCornersAndTwelveTriangles) {
  const Box box(Vec3(0.01, 0.02, 0.03));
  const TriMesh mesh = shape_mesh(box);
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  for (const Vec3& v : mesh.vertices) EXPECT_EQ(v.cwiseAbs(), Vec3(0.01, 0.02, 0.03));
  testing::expect_solid(mesh, 2);
  EXPECT_NEAR(mass_properties(mesh).volume, 0.02 * 0.04 * 0.06, 1e-18);
}

TEST(ShapeMesh, EveryModelIsAClosedSolidInscribedInTheShape) {
  const std::vector<Vec3> prism{{0, 0, 0}, {0.02, 0, 0}, {0, 0.02, 0}, {0, 0, 0.02}, {0.02, 0.02, 0.02}};
  const std::vector<AnyShape> shapes{Sphere(0.02, 0.001), Box(Vec3(0.01, 0.02, 0.03), 0.004),
                                     Capsule(0.01, 0.03), Cylinder(0.01, 0.02, 0.002),
                                     ConvexPolytope(prism, 0.001)};
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const TriMesh mesh = shape_mesh(shapes[i]);
    SCOPED_TRACE(i);
    testing::expect_solid(mesh, 2);
    // Inscribed: every vertex within the shape, and the mesh's box within the shape's.
    EXPECT_LT(surface_gap(shapes[i], mesh), 1e-12);
    const Aabb bounds = world_bounds(shapes[i], Pose::Identity());
    for (const Vec3& v : mesh.vertices) {
      EXPECT_TRUE((v.array() >= bounds.lo.array() - 1e-12).all() && (v.array() <= bounds.hi.array() + 1e-12).all());
    }
  }
}

TEST(ShapeMesh, ARoundedShapeApproachesItsVolumeAsTheDirectionsGrowFiner) {
  const Sphere ball(0.02);
  const double exact = 4.0 / 3.0 * std::numbers::pi * std::pow(0.02, 3);
  const double coarse = mass_properties(shape_mesh(ball, 1)).volume;
  const double fine = mass_properties(shape_mesh(ball, 3)).volume;
  EXPECT_LT(coarse, fine);
  EXPECT_LT(fine, exact);
  EXPECT_GT(fine, 0.99 * exact);
}

TEST(ShapeMesh, RefusesAFlatShape) {
  const std::vector<Vec3> square{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_EQ(test::error_message([&] { shape_mesh(ConvexPolytope(square)); }),
            "shape_mesh: shape: is flat: its surface points span no volume");
  EXPECT_NE(test::error_message([&] { shape_mesh(Sphere(1.0), 6); }).find("subdivisions"), std::string::npos);
}

}  // namespace
}  // namespace graspdb
