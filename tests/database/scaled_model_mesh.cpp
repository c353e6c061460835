// Specification of the canonical scaled-model mesh that the builder plans on and the database
// planner loads: graspable rescale about the centre of mass, then the scale about it, exactly
// as graspable_rescale and scaled_models construct them.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "graspdb/database/graspable_size.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"

namespace graspdb {
namespace {

TriMesh offset_box() {
  Pose p = Pose::Identity();
  p.translation() = Vec3(0.3, -0.2, 0.1);
  return transformed(make_box(Vec3(0.5, 0.3, 0.2)), p);   // radius well above the range
}

TEST(ScaledModelMesh, ReproducesGraspableRescaleAndItsClonesExactly) {
  const TriMesh file = offset_box();
  const GraspableMesh graspable = graspable_rescale(file);
  ASSERT_NE(graspable.factor, 1.0);
  const std::vector<ScaledModel> clones = scaled_models(graspable.mesh);
  for (const ScaledModel& clone : clones) {
    const TriMesh mesh = scaled_model_mesh(file, graspable.factor, clone.scale);
    EXPECT_EQ(mesh.vertices, clone.mesh.vertices) << "scale " << clone.scale;
    EXPECT_EQ(mesh.triangles, clone.mesh.triangles);
  }
}

TEST(ScaledModelMesh, KeepsTheCentreOfMassAndScalesTheRadius) {
  const TriMesh file = offset_box();
  const MassProperties before = mass_properties(file);
  const double rescale = 0.2;
  for (double scale : database_scales) {
    const MassProperties after = mass_properties(scaled_model_mesh(file, rescale, scale));
    EXPECT_LT((after.center_of_mass - before.center_of_mass).norm(), 1e-12);
    EXPECT_NEAR(after.approximate_radius, rescale * scale * before.approximate_radius, 1e-9);
  }
}

TEST(ScaledModelMesh, RefusesScalesThatAreNotPositiveAndFinite) {
  const TriMesh file = offset_box();
  EXPECT_THROW(scaled_model_mesh(file, 0.0, 1.0), Error);
  EXPECT_THROW(scaled_model_mesh(file, 1.0, -1.0), Error);
  EXPECT_THROW(scaled_model_mesh(file, 0.5, std::nan("")), Error);
}

}  // namespace
}  // namespace graspdb
