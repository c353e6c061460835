// Specification of mass_properties: exact solid integrals on polyhedra with known volume and
// inertia, convergence of the polygonal primitives to their smooth solids, the surface radii
// against analytic and brute-force references, and the conventions for inverted and open
// meshes.

#include "graspdb/geometry/mass_properties.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

constexpr double pi = std::numbers::pi;

// Volume of the polyhedron a revolved meridian makes with N segments: every band between two
// rings is a frustum of a regular N-gon pyramid (its quads are planar trapezoids), so
// V = k sum dz / 3 (r0^2 + r0 r1 + r1^2) with k = (N / 2) sin(2 pi / N) the N-gon's area per r^2.
double revolved_polygon_volume(std::span<const std::pair<double, double>> profile, int n) {
  const double k = 0.5 * n * std::sin(2.0 * pi / n);
  double volume = 0.0;
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    const auto [r0, z0] = profile[i];
    const auto [r1, z1] = profile[i + 1];
    volume += k * (z1 - z0) / 3.0 * (r0 * r0 + r0 * r1 + r1 * r1);
  }
  return volume;
}

TEST(MassProperties, UnitCubeHasUnitVolumeAndInertiaOneSixth) {
  const MassProperties mp = mass_properties(make_box(Vec3(1.0, 1.0, 1.0)));
  EXPECT_TRUE(mp.watertight);
  EXPECT_TRUE(mp.has_volume);
  EXPECT_FALSE(mp.inverted);
  EXPECT_NEAR(mp.volume, 1.0, 1e-14);
  EXPECT_NEAR(mp.center_of_mass.norm(), 0.0, 1e-15);
  // I_xx = m (b^2 + c^2) / 12 = 1 * 2 / 12 for m = 1, b = c = 1.
  EXPECT_TRUE(mp.inertia.isApprox(Mat3::Identity() / 6.0, 1e-14)) << mp.inertia;
  EXPECT_NEAR(mp.surface_area, 6.0, 1e-14);
}

TEST(MassProperties, OffsetBoxHasTheBoxInertiaAboutItsCentre) {
  const double a = 0.3, b = 0.5, c = 1.1;
  TriMesh box = make_box(Vec3(a, b, c));
  const Vec3 shift(2.0, -1.0, 0.5);
  for (Vec3& v : box.vertices) v += shift;
  const MassProperties mp = mass_properties(box);
  const double m = a * b * c;
  EXPECT_NEAR(mp.volume, m, 1e-14);
  EXPECT_NEAR((mp.center_of_mass - shift).norm(), 0.0, 1e-14);
  const Vec3 expected(m * (b * b + c * c) / 12.0, m * (a * a + c * c) / 12.0,
                      m * (a * a + b * b) / 12.0);
  EXPECT_TRUE(mp.inertia.isApprox(Mat3(expected.asDiagonal()), 1e-12)) << mp.inertia;
  EXPECT_NEAR(mp.surface_area, 2.0 * (a * b + b * c + a * c), 1e-14);
  EXPECT_NEAR((mp.aabb_min - (shift - 0.5 * Vec3(a, b, c))).norm(), 0.0, 1e-15);
  EXPECT_NEAR((mp.aabb_max - (shift + 0.5 * Vec3(a, b, c))).norm(), 0.0, 1e-15);
}

TEST(MassProperties, PrincipalMomentsOfABoxAreAscendingWithRightHandedAxes) {
  const MassProperties mp = mass_properties(make_box(Vec3(1.0, 3.0, 2.0)));
  // Moments 6 (9 + 4) / 12, 6 (1 + 4) / 12, 6 (1 + 9) / 12 sorted: 2.5, 5, 6.5 about y, z, x.
  EXPECT_NEAR(mp.principal_moments[0], 2.5, 1e-12);
  EXPECT_NEAR(mp.principal_moments[1], 5.0, 1e-12);
  EXPECT_NEAR(mp.principal_moments[2], 6.5, 1e-12);
  EXPECT_NEAR(std::abs(mp.principal_axes.col(0).y()), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(mp.principal_axes.col(1).z()), 1.0, 1e-12);
  EXPECT_NEAR(mp.principal_axes.determinant(), 1.0, 1e-12);
  // Sign rule: the largest component of the first two axes is positive.
  EXPECT_GT(mp.principal_axes(1, 0), 0.0);
  EXPECT_GT(mp.principal_axes(2, 1), 0.0);
}

TEST(MassProperties, IcosphereVolumeConvergesToTheBallFromInside) {
  const double r = 0.8;
  const double ball = 4.0 / 3.0 * pi * r * r * r;
  double previous_error = ball;
  for (int s = 0; s <= 5; ++s) {
    const TriMesh sphere = make_icosphere(r, s);
    const double volume = mass_properties(sphere).volume;
    // Inscribed: the solid lies between the ball of its smallest face distance and the ball.
    double inradius = r;
    for (std::size_t t = 0; t < sphere.triangles.size(); ++t) {
      const auto [a, b, c] = sphere.corners(t);
      inradius = std::min(inradius, std::abs((b - a).cross(c - a).normalized().dot(a)));
    }
    EXPECT_LT(volume, ball);
    EXPECT_GT(volume, 4.0 / 3.0 * pi * inradius * inradius * inradius);
    const double error = ball - volume;
    EXPECT_LT(error, previous_error);
    // Second order in the edge length, which halves per subdivision.
    if (s >= 3) {
      EXPECT_NEAR(previous_error / error, 4.0, 0.1);
    }
    previous_error = error;
  }
}

TEST(MassProperties, CylinderVolumeIsThatOfTheInscribedPrism) {
  for (int n : {3, 8, 50}) {
    const double r = 0.4, h = 1.7;
    const MassProperties mp = mass_properties(make_cylinder(r, h, n));
    EXPECT_NEAR(mp.volume, 0.5 * n * r * r * std::sin(2.0 * pi / n) * h, 1e-14);
    EXPECT_NEAR(mp.center_of_mass.norm(), 0.0, 1e-14);
  }
}

TEST(MassProperties, ConeVolumeAndCentreAreThoseOfTheInscribedPyramid) {
  for (int n : {3, 12, 64}) {
    const double r = 0.5, h = 2.0;
    const MassProperties mp = mass_properties(make_cone(r, h, n));
    // V = base * h / 3 with the base the inscribed N-gon; the centroid of a pyramid is a
    // quarter of the way from base to apex.
    EXPECT_NEAR(mp.volume, 0.5 * n * r * r * std::sin(2.0 * pi / n) * h / 3.0, 1e-14);
    EXPECT_NEAR((mp.center_of_mass - Vec3(0.0, 0.0, h / 4.0)).norm(), 0.0, 1e-14);
  }
}

TEST(MassProperties, CapsuleVolumeIsThatOfTheRevolvedPolygon) {
  const double r = 0.3, length = 1.2;
  const int n = 24, rings = 6;
  std::vector<std::pair<double, double>> profile{{0.0, -length / 2 - r}};
  for (int k = rings - 1; k >= 0; --k) {
    const double lat = 0.5 * pi * k / rings;
    profile.emplace_back(r * std::cos(lat), -length / 2 - r * std::sin(lat));
  }
  for (int k = 0; k < rings; ++k) {
    const double lat = 0.5 * pi * k / rings;
    profile.emplace_back(r * std::cos(lat), length / 2 + r * std::sin(lat));
  }
  profile.emplace_back(0.0, length / 2 + r);
  const MassProperties mp = mass_properties(make_capsule(r, length, n, rings));
  EXPECT_NEAR(mp.volume, revolved_polygon_volume(profile, n), 1e-14);
  EXPECT_NEAR(mp.center_of_mass.norm(), 0.0, 1e-14);
}

TEST(MassProperties, CapsuleVolumeConvergesToCylinderPlusBall) {
  const double r = 0.3, length = 1.2;
  const double smooth = pi * r * r * length + 4.0 / 3.0 * pi * r * r * r;
  double previous = smooth;
  for (int n : {8, 16, 32, 64}) {
    const double error = smooth - mass_properties(make_capsule(r, length, n, n / 4)).volume;
    EXPECT_GT(error, 0.0);
    EXPECT_LT(error, previous);
    previous = error;
  }
  EXPECT_LT(previous / smooth, 5e-3);
}

TEST(MassProperties, TorusVolumeIsExactForThePolygonalTorusAndConverges) {
  const double big = 1.0, small = 0.25;
  const double smooth = 2.0 * pi * pi * big * small * small;
  double previous = smooth;
  for (int n : {8, 16, 32, 64, 128}) {
    const MassProperties mp = mass_properties(make_torus(big, small, n, n));
    // Each of the M wedges sweeps the inscribed N-gon section (area (N/2) r^2 sin(2 pi/N),
    // centroid at radius R) through a prism of Jacobian rho sin(2 pi / M):
    // V = M sin(2 pi / M) R (N / 2) r^2 sin(2 pi / N), tending to 2 pi^2 R r^2.
    const double polygonal =
        n * std::sin(2.0 * pi / n) * big * 0.5 * n * small * small * std::sin(2.0 * pi / n);
    EXPECT_NEAR(mp.volume, polygonal, 1e-13);
    EXPECT_NEAR(mp.center_of_mass.norm(), 0.0, 1e-13);
    const double error = smooth - mp.volume;
    EXPECT_LT(error, previous);
    previous = error;
  }
  EXPECT_LT(previous / smooth, 1e-3);
}

TEST(MassProperties, InwardMeshReportsPositiveVolumeAndIsFlagged) {
  TriMesh mesh = make_box(Vec3(1.0, 2.0, 3.0));
  const MassProperties outward = mass_properties(mesh);
  for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  const MassProperties inward = mass_properties(mesh);
  EXPECT_TRUE(inward.inverted);
  EXPECT_FALSE(outward.inverted);
  EXPECT_NEAR(inward.volume, 6.0, 1e-13);
  EXPECT_TRUE(inward.inertia.isApprox(outward.inertia, 1e-13));
  EXPECT_NEAR((inward.center_of_mass - outward.center_of_mass).norm(), 0.0, 1e-14);
}

TEST(MassProperties, OpenMeshHasNoVolumeAndIsCentredOnItsSurface) {
  TriMesh mesh = make_box(Vec3(2.0, 2.0, 2.0));
  mesh.triangles.erase(mesh.triangles.begin() + 10, mesh.triangles.end());  // drop the +z face
  const MassProperties mp = mass_properties(mesh);
  EXPECT_FALSE(mp.watertight);
  EXPECT_FALSE(mp.has_volume);
  EXPECT_EQ(mp.volume, 0.0);
  EXPECT_TRUE(mp.inertia.isZero());
  // Five unit-area-4 faces: the four sides have centroid z = 0, the bottom z = -1, so the
  // surface centroid is at z = -4 / 20 = -0.2.
  EXPECT_NEAR(mp.surface_area, 20.0, 1e-13);
  EXPECT_NEAR((mp.surface_centroid - Vec3(0.0, 0.0, -0.2)).norm(), 0.0, 1e-14);
  EXPECT_EQ(mp.center_of_mass, mp.surface_centroid);
  EXPECT_EQ(mp.center, mp.surface_centroid);
  // Farthest vertices: the top corners (1, 1, 1) at distance sqrt(1 + 1 + 1.44).
  EXPECT_NEAR(mp.max_radius, std::sqrt(3.44), 1e-14);
}

TEST(MassProperties, ApproximateRadiusOfASphereIsItsRadius) {
  // On the sphere d = R everywhere: mean R, deviation 0. The inscribed polyhedron's faces dip
  // inside by about R (1 - cos(edge)), so the answer converges to R as the mesh is refined.
  const double r = 0.6;
  double previous = r;
  for (int s = 2; s <= 6; ++s) {
    const MassProperties mp = mass_properties(make_icosphere(r, s));
    const double error = r - mp.approximate_radius;
    EXPECT_GT(error, 0.0);
    EXPECT_LT(error, previous);
    EXPECT_LE(mp.mean_radius, r);
    EXPECT_NEAR(mp.max_radius, r, 1e-15);
    previous = error;
  }
  EXPECT_LT(previous / r, 5e-5);
}

// Mean distance from the cube's centre over its surface by the midpoint rule on an n x n grid
// of one face (all six are alike): the brute-force reference.
double cube_mean_distance_by_sampling(int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = -0.5 + (i + 0.5) / n;
      const double y = -0.5 + (j + 0.5) / n;
      sum += std::sqrt(x * x + y * y + 0.25);
    }
  }
  return sum / (static_cast<double>(n) * n);
}

TEST(MassProperties, CubeRadiiMatchDenseSampling) {
  const MassProperties mp = mass_properties(make_box(Vec3(1.0, 1.0, 1.0)));
  const double mean = cube_mean_distance_by_sampling(2000);
  // E[d^2] on a face z = 1/2: 1/4 + E[x^2] + E[y^2] = 1/4 + 1/12 + 1/12 = 5/12.
  const double stddev = std::sqrt(5.0 / 12.0 - mean * mean);
  EXPECT_NEAR(mp.mean_radius / mean, 1.0, 1e-7);
  EXPECT_NEAR(mp.radius_stddev / stddev, 1.0, 1e-5);
  EXPECT_NEAR(mp.approximate_radius / (mean + 2.0 * stddev), 1.0, 5e-4 / 100.0);
  EXPECT_NEAR(mp.max_radius, std::sqrt(0.75), 1e-15);
}

// Splits every triangle into four, `levels` times, keeping vertices shared: the same surface.
TriMesh subdivided(const TriMesh& mesh, int levels) {
  TriMesh out = mesh;
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto [it, inserted] =
          mid.try_emplace({key.first, key.second}, static_cast<std::uint32_t>(out.vertices.size()));
      if (inserted) out.vertices.push_back(0.5 * (out.vertices[a] + out.vertices[b]));
      return it->second;
    };
    std::vector<Triangle> finer;
    for (const Triangle& t : out.triangles) {
      const std::uint32_t ab = midpoint(t[0], t[1]);
      const std::uint32_t bc = midpoint(t[1], t[2]);
      const std::uint32_t ca = midpoint(t[2], t[0]);
      finer.insert(finer.end(), {{t[0], ab, ca}, {ab, t[1], bc}, {ca, bc, t[2]}, {ab, bc, ca}});
    }
    out.triangles = std::move(finer);
  }
  return out;
}

TEST(MassProperties, RadiiDoNotDependOnTheTessellationOfTheSurface) {
  for (const TriMesh& coarse :
       {make_box(Vec3(1.0, 2.0, 0.5)), make_cone(0.5, 1.0, 6), make_torus(1.0, 0.4, 5, 3)}) {
    const MassProperties a = mass_properties(coarse);
    const MassProperties b = mass_properties(subdivided(coarse, 5));
    EXPECT_NEAR(b.volume / a.volume, 1.0, 1e-12);
    EXPECT_NEAR(b.surface_area / a.surface_area, 1.0, 1e-12);
    EXPECT_NEAR(b.mean_radius / a.mean_radius, 1.0, 1e-8);
    EXPECT_NEAR(b.radius_stddev / a.radius_stddev, 1.0, 1e-6);
    EXPECT_NEAR(b.approximate_radius / a.approximate_radius, 1.0, 1e-7);
    EXPECT_NEAR(b.max_radius, a.max_radius, 1e-12);
  }
}

TEST(MassProperties, RadiiAboutACentreOnTheSurfaceMatchDenseSampling) {
  // The integrand |x - c| has a kink where c touches the surface: the adaptive split must
  // still resolve it. Unit cube, c on the +x face.
  const Vec3 c(0.5, 0.1, -0.2);
  const MassProperties mp = mass_properties(make_box(Vec3(1.0, 1.0, 1.0)), c);
  EXPECT_EQ(mp.center, c);
  const int n = 1500;
  double sum = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-0.5, 0.5}) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          Vec3 x;
          x[axis] = side;
          x[(axis + 1) % 3] = -0.5 + (i + 0.5) / n;
          x[(axis + 2) % 3] = -0.5 + (j + 0.5) / n;
          sum += (x - c).norm();
        }
      }
    }
  }
  const double mean = sum / (6.0 * n * n);
  EXPECT_NEAR(mp.mean_radius / mean, 1.0, 1e-6);
}

TEST(MassProperties, ExplicitCentreMovesOnlyTheRadii) {
  const TriMesh mesh = make_cylinder(0.5, 1.0, 16);
  const MassProperties about_com = mass_properties(mesh);
  const MassProperties about_base = mass_properties(mesh, Vec3(0.0, 0.0, -0.5));
  EXPECT_EQ(about_base.volume, about_com.volume);
  EXPECT_EQ(about_base.center_of_mass, about_com.center_of_mass);
  EXPECT_GT(about_base.max_radius, about_com.max_radius);
  // From the base centre the farthest vertices are the top rim: sqrt(0.25 + 1).
  EXPECT_NEAR(about_base.max_radius, std::sqrt(1.25), 1e-15);
}

TEST(MassProperties, RefusesAMeshWithoutArea) {
  EXPECT_THROW(mass_properties(TriMesh{}), Error);
  TriMesh flat;
  flat.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  flat.triangles = {{0, 1, 2}};
  EXPECT_THROW(mass_properties(flat), Error);
}

TEST(MassProperties, RefusesNonFiniteInput) {
  TriMesh mesh = make_box(Vec3(1.0, 1.0, 1.0));
  EXPECT_THROW(mass_properties(mesh, Vec3(0.0, std::nan(""), 0.0)), Error);
  mesh.vertices[3].x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(mass_properties(mesh), Error);
}

}  // namespace
}  // namespace graspdb
