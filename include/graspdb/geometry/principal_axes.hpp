#pragma once
/// \file
/// The principal frame of a surface: PCA of the area-weighted distribution of points on the
/// triangles (exact second moments, not a vertex cloud). The database planner aligns a new
/// object with its neighbours in this frame before transferring their grasps, so the frame
/// must move rigidly with the object, including the axis signs.

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/detail/simplex_moments.hpp"
#include "graspdb/geometry/mesh_magnitude.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// A principal frame of a surface.
struct PrincipalFrame {
  /// Area-weighted surface centroid (m), mesh frame.
  Vec3 center = Vec3::Zero();
  /// Columns are the principal axes in the mesh frame, by decreasing variance, right-handed
  /// (column 2 = column 0 x column 1).
  Mat3 rotation = Mat3::Identity();
  /// Variance of the surface along each axis (m^2), decreasing.
  Vec3 variances = Vec3::Zero();
  /// Third central moment of the surface along each axis, per unit area (m^3): after
  /// orientation the first two are positive unless the sign came from the fallback rule.
  Vec3 third_moments = Vec3::Zero();
  /// Whether the sign of axis 0 and of axis 1 came from the third moment (true) or from the
  /// vertex fallback (false, symmetric shapes).
  std::array<bool, 2> skew_oriented{false, false};

  /// The rigid transform from the principal frame to the mesh frame: `pose() * p` maps a point
  /// given in principal coordinates into mesh coordinates.
  Pose pose() const {
    Pose p = Pose::Identity();
    p.linear() = rotation;
    p.translation() = center;
    return p;
  }
};

/// A third moment smaller than this times variance^(3/2) counts as zero.
inline constexpr double principal_skew_tolerance = 1e-6;

/// PCA of the surface of `mesh` about its area-weighted centroid.
///
/// Sign convention: each of the first two axes points the way the surface is skewed, i.e. so
/// that the third central moment of the surface along it is positive; the third axis is their
/// cross product. When that moment is zero up to `principal_skew_tolerance` (a shape symmetric
/// under the reflection through the plane normal to the axis, such as a box or a cylinder), the
/// axis instead points towards the lowest-index vertex of `mesh.vertices` whose offset along
/// it exceeds 1e-6 standard deviations. Both rules follow the mesh under rotation and
/// translation (vertex order is preserved by `transformed`), so the frame rotates with it.
/// When two variances coincide (a sphere, a cube, a cylinder's cross-section) the axes within
/// that plane are not determined by the shape: they are whatever the eigen-solver returns.
///
/// Throws `Error` (input "mesh") for a mesh without triangles of positive area, a non-finite
/// coordinate or one outside the supported magnitudes (`check_mesh_magnitude`), or an
/// out-of-range index.
inline PrincipalFrame principal_axes(const TriMesh& mesh) {
  validate(mesh, "mesh");
  check_mesh_magnitude(mesh, "mesh");
  if (mesh.triangles.empty()) throw Error("mesh", "", "has no triangles");
  const Vec3 reference = mesh.vertices[mesh.triangles.front()[0]];
  detail::MomentSums sums;
  for (const Triangle& t : mesh.triangles) {
    sums.add(mesh.vertices[t[0]] - reference, mesh.vertices[t[1]] - reference,
             mesh.vertices[t[2]] - reference);
  }
  const double area = sums.area();
  if (!(area > 0.0)) throw Error("mesh", "", "has no triangle of positive area");
  const Vec3 offset = sums.area_moment() / area;
  Mat3 covariance = sums.area_second_moment() / area - offset * offset.transpose();
  covariance = 0.5 * (covariance + covariance.transpose()).eval();

  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariance);
  PrincipalFrame frame;
  frame.center = reference + offset;
  for (int k = 0; k < 3; ++k) {
    frame.variances[k] = std::max(0.0, eigen.eigenvalues()[2 - k]);
    frame.rotation.col(k) = eigen.eigenvectors().col(2 - k);
  }

  // Third moments along the axes: integral (u . (x - centre))^3 dA = A/10 h3(u.a, u.b, u.c).
  Vec3 third = Vec3::Zero();
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - frame.center;
    const Vec3 b = mesh.vertices[t[1]] - frame.center;
    const Vec3 c = mesh.vertices[t[2]] - frame.center;
    const double tri_area = 0.5 * (b - a).cross(c - a).norm();
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = frame.rotation.col(k);
      third[k] += tri_area / 10.0 * detail::complete_cubic(u.dot(a), u.dot(b), u.dot(c));
    }
  }
  third /= area;

  for (int k = 0; k < 2; ++k) {
    const double sigma = std::sqrt(frame.variances[k]);
    bool flip = false;
    if (std::abs(third[k]) > principal_skew_tolerance * sigma * sigma * sigma) {
      frame.skew_oriented[k] = true;
      flip = third[k] < 0.0;
    } else {
      const Vec3 u = frame.rotation.col(k);
      for (const Vec3& v : mesh.vertices) {
        const double along = u.dot(v - frame.center);
        if (std::abs(along) > 1e-6 * sigma) {
          flip = along < 0.0;
          break;
        }
      }
    }
    if (flip) {
      frame.rotation.col(k) = -frame.rotation.col(k);
      third[k] = -third[k];
    }
  }
  const Vec3 solver_axis = frame.rotation.col(2);
  frame.rotation.col(2) = frame.rotation.col(0).cross(frame.rotation.col(1));
  if (frame.rotation.col(2).dot(solver_axis) < 0.0) third[2] = -third[2];
  frame.third_moments = third;
  return frame;
}

}  // namespace graspdb
