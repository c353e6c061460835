#pragma once
/// \file
/// Where a URDF `<mesh filename=...>` is on disk: relative to the URDF's folder, a
/// `file://` URL, or a `package://NAME/...` URL under a folder the caller gives for NAME.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "graspdb/core/error.hpp"

namespace graspdb::detail {

/// The file `filename` names, read from a URDF in `urdf_folder`. Throws `Error` naming
/// `source` and `location` for a `package://` URL whose package is not in `packages`.
inline std::filesystem::path resolve_urdf_mesh_path(
    const std::string& filename, const std::filesystem::path& urdf_folder,
    const std::map<std::string, std::filesystem::path>& packages, const std::string& source,
    const std::string& location) {
  const std::string_view name(filename);
  constexpr std::string_view file_scheme = "file://";
  constexpr std::string_view package_scheme = "package://";
  if (name.starts_with(file_scheme)) {
    const std::filesystem::path path(std::string(name.substr(file_scheme.size())));
    return path.is_absolute() ? path : urdf_folder / path;
  }
  if (name.starts_with(package_scheme)) {
    const std::string_view rest = name.substr(package_scheme.size());
    const std::size_t slash = rest.find('/');
    const std::string package(rest.substr(0, slash));
    const auto found = packages.find(package);
    if (found == packages.end()) {
      throw Error(source, location,
                  "mesh '" + filename + "': cannot resolve package '" + package +
                      "' (give its folder in UrdfReadOptions::packages, or use a path relative "
                      "to the URDF)");
    }
    if (slash == std::string_view::npos) return found->second;
    return found->second / std::string(rest.substr(slash + 1));
  }
  const std::filesystem::path path(filename);
  return path.is_absolute() ? path : urdf_folder / path;
}

}  // namespace graspdb::detail
