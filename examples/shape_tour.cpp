// Shape matching on the bundled meshes: a 3D Zernike descriptor per model, a k-nearest index
// over them, and the neighbours of two models. The descriptor ignores scale, so the pinion's
// nearest model is its smaller copy; the cow's is the other quadruped. Exits 1 otherwise.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "graspdb/geometry/object.hpp"
#include "graspdb/shape/shape_index.hpp"
#include "graspdb/shape/zernike.hpp"

int main() {
  const std::filesystem::path data = GRASPDB_EXAMPLES_DATA_DIR;
  const std::vector<std::string> names = {"anchor", "bunny", "cactus", "cow",    "cube",
                                          "elephant", "joint", "pinion", "pinion_small",
                                          "rotor",  "sphere", "spool"};
  graspdb::ShapeIndex index;        // 121 values per model: order-20 Zernike invariants
  graspdb::ZernikeScratch scratch;  // reused: no allocation once it has grown
  std::vector<graspdb::ZernikeDescriptor> descriptors;
  for (std::size_t id = 0; id < names.size(); ++id) {
    const graspdb::Object object = graspdb::load_object(data / (names[id] + ".off"));
    descriptors.push_back(graspdb::zernike_descriptor(object, {}, scratch));  // 64^3 voxels
    index.add(static_cast<std::int64_t>(id), descriptors.back());
    std::printf("%-13s %6zu voxels, F_00 %.4f\n", names[id].c_str(), scratch.grid().occupied,
                descriptors.back()[0]);
  }

  bool expected = true;
  const std::pair<std::string, std::string> checks[] = {{"pinion", "pinion_small"},
                                                        {"cow", "elephant"}};
  for (const auto& [query, neighbour] : checks) {
    const auto id =
        static_cast<std::int64_t>(std::find(names.begin(), names.end(), query) - names.begin());
    // The three nearest other models, ascending by L2 distance (ties by id).
    const auto nearest = index.k_nearest(descriptors[static_cast<std::size_t>(id)], 3,
                                         graspdb::ExcludeIds{id});
    std::printf("\nnearest to %s:", query.c_str());
    for (const graspdb::ShapeMatch& m : nearest) {
      std::printf("  %s (%.3f)", names[static_cast<std::size_t>(m.id)].c_str(), m.distance);
    }
    expected = expected && names[static_cast<std::size_t>(nearest.front().id)] == neighbour;
  }
  std::printf("\n");
  return expected ? 0 : 1;
}
