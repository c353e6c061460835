#pragma once
/// \file
/// Volume, centre of mass, inertia, surface area and the radii the grasp database stores for
/// every model (Goldfeder et al., "The Columbia Grasp Database", ICRA 2009: the approximate
/// radius, mean + 2 standard deviations of the surface's distance to the centre, sizes the
/// models and scales the planners' search).
///
/// Solid quantities come from exact polynomial integrals over the tetrahedra each triangle
/// spans with a reference point (divergence theorem), so they are exact for the polyhedron;
/// they need a watertight mesh. Surface quantities are integrals over the triangles weighted by
/// area, never averages over vertices, so they do not depend on how finely a flat region is
/// tessellated.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <Eigen/Eigenvalues>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/detail/distance_quadrature.hpp"
#include "graspdb/geometry/detail/simplex_moments.hpp"
#include "graspdb/geometry/mesh_magnitude.hpp"
#include "graspdb/geometry/topology.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// Mass properties of a triangle mesh at unit density (multiply `inertia` and
/// `principal_moments` by the density in kg/m^3 to get kg m^2).
///
/// A solid is assumed only when the mesh is watertight and encloses a volume larger than
/// 1e-12 times the cube of its bounding-box diagonal (`has_volume`). Otherwise `volume` is 0,
/// `inertia` and `principal_moments` are zero, `principal_axes` is the identity and
/// `center_of_mass` is the surface centroid: the best stand-in for a shell or a scan with holes.
struct MassProperties {
  /// Everything `analyze_topology` reports about the mesh.
  MeshTopology topology;
  /// Closed, manifold and consistently oriented (a copy of `topology.watertight`).
  bool watertight = false;
  /// Watertight with a non-negligible enclosed volume: the solid quantities are meaningful.
  bool has_volume = false;
  /// The mesh is wound inward (clockwise seen from outside): its signed volume was negative.
  /// The solid quantities are reported for the solid it bounds, i.e. as if it were flipped.
  bool inverted = false;

  /// Enclosed volume in m^3 (absolute value), 0 without `has_volume`.
  double volume = 0.0;
  /// Centre of the solid in the mesh frame (m); the surface centroid without `has_volume`.
  Vec3 center_of_mass = Vec3::Zero();
  /// Inertia tensor about `center_of_mass`, axes of the mesh frame, per unit density (m^5).
  Mat3 inertia = Mat3::Zero();
  /// Eigenvalues of `inertia`, ascending (m^5 per unit density).
  Vec3 principal_moments = Vec3::Zero();
  /// Eigenvectors of `inertia` as columns, in the order of `principal_moments`, right-handed.
  /// Sign rule: each of the first two columns has its largest-magnitude component positive
  /// (the first such component on a tie); the third is their cross product. Within a repeated
  /// moment (a sphere, a cube, a cylinder's two transverse axes) the axes are arbitrary.
  Mat3 principal_axes = Mat3::Identity();

  /// Total triangle area in m^2.
  double surface_area = 0.0;
  /// Area-weighted centroid of the surface (m), mesh frame.
  Vec3 surface_centroid = Vec3::Zero();
  /// Axis-aligned bounding box of the vertices the triangles use (m), mesh frame.
  Vec3 aabb_min = Vec3::Zero();
  Vec3 aabb_max = Vec3::Zero();

  /// The point the radii below are measured from (m): `center_of_mass` unless the caller gave
  /// an explicit centre.
  Vec3 center = Vec3::Zero();
  /// Largest distance from `center` to the surface (attained at a vertex), m. GraspIt's torque
  /// scale when `center` is the centre of mass.
  double max_radius = 0.0;
  /// Area-weighted mean distance from `center` to the surface, m.
  double mean_radius = 0.0;
  /// Area-weighted standard deviation of that distance, m.
  double radius_stddev = 0.0;
  /// The database's approximate radius, `mean_radius + 2 * radius_stddev`, m.
  double approximate_radius = 0.0;
};

namespace detail {

/// Orients eigenvector columns by the rule documented on `MassProperties::principal_axes` and
/// makes the frame right-handed.
inline Mat3 orient_axes_by_largest_component(Mat3 axes) noexcept {
  for (int k = 0; k < 2; ++k) {
    Eigen::Index largest = 0;
    axes.col(k).cwiseAbs().maxCoeff(&largest);
    if (axes(largest, k) < 0.0) axes.col(k) = -axes.col(k);
  }
  axes.col(2) = axes.col(0).cross(axes.col(1));
  return axes;
}

inline MassProperties compute_mass_properties(const TriMesh& mesh,
                                              const std::optional<Vec3>& explicit_centre,
                                              TopologyScratch& scratch) {
  if (explicit_centre && !explicit_centre->allFinite()) {
    throw Error("centre", "", "coordinate is NaN or infinite");
  }
  if (explicit_centre && explicit_centre->cwiseAbs().maxCoeff() > largest_mesh_coordinate) {
    throw Error("centre", "",
                "coordinate beyond the largest supported magnitude, " +
                    detail::metres_text(largest_mesh_coordinate));
  }
  check_mesh_magnitude(mesh, "mesh");
  MassProperties mp;
  mp.topology = analyze_topology(mesh, scratch);
  mp.watertight = mp.topology.watertight;
  if (mesh.triangles.empty()) throw Error("mesh", "", "has no triangles");

  const auto& referenced = scratch.referenced;
  mp.aabb_min = Vec3::Constant(std::numeric_limits<double>::infinity());
  mp.aabb_max = -mp.aabb_min;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!referenced[v]) continue;
    mp.aabb_min = mp.aabb_min.cwiseMin(mesh.vertices[v]);
    mp.aabb_max = mp.aabb_max.cwiseMax(mesh.vertices[v]);
  }

  // Moments about the box centre: sums of terms of the mesh's own size, not of its offset.
  const Vec3 reference = 0.5 * (mp.aabb_min + mp.aabb_max);
  MomentSums sums;
  for (const Triangle& t : mesh.triangles) {
    sums.add(mesh.vertices[t[0]] - reference, mesh.vertices[t[1]] - reference,
             mesh.vertices[t[2]] - reference);
  }
  const double area = sums.area();
  if (!(area > 0.0)) throw Error("mesh", "", "has no triangle of positive area");
  mp.surface_area = area;
  const Vec3 surface_offset = sums.area_moment() / area;
  mp.surface_centroid = reference + surface_offset;

  const double diagonal = (mp.aabb_max - mp.aabb_min).norm();
  const double signed_volume = sums.volume();
  mp.has_volume = mp.watertight && std::abs(signed_volume) > 1e-12 * diagonal * diagonal * diagonal;
  if (mp.has_volume) {
    mp.inverted = signed_volume < 0.0;
    const double sign = mp.inverted ? -1.0 : 1.0;
    mp.volume = sign * signed_volume;
    const Vec3 offset = sums.volume_moment() / signed_volume;
    mp.center_of_mass = reference + offset;
    // Second moment about the centre of mass by the parallel-axis shift, then
    // I = tr(C) 1 - C for the covariance-like C = integral (x - com)(x - com)^T dV.
    const Mat3 second =
        sign * sums.volume_second_moment() - mp.volume * offset * offset.transpose();
    mp.inertia = second.trace() * Mat3::Identity() - second;
    mp.inertia = 0.5 * (mp.inertia + mp.inertia.transpose()).eval();
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(mp.inertia);
    mp.principal_moments = eigen.eigenvalues();
    mp.principal_axes = orient_axes_by_largest_component(eigen.eigenvectors());
  } else {
    mp.center_of_mass = mp.surface_centroid;
  }

  mp.center = explicit_centre.value_or(mp.center_of_mass);
  double max_sq = 0.0;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (referenced[v]) max_sq = std::max(max_sq, (mesh.vertices[v] - mp.center).squaredNorm());
  }
  mp.max_radius = std::sqrt(max_sq);

  // E[d^2] exactly (integral |x|^2 dA = A/12 (|a|^2 + |b|^2 + |c|^2 + |s|^2) about the centre),
  // E[d] by adaptive quadrature.
  double distance_integral = 0.0;
  double squared_integral = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const Vec3 ya = a - mp.center;
    const Vec3 yb = b - mp.center;
    const Vec3 yc = c - mp.center;
    const double tri_area = 0.5 * (yb - ya).cross(yc - ya).norm();
    squared_integral +=
        tri_area / 12.0 *
        (ya.squaredNorm() + yb.squaredNorm() + yc.squaredNorm() + (ya + yb + yc).squaredNorm());
    distance_integral += integrate_distance(a, b, c, mp.center);
  }
  mp.mean_radius = distance_integral / area;
  // The rule has positive weights and integrates d^2 exactly, so this difference is a
  // quadrature variance and cannot go negative beyond rounding.
  const double variance = std::max(0.0, squared_integral / area - mp.mean_radius * mp.mean_radius);
  mp.radius_stddev = std::sqrt(variance);
  mp.approximate_radius = mp.mean_radius + 2.0 * mp.radius_stddev;
  return mp;
}

}  // namespace detail

/// Mass properties of `mesh`, radii about the centre of mass (the surface centroid when the
/// mesh bounds no solid). Reuses `scratch` so repeated calls do not allocate for topology.
/// Throws `Error` (input "mesh") for a mesh without triangles of positive area, an
/// out-of-range index, or a coordinate that is not finite or outside the supported
/// magnitudes (`check_mesh_magnitude`), so that every value it returns is finite.
inline MassProperties mass_properties(const TriMesh& mesh, TopologyScratch& scratch) {
  return detail::compute_mass_properties(mesh, std::nullopt, scratch);
}

/// As above, with the radii measured from `centre` (mesh frame, m): e.g. the centre a
/// database stored with a model, or the origin of a model that was centred on loading.
inline MassProperties mass_properties(const TriMesh& mesh, const Vec3& centre,
                                      TopologyScratch& scratch) {
  return detail::compute_mass_properties(mesh, centre, scratch);
}

/// `mass_properties` with buffers of its own.
inline MassProperties mass_properties(const TriMesh& mesh) {
  TopologyScratch scratch;
  return mass_properties(mesh, scratch);
}

/// `mass_properties` about an explicit centre, with buffers of its own.
inline MassProperties mass_properties(const TriMesh& mesh, const Vec3& centre) {
  TopologyScratch scratch;
  return mass_properties(mesh, centre, scratch);
}

}  // namespace graspdb
