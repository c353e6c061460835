#pragma once
// Writing the procedural labelled object set to a directory (`graspdb generate`, `graspdb
// demo`): m<id>.off per model at graspable size, the PSB class file generated.cla and the
// manifest models.csv (category, class, rescale factor, approximate radius at each scale).

#include <unistd.h>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <system_error>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/cla.hpp"
#include "graspdb/database/graspable_size.hpp"
#include "graspdb/database/object_set.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/geometry/io/off.hpp"

namespace graspdb::cli {

/// What `write_object_set` wrote: the models (meshes dropped once written) and the two files.
struct ObjectSetFiles {
  std::vector<ObjectModel> models;
  std::filesystem::path classification;
  std::filesystem::path manifest;
};

/// Creates `out` if needed and writes models `ids` of the set of `seed` into it; progress on
/// stderr when `progress`.
inline ObjectSetFiles write_object_set(const std::filesystem::path& out,
                                       std::span<const std::uint32_t> ids, std::uint64_t seed,
                                       bool progress) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (!std::filesystem::is_directory(out)) {
    throw Error(out.string(), "", ec ? "cannot create the directory: " + ec.message()
                                     : "exists and is not a directory");
  }
  const auto number = [](double x) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
    return std::string(buffer, result.ptr);
  };
  ObjectSetFiles files;
  files.models.reserve(ids.size());
  std::string manifest =
      "id,file,category,class,rescale,approximate_radius,radius_0.75,radius_1,radius_1.25,"
      "radius_1.5,vertices,triangles\n";
  for (std::size_t i = 0; i < ids.size(); ++i) {
    ObjectModel model = generate_model(ids[i], seed);
    write_off(model.mesh, out / model_file_name(model.id));
    manifest += std::to_string(model.id) + ',' + model_file_name(model.id) + ',' + model.category +
                ',' + model.class_path + ',' + number(model.rescale) + ',' +
                number(model.approximate_radius);
    for (double scale : database_scales) manifest += ',' + number(scale * model.approximate_radius);
    manifest += ',' + std::to_string(model.mesh.vertices.size()) + ',' +
                std::to_string(model.mesh.triangles.size()) + '\n';
    model.mesh = TriMesh{};  // written: keep only the record
    files.models.push_back(std::move(model));
    if (progress) std::fprintf(stderr, "\rgenerating %zu/%zu", i + 1, ids.size());
  }
  if (progress && !ids.empty()) std::fprintf(stderr, "\n");
  files.classification = out / "generated.cla";
  files.manifest = out / "models.csv";
  write_cla(object_set_classification(files.models), files.classification);
  graspdb::write_file_bytes(files.manifest, manifest);
  return files;
}

}  // namespace graspdb::cli
