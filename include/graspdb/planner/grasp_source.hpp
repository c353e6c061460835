#pragma once
/// \file
/// `GraspSource`: what the database-backed planner needs from a grasp database, as a concept,
/// so the planner layer never includes a store. A source offers its
/// models as neighbour candidates (`SourceModel`: label, shape descriptor, principal frame,
/// scaled versions) and, for a scaled model and a hand, the grasps stored for it. The SQLite
/// store models it (`database/store_grasp_source.hpp`); so does `InMemoryGraspSource`, for
/// tests and for users who keep grasps in their own containers.

#include <concepts>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/dataset/label.hpp"
#include "graspdb/geometry/trimesh.hpp"
#include "graspdb/planner/grasp.hpp"
#include "graspdb/shape/zernike.hpp"

namespace graspdb {

/// One scaled version of a source model (a CGDB `scaled_model` row).
struct SourceScale {
  /// The id under which the source keeps this version's grasps.
  std::int64_t scaled_model_id = 0;
  /// The scale relative to the model's graspable size (0.75, 1.0, 1.25, 1.5).
  double scale = 1.0;
  /// Approximate radius of this version (m): mean + 2 sd of the surface-to-centre distance.
  double approximate_radius = 0.0;
};

/// One model a source offers as a neighbour (a CGDB `original_model` row and what the planner
/// derives from its geometry). The scaled versions are scaled about the centre of mass, so the
/// centre and the principal axes are the same for every version; all in the frame in which
/// that model's grasps are stored (m).
struct SourceModel {
  /// The id the neighbour policies report and exclude by (`original_model_id`).
  std::int64_t id = 0;
  /// A human-readable name (the PSB model number in the CGDB, `m<id>` here).
  std::string name;
  /// The model's label, finest class first (`{"mug", "container"}`); empty when unlabelled.
  Label label;
  /// The 3D Zernike descriptor (`shape/zernike.hpp`); empty when not computed.
  ZernikeDescriptor descriptor;
  /// Centre of mass of the solid (m).
  Vec3 center_of_mass = Vec3::Zero();
  /// Principal axes as the columns of a proper rotation (`geometry/principal_axes.hpp`).
  Mat3 principal_axes = Mat3::Identity();
  /// The scaled versions, by increasing approximate radius.
  std::vector<SourceScale> scales;
};

/// A grasp database as the database planner reads it: `models()` lists the neighbour
/// candidates, `grasps(scaled_model_id, hand)` the grasps stored for one scaled model and one
/// hand registry name (pre-grasps first of all: Algorithm 1 starts from them). Both are const
/// and are called from the planner's calling thread only.
template <class Source>
concept GraspSource = requires(const Source& source, std::int64_t scaled_model_id,
                               const std::string& hand) {
  { source.models() } -> std::convertible_to<std::span<const SourceModel>>;
  { source.grasps(scaled_model_id, hand) } -> std::convertible_to<std::vector<Grasp>>;
};

/// A `GraspSource` that can also give the geometry of a scaled model, in the frame its grasps
/// are stored in (m): what the database planner's ICP alignment refines against. `mesh` may
/// throw `Error` when the geometry is unavailable (a missing file, a model added without one).
template <class Source>
concept GraspSourceWithGeometry = GraspSource<Source> && requires(const Source& source,
                                                                  std::int64_t scaled_model_id) {
  { source.mesh(scaled_model_id) } -> std::convertible_to<TriMesh>;
};

/// A `GraspSource` over plain containers: models and the grasps added for them.
class InMemoryGraspSource {
 public:
  /// Adds a model; its scaled versions' ids must be unique across the source.
  void add_model(SourceModel model) {
    for (const SourceScale& s : model.scales) {
      if (!scaled_ids_.emplace(s.scaled_model_id, model.id).second) {
        throw Error("InMemoryGraspSource", "scaled model " + std::to_string(s.scaled_model_id),
                    "added twice");
      }
    }
    models_.push_back(std::move(model));
  }

  /// Adds a grasp of `grasp.hand` on the scaled model `scaled_model_id`, which must belong to
  /// a model added before.
  void add_grasp(std::int64_t scaled_model_id, Grasp grasp) {
    if (!scaled_ids_.count(scaled_model_id)) {
      throw Error("InMemoryGraspSource", "scaled model " + std::to_string(scaled_model_id),
                  "not a scaled version of any model added");
    }
    grasps_[{scaled_model_id, grasp.hand}].push_back(std::move(grasp));
  }

  /// Gives the scaled model `scaled_model_id` (added before) its mesh, for `mesh()`.
  void add_mesh(std::int64_t scaled_model_id, TriMesh mesh) {
    if (!scaled_ids_.count(scaled_model_id)) {
      throw Error("InMemoryGraspSource", "scaled model " + std::to_string(scaled_model_id),
                  "not a scaled version of any model added");
    }
    meshes_[scaled_model_id] = std::move(mesh);
  }

  std::span<const SourceModel> models() const noexcept { return models_; }

  std::vector<Grasp> grasps(std::int64_t scaled_model_id, const std::string& hand) const {
    const auto it = grasps_.find({scaled_model_id, hand});
    return it == grasps_.end() ? std::vector<Grasp>{} : it->second;
  }

  /// The mesh given by `add_mesh`; throws `Error` when there is none.
  TriMesh mesh(std::int64_t scaled_model_id) const {
    const auto it = meshes_.find(scaled_model_id);
    if (it == meshes_.end()) {
      throw Error("InMemoryGraspSource", "scaled model " + std::to_string(scaled_model_id), "has no mesh");
    }
    return it->second;
  }

 private:
  std::vector<SourceModel> models_;
  std::map<std::int64_t, std::int64_t> scaled_ids_;
  std::map<std::pair<std::int64_t, std::string>, std::vector<Grasp>> grasps_;
  std::map<std::int64_t, TriMesh> meshes_;
};

static_assert(GraspSource<InMemoryGraspSource>);
static_assert(GraspSourceWithGeometry<InMemoryGraspSource>);

}  // namespace graspdb
