#pragma once
/// \file
/// What the database records of each model of a models directory
/// (`dataset/model_directory.hpp`), computed from its file before a build writes anything:
/// the rescale to graspable size, approximate radius, centre of mass, principal axes, Zernike
/// descriptor, the radii of its scaled versions and a digest of the file. A malformed model
/// aborts the build before any job runs (the builder prepares every model first): a database
/// never silently lacks a model of its directory.

#include <cstdint>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "graspdb/core/fnv1a.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/dataset/graspable_size.hpp"
#include "graspdb/dataset/model_directory.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/principal_axes.hpp"
#include "graspdb/geometry/trimesh.hpp"
#include "graspdb/shape/zernike.hpp"

namespace graspdb {

/// A prepared model: what the database records of one model file, computed from the file.
struct PreparedModel {
  /// The model file it was computed from.
  ModelFile file;
  /// File units -> metres at graspable size (`dataset/graspable_size.hpp`).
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

/// Loads `file` and computes its record: the rescale into `range`, the radius, centre and
/// principal axes at graspable size, the descriptor (when `with_descriptor`) and the radius
/// at each of `scales` (each measured on `scaled_model_mesh`). Throws `Error` naming the file
/// for an unreadable or malformed mesh or one without positive area.
inline PreparedModel prepare_model(const ModelFile& file, std::span<const double> scales,
                                   bool with_descriptor, ZernikeScratch& scratch,
                                   const GraspableRange& range = {}) {
  PreparedModel m;
  m.file = file;
  try {
    const std::vector<char> bytes = read_file_bytes(file.path);
    m.digest = fnv1a(std::string_view(bytes.data(), bytes.size()));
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
