#pragma once
/// \file
/// The sizes of mesh the toolkit computes with. The mass properties sum, over every triangle,
/// products of up to five coordinates (the inertia is a length^5); the radii, the collision
/// queries and the wrench spaces square and cube them. In double precision those stay finite
/// and normal only within a range of magnitudes, and outside it they overflow to infinity or
/// NaN (a mesh 1e70 m across gives an infinite inertia and NaN principal axes, one 1e77 m
/// across a NaN centre) or underflow to zero (a mesh 1e-200 m across has no area). The range
/// below leaves a wide margin on both sides: at 1e30 m a length^5 summed over 2^32 triangles is
/// below 1e165, and at 1e-30 m it is above 1e-150. Meshes are read and written at any finite
/// coordinate (the readers round-trip every double); what computes with one checks it here
/// first, so a result is either finite or refused with the reason.

#include <cmath>
#include <cstdio>
#include <string>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// The largest vertex coordinate magnitude a mesh may have (m).
inline constexpr double largest_mesh_coordinate = 1e30;
/// The smallest size a mesh that is not a single point may have (m): the longest side of its
/// vertices' bounding box.
inline constexpr double smallest_mesh_extent = 1e-30;

namespace detail {

inline std::string metres_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g m", value);
  return text;
}

}  // namespace detail

/// The longest side of the bounding box of `mesh`'s vertices (m); 0 without vertices.
inline double mesh_extent(const TriMesh& mesh) {
  if (mesh.vertices.empty()) return 0.0;
  Vec3 low = mesh.vertices.front();
  Vec3 high = low;
  for (const Vec3& v : mesh.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  return (high - low).maxCoeff();
}

/// Throws `Error(input, location, ...)` unless `extent`, a mesh's `mesh_extent`, is 0 (a single
/// point, which has no area to lose) or at least `smallest_mesh_extent`.
inline void check_mesh_extent(double extent, const std::string& input,
                              const std::string& location = "") {
  if (extent > 0.0 && extent < smallest_mesh_extent) {
    throw Error(input, location,
                "size " + detail::metres_text(extent) + " is below the smallest supported, " +
                    detail::metres_text(smallest_mesh_extent) +
                    ": its areas and moments (down to length^5) would underflow");
  }
}

/// Throws `Error` naming `input` unless every vertex coordinate of `mesh` is finite and at most
/// `largest_mesh_coordinate` in magnitude (location: the first vertex that is not), and its
/// extent passes `check_mesh_extent`.
inline void check_mesh_magnitude(const TriMesh& mesh, const std::string& input) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    if (!v.allFinite()) {
      throw Error(input, "vertex " + std::to_string(i), "coordinate is NaN or infinite");
    }
    const double largest = v.cwiseAbs().maxCoeff();
    if (largest > largest_mesh_coordinate) {
      throw Error(input, "vertex " + std::to_string(i),
                  "coordinate " + detail::metres_text(largest) +
                      " is beyond the largest supported magnitude, " +
                      detail::metres_text(largest_mesh_coordinate) +
                      ": the mass properties (up to length^5) would overflow");
    }
  }
  check_mesh_extent(mesh_extent(mesh), input);
}

}  // namespace graspdb
