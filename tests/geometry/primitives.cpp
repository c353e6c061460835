// Specification of the procedural primitives: element counts, vertices on the smooth surface,
// outward winding, watertightness (every edge shared by exactly two triangles traversing it in
// opposite directions, no duplicated vertices) and refusal of invalid parameters.

#include "graspdb/geometry/primitives.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace graspdb {
namespace {

// Brute-force edge census, independent of topology.hpp: true when every directed edge (a, b)
// appears exactly once and its reverse (b, a) appears exactly once too.
bool every_edge_shared_once_each_way(const TriMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const Triangle& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  return std::all_of(directed.begin(), directed.end(), [&](const auto& entry) {
    const auto reverse = directed.find({entry.first.second, entry.first.first});
    return entry.second == 1 && reverse != directed.end() && reverse->second == 1;
  });
}

bool no_duplicate_vertices(const TriMesh& mesh) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (std::size_t j = i + 1; j < mesh.vertices.size(); ++j) {
      if ((mesh.vertices[i] - mesh.vertices[j]).norm() < 1e-12) return false;
    }
  }
  return true;
}

bool every_vertex_referenced(const TriMesh& mesh) {
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const Triangle& t : mesh.triangles) {
    for (std::uint32_t v : t) used[v] = true;
  }
  return std::all_of(used.begin(), used.end(), [](bool u) { return u; });
}

// Sum over triangles of det[a b c] / 6: the signed volume by the divergence theorem; positive
// exactly when a closed mesh is wound counter-clockwise seen from outside.
double signed_volume(const TriMesh& mesh) {
  double six_v = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto [a, b, c] = mesh.corners(t);
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

// For a star-shaped solid about `inner(p)`: every face normal points away from the nearest
// interior reference point of its centroid.
template <class Inner>
bool every_normal_points_away_from(const TriMesh& mesh, Inner inner) {
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto [a, b, c] = mesh.corners(t);
    const Vec3 centroid = (a + b + c) / 3.0;
    if ((b - a).cross(c - a).dot(centroid - inner(centroid)) <= 0.0) return false;
  }
  return true;
}

const auto origin = [](const Vec3&) { return Vec3::Zero(); };

void expect_well_formed_primitive(const TriMesh& mesh) {
  EXPECT_NO_THROW(validate(mesh, "primitive"));
  EXPECT_TRUE(every_edge_shared_once_each_way(mesh));
  EXPECT_TRUE(no_duplicate_vertices(mesh));
  EXPECT_TRUE(every_vertex_referenced(mesh));
  EXPECT_GT(signed_volume(mesh), 0.0);
}

TEST(MakeBox, HasEightCornersAndTwelveOutwardTriangles) {
  const TriMesh box = make_box(Vec3(1.0, 2.0, 3.0));
  ASSERT_EQ(box.vertices.size(), 8u);
  ASSERT_EQ(box.triangles.size(), 12u);
  for (const Vec3& v : box.vertices) {
    EXPECT_DOUBLE_EQ(std::abs(v.x()), 0.5);
    EXPECT_DOUBLE_EQ(std::abs(v.y()), 1.0);
    EXPECT_DOUBLE_EQ(std::abs(v.z()), 1.5);
  }
  expect_well_formed_primitive(box);
  EXPECT_TRUE(every_normal_points_away_from(box, origin));
  // A prism over a rectangle: the divergence-theorem volume is exactly 1 * 2 * 3.
  EXPECT_NEAR(signed_volume(box), 6.0, 1e-12);
}

TEST(MakeBox, FaceNormalsAreTheSixAxisDirections) {
  const TriMesh box = make_box(Vec3(2.0, 2.0, 2.0));
  for (std::size_t t = 0; t < box.triangles.size(); ++t) {
    const auto [a, b, c] = box.corners(t);
    const Vec3 n = (b - a).cross(c - a).normalized();
    const Vec3 centroid = (a + b + c) / 3.0;
    // Each triangle lies in the face whose outward axis is its centroid's largest coordinate.
    Eigen::Index axis = 0;
    centroid.cwiseAbs().maxCoeff(&axis);
    Vec3 expected = Vec3::Zero();
    expected[axis] = centroid[axis] > 0.0 ? 1.0 : -1.0;
    EXPECT_NEAR((n - expected).norm(), 0.0, 1e-12);
  }
}

TEST(MakeIcosphere, CountsFollowTwentyTimesFourToTheS) {
  for (int s = 0; s <= 4; ++s) {
    const TriMesh sphere = make_icosphere(1.0, s);
    const std::size_t four_s = std::size_t{1} << (2 * s);
    EXPECT_EQ(sphere.triangles.size(), 20 * four_s);
    // Euler: V - E + F = 2 with E = 3F/2 gives V = F/2 + 2 = 10 * 4^s + 2.
    EXPECT_EQ(sphere.vertices.size(), 10 * four_s + 2);
  }
}

TEST(MakeIcosphere, EveryVertexLiesOnTheSphere) {
  const TriMesh sphere = make_icosphere(0.37, 3);
  for (const Vec3& v : sphere.vertices) EXPECT_NEAR(v.norm(), 0.37, 1e-15);
}

TEST(MakeIcosphere, IsWatertightAndOutward) {
  for (int s = 0; s <= 2; ++s) {
    const TriMesh sphere = make_icosphere(2.0, s);
    expect_well_formed_primitive(sphere);
    EXPECT_TRUE(every_normal_points_away_from(sphere, origin));
  }
}

TEST(MakeCylinder, CountsAndExtent) {
  const TriMesh cylinder = make_cylinder(0.5, 2.0, 16);
  EXPECT_EQ(cylinder.vertices.size(), 2u * 16 + 2);
  EXPECT_EQ(cylinder.triangles.size(), 4u * 16);
  for (const Vec3& v : cylinder.vertices) {
    EXPECT_DOUBLE_EQ(std::abs(v.z()), 1.0);
    const double rho = std::hypot(v.x(), v.y());
    EXPECT_TRUE(rho < 1e-15 || std::abs(rho - 0.5) < 1e-15) << rho;
  }
}

TEST(MakeCylinder, IsWatertightAndOutward) {
  const TriMesh cylinder = make_cylinder(0.5, 2.0, 7);
  expect_well_formed_primitive(cylinder);
  EXPECT_TRUE(every_normal_points_away_from(cylinder, origin));
}

TEST(MakeCone, CountsAndApex) {
  const TriMesh cone = make_cone(1.0, 3.0, 12);
  EXPECT_EQ(cone.vertices.size(), 12u + 2);
  EXPECT_EQ(cone.triangles.size(), 2u * 12);
  double top = -1.0;
  double bottom = 1.0;
  for (const Vec3& v : cone.vertices) {
    top = std::max(top, v.z());
    bottom = std::min(bottom, v.z());
  }
  EXPECT_DOUBLE_EQ(top, 3.0);
  EXPECT_DOUBLE_EQ(bottom, 0.0);
}

TEST(MakeCone, IsWatertightAndOutward) {
  const TriMesh cone = make_cone(1.0, 3.0, 5);
  expect_well_formed_primitive(cone);
  EXPECT_TRUE(every_normal_points_away_from(cone, [](const Vec3&) { return Vec3(0, 0, 1); }));
}

TEST(MakeTorus, HasExactlyMTimesNVerticesAndTwiceAsManyTriangles) {
  const TriMesh torus = make_torus(1.0, 0.25, 24, 10);
  EXPECT_EQ(torus.vertices.size(), 24u * 10);
  EXPECT_EQ(torus.triangles.size(), 2u * 24 * 10);
}

TEST(MakeTorus, VerticesLieOnTheTubeAroundTheCoreCircle) {
  const TriMesh torus = make_torus(1.0, 0.25, 24, 10);
  for (const Vec3& v : torus.vertices) {
    // Distance to the core circle of radius 1 in the z = 0 plane.
    EXPECT_NEAR(std::hypot(std::hypot(v.x(), v.y()) - 1.0, v.z()), 0.25, 1e-15);
  }
}

TEST(MakeTorus, IsWatertightAndWoundAwayFromTheCore) {
  const TriMesh torus = make_torus(1.0, 0.25, 9, 5);
  expect_well_formed_primitive(torus);
  EXPECT_TRUE(every_normal_points_away_from(torus, [](const Vec3& p) {
    const double rho = std::hypot(p.x(), p.y());
    return Vec3(p.x() / rho, p.y() / rho, 0.0);
  }));
}

TEST(MakeCapsule, CountsAndExtent) {
  const TriMesh capsule = make_capsule(0.5, 2.0, 12, 4);
  EXPECT_EQ(capsule.vertices.size(), 2u * 4 * 12 + 2);
  EXPECT_EQ(capsule.triangles.size(), 4u * 4 * 12);
  double top = 0.0;
  for (const Vec3& v : capsule.vertices) {
    top = std::max(top, v.z());
    // Every vertex is within the radius of the axis segment z in [-1, 1].
    const Vec3 nearest(0.0, 0.0, std::clamp(v.z(), -1.0, 1.0));
    EXPECT_NEAR((v - nearest).norm(), 0.5, 1e-15);
  }
  EXPECT_DOUBLE_EQ(top, 1.5);
}

TEST(MakeCapsule, IsWatertightAndOutward) {
  for (int rings : {1, 2, 5}) {
    const TriMesh capsule = make_capsule(0.5, 2.0, 6, rings);
    expect_well_formed_primitive(capsule);
    EXPECT_TRUE(every_normal_points_away_from(
        capsule, [](const Vec3& p) { return Vec3(0.0, 0.0, std::clamp(p.z(), -1.0, 1.0)); }));
  }
}

TEST(Primitives, RefuseNonPositiveSizes) {
  EXPECT_THROW(make_box(Vec3(1.0, 0.0, 1.0)), Error);
  EXPECT_THROW(make_box(Vec3(1.0, 1.0, -2.0)), Error);
  EXPECT_THROW(make_icosphere(0.0, 2), Error);
  EXPECT_THROW(make_cylinder(-1.0, 1.0, 8), Error);
  EXPECT_THROW(make_cylinder(1.0, 0.0, 8), Error);
  EXPECT_THROW(make_cone(1.0, -1.0, 8), Error);
  EXPECT_THROW(make_torus(1.0, 0.0, 8, 8), Error);
  EXPECT_THROW(make_capsule(1.0, 0.0, 8, 2), Error);
  EXPECT_THROW(make_box(Vec3(1.0, std::nan(""), 1.0)), Error);
}

TEST(Primitives, RefuseTooFewSegments) {
  EXPECT_THROW(make_icosphere(1.0, -1), Error);
  EXPECT_THROW(make_cylinder(1.0, 1.0, 2), Error);
  EXPECT_THROW(make_cone(1.0, 1.0, 2), Error);
  EXPECT_THROW(make_torus(1.0, 0.5, 2, 8), Error);
  EXPECT_THROW(make_torus(1.0, 0.5, 8, 2), Error);
  EXPECT_THROW(make_capsule(1.0, 1.0, 2, 2), Error);
  EXPECT_THROW(make_capsule(1.0, 1.0, 8, 0), Error);
}

TEST(MakeTorus, RefusesATubeThatReachesTheAxis) {
  EXPECT_THROW(make_torus(1.0, 1.0, 8, 8), Error);
  EXPECT_THROW(make_torus(1.0, 1.5, 8, 8), Error);
}

TEST(Primitives, ErrorNamesTheFunctionAndTheParameter) {
  try {
    make_cylinder(1.0, -2.0, 8);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "make_cylinder");
    EXPECT_EQ(e.location(), "height");
  }
}

}  // namespace
}  // namespace graspdb
