#pragma once
/// \file
/// Geometric moments of a voxel model in its unit-ball frame: the only shape-dependent input
/// of the 3D Zernike moments (`shape/zernike_basis.hpp`).
///
/// Normalisation (Novotni and Klein's, the reference implementation's): the frame is centred
/// at the centroid c of the occupied voxel centres and scaled by 1 / (2 rho), rho the RMS
/// distance of the occupied voxel centres from c, so y = (x - c) / (2 rho) along the grid's
/// axes. Twice the RMS radius rather than the bounding sphere because it is an average over
/// the whole solid: a stray fragment, a spike or a scan's outlier points barely move it,
/// whereas they can set the bounding radius and shrink the real shape to a fraction of the
/// ball. Both c and rho
/// come from the same voxels the moments sum over, so the result is invariant to moving,
/// rotating and scaling the model up to sampling (and exactly invariant to scaling for the
/// same voxels). Typical solids fit easily (a ball of radius R has rho = 0.775 R and maps to
/// radius 0.645; a 10:1:1 box's tips reach 0.87); voxels that map outside the unit ball,
/// where the Zernike functions are not orthogonal, are left out of the moments and counted
/// (`GeometricMoments::voxels_outside`).
///
/// The moments are midpoint sums over voxel centres: M_rst = w sum y_x^r y_y^s y_z^t over
/// occupied voxels with |y| <= 1, with w = (spacing / (2 rho))^3 the voxel volume in the
/// frame, so M_000 is the normalised volume. They are separable sums in double (a column
/// along z through prefix sums of the powers of its voxels' z, then y, then x), exact but for
/// rounding: every term is at most 1 in magnitude.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/shape/voxel_grid.hpp"

namespace graspdb {

/// The similarity frame that maps a voxel model into the unit ball:
/// y = axes^T (x - center) * scale, with the grid's axes.
struct UnitBallFrame {
  /// Centroid of the occupied voxel centres (m, object frame).
  Vec3 center = Vec3::Zero();
  /// RMS distance of the occupied voxel centres from `center` (m).
  double rms_radius = 0.0;
  /// 1 / (2 rms_radius) (1/m).
  double scale = 0.0;
  /// The frame's axes in the object frame: the voxel grid's `orientation`.
  Mat3 axes = Mat3::Identity();
  /// `center` in voxel index units (voxel (i, j, k) has its centre at (i, j, k)).
  Vec3 center_index = Vec3::Zero();
  /// `scale` times the voxel spacing: the frame's length of one voxel edge.
  double index_scale = 0.0;
  /// Occupied voxels the frame was computed from.
  std::size_t voxels = 0;

  /// Point x (m, object frame) in the frame.
  Vec3 apply(const Vec3& x) const noexcept { return axes.transpose() * (x - center) * scale; }

  /// Centre of voxel (i, j, k) in the frame, computed from indices: the exact value the
  /// moment sums use.
  Vec3 voxel(int i, int j, int k) const noexcept {
    return (Vec3(i, j, k) - center_index) * index_scale;
  }

  /// Whether a point of the frame counts as inside the unit ball, the test (evaluated in
  /// this order) that decides which voxels the moments include.
  static bool in_unit_ball(const Vec3& y) noexcept {
    return (y.x() * y.x() + y.y() * y.y()) + y.z() * y.z() <= 1.0;
  }
};

/// The unit-ball frame of `grid` (see the file comment): centroid and RMS radius of its
/// occupied voxel centres, from exact integer sums. Throws `Error` when fewer than two voxels
/// are occupied (no scale can be defined).
inline UnitBallFrame unit_ball_frame(const VoxelGrid& grid) {
  const int n = grid.resolution;
  if (n <= 0 || grid.occupancy.size() != static_cast<std::size_t>(n) * n * n) {
    throw Error("voxel grid", "", "occupancy does not match the resolution");
  }
  // Odd integers a = 2 i - (n - 1) about the grid centre: the sums are exact in 64 bits
  // (at most 512^3 voxels of a^2 < 2^18).
  std::int64_t count = 0;
  std::int64_t sum[3] = {0, 0, 0};
  std::int64_t sum_sq = 0;
  std::size_t index = 0;
  for (int i = 0; i < n; ++i) {
    const std::int64_t a = 2 * i - (n - 1);
    for (int j = 0; j < n; ++j) {
      const std::int64_t b = 2 * j - (n - 1);
      std::int64_t c_count = 0, c_sum = 0, c_sq = 0;
      for (int k = 0; k < n; ++k, ++index) {
        if (!grid.occupancy[index]) continue;
        const std::int64_t c = 2 * k - (n - 1);
        ++c_count;
        c_sum += c;
        c_sq += c * c;
      }
      count += c_count;
      sum[0] += a * c_count;
      sum[1] += b * c_count;
      sum[2] += c_sum;
      sum_sq += (a * a + b * b) * c_count + c_sq;
    }
  }
  if (count < 2) {
    throw Error("voxel grid", "",
                "has " + std::to_string(count) +
                    " occupied voxels: the unit-ball frame needs at least two");
  }
  const double total = static_cast<double>(count);
  const Vec3 mean(static_cast<double>(sum[0]) / total, static_cast<double>(sum[1]) / total,
                  static_cast<double>(sum[2]) / total);
  // Variance of a / 2 = i - centre, in voxel units squared.
  const double variance =
      0.25 * std::max(0.0, static_cast<double>(sum_sq) / total - mean.squaredNorm());
  UnitBallFrame frame;
  frame.voxels = static_cast<std::size_t>(count);
  frame.center_index = 0.5 * (mean + Vec3::Constant(n - 1.0));
  const double rms_index = std::sqrt(variance);
  frame.index_scale = 0.5 / rms_index;
  frame.axes = grid.orientation;
  frame.center =
      grid.origin + grid.orientation * (grid.spacing * (frame.center_index + Vec3::Constant(0.5)));
  frame.rms_radius = grid.spacing * rms_index;
  frame.scale = 0.5 / frame.rms_radius;
  return frame;
}

/// Geometric moments M_rst, r + s + t <= order, of a voxel model in its unit-ball frame (see
/// the file comment), with the working buffers that compute them: reuse one object to make
/// repeated computations allocation-free.
class GeometricMoments {
 public:
  /// The largest order supported.
  static constexpr int max_order = 40;

  GeometricMoments() = default;

  /// All moments up to `order` set to zero (to be filled by hand, e.g. with exact values).
  explicit GeometricMoments(int order) { reset(order); }

  /// Sets the order and zeroes every moment. Throws `Error` for an order outside [0, 40].
  void reset(int order) {
    if (order < 0 || order > max_order) {
      throw Error("GeometricMoments", "order",
                  "must be in [0, " + std::to_string(max_order) + "], got " +
                      std::to_string(order));
    }
    order_ = order;
    const auto side = static_cast<std::size_t>(order + 1);
    values_.assign(side * side * side, 0.0);
    voxels_inside = 0;
    voxels_outside = 0;
  }

  /// Computes the moments of `grid` up to `order` in `frame`.
  void compute(const VoxelGrid& grid, const UnitBallFrame& frame, int order);

  int order() const noexcept { return order_; }

  /// M_rst (r + s + t <= order; other entries are zero).
  double operator()(int r, int s, int t) const noexcept { return values_[index(r, s, t)]; }
  double& operator()(int r, int s, int t) noexcept { return values_[index(r, s, t)]; }

  /// Position of M_rst in `values()`: ((r (N + 1)) + s) (N + 1) + t for order N.
  std::size_t index(int r, int s, int t) const noexcept {
    const auto side = static_cast<std::size_t>(order_ + 1);
    return (static_cast<std::size_t>(r) * side + static_cast<std::size_t>(s)) * side +
           static_cast<std::size_t>(t);
  }

  /// The (N + 1)^3 stored values, `index` order.
  std::span<const double> values() const noexcept { return values_; }

  /// Occupied voxels inside the unit ball (summed) and outside it (left out).
  std::size_t voxels_inside = 0;
  std::size_t voxels_outside = 0;

 private:
  int order_ = 0;
  std::vector<double> values_ = std::vector<double>(1, 0.0);
  std::vector<double> prefix_;  // prefix_[t (n + 1) + k] = sum_{k' < k} z_{k'}^t
  std::vector<double> column_;  // sum over one column of z^t
  std::vector<double> plane_;   // sum over one x-slab of y^s z^t
  std::vector<double> powers_;  // y^s or x^r
};

inline void GeometricMoments::compute(const VoxelGrid& grid, const UnitBallFrame& frame,
                                      int order) {
  reset(order);
  const int n = grid.resolution;
  if (n <= 0 || grid.occupancy.size() != static_cast<std::size_t>(n) * n * n) {
    throw Error("voxel grid", "", "occupancy does not match the resolution");
  }
  const auto side = static_cast<std::size_t>(order + 1);
  const auto stride = static_cast<std::size_t>(n + 1);
  const double s = frame.index_scale;
  const Vec3& c = frame.center_index;

  prefix_.assign(side * stride, 0.0);
  for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
    const double z = (static_cast<double>(k) - c.z()) * s;
    double power = 1.0;
    for (std::size_t t = 0; t < side; ++t) {
      prefix_[t * stride + k + 1] = prefix_[t * stride + k] + power;
      power *= z;
    }
  }
  column_.resize(side);
  plane_.resize(side * side);
  powers_.resize(side);

  const std::uint8_t* voxels = grid.occupancy.data();
  for (int i = 0; i < n; ++i) {
    const double x = (i - c.x()) * s;
    std::fill(plane_.begin(), plane_.end(), 0.0);
    bool slab_empty = true;
    for (int j = 0; j < n; ++j) {
      const std::uint8_t* cells = voxels + (static_cast<std::size_t>(i) * n + j) * n;
      const double y = (j - c.y()) * s;
      const double across = x * x + y * y;
      // The voxels of this column inside the ball: k in [lo, hi], found from the square root
      // and then settled by the exact test so that no voxel is judged twice differently.
      int lo = n, hi = -1;
      if (across <= 1.0) {
        const double reach = std::sqrt(1.0 - across) / s;
        lo = static_cast<int>(std::clamp(std::ceil(c.z() - reach), 0.0, static_cast<double>(n)));
        hi = static_cast<int>(std::clamp(std::floor(c.z() + reach), -1.0, n - 1.0));
        const auto inside = [&](int k) {
          return UnitBallFrame::in_unit_ball(Vec3(x, y, (k - c.z()) * s));
        };
        while (lo > 0 && inside(lo - 1)) --lo;
        while (lo < n && lo <= hi && !inside(lo)) ++lo;
        while (hi < n - 1 && inside(hi + 1)) ++hi;
        while (hi >= lo && !inside(hi)) --hi;
      }
      std::fill(column_.begin(), column_.end(), 0.0);
      bool column_empty = true;
      for (int k = 0; k < n;) {
        if (!cells[k]) {
          ++k;
          continue;
        }
        int end = k;
        while (end < n && cells[end]) ++end;
        const int first = std::max(k, lo);
        const int last = std::min(end, hi + 1);
        const int kept = std::max(0, last - first);
        voxels_inside += static_cast<std::size_t>(kept);
        voxels_outside += static_cast<std::size_t>(end - k - kept);
        if (kept > 0) {
          column_empty = false;
          for (std::size_t t = 0; t < side; ++t) {
            column_[t] += prefix_[t * stride + static_cast<std::size_t>(last)] -
                          prefix_[t * stride + static_cast<std::size_t>(first)];
          }
        }
        k = end;
      }
      if (column_empty) continue;
      slab_empty = false;
      double power = 1.0;
      for (std::size_t p = 0; p < side; ++p) {
        for (std::size_t t = 0; p + t < side; ++t) plane_[p * side + t] += power * column_[t];
        power *= y;
      }
    }
    if (slab_empty) continue;
    double power = 1.0;
    for (std::size_t r = 0; r < side; ++r) {
      for (std::size_t p = 0; r + p < side; ++p) {
        double* row = values_.data() + (r * side + p) * side;
        const double* source = plane_.data() + p * side;
        for (std::size_t t = 0; r + p + t < side; ++t) row[t] += power * source[t];
      }
      power *= x;
    }
  }
  const double weight = s * s * s;
  for (double& v : values_) v *= weight;
}

/// The moments of `grid` up to `order` in `frame`, in a new object.
inline GeometricMoments geometric_moments(const VoxelGrid& grid, const UnitBallFrame& frame,
                                          int order) {
  GeometricMoments moments;
  moments.compute(grid, frame, order);
  return moments;
}

}  // namespace graspdb
