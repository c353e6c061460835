// The supported magnitudes (geometry/mesh_magnitude.hpp): meshes from 1e-30 m to 1e30 m give
// finite mass properties that scale as lengths, areas, volumes and length^5 should; beyond,
// every computation that takes a raw mesh refuses it, naming the mesh, the vertex and the limit.

#include "graspdb/geometry/mesh_magnitude.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "graspdb/geometry/detail/distance_quadrature.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/principal_axes.hpp"
#include "io_support.hpp"

namespace graspdb {
namespace {

using test::throws_error;

// The corner tetrahedron of leg `s` at `offset`: volume s^3 / 6; vertex 1 holds the largest
// coordinate when the offset is zero.
TriMesh corner_tetrahedron(double s, const Vec3& offset = Vec3::Zero()) {
  TriMesh mesh;
  mesh.vertices = {offset, offset + Vec3(s, 0, 0), offset + Vec3(0, s, 0), offset + Vec3(0, 0, s)};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return mesh;
}

// Legs s, 2 s, 3 s: no two principal moments alike, so the principal axes are determined.
TriMesh scalene_tetrahedron(double s) {
  TriMesh mesh = corner_tetrahedron(s);
  mesh.vertices[2].y() *= 2.0;
  mesh.vertices[3].z() *= 3.0;
  return mesh;
}

bool every_mass_property_finite(const MassProperties& mp) {
  return std::isfinite(mp.volume) && mp.center_of_mass.allFinite() && mp.inertia.allFinite() &&
         mp.principal_moments.allFinite() && mp.principal_axes.allFinite() &&
         std::isfinite(mp.surface_area) && mp.surface_centroid.allFinite() &&
         std::isfinite(mp.max_radius) && std::isfinite(mp.mean_radius) &&
         std::isfinite(mp.radius_stddev) && std::isfinite(mp.approximate_radius);
}

const std::string beyond_1e30 =
    " is beyond the largest supported magnitude, 1e+30 m: the mass properties (up to length^5) "
    "would overflow";

TEST(MeshMagnitude, AcceptsTheLargestCoordinateAndTheSmallestSize) {
  EXPECT_NO_THROW(check_mesh_magnitude(corner_tetrahedron(largest_mesh_coordinate), "big"));
  EXPECT_NO_THROW(check_mesh_magnitude(corner_tetrahedron(-largest_mesh_coordinate), "big"));
  EXPECT_NO_THROW(check_mesh_magnitude(corner_tetrahedron(smallest_mesh_extent), "small"));
  // A single point has no size to underflow (it has no area either, which is another error).
  EXPECT_NO_THROW(check_mesh_magnitude(corner_tetrahedron(0.0, Vec3(1, 2, 3)), "point"));
  EXPECT_NO_THROW(check_mesh_magnitude(TriMesh{}, "empty"));
}

TEST(MeshMagnitude, ExtentIsTheLongestSideOfTheBoundingBox) {
  EXPECT_EQ(mesh_extent(make_box(Vec3(0.5, 3.0, 2.0))), 3.0);
  EXPECT_EQ(mesh_extent(corner_tetrahedron(0.25, Vec3(7, 8, 9))), 0.25);
  EXPECT_EQ(mesh_extent(TriMesh{}), 0.0);
  // As a scale would make it: refused with the location the caller names.
  EXPECT_TRUE(throws_error([] { check_mesh_extent(1e-300, "ball.off", "at --scale 1e-300"); },
                           "ball.off", "at --scale 1e-300", "size 1e-300 m is below"));
  EXPECT_NO_THROW(check_mesh_extent(0.0, "point.off"));
}

TEST(MeshMagnitude, RefusesACoordinateBeyondTheLargestNamingTheVertexAndTheLimit) {
  EXPECT_TRUE(throws_error([] { check_mesh_magnitude(corner_tetrahedron(1e31), "huge.off"); },
                           "huge.off", "vertex 1", "coordinate 1e+31 m" + beyond_1e30));
  EXPECT_TRUE(throws_error([] { check_mesh_magnitude(corner_tetrahedron(1e77), "huge.off"); },
                           "huge.off", "vertex 1", "coordinate 1e+77 m" + beyond_1e30));
  EXPECT_TRUE(throws_error([] { check_mesh_magnitude(corner_tetrahedron(-1e300), "huge.off"); },
                           "huge.off", "vertex 1", "coordinate 1e+300 m" + beyond_1e30));
  // Far from the origin, however small the mesh.
  EXPECT_TRUE(throws_error(
      [] { check_mesh_magnitude(corner_tetrahedron(1.0, Vec3(0, 0, 2e30)), "far.off"); },
      "far.off", "vertex 0", "coordinate 2e+30 m"));
}

TEST(MeshMagnitude, RefusesANonFiniteCoordinateNamingTheVertex) {
  TriMesh mesh = corner_tetrahedron(1.0);
  mesh.vertices[2].y() = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(throws_error([&] { check_mesh_magnitude(mesh, "m.off"); }, "m.off", "vertex 2",
                           "coordinate is NaN or infinite"));
  mesh.vertices[2].y() = std::nan("");
  EXPECT_TRUE(throws_error([&] { check_mesh_magnitude(mesh, "m.off"); }, "m.off", "vertex 2",
                           "coordinate is NaN or infinite"));
}

TEST(MeshMagnitude, RefusesASizeBelowTheSmallest) {
  EXPECT_TRUE(throws_error(
      [] { check_mesh_magnitude(corner_tetrahedron(1e-31), "dust.off"); }, "dust.off", "",
      "size 1e-31 m is below the smallest supported, 1e-30 m: its areas and moments (down to "
      "length^5) would underflow"));
  EXPECT_TRUE(throws_error([] { check_mesh_magnitude(corner_tetrahedron(1e-300), "dust.off"); },
                           "dust.off", "", "size 1e-300 m is below"));
}

// Over the whole range every value is finite and each scales with its dimension: the volume
// as s^3, the area as s^2, the inertia as s^5, the radii as s; the axes do not change.
TEST(MeshMagnitude, MassPropertiesAreFiniteAndScaleAcrossTheSupportedRange) {
  const MassProperties unit = mass_properties(scalene_tetrahedron(1.0));
  for (int exponent = -30; exponent <= 29; exponent += 1) {
    const double s = std::pow(10.0, exponent);
    const MassProperties mp = mass_properties(scalene_tetrahedron(s));
    ASSERT_TRUE(every_mass_property_finite(mp)) << "s = " << s;
    EXPECT_TRUE(mp.has_volume) << s;
    EXPECT_NEAR(mp.volume / (s * s * s), 1.0, 1e-13) << s;
    EXPECT_NEAR(mp.surface_area / (s * s), unit.surface_area, 1e-13) << s;
    EXPECT_TRUE((mp.inertia / std::pow(s, 5)).isApprox(unit.inertia, 1e-12)) << s;
    EXPECT_TRUE((mp.center_of_mass / s).isApprox(unit.center_of_mass, 1e-13)) << s;
    // The distance quadrature's subdivision follows rounding (about 1e-10 here; the rule is
    // good to 1e-8).
    EXPECT_NEAR(mp.approximate_radius / s, unit.approximate_radius, 1e-9) << s;
    EXPECT_NEAR(mp.max_radius / s, unit.max_radius, 1e-13) << s;
    EXPECT_TRUE(mp.principal_axes.isApprox(unit.principal_axes, 1e-9)) << s;
  }
}

TEST(MeshMagnitude, EveryComputationOnARawMeshRefusesMagnitudesBeyondTheRange) {
  // 1e70 m gave an infinite inertia and NaN axes, 1e77 m a NaN centre after minutes of
  // quadrature.
  for (const double s : {1e31, 1e70, 1e77, 1e200}) {
    EXPECT_TRUE(throws_error([&] { mass_properties(corner_tetrahedron(s)); }, "mesh", "vertex 1",
                             beyond_1e30))
        << s;
    EXPECT_TRUE(throws_error([&] { principal_axes(corner_tetrahedron(s)); }, "mesh", "vertex 1",
                             beyond_1e30))
        << s;
    EXPECT_TRUE(throws_error([&] { Object(corner_tetrahedron(s), "huge.off"); }, "huge.off",
                             "vertex 1", beyond_1e30))
        << s;
  }
  EXPECT_TRUE(throws_error([] { Object(corner_tetrahedron(1e-40), "dust.off"); }, "dust.off", "",
                           "size 1e-40 m is below the smallest supported"));
  EXPECT_TRUE(throws_error([] { mass_properties(make_box(Vec3(1, 1, 1)), Vec3(0, 0, 1e31)); },
                           "centre", "", "beyond the largest supported magnitude, 1e+30 m"));
}

// A corner that is not finite makes every subdivision test NaN: the quadrature must stop at
// once (it used to split every piece to the full depth, 4^14 of them) and say NaN.
TEST(MeshMagnitude, DistanceQuadratureStopsOnNonFiniteInput) {
  const Vec3 nan_point(std::nan(""), 0.0, 0.0);
  const Vec3 a(1, 0, 0), b(0, 1, 0), c(0, 0, 1);
  EXPECT_TRUE(std::isnan(detail::integrate_distance(a, b, c, nan_point)));
  EXPECT_TRUE(std::isnan(detail::integrate_distance(nan_point, b, c, Vec3::Zero())));
  const Vec3 huge(1e200, 0.0, 0.0);
  EXPECT_FALSE(std::isfinite(detail::integrate_distance(huge, 2.0 * huge, c, Vec3::Zero())));
}

}  // namespace
}  // namespace graspdb
