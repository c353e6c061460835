// Specification of transformed / scaled_about: rigid motions leave every intrinsic quantity
// unchanged and carry the frame-dependent ones along; uniform scaling scales each quantity by
// the power of its unit.

#include "graspdb/geometry/transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/topology.hpp"

namespace graspdb {
namespace {

Pose random_pose(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Quat q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  Pose pose = Pose::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = 2.0 * Vec3(normal(rng), normal(rng), normal(rng));
  return pose;
}

// A shape without symmetry, off the origin: a box with distinct edges and an offset cone,
// stacked into one (two-piece) watertight mesh.
TriMesh asymmetric_shape() {
  TriMesh mesh = make_box(Vec3(0.2, 0.35, 0.5));
  const TriMesh cone = make_cone(0.1, 0.3, 9);
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vec3& v : cone.vertices) mesh.vertices.push_back(v + Vec3(0.3, 0.1, 0.2));
  for (const Triangle& t : cone.triangles) {
    mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return mesh;
}

TEST(Transformed, MapsEveryVertexAndKeepsTheTriangles) {
  std::mt19937_64 rng(3);
  const TriMesh mesh = make_cone(0.5, 1.0, 7);
  const Pose pose = random_pose(rng);
  const TriMesh out = transformed(mesh, pose);
  ASSERT_EQ(out.vertices.size(), mesh.vertices.size());
  EXPECT_EQ(out.triangles, mesh.triangles);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    EXPECT_NEAR((out.vertices[i] - pose * mesh.vertices[i]).norm(), 0.0, 1e-15);
  }
}

TEST(Transformed, RigidMotionPreservesIntrinsicMassProperties) {
  std::mt19937_64 rng(20240611);
  const TriMesh mesh = asymmetric_shape();
  const MassProperties base = mass_properties(mesh);
  ASSERT_TRUE(base.has_volume);
  for (int trial = 0; trial < 20; ++trial) {
    const Pose pose = random_pose(rng);
    const MassProperties mp = mass_properties(transformed(mesh, pose));
    const Mat3 rotation = pose.linear();
    EXPECT_NEAR(mp.volume / base.volume, 1.0, 1e-12);
    EXPECT_NEAR(mp.surface_area / base.surface_area, 1.0, 1e-12);
    EXPECT_NEAR(mp.mean_radius / base.mean_radius, 1.0, 1e-10);
    EXPECT_NEAR(mp.approximate_radius / base.approximate_radius, 1.0, 1e-10);
    EXPECT_NEAR(mp.max_radius / base.max_radius, 1.0, 1e-12);
    EXPECT_TRUE(mp.principal_moments.isApprox(base.principal_moments, 1e-10));
    EXPECT_NEAR((mp.center_of_mass - pose * base.center_of_mass).norm(), 0.0, 1e-12);
    EXPECT_NEAR((mp.surface_centroid - pose * base.surface_centroid).norm(), 0.0, 1e-12);
    EXPECT_TRUE(mp.inertia.isApprox(rotation * base.inertia * rotation.transpose(), 1e-10));
    // Distinct moments: each solid axis is the rotated axis, up to the sign rule.
    for (int k = 0; k < 3; ++k) {
      const double alignment = mp.principal_axes.col(k).dot(rotation * base.principal_axes.col(k));
      EXPECT_NEAR(std::abs(alignment), 1.0, 1e-9);
    }
  }
}

TEST(Transformed, ReflectionKeepsTheMeshWoundOutward) {
  Pose mirror = Pose::Identity();
  mirror.linear() = Vec3(-1.0, 1.0, 1.0).asDiagonal();
  const TriMesh out = transformed(make_cone(0.5, 1.0, 7), mirror);
  const MassProperties mp = mass_properties(out);
  EXPECT_TRUE(mp.watertight);
  EXPECT_FALSE(mp.inverted);
  EXPECT_NEAR(mp.volume, mass_properties(make_cone(0.5, 1.0, 7)).volume, 1e-15);
}

TEST(ScaledAbout, ScalesEachQuantityByThePowerOfItsUnit) {
  const TriMesh mesh = asymmetric_shape();
  const MassProperties base = mass_properties(mesh);
  for (double s : {0.75, 1.25, 1.5, 3.0}) {
    const MassProperties mp = mass_properties(scaled_about(mesh, s, base.center_of_mass));
    EXPECT_NEAR(mp.volume / base.volume, s * s * s, 1e-12);
    EXPECT_NEAR(mp.surface_area / base.surface_area, s * s, 1e-12);
    EXPECT_NEAR(mp.max_radius / base.max_radius, s, 1e-12);
    EXPECT_NEAR(mp.mean_radius / base.mean_radius, s, 1e-10);
    EXPECT_NEAR(mp.radius_stddev / base.radius_stddev, s, 1e-8);
    EXPECT_NEAR(mp.approximate_radius / base.approximate_radius, s, 1e-10);
    // Inertia per unit density is a volume times a length squared: m^5.
    EXPECT_TRUE(mp.inertia.isApprox(std::pow(s, 5) * base.inertia, 1e-11));
    EXPECT_NEAR((mp.center_of_mass - base.center_of_mass).norm(), 0.0, 1e-13);
  }
}

TEST(ScaledAbout, KeepsTheCentreFixed) {
  const Vec3 centre(1.0, -2.0, 0.5);
  const TriMesh mesh = make_box(Vec3(1.0, 1.0, 1.0));
  const TriMesh out = scaled_about(mesh, 2.0, centre);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    EXPECT_NEAR((out.vertices[i] - centre - 2.0 * (mesh.vertices[i] - centre)).norm(), 0.0, 1e-15);
  }
}

TEST(ScaledAboutCenterOfMass, LeavesTheCentreOfMassInPlace) {
  const TriMesh cone = make_cone(0.5, 2.0, 12);  // centre of mass at z = h / 4 = 0.5
  const MassProperties mp = mass_properties(scaled_about_center_of_mass(cone, 1.5));
  EXPECT_NEAR((mp.center_of_mass - Vec3(0.0, 0.0, 0.5)).norm(), 0.0, 1e-13);
  EXPECT_NEAR(mp.volume, 1.5 * 1.5 * 1.5 * mass_properties(cone).volume, 1e-13);
}

TEST(ScaledAbout, RefusesNonPositiveOrNonFiniteFactors) {
  const TriMesh mesh = make_box(Vec3(1.0, 1.0, 1.0));
  EXPECT_THROW(scaled_about(mesh, 0.0, Vec3::Zero()), Error);
  EXPECT_THROW(scaled_about(mesh, -1.0, Vec3::Zero()), Error);
  EXPECT_THROW(scaled_about(mesh, std::nan(""), Vec3::Zero()), Error);
  EXPECT_THROW(scaled_about(mesh, std::numeric_limits<double>::infinity(), Vec3::Zero()), Error);
  EXPECT_THROW(scaled_about(mesh, 2.0, Vec3(0.0, 0.0, std::nan(""))), Error);
}

}  // namespace
}  // namespace graspdb
