#pragma once
/// \file
/// The models a database build covers (`database/builder.hpp`): the mesh files under a models
/// directory, their classes from the directory's PSB `.cla` files, and what the database
/// records of each (rescale to graspable size, approximate radius, centre of mass, principal
/// axes, Zernike descriptor, the radii of its scaled versions).
///
/// Layout: every file under the directory (recursively, hidden entries skipped) whose
/// extension is a supported mesh format (`off`, `obj`, `stl`, `ply`, any case) is a model,
/// named by its file stem. So both the Princeton Shape Benchmark's `db/<id/100>/m<id>/m<id>.off`
/// and the generator's flat `m<id>.off` work. The `.cla` files directly in the directory
/// (the PSB's `classification/v1/base/*.cla` must be copied or linked there) label the models:
/// a `.cla` model id `X` names the model `mX` (PSB and generated sets) or else `X` (the
/// bundled real meshes, labelled by stem); a model no `.cla` lists has no class (empty tags).
///
/// Errors (`graspdb::Error` naming the file): a missing or unreadable directory, a directory
/// with no mesh, two mesh files of the same stem, a `.cla` id with no mesh file, a model in
/// two `.cla` files under different classes, an unreadable or malformed mesh. A malformed
/// model aborts the build before any job runs (the builder prepares every model first): a
/// database never silently lacks a model of its directory.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/database/cla.hpp"
#include "graspdb/database/graspable_size.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/principal_axes.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/geometry/trimesh.hpp"
#include "graspdb/shape/zernike.hpp"

namespace graspdb {

/// One model file of a models directory.
struct ModelFile {
  /// The model's name: its file stem (`m812`, `bunny`). Unique in the directory.
  std::string name;
  /// The file's path relative to the models directory, '/'-separated (the CGDB's
  /// `original_model_geometry_path`, relative to the `model_root` meta value).
  std::string relative_path;
  /// The absolute path of the file.
  std::filesystem::path path;
  /// The class path, finest first (`{"mug", "household"}`); empty when no `.cla` lists it.
  std::vector<std::string> tags;
};

namespace detail {

inline bool is_mesh_file(const std::filesystem::path& path) {
  return mesh_format_from_extension(path).has_value();
}

/// `household/mug` -> {"mug", "household"}.
inline std::vector<std::string> tags_of_class_path(const std::string& path) {
  std::vector<std::string> tags;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = path.find('/', start);
    tags.push_back(path.substr(start, slash == std::string::npos ? slash : slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  std::reverse(tags.begin(), tags.end());
  return tags;
}

}  // namespace detail

/// The models of directory `dir`, sorted by name (see the file comment for the layout and the
/// errors).
inline std::vector<ModelFile> find_models(const std::filesystem::path& dir) {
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
    if (!detail::is_mesh_file(p)) continue;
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
  if (models.empty()) throw Error(dir.string(), "", "no mesh file (off, obj, stl, ply) in the models directory");

  std::sort(cla_files.begin(), cla_files.end());
  std::map<std::string, std::pair<std::string, std::string>> labelled;  // model -> (class path, cla file)
  for (const std::filesystem::path& cla : cla_files) {
    const Classification classification = read_cla(cla);
    for (const auto& [id, class_path] : model_class_paths(classification)) {
      std::string name = "m" + id;
      if (!models.count(name)) name = id;
      if (!models.count(name)) {
        throw Error(cla.string(), "model " + id,
                    "no mesh file m" + id + ".* or " + id + ".* under " + root.string());
      }
      const auto [found, fresh] = labelled.emplace(name, std::pair{class_path, cla.string()});
      if (!fresh && found->second.first != class_path) {
        throw Error(cla.string(), "model " + id,
                    "class '" + class_path + "' differs from '" + found->second.first + "' in " +
                        found->second.second);
      }
    }
  }
  std::vector<ModelFile> result;
  result.reserve(models.size());
  for (auto& [name, m] : models) {
    if (const auto l = labelled.find(name); l != labelled.end()) {
      m.tags = detail::tags_of_class_path(l->second.first);
    }
    result.push_back(std::move(m));
  }
  return result;
}

/// What the database records of one model, computed from its file.
struct PreparedModel {
  ModelFile file;
  /// File units -> metres at graspable size (`graspable_size.hpp`).
  double rescale = 1.0;
  /// Approximate radius of the graspable-size (scale 1) mesh, m.
  double approximate_radius = 0.0;
  /// Centre of mass of the graspable-size mesh, in its frame (m): where the file's centre of
  /// mass is, since the rescaling is about it.
  Vec3 center_of_mass = Vec3::Zero();
  /// Principal axes of the graspable-size mesh's surface as the columns of a proper rotation
  /// (`geometry/principal_axes.hpp`).
  Mat3 principal_axes = Mat3::Identity();
  /// The order-20 Zernike descriptor (scale invariant); empty unless asked for.
  ZernikeDescriptor descriptor;
  /// The requested scales and the approximate radius (m) of the mesh at each.
  std::vector<std::pair<double, double>> scaled_radii;
  /// An FNV-1a digest of the file's bytes, by which a resumed build checks the model is the
  /// one built before.
  std::uint64_t digest = 0;
};

namespace detail {

inline std::uint64_t fnv1a(std::span<const char> bytes,
                           std::uint64_t hash = 0xcbf29ce484222325ULL) noexcept {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace detail

/// Loads `file` and computes its record: the rescale into `range`, the radius, centre and
/// principal axes at graspable size, the descriptor (when `with_descriptor`) and the radius
/// at each of `scales` (each measured on `scaled_model_mesh`, graspable_size.hpp). Throws
/// `Error` naming the file for an unreadable or malformed mesh or one without positive area.
inline PreparedModel prepare_model(const ModelFile& file, std::span<const double> scales,
                                   bool with_descriptor, ZernikeScratch& scratch,
                                   const GraspableRange& range = {}) {
  PreparedModel m;
  m.file = file;
  try {
    const std::vector<char> bytes = read_file_bytes(file.path);
    m.digest = detail::fnv1a(bytes);
    const TriMesh mesh = load_mesh(file.path);
    validate(mesh, file.path.string());
    const MassProperties props = mass_properties(mesh);
    m.rescale = graspable_rescale_factor(props.approximate_radius, range);
    const TriMesh graspable = scaled_model_mesh(mesh, m.rescale, 1.0);
    const MassProperties g = mass_properties(graspable);
    m.approximate_radius = g.approximate_radius;
    m.center_of_mass = g.center_of_mass;
    m.principal_axes = principal_axes(graspable).rotation;
    if (with_descriptor) m.descriptor = zernike_descriptor(graspable, ZernikeOptions{}, scratch);
    for (const double scale : scales) {
      m.scaled_radii.emplace_back(
          scale, scale == 1.0 ? m.approximate_radius
                              : mass_properties(scaled_model_mesh(mesh, m.rescale, scale)).approximate_radius);
    }
  } catch (const Error& e) {
    throw Error(file.path.string(), e.location(), e.reason());
  }
  return m;
}

}  // namespace graspdb
