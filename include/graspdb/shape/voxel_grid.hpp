#pragma once
/// \file
/// A solid voxel model: a cubic grid of n^3 voxels in the object's frame with one occupancy
/// flag each, the input of the 3D Zernike descriptors (`shape/zernike.hpp`). `voxelize`
/// (`shape/voxelizer.hpp`) makes one from a mesh.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "graspdb/core/types.hpp"

namespace graspdb {

/// How the voxeliser decided which voxels are inside (see `shape/voxelizer.hpp`).
enum class VoxelFill {
  /// Crossings of one family of rays (along the grid's third axis): exact for a closed mesh.
  single_axis,
  /// Majority of the rays along x, y and z, a ray that does not close abstaining: the
  /// fallback for open or otherwise damaged meshes.
  majority_vote,
  /// No voxel was inside, so the voxels the surface passes through were used (a mesh that
  /// encloses nothing, such as a one-sided range scan).
  surface,
};

/// A cube of `resolution`^3 voxels of edge `spacing` (m) with axes `orientation` (columns, in
/// the object frame) and its corner at `origin` (m, object frame): voxel (i, j, k) spans
/// `origin + orientation * (spacing * ([i, i+1] x [j, j+1] x [k, k+1]))` and is inside the
/// solid when `occupancy[index(i, j, k)]` is 1. Indices run k fastest, so a column of
/// constant (i, j) along the grid's third axis is contiguous.
struct VoxelGrid {
  /// Voxels per axis, n.
  int resolution = 0;
  /// Corner of voxel (0, 0, 0) (m, object frame).
  Vec3 origin = Vec3::Zero();
  /// The grid's axes in the object frame (a rotation; columns are the i, j, k directions).
  Mat3 orientation = Mat3::Identity();
  /// Voxel edge length (m).
  double spacing = 0.0;
  /// n^3 flags, 1 inside, 0 outside, at `index(i, j, k)`.
  std::vector<std::uint8_t> occupancy;
  /// Number of flags that are 1.
  std::size_t occupied = 0;
  /// How the inside was decided.
  VoxelFill fill = VoxelFill::single_axis;
  /// Rays (columns of voxels along an axis) whose surface crossings did not pair up, summed
  /// over the axes cast: 0 for a closed mesh. Such a ray abstains in the majority vote.
  std::size_t open_rays = 0;

  /// Position of voxel (i, j, k) in `occupancy`.
  std::size_t index(int i, int j, int k) const noexcept {
    const auto n = static_cast<std::size_t>(resolution);
    return (static_cast<std::size_t>(i) * n + static_cast<std::size_t>(j)) * n +
           static_cast<std::size_t>(k);
  }

  /// Whether voxel (i, j, k) is inside; indices must lie in [0, n).
  bool is_occupied(int i, int j, int k) const noexcept { return occupancy[index(i, j, k)] != 0; }

  /// Centre of voxel (i, j, k) (m, object frame).
  Vec3 center(int i, int j, int k) const noexcept {
    return origin + orientation * (spacing * Vec3(i + 0.5, j + 0.5, k + 0.5));
  }

  /// Volume of the occupied voxels (m^3): the voxel model's estimate of the solid's volume.
  double volume() const noexcept {
    return static_cast<double>(occupied) * spacing * spacing * spacing;
  }
};

}  // namespace graspdb
