// Specification of the procedural solids of the object set's families: ellipsoids,
// superquadrics, bent tubes, unions of boxes and the mug with its handle joined to the wall.
// Each is watertight with the expected genus, free of self-intersection, and its volume
// matches an analytic value; bad parameters are refused.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "graspdb/dataset/bent_tube.hpp"
#include "graspdb/dataset/box_union.hpp"
#include "graspdb/dataset/mug.hpp"
#include "graspdb/dataset/superquadric.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/topology.hpp"
#include "support/solid_checks.hpp"

namespace graspdb {
namespace {

using testing::expect_solid;
using testing::polygon_prism_volume;

TEST(Ellipsoid, VerticesLieOnTheEllipsoidAndVolumeConverges) {
  const Vec3 axes(0.05, 0.03, 0.02);
  const TriMesh mesh = make_ellipsoid(axes, 4);
  for (const Vec3& v : mesh.vertices) {
    EXPECT_NEAR(v.cwiseQuotient(axes).squaredNorm(), 1.0, 1e-12);
  }
  expect_solid(mesh, 2);
  const double exact = 4.0 / 3.0 * std::numbers::pi * axes.prod();
  EXPECT_NEAR(mass_properties(mesh).volume / exact, 1.0, 5e-3);
  EXPECT_LT(mass_properties(mesh).volume, exact);  // inscribed
}

TEST(Superquadric, UnitExponentsGiveTheEllipsoid) {
  const Vec3 axes(0.04, 0.03, 0.05);
  const TriMesh mesh = make_superquadric(axes, 1.0, 1.0, 32, 16);
  EXPECT_EQ(mesh.vertices.size(), 15u * 32u + 2u);
  EXPECT_EQ(mesh.triangles.size(), 2u * 15u * 32u);
  for (const Vec3& v : mesh.vertices) {
    EXPECT_NEAR(v.cwiseQuotient(axes).squaredNorm(), 1.0, 1e-12);
  }
  expect_solid(mesh, 2);
}

TEST(Superquadric, VerticesSatisfyTheImplicitEquationAndVolumeMatchesTheBetaFormula) {
  const Vec3 axes(0.05, 0.04, 0.03);
  for (const auto& [e1, e2] : std::vector<std::pair<double, double>>{{0.5, 0.7}, {1.6, 0.4}}) {
    const TriMesh mesh = make_superquadric(axes, e1, e2, 256, 192);
    for (const Vec3& v : mesh.vertices) {
      const Vec3 q = v.cwiseQuotient(axes).cwiseAbs();
      const double f = std::pow(std::pow(q.x(), 2 / e2) + std::pow(q.y(), 2 / e2), e2 / e1) +
                       std::pow(q.z(), 2 / e1);
      EXPECT_NEAR(f, 1.0, 1e-9);
    }
    // Barr: V = 2 a b c e1 e2 B(e1/2 + 1, e1) B(e2/2, e2/2).
    const double exact =
        2.0 * axes.prod() * e1 * e2 * std::beta(e1 / 2 + 1, e1) * std::beta(e2 / 2, e2 / 2);
    EXPECT_NEAR(mass_properties(mesh).volume / exact, 1.0, 2e-3) << e1 << " " << e2;
  }
  expect_solid(make_superquadric(axes, 0.3, 1.8, 48, 32), 2);
}

TEST(Superquadric, RefusesBadParameters) {
  EXPECT_THROW(make_superquadric(Vec3(0.0, 1, 1), 1, 1, 8, 8), Error);
  EXPECT_THROW(make_superquadric(Vec3(1, 1, 1), 0.01, 1, 8, 8), Error);
  EXPECT_THROW(make_superquadric(Vec3(1, 1, 1), 1, 6, 8, 8), Error);
  EXPECT_THROW(make_superquadric(Vec3(1, 1, 1), 1, 1, 2, 8), Error);
  EXPECT_THROW(make_superquadric(Vec3(1, 1, 1), 1, 1, 8, 1), Error);
  EXPECT_THROW(make_ellipsoid(Vec3(1, -1, 1), 2), Error);
}

TEST(BentTube, VolumeFollowsPappusAndTheTubeNeverCrossesItself) {
  // Each cross-section is a disc centred on the arc, in a plane through the bend axis, so by
  // Pappus V = pi R (A / 2) integral r(u)^2 du = pi R A r0^2 p / (p + 1).
  const double bend = 0.1;
  const double angle = 1.2;
  const double tube = 0.018;
  for (double p : {2.0, 4.0}) {
    const TriMesh mesh = make_bent_tube(bend, angle, tube, p, 256, 400);
    const double exact = std::numbers::pi * bend * angle * tube * tube * p / (p + 1.0);
    EXPECT_NEAR(mass_properties(mesh).volume / exact, 1.0, 2e-3) << p;
  }
  const TriMesh banana = make_bent_tube(bend, angle, tube, 3.0, 24, 40);
  expect_solid(banana, 2);
  EXPECT_EQ(banana.vertices.size(), 39u * 24u + 2u);
  // The tips are the arc's ends.
  EXPECT_NEAR((banana.vertices.front() - Vec3(bend * std::cos(0.6), -bend * std::sin(0.6), 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((banana.vertices.back() - Vec3(bend * std::cos(0.6), bend * std::sin(0.6), 0)).norm(), 0.0, 1e-15);
  // A half-circle bend of a tube almost as thick as the bend is still clean.
  expect_solid(make_bent_tube(0.05, std::numbers::pi, 0.045, 2.0, 24, 40), 2);
}

TEST(BentTube, RefusesBadParameters) {
  EXPECT_THROW(make_bent_tube(0.1, 1.0, 0.1, 2.0, 16, 16), Error);   // tube as thick as the bend
  EXPECT_THROW(make_bent_tube(0.1, 0.0, 0.01, 2.0, 16, 16), Error);  // no bend
  EXPECT_THROW(make_bent_tube(0.1, 4.0, 0.01, 2.0, 16, 16), Error);  // more than half a turn
  EXPECT_THROW(make_bent_tube(0.1, 1.0, 0.01, 1.0, 16, 16), Error);  // bluntness below 2
  EXPECT_THROW(make_bent_tube(0.1, 1.0, 0.01, 2.0, 16, 1), Error);
}

TEST(BoxUnion, SingleBoxIsTheBox) {
  const std::array<Aabb, 1> box{{{Vec3(-1, -2, -3), Vec3(1, 2, 3)}}};
  const TriMesh mesh = make_box_union(box);
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  expect_solid(mesh, 2);
  EXPECT_DOUBLE_EQ(mass_properties(mesh).volume, 48.0);
}

TEST(BoxUnion, TShapeHasTheVolumeAndAreaOfTheUnion) {
  // A 1 x 1 x 4 shaft under a 5 x 1 x 1 bar overlapping it by 0.5 in height.
  const std::array<Aabb, 2> t{{{Vec3(-0.5, -0.5, 0), Vec3(0.5, 0.5, 4)},
                               {Vec3(-2.5, -0.5, 3.5), Vec3(2.5, 0.5, 4.5)}}};
  const TriMesh mesh = make_box_union(t);
  expect_solid(mesh, 2);
  const MassProperties p = mass_properties(mesh);
  EXPECT_NEAR(p.volume, 4.0 + 5.0 - 0.5, 1e-12);
  // Shaft below the bar: 4 sides of 1 x 3.5 plus the bottom; the bar: 5 x 1 box minus the
  // shaft's 1 x 1 footprint where it enters.
  EXPECT_NEAR(p.surface_area, 4 * 3.5 + 1.0 + (2 * 5 + 2 * 5 + 2 * 1) - 1.0, 1e-12);
}

TEST(BoxUnion, DisjointBoxesGiveSeparateShellsAndEdgeContactsAreRefused) {
  const std::array<Aabb, 2> apart{{{Vec3(0, 0, 0), Vec3(1, 1, 1)}, {Vec3(2, 0, 0), Vec3(3, 1, 1)}}};
  const MassProperties p = mass_properties(make_box_union(apart));
  EXPECT_TRUE(p.watertight);
  EXPECT_EQ(p.topology.components, 2u);
  EXPECT_DOUBLE_EQ(p.volume, 2.0);
  const std::array<Aabb, 2> edge{{{Vec3(0, 0, 0), Vec3(1, 1, 1)}, {Vec3(1, 1, 0), Vec3(2, 2, 1)}}};
  EXPECT_THROW(make_box_union(edge), Error);
  const std::array<Aabb, 2> corner{{{Vec3(0, 0, 0), Vec3(1, 1, 1)}, {Vec3(1, 1, 1), Vec3(2, 2, 2)}}};
  EXPECT_THROW(make_box_union(corner), Error);
  const std::array<Aabb, 1> flat{{{Vec3(0, 0, 0), Vec3(1, 0, 1)}}};
  EXPECT_THROW(make_box_union(flat), Error);
  EXPECT_THROW(make_box_union(std::span<const Aabb>{}), Error);
}

TEST(Mug, IsOneClosedGenusOneSurfaceWithoutSelfIntersection) {
  const MugShape shape;
  const TriMesh mesh = make_mug(shape);
  expect_solid(mesh, 0);
  // The cup alone is the outer prism minus the inner one; the handle adds about its
  // cross-section times its path length (a half ellipse, Ramanujan's perimeter).
  const int n = shape.segments;
  const double cup = polygon_prism_volume(shape.radius, shape.height, n) -
                     polygon_prism_volume(shape.radius - shape.wall, shape.height - shape.base, n);
  const double a = 0.5 * shape.handle_span;
  const double b = shape.handle_reach;
  const double half_ellipse =
      0.5 * std::numbers::pi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
  const double width = 2 * shape.radius * std::sin(std::numbers::pi * shape.handle_columns / n);
  const double handle = width * shape.handle_thickness * half_ellipse;
  const double volume = mass_properties(mesh).volume;
  EXPECT_GT(volume, cup + 0.8 * handle);
  EXPECT_LT(volume, cup + 1.2 * handle);
}

TEST(Mug, EveryHandleWidthAndResolutionIsClean) {
  for (int columns : {1, 3, 6}) {
    MugShape shape;
    shape.handle_columns = columns;
    shape.segments = 24 + 8 * columns;
    shape.handle_rings = 5 + 4 * columns;
    expect_solid(make_mug(shape), 0);
  }
}

TEST(Mug, RefusesHandlesThatDoNotFit) {
  const auto refuses = [](MugShape shape, const char* field) {
    try {
      make_mug(shape);
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const Error& e) {
      EXPECT_EQ(e.location(), field) << e.what();
    }
  };
  MugShape high;
  high.handle_height = 0.07;  // upper joint above the rim
  refuses(high, "handle_height");
  MugShape close;
  close.handle_reach = 0.006;  // less than the thickness
  refuses(close, "handle_reach");
  MugShape thick;
  thick.handle_reach = 0.012;
  thick.handle_thickness = 0.01;  // the bend's radius of curvature 0.012^2 / 0.03 < 0.01
  refuses(thick, "handle_thickness");
  MugShape wide;
  wide.handle_columns = 13;  // more than a quarter of the 48 segments
  refuses(wide, "handle_columns");
  MugShape walls;
  walls.wall = 0.05;
  refuses(walls, "wall");
}

}  // namespace
}  // namespace graspdb
