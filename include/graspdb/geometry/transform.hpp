#pragma once
/// \file
/// Rigid motions and uniform scaling of meshes. The database stores every model at several
/// scales about its centre of mass, and the planners move objects into a hand's frame; both
/// keep the triangle order and vertex order, so per-vertex data stays valid.

#include <cmath>
#include <string>
#include <utility>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// `mesh` with every vertex mapped by `pose` (`pose * v`). Should the linear part be a
/// reflection (determinant < 0, which an `Isometry3d` can hold), every triangle's winding is
/// reversed so that the result stays wound counter-clockwise seen from outside.
inline TriMesh transformed(const TriMesh& mesh, const Pose& pose) {
  TriMesh out;
  out.vertices.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) out.vertices.push_back(pose * v);
  out.triangles = mesh.triangles;
  if (pose.linear().determinant() < 0.0) {
    for (Triangle& t : out.triangles) std::swap(t[1], t[2]);
  }
  return out;
}

/// `mesh` scaled by `factor` about `centre` (m, mesh frame): v -> centre + factor (v - centre).
/// Volumes scale by factor^3, areas by factor^2, lengths and radii by factor. Throws `Error`
/// unless `factor` is positive and finite.
inline TriMesh scaled_about(const TriMesh& mesh, double factor, const Vec3& centre) {
  if (!(std::isfinite(factor) && factor > 0.0)) {
    throw Error("scale factor", "", "must be positive and finite, got " + std::to_string(factor));
  }
  if (!centre.allFinite()) throw Error("centre", "", "coordinate is NaN or infinite");
  TriMesh out;
  out.vertices.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) out.vertices.push_back(centre + factor * (v - centre));
  out.triangles = mesh.triangles;
  return out;
}

/// `mesh` scaled by `factor` about its `mass_properties(...).center_of_mass`, which is the
/// area-weighted surface centroid when the mesh bounds no solid. The centre stays fixed, so the
/// scaled model keeps its place in its frame. Throws as `scaled_about` and `mass_properties`.
inline TriMesh scaled_about_center_of_mass(const TriMesh& mesh, double factor) {
  return scaled_about(mesh, factor, mass_properties(mesh).center_of_mass);
}

}  // namespace graspdb
