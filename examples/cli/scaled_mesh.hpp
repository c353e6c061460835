#pragma once
// How the subcommands that read one mesh with `--scale S` load it (`massprops`, `grasp`,
// `eigengrasp`): read the file, scale it by S about its centre of mass, and check that the
// scaled mesh's magnitudes are ones the toolkit computes with (geometry/mesh_magnitude.hpp).
// Every error names the file, and an error of the scaled mesh also names the scale, so that
// "--scale 1e80" is refused as an overflow at that scale, not as a fault of the file.

#include <cstdio>
#include <string>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/mesh_magnitude.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::cli {

/// "at --scale S" (empty at scale 1): where in the input a scaled mesh's error lies.
inline std::string at_scale(double scale) {
  if (scale == 1.0) return {};
  char text[48];
  std::snprintf(text, sizeof text, "at --scale %g", scale);
  return text;
}

/// `e` as an error of the file `path`, at `where` (before `e`'s own location).
inline Error error_of(const std::string& path, const std::string& where, const Error& e) {
  std::string location = e.location();
  if (!where.empty()) location = location.empty() ? where : location + " " + where;
  return Error(path, location, e.reason());
}

/// `mass_properties(mesh)` of the mesh read from `path` at `scale`, its errors naming both.
inline MassProperties mass_properties_of(const TriMesh& mesh, const std::string& path,
                                         double scale) {
  try {
    return mass_properties(mesh);
  } catch (const Error& e) {
    throw error_of(path, at_scale(scale), e);
  }
}

/// The mesh file at `path` scaled by `scale` about its centre of mass (unchanged at 1), with
/// coordinates within the supported magnitudes. Throws `Error` naming `path` (and the scale,
/// for a fault of the scaled mesh).
inline TriMesh load_scaled_mesh(const std::string& path, double scale) {
  TriMesh mesh = load_mesh(path);
  if (scale != 1.0) {
    // Judged before scaling: a scale below the rounding of the centre collapses every vertex
    // onto it, and the scaled mesh would look like a single point.
    check_mesh_extent(scale * mesh_extent(mesh), path, at_scale(scale));
    mesh = scaled_about(mesh, scale, mass_properties_of(mesh, path, 1.0).center_of_mass);
  }
  try {
    check_mesh_magnitude(mesh, path);
  } catch (const Error& e) {
    throw error_of(path, at_scale(scale), e);
  }
  return mesh;
}

}  // namespace graspdb::cli
