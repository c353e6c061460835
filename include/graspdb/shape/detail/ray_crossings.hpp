#pragma once
/// \file
/// Where the rays through voxel centres along one grid axis cross a mesh's triangles: the
/// kernel of the solid voxeliser.
///
/// The two coordinates across the rays are snapped to a fixed-point lattice of 2^20 units per
/// voxel (a shift of at most 5e-7 voxel), so the 2D point-in-triangle tests are exact integer
/// arithmetic. A ray that passes exactly through an edge or a vertex is decided by symbolic
/// perturbation: the ray is taken as displaced by (e, e^2) for an infinitesimal e > 0, which
/// is a top-left rule that also covers vertices. With exact signs and one shared rule, every
/// ray crosses a closed mesh an even number of times (and with winding zero when it is
/// consistently oriented), whatever the coincidences: no crossing is lost or counted twice
/// where triangles meet.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "graspdb/core/types.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::detail {

/// Fixed-point units per voxel across the rays: 2^20. With at most 512 voxels per axis every
/// coordinate fits 29 bits, so edge functions (products of two differences) fit 59 bits.
inline constexpr int voxel_fraction_bits = 20;
inline constexpr std::int64_t voxel_fraction_unit = std::int64_t{1} << voxel_fraction_bits;
/// The largest grid the fixed-point arithmetic supports.
inline constexpr int max_voxel_resolution = 512;

/// One crossing of a ray with a triangle: the position along the ray in voxel units (voxel k
/// spans [k, k + 1]) and the triangle's orientation seen along the ray (+1 when its normal
/// points along the ray's direction, i.e. the ray leaves the solid of an outward mesh).
struct RayCrossing {
  double depth;
  std::uint32_t ray;
  std::int32_t sign;
};

/// A point of the 2D lattice across the rays.
struct LatticePoint {
  std::int64_t u;
  std::int64_t v;
};

/// Sign of the edge function of the directed edge a -> b at p (positive when p lies to the
/// left), with the symbolic perturbation p + (e, e^2) breaking exact zeros. Antisymmetric in
/// (a, b), so the two triangles on a shared edge always disagree. 0 only when a == b.
inline int perturbed_edge_sign(const LatticePoint& a, const LatticePoint& b,
                               const LatticePoint& p, std::int64_t& value) noexcept {
  value = (b.u - a.u) * (p.v - a.v) - (b.v - a.v) * (p.u - a.u);
  if (value != 0) return value > 0 ? 1 : -1;
  // d/de of the edge function is -(b.v - a.v); then d/de^2 is (b.u - a.u).
  if (a.v != b.v) return a.v > b.v ? 1 : -1;
  if (a.u != b.u) return b.u > a.u ? 1 : -1;
  return 0;
}

/// The crossings of all n^2 rays along one axis, grouped by ray and sorted along it.
/// Buffers are kept between calls, so a reused object stops allocating once it has grown.
class RayCrossings {
 public:
  /// Casts the rays along `axis` (0, 1, 2 for x, y, z) through the voxel centres of an n^3
  /// grid. `grid_points[v]` is vertex v in voxel units (x - origin) / spacing and `lattice`
  /// its three coordinates in fixed point (clamped to [0, n * 2^20]). Ray (a, b) runs along
  /// `axis` through the centres with coordinate a along axis + 1 and b along axis + 2
  /// (cyclically), and has index a * n + b.
  void cast(const TriMesh& mesh, std::span<const Vec3> grid_points,
            std::span<const std::array<std::int64_t, 3>> lattice, int n, int axis) {
    const int pa = (axis + 1) % 3;
    const int pb = (axis + 2) % 3;
    const auto rays = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
    hits_.clear();
    for (const Triangle& t : mesh.triangles) {
      add_triangle(t, grid_points, lattice, n, axis, pa, pb);
    }
    // Counting sort by ray, then each ray's few crossings along the ray.
    offsets_.assign(rays + 1, 0);
    for (const RayCrossing& h : hits_) ++offsets_[h.ray + 1];
    for (std::size_t r = 0; r < rays; ++r) offsets_[r + 1] += offsets_[r];
    sorted_.resize(hits_.size());
    cursor_.assign(offsets_.begin(), offsets_.end() - 1);
    for (const RayCrossing& h : hits_) sorted_[cursor_[h.ray]++] = h;
    for (std::size_t r = 0; r < rays; ++r) {
      const auto first = sorted_.begin() + static_cast<std::ptrdiff_t>(offsets_[r]);
      const auto last = sorted_.begin() + static_cast<std::ptrdiff_t>(offsets_[r + 1]);
      if (last - first > 1) {
        std::sort(first, last, [](const RayCrossing& x, const RayCrossing& y) {
          return x.depth < y.depth || (x.depth == y.depth && x.sign < y.sign);
        });
      }
    }
  }

  /// The crossings of ray `r`, ascending along the ray.
  std::span<const RayCrossing> ray(std::size_t r) const noexcept {
    return std::span<const RayCrossing>(sorted_).subspan(offsets_[r],
                                                         offsets_[r + 1] - offsets_[r]);
  }

  /// Every crossing, grouped by ray.
  std::span<const RayCrossing> all() const noexcept { return sorted_; }

 private:
  void add_triangle(const Triangle& t, std::span<const Vec3> grid_points,
                    std::span<const std::array<std::int64_t, 3>> lattice, int n, int axis,
                    int pa, int pb) {
    const LatticePoint a{lattice[t[0]][pa], lattice[t[0]][pb]};
    const LatticePoint b{lattice[t[1]][pa], lattice[t[1]][pb]};
    const LatticePoint c{lattice[t[2]][pa], lattice[t[2]][pb]};
    // Twice the projected signed area: the sum of the three edge functions at any point.
    const std::int64_t area2 = (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
    if (area2 == 0) return;  // seen edge-on: no ray crosses it (the perturbation agrees)
    const double da = grid_points[t[0]][axis];
    const double db = grid_points[t[1]][axis];
    const double dc = grid_points[t[2]][axis];
    const double inverse_area = 1.0 / static_cast<double>(area2);

    // Rays whose centre (i + 1/2) * 2^20 lies in the triangle's lattice box.
    constexpr std::int64_t half = voxel_fraction_unit / 2;
    const auto first_ray = [](std::int64_t lo) {
      // Smallest i with (i + 1/2) unit >= lo, for lo >= 0.
      return static_cast<int>((std::max<std::int64_t>(lo - half, 0) + voxel_fraction_unit - 1) >>
                              voxel_fraction_bits);
    };
    const auto last_ray = [n](std::int64_t hi) {
      // Largest i with (i + 1/2) unit <= hi (-1 when none).
      if (hi < half) return -1;
      return std::min(n - 1, static_cast<int>((hi - half) >> voxel_fraction_bits));
    };
    const int i0 = first_ray(std::min({a.u, b.u, c.u}));
    const int i1 = last_ray(std::max({a.u, b.u, c.u}));
    const int j0 = first_ray(std::min({a.v, b.v, c.v}));
    const int j1 = last_ray(std::max({a.v, b.v, c.v}));
    for (int i = i0; i <= i1; ++i) {
      for (int j = j0; j <= j1; ++j) {
        const LatticePoint p{(2 * std::int64_t{i} + 1) * half, (2 * std::int64_t{j} + 1) * half};
        std::int64_t wa = 0, wb = 0, wc = 0;  // edge functions opposite a, b, c
        const int sa = perturbed_edge_sign(b, c, p, wa);
        const int sb = perturbed_edge_sign(c, a, p, wb);
        if (sa != sb) continue;
        const int sc = perturbed_edge_sign(a, b, p, wc);
        if (sc != sa || sa == 0) continue;
        // Barycentric weights from the exact edge functions: a convex combination, so the
        // crossing stays within the triangle's extent along the ray.
        const double depth = (static_cast<double>(wa) * da + static_cast<double>(wb) * db +
                              static_cast<double>(wc) * dc) *
                             inverse_area;
        hits_.push_back({depth, static_cast<std::uint32_t>(i * n + j), sa});
      }
    }
  }

  std::vector<RayCrossing> hits_;
  std::vector<RayCrossing> sorted_;
  std::vector<std::size_t> offsets_;
  std::vector<std::size_t> cursor_;
};

}  // namespace graspdb::detail
