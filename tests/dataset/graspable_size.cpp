// Specification of graspable size and the database's scales: the rescale factor brings an
// approximate radius to the nearer end of the graspable range, real meshes in file units come
// into it, and a model at a scale (`scaled_model_mesh`, the mesh the builder plans on and the
// database planner loads) keeps its centre of mass, its triangles and scales its approximate
// radius linearly.

#include "graspdb/dataset/graspable_size.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>

#include "graspdb/dataset/object_set.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"

namespace graspdb {
namespace {

TriMesh offset_box() {
  Pose p = Pose::Identity();
  p.translation() = Vec3(0.3, -0.2, 0.1);
  return transformed(make_box(Vec3(0.5, 0.3, 0.2)), p);  // radius well above the range
}

TEST(GraspableSize, RescaleFactorBringsRadiiToTheNearerEndOfTheRange) {
  const GraspableRange range{0.03, 0.08};
  EXPECT_EQ(graspable_rescale_factor(0.05, range), 1.0);
  EXPECT_EQ(graspable_rescale_factor(0.03, range), 1.0);
  EXPECT_DOUBLE_EQ(graspable_rescale_factor(0.01, range), 3.0);
  EXPECT_DOUBLE_EQ(graspable_rescale_factor(0.16, range), 0.5);
  EXPECT_DOUBLE_EQ(graspable_rescale_factor(25.4, range), 0.08 / 25.4);  // inches to toy size
  EXPECT_THROW(graspable_rescale_factor(0.0, range), Error);
  EXPECT_THROW(graspable_rescale_factor(std::nan(""), range), Error);
  EXPECT_THROW(graspable_rescale_factor(0.05, GraspableRange{0.08, 0.03}), Error);
  EXPECT_THROW(graspable_rescale_factor(0.05, GraspableRange{0.0, 0.03}), Error);
}

TEST(GraspableSize, RealMeshesInFileUnitsAreRescaledIntoRange) {
  const std::filesystem::path data = GRASPDB_EXAMPLES_DATA_DIR;
  // The cube of edge 2 (units unknown) and the open mushroom scan.
  for (const char* file : {"cube.off", "bunny.off", "mushroom.off"}) {
    const TriMesh mesh = load_mesh(data / file);
    const MassProperties before = mass_properties(mesh);
    const double factor = graspable_rescale_factor(before.approximate_radius);
    const MassProperties after = mass_properties(scaled_model_mesh(mesh, factor, 1.0));
    const double r = before.approximate_radius;
    EXPECT_NEAR(after.approximate_radius, factor * r, 1e-12 * r) << file;
    EXPECT_GE(after.approximate_radius, 0.03 * (1 - 1e-9)) << file;
    EXPECT_LE(after.approximate_radius, 0.08 * (1 + 1e-9)) << file;
    EXPECT_NEAR((after.center_of_mass - before.center_of_mass).norm(), 0.0, 1e-9 * r) << file;
  }
}

TEST(GraspableSize, ModelsAtTheFourScalesScaleTheApproximateRadiusLinearly) {
  EXPECT_EQ(database_scales, (std::array<double, 4>{0.75, 1.0, 1.25, 1.5}));
  for (std::uint32_t id : {0u, 8u, 12u}) {  // a box, a mug, a hammer
    const ObjectModel m = generate_model(id, 3);
    const MassProperties one = mass_properties(m.mesh);
    for (const double scale : database_scales) {
      const TriMesh mesh = scaled_model_mesh(m.mesh, 1.0, scale);
      const MassProperties p = mass_properties(mesh);
      EXPECT_NEAR(p.approximate_radius, scale * m.approximate_radius, 1e-12 * m.approximate_radius);
      EXPECT_NEAR(p.volume, scale * scale * scale * one.volume, 1e-12 * one.volume);
      EXPECT_LT((p.center_of_mass - one.center_of_mass).norm(), 1e-12);
      EXPECT_EQ(mesh.triangles, m.mesh.triangles);
    }
  }
}

TEST(GraspableSize, ScaledModelMeshKeepsTheCentreOfMassAndScalesTheRadius) {
  const TriMesh file = offset_box();
  const MassProperties before = mass_properties(file);
  const double rescale = 0.2;
  for (double scale : database_scales) {
    const MassProperties after = mass_properties(scaled_model_mesh(file, rescale, scale));
    EXPECT_LT((after.center_of_mass - before.center_of_mass).norm(), 1e-12);
    EXPECT_NEAR(after.approximate_radius, rescale * scale * before.approximate_radius, 1e-9);
  }
}

TEST(GraspableSize, ScaledModelMeshRefusesScalesThatAreNotPositiveAndFinite) {
  const TriMesh file = offset_box();
  EXPECT_THROW(scaled_model_mesh(file, 0.0, 1.0), Error);
  EXPECT_THROW(scaled_model_mesh(file, 1.0, -1.0), Error);
  EXPECT_THROW(scaled_model_mesh(file, 0.5, std::nan("")), Error);
}

}  // namespace
}  // namespace graspdb
