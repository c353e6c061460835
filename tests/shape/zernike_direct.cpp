// The fast path (separable geometric moments, then the coefficient tables) against the
// definition: every Zernike function evaluated directly at every voxel centre, from
// std::sph_legendre and the Jacobi recurrence, and summed. The tables cancel terms of 5e7 at
// order 20; this elongated model reaches 0.9 of the ball, where that cancellation is large,
// and still agrees to 2e-10 of its largest moment (1.5e-6 at order 30).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/shape/voxelizer.hpp"
#include "graspdb/shape/zernike.hpp"

namespace graspdb {
namespace {


// P_k^(a, b)(x) by the three-term recurrence (Abramowitz and Stegun 22.7.1).
double jacobi(int k, double a, double b, double x) {
  double p0 = 1.0, p1 = (a + 1) + (a + b + 2) * (x - 1) / 2;
  if (k == 0) return p0;
  for (int j = 2; j <= k; ++j) {
    const double c = 2 * j + a + b;
    const double p2 = ((c - 1) * (c * (c - 2) * x + a * a - b * b) * p1 -
                       2 * (j + a - 1) * (j + b - 1) * c * p0) /
                      (2 * j * (j + a + b) * (c - 2));
    p0 = p1;
    p1 = p2;
  }
  return p1;
}

// Omega_nl^m = 3 / (4 pi) sum over voxels in the unit ball of w conj(Z_nl^m(y)), with
// Z_nl^m = R_nl(r) Y_l^m(theta, phi), R_nl = sqrt(4 pi (2n+3) / 3) r^l P_k^(0, l+1/2)(2r^2-1).
std::vector<std::complex<double>> direct_moments(const VoxelGrid& grid, const UnitBallFrame& frame,
                                                 const ZernikeBasis& basis) {
  std::vector<std::complex<double>> omega(basis.moment_count(), 0.0);
  const double w = std::pow(frame.index_scale, 3);
  for (int i = 0; i < grid.resolution; ++i) {
    for (int j = 0; j < grid.resolution; ++j) {
      for (int k = 0; k < grid.resolution; ++k) {
        if (!grid.is_occupied(i, j, k)) continue;
        const Vec3 y = frame.voxel(i, j, k);
        if (!UnitBallFrame::in_unit_ball(y)) continue;
        const double r = y.norm();
        const double theta = r > 0.0 ? std::acos(std::clamp(y.z() / r, -1.0, 1.0)) : 0.0;
        const double phi = std::atan2(y.y(), y.x());
        for (const auto& [n, l] : basis.invariant_orders()) {
          const double radial = std::sqrt(4.0 * std::numbers::pi * (2 * n + 3) / 3.0) * std::pow(r, l) *
                                jacobi((n - l) / 2, 0.0, l + 0.5, 2.0 * r * r - 1.0);
          for (int m = 0; m <= l; ++m) {
            const std::complex<double> harmonic =
                std::sph_legendre(static_cast<unsigned>(l), static_cast<unsigned>(m), theta) *
                std::polar(1.0, m * phi);
            omega[basis.moment_index(n, l, m)] +=
                3.0 / (4.0 * std::numbers::pi) * w * radial * std::conj(harmonic);
          }
        }
      }
    }
  }
  return omega;
}

// A voxel model without symmetries, so that moments of every m are far from zero.
VoxelGrid asymmetric_model(int resolution) {
  TriMesh mesh = make_box(Vec3(1.0, 0.55, 0.3));
  TriMesh cone = make_cone(0.35, 0.9, 24);
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(0.6, Vec3(1, 0.3, 0).normalized()).toRotationMatrix();
  pose.translation() = Vec3(0.3, 0.1, 0.0);
  cone = transformed(cone, pose);
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), cone.vertices.begin(), cone.vertices.end());
  for (const Triangle& t : cone.triangles) {
    mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  Pose tilt = Pose::Identity();
  tilt.linear() = Eigen::AngleAxisd(0.9, Vec3(0.2, 0.5, 1.0).normalized()).toRotationMatrix();
  VoxelizerOptions options;
  options.resolution = resolution;
  options.rule = FillRule::nonzero;
  return voxelize(transformed(mesh, tilt), options);
}

void expect_fast_matches_direct(int order, int resolution, double tolerance) {
  const VoxelGrid grid = asymmetric_model(resolution);
  const ZernikeBasis& basis = zernike_basis(order);
  ZernikeScratch scratch;
  ZernikeDescriptor fast;
  zernike_descriptor(grid, basis, scratch, fast);
  const std::vector<std::complex<double>> direct = direct_moments(grid, scratch.frame(), basis);
  const auto omega = scratch.moments();
  ASSERT_EQ(omega.size(), direct.size());
  double largest = 0.0, worst = 0.0;
  std::size_t large_m = 0;
  for (std::size_t i = 0; i < direct.size(); ++i) {
    largest = std::max(largest, std::abs(direct[i]));
    worst = std::max(worst, std::abs(omega[i] - direct[i]));
  }
  for (const auto& [n, l] : basis.invariant_orders()) {
    for (int m = 1; m <= l; ++m) large_m += std::abs(direct[basis.moment_index(n, l, m)]) > 1e-3;
  }
  EXPECT_GT(large_m, basis.moment_count() / 4) << "the model should excite every m";
  EXPECT_LT(worst, tolerance * largest) << "order " << order << ": worst " << worst;

  std::vector<double> invariants(basis.invariant_count());
  basis.invariants(direct, invariants);
  for (std::size_t p = 0; p < invariants.size(); ++p) {
    EXPECT_NEAR(fast[static_cast<Eigen::Index>(p)], invariants[p], tolerance * largest) << p;
  }
}

TEST(ZernikeDirect, FastPathMatchesDirectSummationAtOrder20) {
  expect_fast_matches_direct(20, 24, 1e-9);
}

TEST(ZernikeDirect, FastPathMatchesDirectSummationAtOrder30) {
  expect_fast_matches_direct(30, 16, 1e-5);
}

TEST(ZernikeDirect, VoxelsOutsideTheUnitBallAreLeftOut) {
  // A long thin rod: its tips map beyond twice the RMS radius.
  Pose tilt = Pose::Identity();
  tilt.linear() = Eigen::AngleAxisd(0.5, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  TriMesh rod = make_box(Vec3(3.0, 0.1, 0.1));
  // A heavy block at one end moves the centroid and shrinks the RMS radius.
  TriMesh block = make_box(Vec3(0.5, 0.5, 0.5));
  for (Vec3& v : block.vertices) v.x() += 1.25;
  const auto offset = static_cast<std::uint32_t>(rod.vertices.size());
  rod.vertices.insert(rod.vertices.end(), block.vertices.begin(), block.vertices.end());
  for (const Triangle& t : block.triangles) {
    rod.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  VoxelizerOptions options;
  options.resolution = 24;
  options.rule = FillRule::nonzero;
  const VoxelGrid grid = voxelize(transformed(rod, tilt), options);
  const ZernikeBasis& basis = zernike_basis(12);
  ZernikeScratch scratch;
  ZernikeDescriptor fast;
  zernike_descriptor(grid, basis, scratch, fast);
  EXPECT_GT(scratch.geometric().voxels_outside, 0u);
  EXPECT_EQ(scratch.geometric().voxels_inside + scratch.geometric().voxels_outside, grid.occupied);
  const std::vector<std::complex<double>> direct = direct_moments(grid, scratch.frame(), basis);
  for (std::size_t i = 0; i < direct.size(); ++i) {
    EXPECT_LT(std::abs(scratch.moments()[i] - direct[i]), 1e-11) << i;
  }
}

}  // namespace
}  // namespace graspdb
