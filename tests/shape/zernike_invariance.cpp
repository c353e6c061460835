// Specification of the descriptor's invariances (rotation, translation, scale), its known
// values (a solid sphere has no invariant with l > 0; the centring removes F_11; F_00 is
// the normalised volume), the equivalence of its entry points, repeatability with reused
// scratch and across threads, damaged models, and bad input.

#include "graspdb/shape/zernike.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>
#include <utility>
#include <vector>

#include "graspdb/core/random.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"

namespace graspdb {
namespace {

Pose random_pose(Rng& rng) {
  Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  Pose pose = Pose::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = Vec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
  return pose;
}

double relative_difference(const ZernikeDescriptor& a, const ZernikeDescriptor& b) {
  return (a - b).norm() / b.norm();
}

std::vector<TriMesh> test_shapes() {
  return {make_box(Vec3(1.0, 0.6, 0.3)), make_torus(1.0, 0.3, 64, 32),
          make_cylinder(0.4, 1.5, 64), make_cone(0.5, 1.0, 64)};
}

TEST(ZernikeDescriptor, Order20Has121Values) {
  const ZernikeDescriptor d = zernike_descriptor(make_box(Vec3(1, 2, 3)));
  EXPECT_EQ(d.size(), 121);
  EXPECT_EQ(zernike_descriptor_size(), 121u);
  EXPECT_TRUE(d.allFinite());
  EXPECT_TRUE((d.array() >= 0.0).all());
  ZernikeOptions options;
  options.order = 8;
  EXPECT_EQ(zernike_descriptor(make_box(Vec3(1, 2, 3)), options).size(), 25);
}

TEST(ZernikeDescriptor, InvariantUnderRotation) {
  // Random orientations against each other: only the voxel sampling differs, 0.3 % of the
  // descriptor on average at 64^3 and 1 % at worst in these draws.
  Rng rng(2024);
  ZernikeScratch scratch;
  for (const TriMesh& shape : test_shapes()) {
    std::vector<ZernikeDescriptor> rotated;
    for (int t = 0; t < 4; ++t) {
      rotated.push_back(zernike_descriptor(transformed(shape, random_pose(rng)), {}, scratch));
    }
    for (std::size_t a = 0; a < rotated.size(); ++a) {
      for (std::size_t b = a + 1; b < rotated.size(); ++b) {
        EXPECT_LT(relative_difference(rotated[a], rotated[b]), 0.02);
      }
    }
  }
}

TEST(ZernikeDescriptor, AxisAlignedModelsAreSampledAsWellAsAnyPose) {
  // A cylinder along z, as models are built: with grid planes along the coordinate planes
  // its caps flip whole voxel layers (2 % off the average over random poses); the default
  // grid is tilted and keeps it at 0.1 %.
  Rng rng(31);
  const TriMesh cylinder = make_cylinder(0.4, 1.5, 64);
  ZernikeScratch scratch;
  ZernikeDescriptor average = ZernikeDescriptor::Zero(121);
  for (int t = 0; t < 8; ++t) {
    average += zernike_descriptor(transformed(cylinder, random_pose(rng)), {}, scratch) / 8.0;
  }
  EXPECT_LT(relative_difference(zernike_descriptor(cylinder, {}, scratch), average), 0.005);
  ZernikeOptions aligned;
  aligned.voxelizer.orientation = Mat3::Identity();
  EXPECT_GT(relative_difference(zernike_descriptor(cylinder, aligned, scratch), average), 0.01);
}

TEST(ZernikeDescriptor, RotationErrorShrinksWithTheGrid) {
  Rng rng(77);
  const TriMesh torus = make_torus(1.0, 0.3, 64, 32);
  const TriMesh a = transformed(torus, random_pose(rng));
  const TriMesh b = transformed(torus, random_pose(rng));
  const auto error_at = [&](int resolution) {
    ZernikeOptions options;
    options.voxelizer.resolution = resolution;
    return relative_difference(zernike_descriptor(a, options), zernike_descriptor(b, options));
  };
  EXPECT_LT(error_at(96), error_at(24));
}

TEST(ZernikeDescriptor, InvariantUnderTranslationAndScale) {
  // The grid follows the mesh's centre and radius, so moving or scaling a mesh changes only
  // rounding: the same voxels, nearly always (every case here is identical).
  Rng rng(5);
  ZernikeScratch scratch;
  for (const TriMesh& shape : test_shapes()) {
    const TriMesh posed = transformed(shape, random_pose(rng));
    const ZernikeDescriptor reference = zernike_descriptor(posed, {}, scratch);
    for (const double factor : {0.01, 0.37, 2.5, 1000.0}) {
      Pose shift = Pose::Identity();
      shift.translation() = Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
      const TriMesh moved = transformed(scaled_about(posed, factor, Vec3::Zero()), shift);
      EXPECT_LT(relative_difference(zernike_descriptor(moved, {}, scratch), reference), 1e-3)
          << "factor " << factor;
    }
  }
}

// The largest invariant with l = 0 and the largest with l > 0.
std::pair<double, double> radial_and_angular(const ZernikeDescriptor& d) {
  double radial = 0.0, angular = 0.0;
  for (const auto& [n, l] : zernike_basis(20).invariant_orders()) {
    const double value = d[static_cast<Eigen::Index>(ZernikeBasis::invariant_index(n, l))];
    (l == 0 ? radial : angular) = std::max(l == 0 ? radial : angular, value);
  }
  return {radial, angular};
}

TEST(ZernikeDescriptor, ASolidSphereHasNoInvariantWithPositiveL) {
  // A ball is rotation symmetric: Omega_nl^m = 0 for l > 0. Its voxel model keeps only the
  // grid's cubic anisotropy, three thousandths of the radial invariants F_n0 at 64^3, where a
  // cube's l > 0 invariants are of the order of its radial ones.
  const auto [radial, angular] = radial_and_angular(zernike_descriptor(make_icosphere(1.0, 5)));
  EXPECT_GT(radial, 0.2);
  EXPECT_LT(angular, 5e-3 * radial);
  const auto [cube_radial, cube_angular] =
      radial_and_angular(zernike_descriptor(make_box(Vec3(1, 1, 1))));
  EXPECT_GT(cube_angular, 20.0 * angular);
  EXPECT_GT(cube_angular, 0.05 * cube_radial);
}

TEST(ZernikeDescriptor, F00IsTheNormalisedVolume) {
  // A ball of radius R has RMS radius sqrt(3/5) R and maps to radius 1 / (2 sqrt(3/5)), so
  // F_00 = Omega_000 = 3 / (4 pi) (4 pi / 3) 0.6455^3 = 0.2690.
  const ZernikeDescriptor d = zernike_descriptor(make_icosphere(1.0, 5));
  EXPECT_NEAR(d[0], std::pow(0.5 / std::sqrt(0.6), 3), 2e-3);
}

TEST(ZernikeDescriptor, CentringRemovesF11) {
  // F_11 is the length of the first moment about the centroid: zero when no voxel is left
  // outside the ball (the cone of test_shapes() loses a dozen tip voxels and keeps 2e-4).
  ZernikeScratch scratch;
  for (const TriMesh& shape : {make_box(Vec3(1.0, 0.6, 0.3)), make_torus(1.0, 0.3, 64, 32),
                               make_cylinder(0.4, 1.5, 64)}) {
    const ZernikeDescriptor d = zernike_descriptor(shape, {}, scratch);
    ASSERT_EQ(scratch.geometric().voxels_outside, 0u);
    EXPECT_LT(d[static_cast<Eigen::Index>(ZernikeBasis::invariant_index(1, 1))], 1e-12);
  }
}

TEST(ZernikeDescriptor, MeshObjectAndGridPathsAgree) {
  Rng rng(9);
  const TriMesh mesh = transformed(make_torus(1.0, 0.4, 48, 24), random_pose(rng));
  const Object object(mesh, "torus");
  ZernikeScratch scratch;
  const ZernikeDescriptor from_mesh = zernike_descriptor(mesh, {}, scratch);
  const ZernikeDescriptor from_object = zernike_descriptor(object, {}, scratch);
  ZernikeDescriptor from_grid;
  zernike_descriptor(voxelize(object), zernike_basis(20), scratch, from_grid);
  EXPECT_EQ(from_mesh, from_object);
  EXPECT_EQ(from_grid, from_object);
  EXPECT_EQ(scratch.grid().occupancy, voxelize(object).occupancy);
  EXPECT_EQ(scratch.frame().voxels, scratch.grid().occupied);
}

TEST(ZernikeDescriptor, ReusedScratchAndThreadsGiveIdenticalDescriptors) {
  const std::vector<TriMesh> shapes = test_shapes();
  std::vector<ZernikeDescriptor> fresh;
  for (const TriMesh& s : shapes) fresh.push_back(zernike_descriptor(s));
  std::vector<std::vector<ZernikeDescriptor>> results(2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      ZernikeScratch scratch;
      for (int round = 0; round < 2; ++round) {
        for (const TriMesh& s : shapes) results[t].push_back(zernike_descriptor(s, {}, scratch));
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (const auto& r : results) {
    ASSERT_EQ(r.size(), 2 * shapes.size());
    for (std::size_t i = 0; i < r.size(); ++i) EXPECT_EQ(r[i], fresh[i % shapes.size()]);
  }
}

TEST(ZernikeDescriptor, ADamagedModelStaysCloseToTheIntactOne) {
  // A range-scan-like model: 5 % of the triangles missing, scattered over the surface.
  Rng rng(13);
  const TriMesh torus = transformed(make_torus(1.0, 0.4, 64, 32), random_pose(rng));
  TriMesh damaged = torus;
  damaged.triangles.clear();
  for (const Triangle& t : torus.triangles) {
    if (rng.uniform() >= 0.05) damaged.triangles.push_back(t);
  }
  ZernikeScratch scratch;
  const ZernikeDescriptor intact = zernike_descriptor(torus, {}, scratch);
  const ZernikeDescriptor d = zernike_descriptor(damaged, {}, scratch);
  EXPECT_EQ(scratch.grid().fill, VoxelFill::majority_vote);
  EXPECT_LT(relative_difference(d, intact), 0.03);
  // Much closer to its own class than to a sphere or a box.
  const ZernikeDescriptor sphere = zernike_descriptor(make_icosphere(1.0, 3));
  const ZernikeDescriptor box = zernike_descriptor(make_box(Vec3(2, 2, 0.8)));
  EXPECT_LT((d - intact).norm(), 0.2 * (sphere - intact).norm());
  EXPECT_LT((d - intact).norm(), 0.2 * (box - intact).norm());
}

TEST(ZernikeDescriptor, BadInputIsAnError) {
  EXPECT_THROW(zernike_descriptor(TriMesh{}), Error);
  TriMesh nan = make_box(Vec3(1, 1, 1));
  nan.vertices[2].y() = std::nan("");
  EXPECT_THROW(zernike_descriptor(nan), Error);
  TriMesh infinite = make_box(Vec3(1, 1, 1));
  infinite.vertices[0].z() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(zernike_descriptor(infinite), Error);
  TriMesh flat;  // zero-area triangles only
  flat.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  flat.triangles = {{0, 1, 2}};
  EXPECT_THROW(zernike_descriptor(flat), Error);
  ZernikeOptions options;
  options.order = 31;
  EXPECT_THROW(zernike_descriptor(make_box(Vec3(1, 1, 1)), options), Error);
  options.order = -1;
  EXPECT_THROW(zernike_descriptor(make_box(Vec3(1, 1, 1)), options), Error);
  options.order = 20;
  options.voxelizer.resolution = 1;
  EXPECT_THROW(zernike_descriptor(make_box(Vec3(1, 1, 1)), options), Error);
  // An empty voxel grid has no frame.
  VoxelGrid empty;
  empty.resolution = 4;
  empty.occupancy.assign(64, 0);
  ZernikeScratch scratch;
  ZernikeDescriptor d;
  EXPECT_THROW(zernike_descriptor(empty, zernike_basis(20), scratch, d), Error);
  // An Error from a named object names it.
  try {
    // A thin rod on a 2^3 grid: every voxel centre, and every ray, misses it.
    const Object tiny(make_cylinder(0.1, 2.0, 16), "rod.off");
    ZernikeOptions coarse;
    coarse.voxelizer.resolution = 2;
    zernike_descriptor(tiny, coarse);
    ADD_FAILURE() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "rod.off");
  }
}

}  // namespace
}  // namespace graspdb
