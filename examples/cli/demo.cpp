// graspdb demo [--data DIR] [--json]: the main job on the bundled data. For now it loads
// every bundled mesh, prepares it as an Object and prints its mass properties and tree depth;
// the later stages of the pipeline (database build, planning, plot) extend it.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "mesh_report.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/object.hpp"

namespace graspdb::cli {
namespace {

std::vector<std::filesystem::path> bundled_meshes(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw Error(dir.string(), "", "is not a directory (pass --data DIR)");
  }
  std::vector<std::filesystem::path> meshes;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && mesh_format_from_extension(entry.path())) {
      meshes.push_back(entry.path());
    }
  }
  std::sort(meshes.begin(), meshes.end());
  if (meshes.empty()) throw Error(dir.string(), "", "holds no mesh files");
  return meshes;
}

/// The bundled data: the source tree's when it is there, else the installed copy.
std::filesystem::path default_data_dir() {
  const std::filesystem::path source = GRASPDB_EXAMPLES_DATA_DIR;
  return std::filesystem::is_directory(source) ? source
                                               : std::filesystem::path(GRASPDB_INSTALLED_DATA_DIR);
}

}  // namespace

int run_demo(const Words& words) {
  const Arguments args(words, {"--data"}, {});
  args.expect_positionals(0);
  const std::filesystem::path data = args.value("--data").value_or(default_data_dir().string());

  JsonWriter json;
  json.begin_object().key("meshes").begin_array();
  if (!args.json()) {
    std::printf("%-18s %8s %9s %6s %12s %12s %10s %10s %6s %8s\n", "mesh", "vertices",
                "triangles", "closed", "volume", "area", "approx_r", "max_r", "depth", "ms");
  }
  for (const auto& path : bundled_meshes(data)) {
    const auto start = std::chrono::steady_clock::now();
    const Object object = load_object(path);
    const TriMesh& mesh = object.mesh();
    const MassProperties& props = object.properties();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const std::string name = path.filename().string();
    if (args.json()) {
      json.begin_object().field("mesh", name);
      write_mass_properties(json, mesh, props);
      json.field("tree_nodes", object.tree().nodes().size())
          .field("tree_depth", object.tree().depth())
          .field("milliseconds", ms)
          .end_object();
    } else {
      std::printf("%-18s %8zu %9zu %6s %12.6g %12.6g %10.6g %10.6g %6d %8.2f\n", name.c_str(),
                  mesh.vertices.size(), mesh.triangles.size(), props.watertight ? "yes" : "no",
                  props.volume, props.surface_area, props.approximate_radius, props.max_radius,
                  object.tree().depth(), ms);
    }
  }
  json.end_array().end_object();
  if (args.json()) std::printf("%s\n", json.str().c_str());
  return 0;
}

}  // namespace graspdb::cli
