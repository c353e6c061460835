#pragma once
/// \file
/// PCA alignment of a new model to a database neighbour (Goldfeder et al., ICRA 2009,
/// Algorithm 1: "align alpha and n_i using PCA, co-locate the centres of mass"; the CGDB's
/// `alignment` table holds a rotation only, the translation comes from co-locating the
/// centres of mass). Each model's frame for alignment is its centre of mass and its
/// principal axes (`geometry/principal_axes.hpp`: surface PCA, axis signs by the third-moment
/// rule, so the frame moves rigidly with the model). The alignment maps the neighbour's
/// principal frame onto the model's: a point at principal coordinates u of the neighbour goes
/// to the point at the same principal coordinates of the model.
///
/// The sign rule fails on shapes that are symmetric along an axis (no skew), and even a skewed
/// shape may be skewed the other way than its neighbour. `pca_alignment_candidates` therefore
/// also offers the three other proper alignments (two axes flipped, determinant +1), which the
/// database planner may try in turn.

#include <array>
#include <cmath>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/principal_axes.hpp"

namespace graspdb {

/// A model's frame as alignment sees it (model frame, m).
struct AlignmentFrame {
  /// Centre of mass (the point the centres are co-located at).
  Vec3 center = Vec3::Zero();
  /// Principal axes as the columns of a proper rotation.
  Mat3 axes = Mat3::Identity();
};

/// The alignment frame of a prepared object: its centre of mass (`Object::center`) and the
/// principal axes of its surface.
inline AlignmentFrame alignment_frame(const Object& object) {
  return {object.center(), principal_axes(object.mesh()).rotation};
}

namespace detail {

inline void check_alignment_frame(const AlignmentFrame& f, const char* which) {
  if (!f.center.allFinite() || !f.axes.allFinite()) {
    throw Error(which, "alignment frame", "centre or axes are NaN or infinite");
  }
  const double orthogonality = (f.axes.transpose() * f.axes - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-6 || f.axes.determinant() < 0.0) {
    throw Error(which, "alignment frame", "axes are not a proper rotation (orthonormal, determinant +1)");
  }
}

}  // namespace detail

/// The four proper sign patterns of the principal axes, the identity first: (+,+,+),
/// (-,-,+), (-,+,-), (+,-,-). Flipping two axes keeps the determinant +1.
inline constexpr std::array<std::array<double, 3>, 4> principal_axis_flips{{
    {1.0, 1.0, 1.0}, {-1.0, -1.0, 1.0}, {-1.0, 1.0, -1.0}, {1.0, -1.0, -1.0}}};

/// The rigid transform from the neighbour's frame to the model's frame (`T * p_neighbour =
/// p_model`) that maps the neighbour's principal frame onto the model's with the model's axes
/// flipped by `principal_axis_flips[candidate]` (0: the frames as given). Its linear part is
/// `A_model D A_neighbour^T`, and it maps the neighbour's centre of mass onto the model's.
/// Throws `Error` for a frame that is not finite or not a proper rotation, or a candidate
/// outside 0..3.
inline Pose pca_alignment(const AlignmentFrame& model, const AlignmentFrame& neighbour,
                          int candidate = 0) {
  detail::check_alignment_frame(model, "model");
  detail::check_alignment_frame(neighbour, "neighbour");
  if (candidate < 0 || candidate > 3) {
    throw Error("pca_alignment", "candidate", "must be 0..3, got " + std::to_string(candidate));
  }
  const auto& flip = principal_axis_flips[static_cast<std::size_t>(candidate)];
  const Mat3 flipped = model.axes * Vec3(flip[0], flip[1], flip[2]).asDiagonal();
  Pose t = Pose::Identity();
  t.linear() = flipped * neighbour.axes.transpose();
  t.translation() = model.center - t.linear() * neighbour.center;
  return t;
}

/// The four proper PCA alignments (`pca_alignment` with candidates 0..3).
inline std::array<Pose, 4> pca_alignment_candidates(const AlignmentFrame& model,
                                                    const AlignmentFrame& neighbour) {
  return {pca_alignment(model, neighbour, 0), pca_alignment(model, neighbour, 1),
          pca_alignment(model, neighbour, 2), pca_alignment(model, neighbour, 3)};
}

}  // namespace graspdb
