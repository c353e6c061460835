#pragma once
// How the CLI reports a mesh's mass properties, as JSON fields and as a human table; shared
// by `massprops` and `demo` so both print the same keys.

#include <cstdio>

#include "json.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::cli {

/// The `massprops` JSON keys (README.md, "The graspdb CLI"), written into the open object. The
/// principal axes are the rows of `principal_axes`, the eigenvectors of the inertia tensor
/// about the centre of mass, matching `principal_moments` (unit density, m^5).
inline void write_mass_properties(JsonWriter& json, const TriMesh& mesh,
                                  const MassProperties& props) {
  json.field("volume", props.volume)
      .field("area", props.surface_area)
      .field("center_of_mass", props.center_of_mass)
      .field("approximate_radius", props.approximate_radius)
      .field("max_radius", props.max_radius);
  json.key("principal_axes").begin_array();
  for (int axis = 0; axis < 3; ++axis) json.value(props.principal_axes.col(axis));
  json.end_array();
  json.field("principal_moments", props.principal_moments)
      .field("vertices", mesh.vertices.size())
      .field("triangles", mesh.triangles.size())
      .field("watertight", props.watertight)
      .field("mean_radius", props.mean_radius)
      .field("radius_stddev", props.radius_stddev)
      .field("surface_centroid", props.surface_centroid)
      .field("bounding_box_min", props.aabb_min)
      .field("bounding_box_max", props.aabb_max)
      .field("components", props.topology.components)
      .field("boundary_edges", props.topology.boundary_edges);
}

inline void print_mass_properties(const TriMesh& mesh, const MassProperties& props) {
  const auto vec = [](const Vec3& v) {
    static char text[96];
    std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", v.x(), v.y(), v.z());
    return text;
  };
  std::printf("  vertices            %zu\n", mesh.vertices.size());
  std::printf("  triangles           %zu\n", mesh.triangles.size());
  std::printf("  watertight          %s (%zu boundary edges, %zu components)\n",
              props.watertight ? "yes" : "no", props.topology.boundary_edges,
              props.topology.components);
  std::printf("  volume              %.6g\n", props.volume);
  std::printf("  area                %.6g\n", props.surface_area);
  std::printf("  centre of mass      %s%s\n", vec(props.center_of_mass),
              props.has_volume ? "" : " (surface centroid: no enclosed volume)");
  std::printf("  approximate radius  %.6g (mean %.6g + 2 x sd %.6g)\n", props.approximate_radius,
              props.mean_radius, props.radius_stddev);
  std::printf("  max radius          %.6g\n", props.max_radius);
  std::printf("  principal moments   %s\n", vec(props.principal_moments));
  for (int axis = 0; axis < 3; ++axis) {
    std::printf("  principal axis %d    %s\n", axis, vec(props.principal_axes.col(axis)));
  }
}

}  // namespace graspdb::cli
