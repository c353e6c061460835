#pragma once
/// \file
/// 3D Zernike descriptors (Novotni and Klein, ACM Solid Modeling 2003): the shape signature
/// the database planner compares models by (Goldfeder et al., ICRA 2009: L2 distance between
/// descriptors, `shape/shape_index.hpp`).
///
/// Pipeline: solid voxels on a 64^3 grid (`shape/voxelizer.hpp`), the unit-ball frame (voxel
/// centroid, twice the RMS voxel radius to radius 1) and the geometric moments in it
/// (`shape/geometric_moments.hpp`), the Zernike moments Omega_nl^m from them through the
/// shared tables (`shape/zernike_basis.hpp`), and the rotation invariants F_nl =
/// ||Omega_nl||: 121 numbers at order 20, ordered by n, then l
/// (`ZernikeBasis::invariant_index`). The descriptor is invariant to translation (the
/// centroid) and scale (the RMS radius), exactly but for rounding since the grid moves and
/// scales with the mesh, and to rotation (the norms) up to voxel sampling: 0.3 % of its norm
/// on average, 1 % at worst, between random orientations at 64^3; the grid's generic tilt
/// keeps models built along their coordinate axes as well sampled as any other pose
/// (tests/shape/zernike_invariance.cpp).
/// F_11 vanishes by the centring (when no voxel falls outside the ball). Values are
/// dimensionless; F_00 = Omega_000 is the model's volume in the frame, 0.269 for a ball.
///
/// Cost at 64^3 on one core (thread CPU time, benchmarks/results/shape.json): about 1 ms for
/// a prepared Object of 10k triangles (2.4 ms at 100k), 3 ms for an open one (the three-axis
/// vote), 0.7 ms of it the frame, moments and tables; a bare TriMesh adds its mass properties.

#include <complex>
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/topology.hpp"
#include "graspdb/geometry/trimesh.hpp"
#include "graspdb/shape/geometric_moments.hpp"
#include "graspdb/shape/voxel_grid.hpp"
#include "graspdb/shape/voxelizer.hpp"
#include "graspdb/shape/zernike_basis.hpp"

namespace graspdb {

/// The order Novotni and Klein, and the Columbia Grasp Database, use.
inline constexpr int default_zernike_order = 20;

/// The invariants F_nl in `ZernikeBasis::invariant_index` order: 121 values at order 20.
using ZernikeDescriptor = Eigen::VectorXd;

/// Number of invariants of a descriptor of `order` (121 at 20).
inline std::size_t zernike_descriptor_size(int order = default_zernike_order) noexcept {
  return ZernikeBasis::invariant_count(order);
}

/// Descriptor settings.
struct ZernikeOptions {
  /// Largest n, in [0, 30].
  int order = default_zernike_order;
  /// The voxel grid (64^3, parity fill, automatic vote for open meshes by default).
  VoxelizerOptions voxelizer;
};

/// Working memory of `zernike_descriptor` and the intermediate results of its last call (for
/// reports and diagnostics). With a reused scratch a call allocates nothing once the buffers
/// have grown. Not thread-safe: one per thread (the shared tables are).
class ZernikeScratch {
 public:
  /// The voxel model of the last mesh or object (untouched by the grid overload).
  const VoxelGrid& grid() const noexcept { return buffers_.grid; }
  /// The unit-ball frame of the last call.
  const UnitBallFrame& frame() const noexcept { return buffers_.frame; }
  /// Its geometric moments, with the count of voxels left outside the unit ball.
  const GeometricMoments& geometric() const noexcept { return buffers_.geometric; }
  /// Omega_nl^m, m >= 0, in `ZernikeBasis::moment_index` order.
  std::span<const std::complex<double>> moments() const noexcept { return buffers_.moments; }

  struct Buffers {
    VoxelGrid grid;
    UnitBallFrame frame;
    GeometricMoments geometric;
    std::vector<std::complex<double>> moments;
    VoxelizerScratch voxelizer;
    TopologyScratch topology;
  };
  /// The buffers themselves, for the functions below.
  Buffers& buffers() noexcept { return buffers_; }

 private:
  Buffers buffers_;
};

/// The descriptor of a voxel model, into `out` (resized to the basis's invariant count).
/// Throws `Error` when fewer than two voxels are occupied.
inline void zernike_descriptor(const VoxelGrid& grid, const ZernikeBasis& basis,
                               ZernikeScratch& scratch, ZernikeDescriptor& out) {
  auto& b = scratch.buffers();
  b.frame = unit_ball_frame(grid);
  b.geometric.compute(grid, b.frame, basis.order());
  b.moments.resize(basis.moment_count());
  basis.moments(b.geometric, b.moments);
  out.resize(static_cast<Eigen::Index>(basis.invariant_count()));
  basis.invariants(b.moments, std::span<double>(out.data(), basis.invariant_count()));
}

/// The descriptor of a prepared object, into `out`. Throws `Error` for an order outside
/// [0, 30], a resolution outside [2, 512], or a model that voxelises to fewer than two voxels.
inline void zernike_descriptor(const Object& object, const ZernikeOptions& options,
                               ZernikeScratch& scratch, ZernikeDescriptor& out) {
  const ZernikeBasis& basis = zernike_basis(options.order);
  auto& b = scratch.buffers();
  voxelize(object, options.voxelizer, b.voxelizer, b.grid);
  try {
    zernike_descriptor(b.grid, basis, scratch, out);
  } catch (const Error& e) {
    throw Error(object.name(), e.location(), e.reason());
  }
}

/// The descriptor of a mesh, as of its `Object` (validated, centre and bounding radius from
/// its mass properties), into `out`. Throws `Error` (input "mesh") for an empty mesh, a NaN,
/// infinite or out-of-range entry, or as the object overload.
inline void zernike_descriptor(const TriMesh& mesh, const ZernikeOptions& options,
                               ZernikeScratch& scratch, ZernikeDescriptor& out) {
  const ZernikeBasis& basis = zernike_basis(options.order);
  detail::check_voxelizer_options(options.voxelizer);
  validate(mesh, "mesh");
  auto& b = scratch.buffers();
  const MassProperties props = mass_properties(mesh, b.topology);
  voxelize(mesh, props.center, props.max_radius, props.watertight, options.voxelizer,
           b.voxelizer, b.grid);
  try {
    zernike_descriptor(b.grid, basis, scratch, out);
  } catch (const Error& e) {
    throw Error("mesh", e.location(), e.reason());
  }
}

/// The descriptor of a prepared object (see above), returned.
inline ZernikeDescriptor zernike_descriptor(const Object& object, const ZernikeOptions& options,
                                            ZernikeScratch& scratch) {
  ZernikeDescriptor out;
  zernike_descriptor(object, options, scratch, out);
  return out;
}

/// The descriptor of a mesh (see above), returned.
inline ZernikeDescriptor zernike_descriptor(const TriMesh& mesh, const ZernikeOptions& options,
                                            ZernikeScratch& scratch) {
  ZernikeDescriptor out;
  zernike_descriptor(mesh, options, scratch, out);
  return out;
}

/// The descriptor of a prepared object with buffers of its own.
inline ZernikeDescriptor zernike_descriptor(const Object& object,
                                            const ZernikeOptions& options = {}) {
  ZernikeScratch scratch;
  return zernike_descriptor(object, options, scratch);
}

/// The descriptor of a mesh with buffers of its own.
inline ZernikeDescriptor zernike_descriptor(const TriMesh& mesh,
                                            const ZernikeOptions& options = {}) {
  ZernikeScratch scratch;
  return zernike_descriptor(mesh, options, scratch);
}

}  // namespace graspdb
