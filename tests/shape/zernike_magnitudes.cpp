// The descriptor across the supported magnitudes (geometry/mesh_magnitude.hpp): the grid
// follows the mesh's centre and radius, so a model 1e-28 m or 1e28 m across has the
// descriptor it has at 1 m, every value finite; beyond the range the mesh is refused.

#include "graspdb/shape/zernike.hpp"

#include <gtest/gtest.h>

#include <string>

#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"

namespace graspdb {
namespace {

TEST(ZernikeDescriptor, IsFiniteAndTheSameAtTheEdgesOfTheSupportedMagnitudes) {
  const TriMesh box = make_box(Vec3(1.0, 0.6, 0.3));
  ZernikeScratch scratch;
  const ZernikeDescriptor reference = zernike_descriptor(box, {}, scratch);
  for (const double factor : {1e-28, 1e-10, 1e10, 1e28}) {
    const ZernikeDescriptor d =
        zernike_descriptor(scaled_about(box, factor, Vec3::Zero()), {}, scratch);
    ASSERT_TRUE(d.allFinite()) << factor;
    EXPECT_LT((d - reference).norm() / reference.norm(), 1e-3) << factor;
  }
}

TEST(ZernikeDescriptor, RefusesAMeshBeyondTheSupportedMagnitudes) {
  const TriMesh box = make_box(Vec3(1.0, 0.6, 0.3));
  for (const double factor : {1e-40, 1e40, 1e77}) {
    try {
      zernike_descriptor(scaled_about(box, factor, Vec3::Zero()));
      ADD_FAILURE() << "described a box scaled by " << factor;
    } catch (const Error& e) {
      EXPECT_EQ(e.input(), "mesh");
      EXPECT_NE(e.reason().find("supported"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace graspdb
