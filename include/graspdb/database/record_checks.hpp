#pragma once
/// \file
/// The rules a row must meet to be stored, one function per record (`record_problem`), each
/// returning the first broken rule as the column it concerns and why, or nothing. The CGDB
/// text import applies them to every row before it writes anything; they hold for whatever
/// the builder writes. The rule set:
///
/// - Text (names, descriptions, paths, tags, meta keys and values) is printable UTF-8: well
///   formed, no control characters (no NUL, tab or line break). Names, paths, tags and meta
///   keys are non-empty; tags also hold no commas, braces, quotes or whitespace.
/// - Every number is finite (no NaN, no infinity), and within its domain: a model's rescale
///   and every approximate radius and scale > 0; job seconds, grasp and evaluation counts,
///   grasp volumes, friction coefficients and neighbour distances >= 0; contact links >= -1.
/// - Rotations (principal axes, pose rotations, contact frames) are proper: orthonormal to
///   `rotation_tolerance` with determinant > 0. Contact normals have unit length to
///   `rotation_tolerance` and are their frame's third column to the same tolerance.
/// - A grasp's pre-grasp and grasp have as many DOF values as each other.
/// - A pending job has no results: 0 seconds, 0 grasps, 0 evaluations.
/// - A model is not its own neighbour.
///
/// What concerns several rows (references resolve, unique names and keys, a done job holds
/// exactly its count of grasps and a pending one none, equal array lengths per hand) is the
/// importer's, which knows every row (`database/cgdb_text.hpp`).

#include <cmath>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "graspdb/core/number_text.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/database/detail/field_text.hpp"
#include "graspdb/database/records.hpp"

namespace graspdb {

/// A broken rule: the column (the store's and the CGDB text's column name), why, and for a
/// number out of its domain the number as the record holds it (SI units).
struct RecordProblem {
  std::string column;
  std::string reason;
  std::string value;

  /// "reason, not value" (or the reason alone).
  std::string text() const { return value.empty() ? reason : reason + ", not " + value; }
};

/// How far a stored rotation may be from orthonormal, and a normal from unit length
/// (largest entry of R^T R - I; |‖n‖ - 1|): far above rounding, far below any real edit.
inline constexpr double rotation_tolerance = 1e-6;

namespace detail {

using Problem = std::optional<RecordProblem>;

inline std::string number_text(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

inline Problem text_rule(const char* column, std::string_view text, bool may_be_empty) {
  if (text.empty() && !may_be_empty) return RecordProblem{column, "is empty", {}};
  const std::string why = printable_utf8_problem(text);
  if (!why.empty()) return RecordProblem{column, quoted_excerpt(text) + " " + why, {}};
  return std::nullopt;
}

inline Problem finite_rule(const char* column, std::span<const double> values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      return RecordProblem{column, (values.size() > 1 ? "value " + std::to_string(i + 1) + " " : std::string()) +
                                       "is not finite (" + number_text(values[i]) + ")", {}};
    }
  }
  return std::nullopt;
}

inline Problem finite_rule(const char* column, double value) {
  return finite_rule(column, std::span<const double>(&value, 1));
}

/// `value` finite and > 0 (`strict`) or >= 0.
inline Problem sign_rule(const char* column, double value, bool strict) {
  if (auto p = finite_rule(column, value)) return p;
  if (strict ? !(value > 0.0) : !(value >= 0.0)) {
    return RecordProblem{column, strict ? "must be > 0" : "must be >= 0", number_text(value)};
  }
  return std::nullopt;
}

inline Problem rotation_rule(const char* column, const Mat3& r, const std::string& what = {}) {
  const std::string prefix = what.empty() ? std::string() : what + ": ";
  if (!r.allFinite()) return RecordProblem{column, prefix + "is not finite", {}};
  const double off = (r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (!(off <= rotation_tolerance) || !(r.determinant() > 0.0)) {
    return RecordProblem{column, prefix + "is not a rotation (orthonormal to " +
                                     number_text(rotation_tolerance) + ", determinant > 0)", {}};
  }
  return std::nullopt;
}

inline Problem pose_rule(const char* column, const Pose& pose) {
  if (!pose.translation().allFinite()) return RecordProblem{column, "translation is not finite", {}};
  return rotation_rule(column, pose.linear());
}

inline Problem first(std::initializer_list<Problem> problems) {
  for (const Problem& p : problems) {
    if (p) return p;
  }
  return std::nullopt;
}

inline Problem tag_rule(const std::string& tag) {
  if (auto p = text_rule("original_model_tags", tag, false)) return p;
  if (tag.find_first_of(",{}\" ") != std::string::npos) {
    return RecordProblem{"original_model_tags", "tag " + quoted_excerpt(tag) +
                                                    " holds a comma, brace, quote or space", {}};
  }
  return std::nullopt;
}

}  // namespace detail

/// The first rule (see the file comment) an original model breaks.
inline std::optional<RecordProblem> record_problem(const OriginalModelRecord& r) {
  using namespace detail;
  if (auto p = first({text_rule("original_model_name", r.name, false),
                      text_rule("original_model_geometry_path", r.geometry_path, false)})) {
    return p;
  }
  for (const std::string& tag : r.label) {
    if (auto p = tag_rule(tag)) return p;
  }
  return first({sign_rule("original_model_grasping_rescale", r.rescale, true),
                sign_rule("original_model_approximate_radius", r.approximate_radius, true),
                finite_rule("original_model_center_of_mass",
                            std::span<const double>(r.center_of_mass.data(), 3)),
                rotation_rule("original_model_principal_axes", r.principal_axes),
                finite_rule("original_model_descriptor", r.descriptor)});
}

/// The first rule a scaled model breaks.
inline std::optional<RecordProblem> record_problem(const ScaledModelRecord& r) {
  using namespace detail;
  return first({text_rule("scaled_model_name", r.name, false),
                sign_rule("scaled_model_scale", r.scale, true),
                sign_rule("scaled_model_approximate_radius", r.approximate_radius, true)});
}

/// The first rule a hand row breaks.
inline std::optional<RecordProblem> record_problem(const HandRecord& r) {
  return detail::text_rule("hand_name", r.name, false);
}

/// The first rule a grasp source breaks.
inline std::optional<RecordProblem> record_problem(const GraspSourceRecord& r) {
  using namespace detail;
  return first({text_rule("grasp_source_name", r.name, false),
                text_rule("grasp_source_description", r.description, true)});
}

/// The first rule a distance function breaks.
inline std::optional<RecordProblem> record_problem(const DistanceFunctionRecord& r) {
  using namespace detail;
  return first({text_rule("distance_function_name", r.name, false),
                text_rule("distance_function_description", r.description, true)});
}

/// The first rule an alignment method breaks.
inline std::optional<RecordProblem> record_problem(const AlignmentMethodRecord& r) {
  return detail::text_rule("alignment_method_name", r.name, false);
}

/// The first rule a build job breaks.
inline std::optional<RecordProblem> record_problem(const BuildJobRecord& r) {
  using namespace detail;
  if (auto p = first({sign_rule("build_job_seconds", r.seconds, false),
                      sign_rule("build_job_grasps", static_cast<double>(r.grasps), false),
                      sign_rule("build_job_evaluations", static_cast<double>(r.evaluations), false)})) {
    return p;
  }
  if (r.status == JobStatus::pending && (r.seconds != 0.0 || r.grasps != 0 || r.evaluations != 0)) {
    return RecordProblem{"build_job_status",
                         "a pending job has 0 seconds, 0 grasps and 0 evaluations", {}};
  }
  return std::nullopt;
}

/// The first rule a grasp breaks (its ids are the importer's).
inline std::optional<RecordProblem> record_problem(const GraspRecord& r) {
  using namespace detail;
  const Grasp& g = r.grasp;
  if (auto p = first({finite_rule("grasp_pregrasp_joints", g.pregrasp_dofs),
                      pose_rule("grasp_pregrasp_transform", g.pregrasp_pose),
                      finite_rule("grasp_grasp_joints", g.grasp_dofs),
                      pose_rule("grasp_grasp_transform", g.grasp_pose),
                      finite_rule("grasp_epsilon_quality", g.epsilon),
                      sign_rule("grasp_volume_quality", g.volume, false),
                      finite_rule("grasp_energy", g.energy),
                      finite_rule("grasp_pregrasp_eigen", g.pregrasp_eigen),
                      finite_rule("grasp_grasp_joint_angles", g.grasp_joints)})) {
    return p;
  }
  if (g.pregrasp_dofs.size() != g.grasp_dofs.size()) {
    return RecordProblem{"grasp_grasp_joints",
                         std::to_string(g.grasp_dofs.size()) + " DOF values, the pre-grasp has " +
                             std::to_string(g.pregrasp_dofs.size()), {}};
  }
  for (std::size_t i = 0; i < g.contacts.size(); ++i) {
    const Contact& c = g.contacts[i];
    const std::string which = "contact " + std::to_string(i + 1);
    if (!c.point.allFinite()) return RecordProblem{"grasp_contacts", which + ": point is not finite", {}};
    if (!c.normal.allFinite() || !(std::abs(c.normal.norm() - 1.0) <= rotation_tolerance)) {
      return RecordProblem{"grasp_contact_normals", which + ": normal is not a unit vector", {}};
    }
    if (!std::isfinite(c.mu) || !(c.mu >= 0.0)) {
      return RecordProblem{"grasp_contact_mu", which + ": friction must be finite and >= 0",
                           number_text(c.mu)};
    }
    if (c.link < -1) return RecordProblem{"grasp_contact_links", which + ": link below -1", {}};
    if (auto p = rotation_rule("grasp_contact_frames", c.frame, which)) return p;
    if (!((c.frame.col(2) - c.normal).cwiseAbs().maxCoeff() <= rotation_tolerance)) {
      return RecordProblem{"grasp_contact_frames", which + ": the frame's third column is not the normal", {}};
    }
  }
  return std::nullopt;
}

/// The first rule a neighbour row breaks.
inline std::optional<RecordProblem> record_problem(const NeighbourRecord& r) {
  if (r.original_model_id == r.neighbour_original_model_id) {
    return RecordProblem{"neighbor_original_model_id", "a model is not its own neighbour", {}};
  }
  return detail::sign_rule("neighbor_distance", r.distance, false);
}

/// The first rule an alignment breaks.
inline std::optional<RecordProblem> record_problem(const AlignmentRecord& r) {
  return detail::pose_rule("alignment", r.alignment);
}

/// The first rule a meta entry breaks.
inline std::optional<RecordProblem> meta_problem(std::string_view key, std::string_view value) {
  using namespace detail;
  return first({text_rule("graspdb_meta_key", key, false), text_rule("graspdb_meta_value", value, true)});
}

}  // namespace graspdb
