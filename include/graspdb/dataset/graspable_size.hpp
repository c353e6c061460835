#pragma once
/// \file
/// Graspable size and the database's scales (Goldfeder et al., ICRA 2009, section III-A).
/// The paper rescales models outside the range of a human-sized hand "as toys", records the
/// factor, and clones every model at 0.75, 1.0, 1.25 and 1.5 of that size
/// (`scaled_model_mesh`), with each clone's approximate radius (mean + 2 standard deviations
/// of the surface's distance to the centre of mass, `MassProperties::approximate_radius`), by
/// which the database planner picks neighbours of a similar size.
///
/// graspdb's graspable range is an approximate radius of 3 to 8 cm at scale 1.0: the Barrett
/// hand (palm about 9 cm wide, fingers about 12 cm long when straight) and a human hand close
/// around such an object, a sphere of 6 to 16 cm diameter or a 10 to 30 cm long handle. A
/// model already inside the range keeps its size (factor 1); one outside is scaled to the
/// nearer end of it, so the set keeps its natural spread of sizes.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// The approximate radii (m) a model may have at scale 1.0.
struct GraspableRange {
  double min_radius = 0.03;
  double max_radius = 0.08;
};

/// The paper's four scales of every model, relative to its graspable size.
inline constexpr std::array<double, 4> database_scales{0.75, 1.0, 1.25, 1.5};

/// The factor that brings a model of approximate radius `radius` (m) into `range`: 1 inside
/// it, min_radius / radius below, max_radius / radius above. Throws `Error` unless the radius
/// is positive and finite and 0 < min_radius <= max_radius.
inline double graspable_rescale_factor(double radius, const GraspableRange& range = {}) {
  if (!(std::isfinite(range.min_radius) && std::isfinite(range.max_radius) &&
        range.min_radius > 0.0 && range.min_radius <= range.max_radius)) {
    throw Error("graspable range", "", "needs 0 < min_radius <= max_radius");
  }
  if (!(std::isfinite(radius) && radius > 0.0)) {
    throw Error("approximate radius", "", "must be positive and finite, got " + std::to_string(radius));
  }
  return std::clamp(radius, range.min_radius, range.max_radius) / radius;
}

/// The mesh of a database model at `scale`: the file mesh scaled by `rescale` (the model's
/// graspable-size factor, `original_model_grasping_rescale`) about its centre of mass, then
/// by `scale` about the centre of mass of that graspable-size mesh (scale 1 is applied too).
/// The one construction of a model at a size: the builder plans on it and the database
/// planner loads it, so stored grasps and the planner's mesh agree bit for bit. Throws as
/// `scaled_about` and `mass_properties` (a scale or rescale that is not positive and finite).
inline TriMesh scaled_model_mesh(const TriMesh& file_mesh, double rescale, double scale) {
  TriMesh graspable =
      rescale == 1.0 ? file_mesh
                     : scaled_about(file_mesh, rescale, mass_properties(file_mesh).center_of_mass);
  return scaled_about(graspable, scale, mass_properties(graspable).center_of_mass);
}

}  // namespace graspdb
