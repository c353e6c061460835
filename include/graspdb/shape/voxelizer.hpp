#pragma once
/// \file
/// Solid voxelisation of a triangle mesh: the voxel model the 3D Zernike descriptors are
/// computed from (Novotni and Klein, "3D Zernike descriptors for content based shape
/// retrieval", ACM Solid Modeling 2003, section 4).
///
/// The grid is the cube circumscribing the mesh's bounding sphere about its centre
/// (`MassProperties::center`: the centre of mass, or the surface centroid of a mesh that
/// bounds no solid) of radius `max_radius`: its size and place follow the mesh, so moving or
/// scaling the mesh moves the grid with it and only rounding changes. Its axes are turned by
/// a fixed rotation (`generic_grid_orientation`, at least 5.4 degrees from every coordinate
/// axis, face diagonal and body diagonal and from the planes normal to them) because models
/// tend to be built along their coordinate axes: a face lying along a grid plane flips all
/// its voxels at once (an axis-aligned cube of 37 voxels' width keeps 36^3 of them, 7.5 %
/// too little volume), while a tilted face averages out. The descriptors are rotation
/// invariant, so the tilt changes only the sampling; it takes a grid-aligned model's
/// descriptor from up to 2 % off its rotation average to the 0.3 % of any pose.
///
/// A voxel is inside when its centre is: rays through the voxel centres along a grid axis are
/// crossed with every triangle by an exact integer point-in-triangle test with a symbolic
/// tie-break (`shape/detail/ray_crossings.hpp`), sorted, and the spans between crossings
/// filled by the fill rule. Parity (the default) counts crossings; `nonzero` counts their
/// orientation, so that overlapping closed parts of one model make their union instead of
/// cancelling. For a closed mesh every ray's crossings pair up exactly, and one family of
/// rays (along the grid's third axis) decides. For an open or damaged mesh (holes, cracks, a
/// missing part as in a range scan) rays along the three grid axes each vote inside or
/// outside for every voxel they pass, a ray whose crossings do not pair up abstains, and the
/// majority decides (a tie is outside): a hole spoils only the rays through it, so the model
/// still gets a usable solid.
/// Should nothing at all be inside (a mesh that encloses nothing), the voxels the surface
/// crosses are used instead (`VoxelFill::surface`).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/trimesh.hpp"
#include "graspdb/shape/detail/ray_crossings.hpp"
#include "graspdb/shape/voxel_grid.hpp"

namespace graspdb {

/// How crossings along a ray decide inside.
enum class FillRule {
  /// Inside after an odd number of crossings: indifferent to triangle orientation.
  parity,
  /// Inside where the crossings' orientations do not sum to zero: the union of overlapping
  /// closed parts; needs consistently oriented triangles.
  nonzero,
};

/// Which rays decide.
enum class FillAxes {
  /// Rays along the grid's third axis for a watertight mesh (per `analyze_topology`), the
  /// vote otherwise.
  automatic,
  /// Rays along the grid's third axis only; a ray whose crossings do not pair up leaves its
  /// voxels outside.
  z_only,
  /// The majority of the rays along the grid's three axes, always.
  majority_vote,
};

/// The default grid axes (columns, in the object frame): the rotation by 0.475 rad about
/// (3, 5, 7), whose axes and planes stay at least 5.4 degrees from the 13 lattice directions
/// (1, 0, 0), (1, 1, 0), (1, 1, 1), ... and 1.4 degrees from those like (1, 2, 0). Literal
/// entries, so that every platform samples alike.
inline Mat3 generic_grid_orientation() noexcept {
  Mat3 r;
  r << 0.90129712530258371, -0.33138857407033246, 0.27900735634913017,  //
      0.37140325300171744, 0.92263828739932236, -0.10391445657168059,   //
      -0.22298680584519119, 0.19728204074491222, 0.95465003054443035;
  return r;
}

/// Voxeliser settings.
struct VoxelizerOptions {
  /// Voxels per axis, n, in [2, 512] (memory n^3 bytes; the default grid is 64^3).
  int resolution = 64;
  /// The grid's axes in the object frame, a rotation (identity: grid planes along the
  /// coordinate planes).
  Mat3 orientation = generic_grid_orientation();
  /// How crossings decide inside (parity: any orientation; nonzero: unions of parts).
  FillRule rule = FillRule::parity;
  /// Which rays decide (automatic: one family for a watertight mesh, the vote otherwise).
  FillAxes axes = FillAxes::automatic;
};

/// Reusable buffers of `voxelize`: a reused scratch (and grid) makes repeated calls
/// allocation-free once they have grown. Not thread-safe: one per thread.
class VoxelizerScratch {
 public:
  struct Buffers {
    std::vector<Vec3> grid_points;
    std::vector<std::array<std::int64_t, 3>> lattice;
    detail::RayCrossings crossings;
    std::vector<std::int8_t> votes;
  };
  Buffers& buffers() noexcept { return buffers_; }

 private:
  Buffers buffers_;
};

namespace detail {

inline void check_voxelizer_options(const VoxelizerOptions& options) {
  if (options.resolution < 2 || options.resolution > max_voxel_resolution) {
    throw Error("VoxelizerOptions", "resolution",
                "must be in [2, " + std::to_string(max_voxel_resolution) + "], got " +
                    std::to_string(options.resolution));
  }
  const Mat3& r = options.orientation;
  if (!r.allFinite() || !(r.transpose() * r).isApprox(Mat3::Identity(), 1e-9) ||
      !(r.determinant() > 0.0)) {
    throw Error("VoxelizerOptions", "orientation", "must be a rotation matrix");
  }
}

/// Whether a ray's crossings pair up: an even count for parity, orientations summing to
/// zero for nonzero. Every ray through a closed (and, for nonzero, consistently oriented)
/// mesh is closed.
inline bool ray_is_closed(std::span<const RayCrossing> ray, FillRule rule) noexcept {
  if (rule == FillRule::parity) return ray.size() % 2 == 0;
  int total = 0;
  for (const RayCrossing& h : ray) total += h.sign;
  return total == 0;
}

/// Calls `inside(first, last)` for every voxel span [first, last) of a closed ray that the
/// rule puts inside: voxel k is inside when its centre k + 1/2 lies in a filled interval,
/// intervals half-open [enter, leave).
template <class Inside>
void for_each_inside_span(std::span<const RayCrossing> ray, FillRule rule, int n,
                          Inside&& inside) {
  const auto voxel_after = [n](double depth) {
    // First voxel whose centre is at or beyond `depth`.
    const double k = std::ceil(depth - 0.5);
    return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(n)));
  };
  if (rule == FillRule::parity) {
    for (std::size_t h = 0; h + 1 < ray.size(); h += 2) {
      const int first = voxel_after(ray[h].depth);
      const int last = voxel_after(ray[h + 1].depth);
      if (first < last) inside(first, last);
    }
    return;
  }
  int winding = 0;
  double enter = 0.0;
  for (const RayCrossing& h : ray) {
    const int before = winding;
    winding -= h.sign;  // entering an outward solid crosses a triangle facing against the ray
    if (before == 0 && winding != 0) enter = h.depth;
    if (before != 0 && winding == 0) {
      const int first = voxel_after(enter);
      const int last = voxel_after(h.depth);
      if (first < last) inside(first, last);
    }
  }
}

/// Strides of the voxel index along each axis (x, y, z) for grid size n.
inline std::array<std::size_t, 3> voxel_strides(int n) noexcept {
  const auto s = static_cast<std::size_t>(n);
  return {s * s, s, 1};
}

/// Fills `grid` from the rays along z alone; an open ray's spans would be wrong past the
/// missing crossing, so it leaves its voxels empty. Returns the number of open rays.
inline std::size_t fill_single_axis(const RayCrossings& crossings, FillRule rule, int n,
                                    VoxelGrid& grid) {
  std::size_t open = 0;
  const auto rays = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  for (std::size_t r = 0; r < rays; ++r) {
    const std::span<const RayCrossing> ray = crossings.ray(r);
    if (!ray_is_closed(ray, rule)) {
      ++open;
      continue;
    }
    std::uint8_t* column = grid.occupancy.data() + r * static_cast<std::size_t>(n);
    for_each_inside_span(ray, rule, n, [column](int first, int last) {
      std::fill(column + first, column + last, std::uint8_t{1});
    });
  }
  return open;
}

/// Adds the vote of every closed ray along `axis` (+1 inside, -1 outside for each voxel it
/// passes) to `votes`; open rays abstain. Returns the number of open rays.
inline std::size_t add_votes(const RayCrossings& crossings, FillRule rule, int n, int axis,
                             std::vector<std::int8_t>& votes) {
  const auto strides = voxel_strides(n);
  const std::size_t sa = strides[static_cast<std::size_t>(axis)];
  const std::size_t sp = strides[static_cast<std::size_t>((axis + 1) % 3)];
  const std::size_t sq = strides[static_cast<std::size_t>((axis + 2) % 3)];
  const auto un = static_cast<std::size_t>(n);
  std::size_t open = 0;
  for (std::size_t p = 0; p < un; ++p) {
    for (std::size_t q = 0; q < un; ++q) {
      const std::span<const RayCrossing> ray = crossings.ray(p * un + q);
      if (!ray_is_closed(ray, rule)) {
        ++open;
        continue;
      }
      std::int8_t* column = votes.data() + p * sp + q * sq;
      for (std::size_t k = 0; k < un; ++k) column[k * sa] -= 1;
      for_each_inside_span(ray, rule, n, [column, sa](int first, int last) {
        for (int k = first; k < last; ++k) column[static_cast<std::size_t>(k) * sa] += 2;
      });
    }
  }
  return open;
}

/// Marks every voxel that holds a crossing of the rays along `axis`.
inline void mark_surface(const RayCrossings& crossings, int n, int axis, VoxelGrid& grid) {
  const auto strides = voxel_strides(n);
  const std::size_t sa = strides[static_cast<std::size_t>(axis)];
  const std::size_t sp = strides[static_cast<std::size_t>((axis + 1) % 3)];
  const std::size_t sq = strides[static_cast<std::size_t>((axis + 2) % 3)];
  const auto un = static_cast<std::size_t>(n);
  for (const RayCrossing& h : crossings.all()) {
    const std::size_t p = h.ray / un;
    const std::size_t q = h.ray % un;
    const double k = std::clamp(std::floor(h.depth), 0.0, static_cast<double>(n - 1));
    grid.occupancy[p * sp + q * sq + static_cast<std::size_t>(k) * sa] = 1;
  }
}

inline std::size_t count_occupied(const VoxelGrid& grid) noexcept {
  std::size_t count = 0;
  for (const std::uint8_t flag : grid.occupancy) count += flag;
  return count;
}

}  // namespace detail

/// Voxelises `mesh` into `grid` on the cube of half-width `radius` (m) about `center` (m,
/// mesh frame) with the options' axes, which must contain every vertex the triangles use
/// (the bounding sphere's cube: `MassProperties::center` and `max_radius`). `watertight`
/// selects the single-axis fill under `FillAxes::automatic`. The mesh must be valid
/// (`validate`); throws `Error` for a resolution outside [2, 512], an orientation that is not
/// a rotation, or a radius that is not positive and finite.
inline void voxelize(const TriMesh& mesh, const Vec3& center, double radius, bool watertight,
                     const VoxelizerOptions& options, VoxelizerScratch& scratch,
                     VoxelGrid& grid) {
  detail::check_voxelizer_options(options);
  if (!(std::isfinite(radius) && radius > 0.0)) {
    throw Error("voxelize", "radius", "must be positive and finite, got " + std::to_string(radius));
  }
  if (!center.allFinite()) throw Error("voxelize", "center", "coordinate is NaN or infinite");
  const int n = options.resolution;
  // A hair of margin keeps the extreme vertices off the grid's boundary.
  const double half_width = radius * (1.0 + 1e-9);
  grid.resolution = n;
  grid.spacing = 2.0 * half_width / n;
  grid.orientation = options.orientation;
  grid.origin = center - grid.orientation * Vec3::Constant(half_width);
  const auto count = static_cast<std::size_t>(n) * static_cast<std::size_t>(n) *
                     static_cast<std::size_t>(n);
  grid.occupancy.assign(count, 0);
  grid.open_rays = 0;

  auto& buffers = scratch.buffers();
  const double inverse_spacing = 1.0 / grid.spacing;
  const double top = static_cast<double>(n) * static_cast<double>(detail::voxel_fraction_unit);
  buffers.grid_points.resize(mesh.vertices.size());
  buffers.lattice.resize(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3 g =
        grid.orientation.transpose() * (mesh.vertices[v] - grid.origin) * inverse_spacing;
    buffers.grid_points[v] = g;
    for (int d = 0; d < 3; ++d) {
      // Vertices the triangles use lie inside the grid; clamping guards unused ones.
      const double snapped = std::clamp(
          std::nearbyint(g[d] * static_cast<double>(detail::voxel_fraction_unit)), 0.0, top);
      buffers.lattice[v][static_cast<std::size_t>(d)] = static_cast<std::int64_t>(snapped);
    }
  }

  const bool vote = options.axes == FillAxes::majority_vote ||
                    (options.axes == FillAxes::automatic && !watertight);
  if (!vote) {
    buffers.crossings.cast(mesh, buffers.grid_points, buffers.lattice, n, 2);
    grid.open_rays = detail::fill_single_axis(buffers.crossings, options.rule, n, grid);
    grid.fill = VoxelFill::single_axis;
  }
  // A closed mesh never has open rays; should one appear anyway, vote rather than trust z.
  if (vote || (options.axes == FillAxes::automatic && grid.open_rays > 0)) {
    buffers.votes.assign(count, 0);
    grid.open_rays = 0;
    for (int axis = 0; axis < 3; ++axis) {
      buffers.crossings.cast(mesh, buffers.grid_points, buffers.lattice, n, axis);
      grid.open_rays += detail::add_votes(buffers.crossings, options.rule, n, axis, buffers.votes);
    }
    for (std::size_t i = 0; i < count; ++i) grid.occupancy[i] = buffers.votes[i] > 0 ? 1 : 0;
    grid.fill = VoxelFill::majority_vote;
  }
  grid.occupied = detail::count_occupied(grid);
  if (grid.occupied == 0) {
    for (int axis = 0; axis < 3; ++axis) {
      buffers.crossings.cast(mesh, buffers.grid_points, buffers.lattice, n, axis);
      detail::mark_surface(buffers.crossings, n, axis, grid);
    }
    grid.occupied = detail::count_occupied(grid);
    grid.fill = VoxelFill::surface;
  }
}

/// Voxelises a prepared object on the cube of its bounding sphere about its centre
/// (`Object::center()`, `Object::max_radius()`), choosing the fill by its watertightness.
inline void voxelize(const Object& object, const VoxelizerOptions& options,
                     VoxelizerScratch& scratch, VoxelGrid& grid) {
  voxelize(object.mesh(), object.center(), object.max_radius(), object.properties().watertight,
           options, scratch, grid);
}

/// `voxelize` of an object into a new grid, with buffers of its own.
inline VoxelGrid voxelize(const Object& object, const VoxelizerOptions& options = {}) {
  VoxelizerScratch scratch;
  VoxelGrid grid;
  voxelize(object, options, scratch, grid);
  return grid;
}

/// Voxelises a mesh as its `Object` would be: validates it and computes its mass properties
/// (centre, bounding radius, watertightness) first. Throws `Error` (input "mesh") for a mesh
/// without triangles of positive area or with a NaN, infinite or out-of-range entry.
inline VoxelGrid voxelize(const TriMesh& mesh, const VoxelizerOptions& options = {}) {
  detail::check_voxelizer_options(options);
  validate(mesh, "mesh");
  const MassProperties props = mass_properties(mesh);
  VoxelizerScratch scratch;
  VoxelGrid grid;
  voxelize(mesh, props.center, props.max_radius, props.watertight, options, scratch, grid);
  return grid;
}

}  // namespace graspdb
