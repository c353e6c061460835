// Specification of the solid voxeliser: inside/outside at every voxel centre against the
// generalised winding number, volumes against the exact mesh volumes, rays through edges and
// vertices, the fill rules on overlapping parts, the majority vote for damaged meshes, the
// surface fallback and bad input.

#include "graspdb/shape/voxelizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "graspdb/core/random.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"

namespace graspdb {
namespace {

using std::numbers::pi;

// Generalised winding number of a closed mesh about p (van Oosterom and Strackee's solid
// angle per triangle): an integer away from the surface, 1 inside an outward mesh.
double winding_number(const TriMesh& mesh, const Vec3& p) {
  double total = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - p;
    const Vec3 b = mesh.vertices[t[1]] - p;
    const Vec3 c = mesh.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * pi);
}

Pose generic_pose(std::uint64_t seed) {
  Rng rng(seed);
  Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  Pose pose = Pose::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return pose;
}

TriMesh merged(const TriMesh& a, const TriMesh& b) {
  TriMesh out = a;
  const auto offset = static_cast<std::uint32_t>(a.vertices.size());
  out.vertices.insert(out.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const Triangle& t : b.triangles) {
    out.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return out;
}

// Counts voxels whose occupancy disagrees with `expected(winding number)` at the centre.
template <class Expected>
int count_disagreements(const TriMesh& mesh, const VoxelGrid& grid, Expected expected) {
  int wrong = 0;
  for (int i = 0; i < grid.resolution; ++i) {
    for (int j = 0; j < grid.resolution; ++j) {
      for (int k = 0; k < grid.resolution; ++k) {
        const long w = std::lround(winding_number(mesh, grid.center(i, j, k)));
        if (grid.is_occupied(i, j, k) != expected(w)) ++wrong;
      }
    }
  }
  return wrong;
}

TEST(Voxelizer, EveryVoxelCentreMatchesTheWindingNumber) {
  const TriMesh torus = transformed(make_torus(1.0, 0.4, 24, 12), generic_pose(11));
  VoxelizerOptions options;
  options.resolution = 20;
  const VoxelGrid grid = voxelize(torus, options);
  EXPECT_EQ(grid.fill, VoxelFill::single_axis);
  EXPECT_EQ(grid.open_rays, 0u);
  EXPECT_GT(grid.occupied, 500u);
  EXPECT_EQ(count_disagreements(torus, grid, [](long w) { return w != 0; }), 0);
}

TEST(Voxelizer, TheVoteAgreesWithTheSingleAxisOnAClosedMesh) {
  const TriMesh torus = transformed(make_torus(1.0, 0.4, 24, 12), generic_pose(12));
  VoxelizerOptions options;
  options.resolution = 24;
  const VoxelGrid z = voxelize(torus, options);
  options.axes = FillAxes::majority_vote;
  const VoxelGrid vote = voxelize(torus, options);
  EXPECT_EQ(vote.fill, VoxelFill::majority_vote);
  EXPECT_EQ(vote.open_rays, 0u);
  // Rays along every axis decide every voxel centre exactly, so they agree everywhere.
  EXPECT_EQ(vote.occupancy, z.occupancy);
}

TEST(Voxelizer, GridIsTheCubeOfTheBoundingSphere) {
  const TriMesh box = make_box(Vec3(2.0, 1.0, 0.5));
  VoxelizerOptions options;
  options.resolution = 16;
  const VoxelGrid grid = voxelize(box, options);
  const double radius = std::sqrt(1.0 + 0.25 + 0.0625);
  EXPECT_EQ(grid.resolution, 16);
  EXPECT_EQ(grid.occupancy.size(), 16u * 16u * 16u);
  EXPECT_NEAR(grid.spacing, 2.0 * radius / 16, 1e-8);
  EXPECT_TRUE(grid.orientation.isApprox(generic_grid_orientation(), 1e-15));
  // The cube's centre is the box's, and its corner voxel's centre half a voxel diagonal in.
  EXPECT_NEAR((grid.origin + grid.orientation * Vec3::Constant(radius)).norm(), 0.0, 1e-8);
  EXPECT_NEAR((grid.center(0, 0, 0) - grid.origin).norm(), std::sqrt(3.0) * grid.spacing / 2,
              1e-12);
  EXPECT_NEAR((grid.center(15, 15, 15) + grid.center(0, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(Voxelizer, TheGenericOrientationAvoidsAliasingOfAxisAlignedFaces) {
  // The cube of edge 2 spans 36.95 voxels of a 64^3 grid: along the coordinate planes only
  // 36^3 voxel centres fall inside (7.5 % short); tilted, the faces average out.
  const TriMesh cube = make_box(Vec3(2.0, 2.0, 2.0));
  VoxelizerOptions aligned;
  aligned.orientation = Mat3::Identity();
  EXPECT_EQ(voxelize(cube, aligned).occupied, 36u * 36u * 36u);
  EXPECT_NEAR(voxelize(cube).volume(), 8.0, 8.0 * 1e-3);
  // Every axis and every plane of the grid stays away from the lattice directions.
  const Mat3 r = generic_grid_orientation();
  EXPECT_TRUE((r.transpose() * r).isApprox(Mat3::Identity(), 1e-15));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
  for (int a = -1; a <= 1; ++a) {
    for (int b = -1; b <= 1; ++b) {
      for (int c = -1; c <= 1; ++c) {
        if (a == 0 && b == 0 && c == 0) continue;
        const Vec3 direction = Vec3(a, b, c).normalized();
        for (int axis = 0; axis < 3; ++axis) {
          const double cosine = std::abs(direction.dot(r.col(axis)));
          EXPECT_LT(cosine, std::cos(5.4 * pi / 180));  // off the axis
          EXPECT_GT(cosine, std::sin(5.4 * pi / 180));  // off the plane
        }
      }
    }
  }
}

struct VolumeCase {
  const char* name;
  TriMesh mesh;
  double exact;
  double tolerance;  // relative, at 64^3
};

TEST(Voxelizer, VolumeApproachesTheExactMeshVolume) {
  const int segments = 96;
  // The cylinder is a prism over a regular N-gon of area ngon r^2.
  const double ngon = 0.5 * segments * std::sin(2.0 * pi / segments);
  std::vector<VolumeCase> cases;
  // Measured at 64^3: 0.08 %, 0.10 %, 0.16 %, 0.01 %; at 16^3 about ten times more.
  cases.push_back({"box", make_box(Vec3(1.0, 0.6, 0.3)), 0.18, 0.005});
  cases.push_back({"cylinder", make_cylinder(0.4, 1.5, segments), ngon * 0.16 * 1.5, 0.005});
  cases.push_back({"sphere", make_icosphere(1.0, 4), 0.0, 0.005});
  cases.push_back({"torus", make_torus(1.0, 0.3, 192, 48), 0.0, 0.005});
  // Volumes the polyhedra really enclose, by the divergence theorem, for the curved ones
  // (mass_properties is exact on polyhedra: tests/geometry/mass_properties.cpp).
  cases[2].exact = mass_properties(cases[2].mesh).volume;
  cases[3].exact = mass_properties(cases[3].mesh).volume;
  EXPECT_NEAR(cases[2].exact, 4.0 / 3.0 * pi, 0.01);
  EXPECT_NEAR(cases[3].exact, 2.0 * pi * pi * 1.0 * 0.09, 0.01);

  for (std::size_t c = 0; c < cases.size(); ++c) {
    const TriMesh mesh = transformed(cases[c].mesh, generic_pose(100 + c));
    const VoxelGrid grid = voxelize(mesh);
    const double error = std::abs(grid.volume() - cases[c].exact) / cases[c].exact;
    EXPECT_LT(error, cases[c].tolerance) << cases[c].name << ": " << grid.volume() << " vs "
                                         << cases[c].exact;
    // Four times the voxels per axis: the surface error shrinks with the voxel size.
    VoxelizerOptions coarse;
    coarse.resolution = 16;
    const double coarse_error =
        std::abs(voxelize(mesh, coarse).volume() - cases[c].exact) / cases[c].exact;
    EXPECT_LT(error, coarse_error + 1e-3) << cases[c].name;
  }
}

// Rays through the voxel centres of an n^3 grid whose mesh vertices sit exactly on ray
// positions (multiples of half a voxel), so that rays run through vertices and along edges.
TEST(Voxelizer, RaysThroughVerticesAndEdgesCrossAClosedMeshEvenly) {
  // An icosphere of radius 6 voxels about the grid centre, its vertices rounded to half
  // voxels: vertices on rays, edges along them, coplanar and degenerate triangles.
  const int n = 16;
  TriMesh sphere = make_icosphere(6.0, 2);
  for (Vec3& v : sphere.vertices) v = (2.0 * v).array().round() / 2.0 + 8.0;
  std::vector<Vec3> grid_points(sphere.vertices.begin(), sphere.vertices.end());
  std::vector<std::array<std::int64_t, 3>> lattice;
  for (const Vec3& g : grid_points) {
    lattice.push_back({std::llround(g.x() * detail::voxel_fraction_unit),
                       std::llround(g.y() * detail::voxel_fraction_unit),
                       std::llround(g.z() * detail::voxel_fraction_unit)});
  }
  detail::RayCrossings crossings;
  int on_vertex_rays = 0;
  for (int axis = 0; axis < 3; ++axis) {
    crossings.cast(sphere, grid_points, lattice, n, axis);
    for (std::size_t r = 0; r < static_cast<std::size_t>(n * n); ++r) {
      const auto ray = crossings.ray(r);
      int total = 0;
      for (const auto& h : ray) total += h.sign;
      EXPECT_EQ(ray.size() % 2, 0u) << "axis " << axis << " ray " << r;
      EXPECT_EQ(total, 0) << "axis " << axis << " ray " << r;
      for (std::size_t h = 1; h < ray.size(); ++h) EXPECT_LE(ray[h - 1].depth, ray[h].depth);
    }
    // The rounding put vertices on rays: count the rays that pass through one.
    const int pa = (axis + 1) % 3, pb = (axis + 2) % 3;
    for (const Vec3& g : grid_points) {
      const double u = g[pa] - 0.5, v = g[pb] - 0.5;
      if (u == std::round(u) && v == std::round(v)) ++on_vertex_rays;
    }
  }
  EXPECT_GT(on_vertex_rays, 10);
}

TEST(Voxelizer, AVertexOnARayIsCrossedOnceByAFlatFan) {
  // Six triangles around a centre vertex exactly on ray (1, 1) of a 4 x 4 grid, in the plane
  // z = 2: the ray must cross the fan exactly once, whichever triangle claims it.
  const int n = 4;
  TriMesh fan;
  fan.vertices.push_back(Vec3(1.5, 1.5, 2.0));
  for (int s = 0; s < 6; ++s) {
    const double angle = 2.0 * pi * s / 6.0;
    fan.vertices.push_back(Vec3(1.5 + std::cos(angle), 1.5 + std::sin(angle), 2.0));
  }
  for (std::uint32_t s = 0; s < 6; ++s) fan.triangles.push_back({0, 1 + s, 1 + (s + 1) % 6});
  std::vector<Vec3> points(fan.vertices.begin(), fan.vertices.end());
  std::vector<std::array<std::int64_t, 3>> lattice;
  for (const Vec3& g : points) {
    lattice.push_back({std::llround(g.x() * detail::voxel_fraction_unit),
                       std::llround(g.y() * detail::voxel_fraction_unit),
                       std::llround(g.z() * detail::voxel_fraction_unit)});
  }
  detail::RayCrossings crossings;
  crossings.cast(fan, points, lattice, n, 2);
  ASSERT_EQ(crossings.ray(1 * n + 1).size(), 1u);
  EXPECT_DOUBLE_EQ(crossings.ray(1 * n + 1)[0].depth, 2.0);
  EXPECT_EQ(crossings.ray(1 * n + 1)[0].sign, 1);  // counter-clockwise seen from +z
}

TEST(Voxelizer, NonzeroFillsTheUnionAndParityTheSymmetricDifference) {
  const TriMesh a = transformed(make_box(Vec3(1.0, 0.6, 0.5)), generic_pose(21));
  Pose shift = generic_pose(21);
  shift.translation() += shift.linear() * Vec3(0.4, 0.2, 0.1);
  const TriMesh both = merged(a, transformed(make_box(Vec3(1.0, 0.6, 0.5)), shift));
  VoxelizerOptions options;
  options.resolution = 16;
  // Two overlapping closed parts are topologically watertight, so z alone decides.
  const VoxelGrid parity = voxelize(both, options);
  options.rule = FillRule::nonzero;
  const VoxelGrid nonzero = voxelize(both, options);
  EXPECT_EQ(parity.fill, VoxelFill::single_axis);
  EXPECT_EQ(nonzero.fill, VoxelFill::single_axis);
  EXPECT_EQ(count_disagreements(both, nonzero, [](long w) { return w != 0; }), 0);
  EXPECT_EQ(count_disagreements(both, parity, [](long w) { return w % 2 != 0; }), 0);
  EXPECT_LT(parity.occupied, nonzero.occupied);
}

TEST(Voxelizer, AnInvertedMeshGivesTheSameSolid) {
  const TriMesh torus = transformed(make_torus(1.0, 0.35, 32, 16), generic_pose(31));
  TriMesh inverted = torus;
  for (Triangle& t : inverted.triangles) std::swap(t[1], t[2]);
  VoxelizerOptions options;
  options.resolution = 24;
  for (const FillRule rule : {FillRule::parity, FillRule::nonzero}) {
    options.rule = rule;
    EXPECT_EQ(voxelize(inverted, options).occupancy, voxelize(torus, options).occupancy);
  }
}

TEST(Voxelizer, AMeshWithHolesIsFilledByTheVote) {
  const TriMesh sphere = transformed(make_icosphere(1.0, 3), generic_pose(41));
  const VoxelGrid intact = voxelize(sphere);
  // Punch holes: drop every 20th triangle (5 % of the surface).
  TriMesh holed = sphere;
  holed.triangles.clear();
  for (std::size_t t = 0; t < sphere.triangles.size(); ++t) {
    if (t % 20 != 7) holed.triangles.push_back(sphere.triangles[t]);
  }
  const VoxelGrid grid = voxelize(holed);
  EXPECT_EQ(grid.fill, VoxelFill::majority_vote);
  EXPECT_GT(grid.open_rays, 0u);
  std::size_t differ = 0;
  for (std::size_t v = 0; v < grid.occupancy.size(); ++v) {
    differ += grid.occupancy[v] != intact.occupancy[v];
  }
  EXPECT_LT(static_cast<double>(differ), 0.02 * static_cast<double>(intact.occupied));
  // The z rays alone would leave every ray through a hole empty.
  VoxelizerOptions z_only;
  z_only.axes = FillAxes::z_only;
  const VoxelGrid z = voxelize(holed, z_only);
  EXPECT_EQ(z.fill, VoxelFill::single_axis);
  EXPECT_LT(z.occupied, grid.occupied);
}

TEST(Voxelizer, AnOpenBowlIsClosedByTheRaysAcrossIt) {
  // The lower half of a sphere's surface, open at the top: the rays along x and y cross it
  // twice and fill the half ball, the rays along z cross it once and abstain. (The jagged rim
  // of the icosphere's lower triangles lets a few rays just below it escape: 4 % less.)
  const TriMesh sphere = make_icosphere(1.0, 4);
  TriMesh bowl;
  bowl.vertices = sphere.vertices;
  for (const Triangle& t : sphere.triangles) {
    const Vec3 c = (sphere.vertices[t[0]] + sphere.vertices[t[1]] + sphere.vertices[t[2]]) / 3;
    if (c.z() < 0.0) bowl.triangles.push_back(t);
  }
  VoxelizerOptions options;
  options.orientation = Mat3::Identity();  // the rim along a grid plane
  const VoxelGrid grid = voxelize(bowl, options);
  EXPECT_EQ(grid.fill, VoxelFill::majority_vote);
  EXPECT_NEAR(grid.volume(), 2.0 / 3.0 * pi, 0.06 * 2.0 / 3.0 * pi);
}

TEST(Voxelizer, AMeshThatEnclosesNothingGivesItsSurfaceVoxels) {
  // One flat square: no solid anywhere, so the voxels it passes through stand in.
  TriMesh square;
  square.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  VoxelizerOptions options;
  options.resolution = 32;
  options.orientation = Mat3::Identity();  // the square along a grid plane
  const VoxelGrid grid = voxelize(square, options);
  EXPECT_EQ(grid.fill, VoxelFill::surface);
  // The square spans 1 / (2 r) = 0.707 of the grid's width: about 22.6^2 voxels of one layer.
  const double side = 32.0 / std::sqrt(2.0);
  EXPECT_NEAR(static_cast<double>(grid.occupied), side * side, 2.0 * side);
}

TEST(Voxelizer, ReusedScratchGivesIdenticalGrids) {
  VoxelizerScratch scratch;
  VoxelGrid grid;
  const Object torus(make_torus(1.0, 0.3, 40, 20));
  const Object box(transformed(make_box(Vec3(1, 2, 3)), generic_pose(51)));
  voxelize(torus, {}, scratch, grid);
  voxelize(box, {}, scratch, grid);
  EXPECT_EQ(grid.occupancy, voxelize(box).occupancy);
  voxelize(torus, {}, scratch, grid);
  EXPECT_EQ(grid.occupancy, voxelize(torus).occupancy);
}

TEST(Voxelizer, BadInputIsAnError) {
  EXPECT_THROW(voxelize(TriMesh{}), Error);
  TriMesh nan = make_box(Vec3(1, 1, 1));
  nan.vertices[3].x() = std::nan("");
  EXPECT_THROW(voxelize(nan), Error);
  TriMesh bad_index = make_box(Vec3(1, 1, 1));
  bad_index.triangles[0][1] = 99;
  EXPECT_THROW(voxelize(bad_index), Error);
  VoxelizerOptions options;
  for (const int resolution : {1, 0, -4, 513}) {
    options.resolution = resolution;
    EXPECT_THROW(voxelize(make_box(Vec3(1, 1, 1)), options), Error) << resolution;
  }
  options.resolution = 16;
  options.orientation = 2.0 * Mat3::Identity();
  EXPECT_THROW(voxelize(make_box(Vec3(1, 1, 1)), options), Error);
  options.orientation = -Mat3::Identity();  // a reflection
  EXPECT_THROW(voxelize(make_box(Vec3(1, 1, 1)), options), Error);
  VoxelizerScratch scratch;
  VoxelGrid grid;
  const TriMesh box = make_box(Vec3(1, 1, 1));
  EXPECT_THROW(voxelize(box, Vec3::Zero(), 0.0, true, {}, scratch, grid), Error);
  EXPECT_THROW(voxelize(box, Vec3::Zero(), std::nan(""), true, {}, scratch, grid), Error);
  EXPECT_THROW(voxelize(box, Vec3(0, std::nan(""), 0), 1.0, true, {}, scratch, grid), Error);
}

}  // namespace
}  // namespace graspdb
