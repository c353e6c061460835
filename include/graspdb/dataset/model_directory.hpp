#pragma once
/// \file
/// A models directory: the labelled model files a database build covers
/// (`database/builder.hpp`), read by `read_model_directory`, and the generated object set
/// written as one by `write_object_set`.
///
/// Layout: every file under the directory (recursively, hidden entries skipped) whose
/// extension is a supported mesh format (`off`, `obj`, `stl`, `ply`, any case) is a model,
/// named by its file stem. So both the Princeton Shape Benchmark's `db/<id/100>/m<id>/m<id>.off`
/// and the generator's flat `m<id>.off` work. Labels (`dataset/label.hpp`) come from the files
/// directly in the directory: the PSB `.cla` files (the PSB's `classification/v1/base/*.cla`
/// must be copied or linked there), where a model id `X` names the model `mX` (PSB and
/// generated sets) or else `X` (the bundled real meshes, labelled by stem), and the label table
/// `labels.tsv` (`dataset/label_table.hpp`), which names models as they are named here. A model
/// no file labels has an empty label.
///
/// Errors (`graspdb::Error` naming the file): a missing or unreadable directory, a directory
/// with no mesh, two mesh files of the same stem, a `.cla` id or table name with no mesh file,
/// a model given two different labels, a malformed `.cla` file or label table.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/core/number_text.hpp"
#include "graspdb/dataset/cla.hpp"
#include "graspdb/dataset/graspable_size.hpp"
#include "graspdb/dataset/label.hpp"
#include "graspdb/dataset/label_table.hpp"
#include "graspdb/dataset/object_set.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/io/off.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// A labelled model file of a models directory: what a build needs to find, load and label
/// one model.
struct ModelFile {
  /// The model's name: its file stem (`m812`, `bunny`). Unique in the directory.
  std::string name;
  /// The file's path relative to the models directory, '/'-separated (the CGDB's
  /// `original_model_geometry_path`, relative to the `model_root` meta value).
  std::string relative_path;
  /// The absolute path of the file.
  std::filesystem::path path;
  /// The model's label (`{"mug", "household"}`); empty when no `.cla` file or label table
  /// labels it.
  Label label;
};

/// The label table a models directory may hold, directly in it.
inline constexpr const char* label_table_file = "labels.tsv";

namespace detail {

/// Records `label` for the model `name` from `source`, refusing a different label given before.
inline void add_directory_label(std::map<std::string, std::pair<Label, std::string>>& labels,
                                const std::string& name, Label label, const std::string& source,
                                const std::string& location) {
  const auto [found, fresh] = labels.emplace(name, std::pair{label, source});
  if (!fresh && found->second.first != label) {
    throw Error(source, location,
                "label '" + format_label(label) + "' differs from '" +
                    format_label(found->second.first) + "' in " + found->second.second);
  }
}

}  // namespace detail

/// The labelled models of directory `dir`, sorted by name (see the file comment for the
/// layout and the errors).
inline std::vector<ModelFile> read_model_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  const std::filesystem::path root = std::filesystem::absolute(dir, ec).lexically_normal();
  if (ec || !std::filesystem::is_directory(root, ec)) {
    throw Error(dir.string(), "", "the models directory does not exist or is not a directory");
  }
  std::map<std::string, ModelFile> models;
  std::vector<std::filesystem::path> cla_files;
  std::filesystem::recursive_directory_iterator it(root, ec), end;
  if (ec) throw Error(dir.string(), "", "cannot read the directory: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw Error(dir.string(), "", "cannot read the directory: " + ec.message());
    const std::filesystem::path& p = it->path();
    if (p.filename().string().starts_with('.')) {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(ec)) continue;
    if (p.extension() == ".cla" && p.parent_path() == root) {
      cla_files.push_back(p);
      continue;
    }
    if (!mesh_format_from_extension(p)) continue;
    ModelFile m;
    m.name = p.stem().string();
    m.path = p;
    m.relative_path = p.lexically_relative(root).generic_string();
    const auto [found, fresh] = models.emplace(m.name, m);
    if (!fresh) {
      throw Error(p.string(), "", "two mesh files define the model '" + m.name + "': " +
                                      found->second.relative_path + " and " + m.relative_path);
    }
  }
  if (models.empty()) {
    throw Error(dir.string(), "", "no mesh file (off, obj, stl, ply) in the models directory");
  }

  std::sort(cla_files.begin(), cla_files.end());
  std::map<std::string, std::pair<Label, std::string>> labels;  // model -> (label, its file)
  for (const std::filesystem::path& cla : cla_files) {
    for (auto& [id, label] : model_labels(read_cla(cla))) {
      std::string name = "m" + id;
      if (!models.count(name)) name = id;
      if (!models.count(name)) {
        throw Error(cla.string(), "model " + id,
                    "no mesh file m" + id + ".* or " + id + ".* under " + root.string());
      }
      detail::add_directory_label(labels, name, std::move(label), cla.string(), "model " + id);
    }
  }
  const std::filesystem::path table = root / label_table_file;
  if (std::filesystem::is_regular_file(table, ec)) {
    for (auto& [name, label] : read_label_table(table)) {
      if (!models.count(name)) {
        throw Error(table.string(), "model " + name,
                    "no mesh file " + name + ".* under " + root.string());
      }
      detail::add_directory_label(labels, name, std::move(label), table.string(), "model " + name);
    }
  }
  std::vector<ModelFile> result;
  result.reserve(models.size());
  for (auto& [name, m] : models) {
    if (const auto l = labels.find(name); l != labels.end()) m.label = l->second.first;
    result.push_back(std::move(m));
  }
  return result;
}

/// The `.cla` file `write_object_set` labels the generated models with.
inline constexpr const char* object_set_cla_file = "generated.cla";

/// The manifest `write_object_set` writes: a CSV line per model with its id, file, family,
/// label, rescale factor, approximate radius at each of the database's scales and counts.
inline constexpr const char* object_set_manifest_file = "models.csv";

/// Called after each model `write_object_set` writes, with the number written and the total.
using ObjectSetProgress = std::function<void(std::size_t written, std::size_t total)>;

/// Writes models `ids` of the object set of `seed` (`generate_model`) into `dir` as a models
/// directory, creating it if needed: `m<id>.off` per model (at graspable size, m, centre of
/// mass at the origin), their labels in `object_set_cla_file` and the manifest
/// `object_set_manifest_file`. Returns the models written, in the order of `ids`, their
/// meshes released (they are in the files). Throws `Error` naming the path when the directory
/// cannot be created or a file cannot be written.
inline std::vector<ObjectModel> write_object_set(const std::filesystem::path& dir,
                                                 std::span<const std::uint32_t> ids,
                                                 std::uint64_t seed,
                                                 const ObjectSetProgress& on_written = {}) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) {
    throw Error(dir.string(), "", ec ? "cannot create the directory: " + ec.message()
                                     : "exists and is not a directory");
  }
  std::vector<ObjectModel> models;
  models.reserve(ids.size());
  std::string manifest =
      "id,file,category,class,rescale,approximate_radius,radius_0.75,radius_1,radius_1.25,"
      "radius_1.5,vertices,triangles\n";
  for (const std::uint32_t id : ids) {
    ObjectModel model = generate_model(id, seed);
    write_off(model.mesh, dir / model_file_name(model.id));
    manifest += std::to_string(model.id) + ',' + model_file_name(model.id) + ',' + model.family +
                ',' + format_label(model.label) + ',';
    append_double(manifest, model.rescale);
    manifest += ',';
    append_double(manifest, model.approximate_radius);
    for (const double scale : database_scales) {
      manifest += ',';
      append_double(manifest, scale * model.approximate_radius);
    }
    manifest += ',' + std::to_string(model.mesh.vertices.size()) + ',' +
                std::to_string(model.mesh.triangles.size()) + '\n';
    model.mesh = TriMesh{};
    models.push_back(std::move(model));
    if (on_written) on_written(models.size(), ids.size());
  }
  write_cla(object_set_cla(models), dir / object_set_cla_file);
  write_file_bytes(dir / object_set_manifest_file, manifest);
  return models;
}

}  // namespace graspdb
