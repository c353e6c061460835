// graspdb descriptor MESH [--resolution N] [--order N] [--json]: the 3D Zernike descriptor the
// database matches models by (README.md, "The graspdb CLI"), with the voxel model it came from.

#include <cmath>
#include <cstdio>
#include <string>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/shape/zernike.hpp"

namespace graspdb::cli {
namespace {

int integer_option(const Arguments& args, const std::string& flag, int fallback, int lo, int hi) {
  const double value = args.number(flag, fallback);
  if (value != std::floor(value) || value < lo || value > hi) {
    throw UsageError(flag + " must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  }
  return static_cast<int>(value);
}

const char* fill_name(VoxelFill fill) {
  switch (fill) {
    case VoxelFill::single_axis: return "single_axis";
    case VoxelFill::majority_vote: return "majority_vote";
    case VoxelFill::surface: return "surface";
  }
  return "unknown";
}

}  // namespace

int run_descriptor(const Words& words) {
  const Arguments args(words, {"--resolution", "--order"}, {});
  args.expect_positionals(1);
  const std::string path = args.positional(0, "MESH");
  ZernikeOptions options;
  options.voxelizer.resolution = integer_option(args, "--resolution", 64, 2, 512);
  options.order =
      integer_option(args, "--order", default_zernike_order, 0, ZernikeBasis::max_order);

  const Object object = load_object(path);
  ZernikeScratch scratch;
  const ZernikeDescriptor descriptor = zernike_descriptor(object, options, scratch);
  const VoxelGrid& grid = scratch.grid();
  const UnitBallFrame& frame = scratch.frame();

  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("mesh", path)
        .field("order", options.order)
        .field("grid", grid.resolution)
        .field("voxels", grid.occupied)
        .field("voxels_outside_ball", scratch.geometric().voxels_outside)
        .field("fill", fill_name(grid.fill))
        .field("open_rays", grid.open_rays)
        .field("watertight", object.properties().watertight)
        .field("voxel_volume", grid.volume())
        .field("center", frame.center)
        .field("rms_radius", frame.rms_radius)
        .field("descriptor", descriptor);
    json.end_object();
    std::printf("%s\n", json.str().c_str());
    return 0;
  }
  std::printf("%s\n", path.c_str());
  std::printf("  grid                %d^3, %zu voxels inside (%s fill, %zu open rays)\n",
              grid.resolution, grid.occupied, fill_name(grid.fill), grid.open_rays);
  std::printf("  voxel volume        %.6g (mesh volume %.6g)\n", grid.volume(),
              object.properties().volume);
  std::printf("  unit-ball frame     centre (%.6g, %.6g, %.6g), RMS radius %.6g, %zu voxels "
              "outside the ball\n",
              frame.center.x(), frame.center.y(), frame.center.z(), frame.rms_radius,
              scratch.geometric().voxels_outside);
  std::printf("  Zernike invariants  order %d, %td values, norm %.6g\n\n", options.order,
              descriptor.size(), descriptor.norm());
  std::printf("     n   l          F_nl\n");
  for (const auto& [n, l] : zernike_basis(options.order).invariant_orders()) {
    std::printf("  %4d %3d  %12.6e\n", n, l,
                descriptor[static_cast<Eigen::Index>(ZernikeBasis::invariant_index(n, l))]);
  }
  return 0;
}

}  // namespace graspdb::cli
