#pragma once
/// \file
/// `StoreGraspSource`: an `SqliteStore` seen as the database planner's `GraspSource`
/// (`planner/grasp_source.hpp`). The models (labels, descriptor, centre of mass, principal
/// axes, scaled versions by radius) are read once at construction; grasps are queried from
/// the store on each call, a build job's checked against its stored digest. Also where a
/// stored model's geometry lives and how its scaled mesh is rebuilt (`scaled_model_mesh`, the
/// same construction the builder planned on).

#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/dataset/graspable_size.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/planner/grasp_source.hpp"

namespace graspdb {

/// The file of `model`'s mesh: its geometry path if absolute, else relative to the store's
/// `model_root` meta value (the models directory's absolute path at build time), else to the
/// store file's directory when the store has no model root.
inline std::filesystem::path model_geometry_file(const SqliteStore& store,
                                                 const OriginalModelRecord& model) {
  const std::filesystem::path path(model.geometry_path);
  if (path.is_absolute()) return path;
  if (const auto root = store.meta("model_root")) return std::filesystem::path(*root) / path;
  return store.path().parent_path() / path;
}

/// The mesh of the scaled model `scaled_model_id` in the frame its grasps are stored in (m):
/// its original model's file, rescaled to graspable size and scaled (`scaled_model_mesh`).
/// Throws `Error` for an unknown id or an unreadable mesh file (naming it).
inline TriMesh load_scaled_model_mesh(const SqliteStore& store, std::int64_t scaled_model_id) {
  const auto scaled = store.scaled_model(scaled_model_id);
  if (!scaled) {
    throw Error(store.path().string(), "scaled model " + std::to_string(scaled_model_id),
                "no such scaled model");
  }
  const auto model = store.original_model(scaled->original_model_id);
  if (!model) {
    throw Error(store.path().string(), "scaled model " + std::to_string(scaled_model_id),
                "its original model is missing");
  }
  return scaled_model_mesh(load_mesh(model_geometry_file(store, *model)), model->rescale,
                           scaled->scale);
}

/// A `GraspSource` over an open `SqliteStore`, which must outlive it. Models are a snapshot
/// taken at construction (by original model id); `grasps` reads the store each time. Used
/// from one thread at a time, like the store.
class StoreGraspSource {
 public:
  explicit StoreGraspSource(const SqliteStore& store) : store_(&store) {
    for (const OriginalModelRecord& r : store.original_models()) {
      SourceModel m;
      m.id = r.id;
      m.name = r.name;
      m.label = r.label;
      m.descriptor = Eigen::Map<const Eigen::VectorXd>(r.descriptor.data(),
                                                       static_cast<Eigen::Index>(r.descriptor.size()));
      m.center_of_mass = r.center_of_mass;
      m.principal_axes = r.principal_axes;
      for (const ScaledModelRecord& s : store.scaled_models_of(r.id)) {
        m.scales.push_back({s.id, s.scale, s.approximate_radius});
      }
      models_.push_back(std::move(m));
    }
    for (const HandRecord& h : store.hands()) hands_.emplace(h.name, h.id);
  }

  /// The models, by original model id; scaled versions by increasing radius.
  std::span<const SourceModel> models() const noexcept { return models_; }

  /// The grasps of the hand named `hand` on `scaled_model_id`, by grasp id (every source:
  /// EIGENGRASPS, HUMAN, ...); empty for a hand the store does not know. Grasps of a build job
  /// with a stored digest are checked against it (`database/job_digest.hpp`): throws `Error`
  /// naming the job when a stored value changed since its build.
  std::vector<Grasp> grasps(std::int64_t scaled_model_id, const std::string& hand) const {
    std::vector<Grasp> out;
    const auto it = hands_.find(hand);
    if (it == hands_.end()) return out;
    if (const auto job = store_->job(scaled_model_id, it->second)) {
      const auto stored = store_->stored_job_digest(job->id);
      if (stored) {
        const std::string now = store_->computed_job_digest(job->id);
        if (now != *stored) {
          throw Error(store_->path().string(), "build job " + std::to_string(job->id),
                      "its grasps changed since they were stored (digest " + *stored + " then, " +
                          now + " now); graspdb check --db " + store_->path().string() +
                          " names the rows");
        }
      }
    }
    for (GraspRecord& r : store_->grasps(scaled_model_id, it->second)) {
      out.push_back(std::move(r.grasp));
    }
    return out;
  }

  /// The mesh of `scaled_model_id` (see `load_scaled_model_mesh`).
  TriMesh mesh(std::int64_t scaled_model_id) const {
    return load_scaled_model_mesh(*store_, scaled_model_id);
  }

  /// The store read.
  const SqliteStore& store() const noexcept { return *store_; }

 private:
  const SqliteStore* store_;
  std::vector<SourceModel> models_;
  std::map<std::string, std::int64_t, std::less<>> hands_;
};

static_assert(GraspSourceWithGeometry<StoreGraspSource>);

}  // namespace graspdb
