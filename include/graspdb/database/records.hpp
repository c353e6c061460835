#pragma once
/// \file
/// The grasp database's rows as plain records, one struct per table of the Columbia Grasp
/// Database (CGDB) schema (GraspIt!'s `src/DBase/DBPlanner/sql_database_manager.cpp`), plus
/// graspdb's own build jobs. Records are what the stores read and write; they hold no
/// behaviour. Everything is SI: metres and radians (the CGDB text format converts to
/// millimetres in its reader and writer only).
///
/// Ids are the tables' primary keys. A record inserted with `id == 0` gets a new id from the
/// store; a record with a positive id keeps it (the text importer and merge rely on that).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "graspdb/core/types.hpp"
#include "graspdb/dataset/label.hpp"
#include "graspdb/planner/grasp.hpp"

namespace graspdb {

/// A model as found in the models directory (a CGDB `original_model` row), with what graspdb
/// derives from its graspable-size mesh (the file mesh scaled by `rescale` about its centre
/// of mass, `scaled_model_mesh(file_mesh, rescale, 1.0)`).
struct OriginalModelRecord {
  std::int64_t id = 0;
  /// Unique name (the PSB model number in the CGDB, `m<id>` for the generated set).
  std::string name;
  /// The mesh file, relative to the store's `model_root` meta value unless absolute.
  std::string geometry_path;
  /// The model's label, finest class first (`{"mug", "household"}`; the CGDB's
  /// `original_model_tags`); empty when unlabelled.
  Label label;
  /// File units -> metres at graspable size (`original_model_grasping_rescale`).
  double rescale = 1.0;
  /// Approximate radius of the graspable-size (scale 1.0) mesh, m.
  double approximate_radius = 0.0;
  /// Centre of mass of the graspable-size mesh, in its frame, m (graspdb column).
  Vec3 center_of_mass = Vec3::Zero();
  /// Principal axes of the graspable-size mesh as columns of a rotation (graspdb column).
  Mat3 principal_axes = Mat3::Identity();
  /// The 3D Zernike descriptor (`shape/zernike.hpp`); empty when not computed.
  std::vector<double> descriptor;

  friend bool operator==(const OriginalModelRecord&, const OriginalModelRecord&) = default;
};

/// One scaled version of an original model (a CGDB `scaled_model` row).
struct ScaledModelRecord {
  std::int64_t id = 0;
  std::int64_t original_model_id = 0;
  /// Unique name (the CGDB's `psb_<scale>_<model>` style).
  std::string name;
  /// Scale relative to the graspable size (0.75, 1.0, 1.25, 1.5).
  double scale = 1.0;
  /// Approximate radius of this version, m (graspdb column).
  double approximate_radius = 0.0;

  friend bool operator==(const ScaledModelRecord&, const ScaledModelRecord&) = default;
};

/// A hand (a CGDB `hand` row); `name` is the hand registry's name (`barrett-rubber`, ...).
struct HandRecord {
  std::int64_t id = 0;
  std::string name;

  friend bool operator==(const HandRecord&, const HandRecord&) = default;
};

/// The hand a hand's grasps were planned with (a graspdb `hand_digest` row, schema version 3):
/// its `hand_digest_text` (16 hex digits, `hand/hand_digest.hpp`) and its number of DOFs.
struct HandDigestRecord {
  std::int64_t hand_id = 0;
  std::string digest;
  int dofs = 0;

  friend bool operator==(const HandDigestRecord&, const HandDigestRecord&) = default;
};

/// Where grasps came from (a CGDB `grasp_source` row): EIGENGRASPS, HUMAN, HUMAN_REFINED.
struct GraspSourceRecord {
  std::int64_t id = 0;
  std::string name;
  std::string description;

  friend bool operator==(const GraspSourceRecord&, const GraspSourceRecord&) = default;
};

/// One stored grasp (a CGDB `grasp` row). `grasp.hand` names the hand of `hand_id`; the store
/// fills it on reading and refuses a different name on writing (an empty name is accepted).
struct GraspRecord {
  std::int64_t id = 0;
  std::int64_t scaled_model_id = 0;
  std::int64_t hand_id = 0;
  std::int64_t grasp_source_id = 0;
  /// Poses, DOFs and contacts in the scaled model's frame, m and rad.
  Grasp grasp;
};

/// A shape distance (a CGDB `distance_function` row): ZERNIKE, RANDOM, PSB.
struct DistanceFunctionRecord {
  std::int64_t id = 0;
  std::string name;
  std::string description;

  friend bool operator==(const DistanceFunctionRecord&, const DistanceFunctionRecord&) = default;
};

/// One stored neighbour of an original model under a distance function (a CGDB `neighbor`
/// row); a larger distance is less similar.
struct NeighbourRecord {
  std::int64_t id = 0;
  std::int64_t original_model_id = 0;
  std::int64_t neighbour_original_model_id = 0;
  std::int64_t distance_function_id = 0;
  double distance = 0.0;

  friend bool operator==(const NeighbourRecord&, const NeighbourRecord&) = default;
};

/// An alignment method (a CGDB `alignment_method` row): PCA, ICP, ...
struct AlignmentMethodRecord {
  std::int64_t id = 0;
  std::string name;

  friend bool operator==(const AlignmentMethodRecord&, const AlignmentMethodRecord&) = default;
};

/// A stored alignment of one original model onto another (a CGDB `alignment` row): the pose
/// that maps `original_model_id`'s frame into `alignment_original_model_id`'s (the CGDB keeps
/// the rotation only and co-locates the centres of mass; graspdb keeps the whole pose, m).
struct AlignmentRecord {
  std::int64_t id = 0;
  std::int64_t original_model_id = 0;
  std::int64_t alignment_original_model_id = 0;
  std::int64_t alignment_method_id = 0;
  Pose alignment = Pose::Identity();
};

/// A build job's state: pending until its grasps are committed.
enum class JobStatus { pending, done };

/// One unit of a batch build (graspdb's `build_job` table): plan grasps of one hand on one
/// scaled model. Unique per (scaled model, hand).
struct BuildJobRecord {
  std::int64_t id = 0;
  std::int64_t scaled_model_id = 0;
  std::int64_t hand_id = 0;
  JobStatus status = JobStatus::pending;
  /// The planner seed of this job.
  std::uint64_t seed = 0;
  /// Wall time the job took, s (0 while pending).
  double seconds = 0.0;
  /// Grasps stored by the job (0 while pending).
  std::int64_t grasps = 0;
  /// Planner energy evaluations the job used (0 while pending).
  std::int64_t evaluations = 0;

  friend bool operator==(const BuildJobRecord&, const BuildJobRecord&) = default;
};

/// Exact equality of two poses' matrices (the store keeps them bit-exactly).
inline bool same_pose(const Pose& a, const Pose& b) noexcept {
  return a.matrix() == b.matrix();
}

/// Exact equality of two contacts, every field.
inline bool same_contact(const Contact& a, const Contact& b) noexcept {
  return a.point == b.point && a.normal == b.normal && a.mu == b.mu && a.link == b.link &&
         a.frame == b.frame;
}

/// Exact equality of two grasps, every field (hand name, poses, DOFs, contacts, qualities).
inline bool same_grasp(const Grasp& a, const Grasp& b) noexcept {
  if (a.contacts.size() != b.contacts.size()) return false;
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    if (!same_contact(a.contacts[i], b.contacts[i])) return false;
  }
  return a.hand == b.hand && same_pose(a.pregrasp_pose, b.pregrasp_pose) &&
         a.pregrasp_dofs == b.pregrasp_dofs && a.pregrasp_eigen == b.pregrasp_eigen &&
         same_pose(a.grasp_pose, b.grasp_pose) && a.grasp_dofs == b.grasp_dofs &&
         a.grasp_joints == b.grasp_joints && a.epsilon == b.epsilon && a.volume == b.volume &&
         a.energy == b.energy;
}

inline bool operator==(const GraspRecord& a, const GraspRecord& b) noexcept {
  return a.id == b.id && a.scaled_model_id == b.scaled_model_id && a.hand_id == b.hand_id &&
         a.grasp_source_id == b.grasp_source_id && same_grasp(a.grasp, b.grasp);
}

inline bool operator==(const AlignmentRecord& a, const AlignmentRecord& b) noexcept {
  return a.id == b.id && a.original_model_id == b.original_model_id &&
         a.alignment_original_model_id == b.alignment_original_model_id &&
         a.alignment_method_id == b.alignment_method_id && same_pose(a.alignment, b.alignment);
}

}  // namespace graspdb
