// Specification of solids of revolution from a meridian profile: the revolved rectangle is the
// cylinder primitive, a cup's volume is its outer minus its inner prism whichever way the
// profile runs, and profiles that are not simple or not closed on the axis are refused. Also
// the self-intersection check the solids' tests rely on.

#include "graspdb/geometry/revolution.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "support/solid_checks.hpp"

namespace graspdb {
namespace {

using testing::expect_solid;
using testing::polygon_prism_volume;

TEST(SelfIntersectionCheck, FindsTwoInterpenetratingShells) {
  // The check the other tests rely on: two cubes pushed halfway into each other as one mesh.
  TriMesh mesh = make_box(Vec3(1, 1, 1));
  const TriMesh other = make_box(Vec3(1, 1, 1));
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vec3& v : other.vertices) mesh.vertices.push_back(v + Vec3(0.5, 0.3, 0.2));
  for (Triangle t : other.triangles) mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  EXPECT_GT(testing::self_intersections(mesh), 0u);
  EXPECT_EQ(testing::self_intersections(make_box(Vec3(1, 1, 1))), 0u);
}

TEST(SolidOfRevolution, RevolvedRectangleIsTheCylinder) {
  const std::array<ProfilePoint, 4> profile{{{0, -0.5}, {0.3, -0.5}, {0.3, 0.5}, {0, 0.5}}};
  const TriMesh revolved = make_solid_of_revolution(profile, 24);
  const TriMesh cylinder = make_cylinder(0.3, 1.0, 24);
  ASSERT_EQ(revolved.vertices.size(), cylinder.vertices.size());
  for (std::size_t i = 0; i < revolved.vertices.size(); ++i) {
    EXPECT_EQ(revolved.vertices[i], cylinder.vertices[i]);
  }
  EXPECT_EQ(revolved.triangles, cylinder.triangles);
}

TEST(SolidOfRevolution, CupVolumeIsOuterMinusInnerPrismAndEitherDirectionWorks) {
  // Cup: outer radius 4 cm, height 9 cm, wall 4 mm, bottom 6 mm.
  const std::vector<ProfilePoint> cup{{0, 0},       {0.04, 0},      {0.04, 0.09},
                                      {0.036, 0.09}, {0.036, 0.006}, {0, 0.006}};
  const int n = 40;
  const double exact =
      polygon_prism_volume(0.04, 0.09, n) - polygon_prism_volume(0.036, 0.084, n);
  const TriMesh mesh = make_solid_of_revolution(cup, n);
  expect_solid(mesh, 2);
  EXPECT_NEAR(mass_properties(mesh).volume, exact, 1e-15);
  const std::vector<ProfilePoint> reversed(cup.rbegin(), cup.rend());
  const TriMesh flipped = make_solid_of_revolution(reversed, n);
  expect_solid(flipped, 2);
  EXPECT_NEAR(mass_properties(flipped).volume, exact, 1e-15);
}

TEST(SolidOfRevolution, RefusesProfilesThatAreNotSimpleOrNotClosedOnTheAxis) {
  const auto refuses = [](std::vector<ProfilePoint> profile, const char* location) {
    try {
      make_solid_of_revolution(profile, 16);
      ADD_FAILURE() << "accepted " << location;
    } catch (const Error& e) {
      EXPECT_NE(e.location().find(location), std::string::npos) << e.what();
    }
  };
  refuses({{0.1, 0}, {1, 0}, {0, 1}}, "profile point 0");          // first point off the axis
  refuses({{0, 0}, {1, 0}, {0, 0}, {0, 1}}, "profile point 2");   // interior point on the axis
  refuses({{0, 0}, {1, 0}, {1, 1}, {2, 0.5}, {0.5, 0.5}, {0, 2}}, "profile segments");  // crossing
  refuses({{0, 0}, {1, 0}, {1, 0}, {0, 1}}, "profile point 2");   // repeated point
  refuses({{0, 0}, {1, 0}, {2, 0}, {1.5, 0}, {0, 1}}, "profile point 2");  // doubles back
  refuses({{0, 0}, {1, 1}, {0, 0}}, "profile");                    // poles coincide
  EXPECT_THROW(make_solid_of_revolution(std::vector<ProfilePoint>{{0, 0}, {0, 1}}, 16), Error);
  EXPECT_THROW(make_solid_of_revolution(std::vector<ProfilePoint>{{0, 0}, {1, 0}, {0, 1}}, 2), Error);
}

}  // namespace
}  // namespace graspdb
