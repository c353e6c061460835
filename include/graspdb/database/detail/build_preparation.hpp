#pragma once
/// \file
/// The stages of `build_database` before any job runs: the checks that a resumed build is the
/// first run's, the prepared models, and the rows written in one transaction (models,
/// neighbours, meta values, scaled models, hands, jobs).

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "graspdb/core/fnv1a.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/core/parallel.hpp"
#include "graspdb/database/build_jobs.hpp"
#include "graspdb/database/build_options.hpp"
#include "graspdb/database/prepared_model.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/shape/shape_index.hpp"
#include "graspdb/shape/zernike.hpp"

namespace graspdb::detail {

/// The settings a resumed build must share with the first run, as meta key/value pairs.
inline std::vector<std::pair<std::string, std::string>> build_settings(const BuildOptions& o) {
  const auto num = [](double x) { return scale_text(x); };
  const EigengraspPlannerOptions& p = o.planner;
  std::string planner = "parent_steps=" + std::to_string(p.parent_steps) +
                        ",children_per_batch=" + std::to_string(p.children_per_batch) +
                        ",child_steps=" + std::to_string(p.child_steps) + ",seed_energy=" + num(p.seed_energy) +
                        ",max_seeds=" + std::to_string(p.max_seeds) + ",distance=" + num(p.distance) +
                        ",parent_restart=" + std::to_string(p.parent_restart) + ",child_quality=" +
                        (p.child_quality == ChildQuality::epsilon ? "epsilon" : "graspit") +
                        ",polish=" + (p.polish ? "1" : "0");
  if (p.polish) {
    planner += ",polish_algorithm=" + std::to_string(static_cast<int>(p.polish_options.algorithm)) +
               ",polish_evaluations=" + std::to_string(p.polish_options.max_evaluations) +
               ",polish_translation=" + num(p.polish_options.translation) +
               ",polish_rotation=" + num(p.polish_options.rotation) +
               ",polish_amplitude=" + num(p.polish_options.amplitude);
  }
  return {{"build.seed", std::to_string(o.seed)},
          {"build.grasps", std::to_string(o.grasps)},
          {"build.time_limit", num(o.time_limit)},
          {"build.planner", planner},
          {"build.graspable_range", num(o.range.min_radius) + "," + num(o.range.max_radius)},
          {"build.neighbours", std::to_string(o.neighbours)}};
}

/// A digest of the directory's models: names, relative paths and file digests in name order.
inline std::string models_digest(std::span<const PreparedModel> models) {
  std::uint64_t h = fnv1a_offset_basis;
  for (const PreparedModel& m : models) {
    const std::string line = m.file.name + '\n' + m.file.relative_path + '\n' + hex64(m.digest) + '\n';
    h = fnv1a(line, h);
  }
  return std::to_string(models.size()) + ":" + hex64(h);
}

inline std::string scaled_model_name(const std::string& model, double scale) {
  return model + "_" + scale_text(scale);
}

/// Prepares every model on `threads` threads (0: all cores), each with its own Zernike
/// scratch; results in `files` order, the error of the first bad model (in that order)
/// rethrown.
inline std::vector<PreparedModel> prepare_models(std::span<const ModelFile> files,
                                                 std::span<const double> scales, bool descriptors,
                                                 const GraspableRange& range, int threads) {
  return parallel_map(files.size(), threads, [] { return ZernikeScratch{}; },
                      [&](std::size_t i, ZernikeScratch& scratch) {
                        return prepare_model(files[i], scales, descriptors, scratch, range);
                      });
}

/// Zernike and same-class neighbour rows of every model (ids from `ids`, parallel to `models`).
inline void insert_neighbours(SqliteStore& store, std::span<const PreparedModel> models,
                              std::span<const std::int64_t> ids, int k) {
  const std::int64_t zernike = store.ensure_distance_function(
      "ZERNIKE", "L2 distance between order-20 3D Zernike descriptors (Novotni and Klein)");
  const std::int64_t psb = store.ensure_distance_function(
      "PSB", "same finest class of the models' .cla files, nearest Zernike descriptor first");
  if (models.empty()) return;
  ShapeIndex index(static_cast<std::size_t>(models.front().descriptor.size()));
  index.reserve(models.size());
  for (std::size_t i = 0; i < models.size(); ++i) index.add(ids[i], models[i].descriptor);
  std::map<std::int64_t, std::size_t> row_of;
  for (std::size_t i = 0; i < models.size(); ++i) row_of[ids[i]] = i;
  std::vector<NeighbourRecord> rows;
  for (std::size_t i = 0; i < models.size(); ++i) {
    const ExcludeIds self{ids[i]};
    rows.clear();
    for (const ShapeMatch& m : index.k_nearest(models[i].descriptor, static_cast<std::size_t>(k), self)) {
      rows.push_back({0, ids[i], m.id, zernike, m.distance});
    }
    store.replace_neighbours(ids[i], zernike, rows);
    rows.clear();
    if (!models[i].file.label.empty()) {
      const std::string& cls = models[i].file.label.front();
      const auto other_class = [&](std::int64_t id) {
        const PreparedModel& o = models[row_of.at(id)];
        return id == ids[i] || o.file.label.empty() || o.file.label.front() != cls;
      };
      for (const ShapeMatch& m : index.k_nearest(models[i].descriptor, static_cast<std::size_t>(k), other_class)) {
        rows.push_back({0, ids[i], m.id, psb, m.distance});
      }
    }
    store.replace_neighbours(ids[i], psb, rows);
  }
}

/// The record the store keeps of a prepared model.
inline OriginalModelRecord original_model_record(const PreparedModel& m) {
  OriginalModelRecord r;
  r.name = m.file.name;
  r.geometry_path = m.file.relative_path;
  r.label = m.file.label;
  r.rescale = m.rescale;
  r.approximate_radius = m.approximate_radius;
  r.center_of_mass = m.center_of_mass;
  r.principal_axes = m.principal_axes;
  r.descriptor.assign(m.descriptor.data(), m.descriptor.data() + m.descriptor.size());
  return r;
}

/// Whether `store` is new to the builder (true) or a build to resume. Throws `Error` for a
/// store with models but no build settings, or one built from another models directory
/// (`root`, absolute) or with other settings.
inline bool check_first_run_or_resume(const SqliteStore& store, const BuildOptions& options,
                                      const std::string& root) {
  const std::string db = store.path().string();
  const bool first = !store.meta("build.seed").has_value();
  if (first) {
    if (!store.original_models().empty()) {
      throw Error(db, "", "holds models but no build settings: not a database made by graspdb build");
    }
    return true;
  }
  const std::string stored_root = store.meta("model_root").value_or("");
  if (stored_root != root) {
    throw Error(db, "model_root",
                "was built from the models directory " + stored_root + ", not " + root +
                    " (build into a new database, or point --models at the original directory)");
  }
  for (const auto& [key, value] : build_settings(options)) {
    const std::string stored = store.meta(key).value_or("(none)");
    if (stored != value) {
      throw Error(db, key,
                  "was built with " + stored + ", this build asks for " + value +
                      " (a database keeps the settings of its first build)");
    }
  }
  return false;
}

/// Throws `Error` naming the first pending job that already has grasps (and how many more
/// there are): a state only a file not written by graspdb build can hold (a version-2 store's
/// schema refuses it), where running the job would store its grasps twice. The builder
/// refuses rather than delete grasps it did not store.
inline void check_no_pending_job_has_grasps(const SqliteStore& store) {
  const auto jobs = store.pending_jobs_with_grasps();
  if (jobs.empty()) return;
  const auto [job_id, grasps] = jobs.front();
  std::string job = "build job " + std::to_string(job_id);
  for (const BuildJobRecord& j : store.jobs()) {
    if (j.id != job_id) continue;
    const auto scaled = store.scaled_model(j.scaled_model_id);
    const auto hand = store.hand_name(j.hand_id);
    if (scaled && hand) job += " (" + scaled->name + ", " + *hand + ")";
  }
  throw Error(store.path().string(), job,
              "pending, yet " + std::to_string(grasps) + " grasp(s) of its scaled model and hand "
              "are stored" + (jobs.size() > 1 ? " (and " + std::to_string(jobs.size() - 1) +
                                                    " more such jobs)" : std::string()) +
                  ": running it would store them twice; graspdb build stores a job's grasps "
                  "only with its done mark, so this file was written by something else "
                  "(graspdb check --db FILE lists the problems)");
}

/// Throws `Error` when the models digest differs from the one the first build stored.
inline void check_models_unchanged(const SqliteStore& store, const std::string& digest,
                                   const std::string& root) {
  const std::string stored = store.meta("build.models_digest").value_or("(none)");
  if (stored != digest) {
    throw Error(store.path().string(), "build.models_digest",
                "the models directory " + root +
                    " changed since the first build (models added, removed or edited: digest " +
                    stored + " then, " + digest + " now)");
  }
}

/// The first run's rows: the original models, their neighbour rows and the meta values (the
/// models directory, the settings, the digest). Returns the model ids by name.
inline std::map<std::string, std::int64_t> insert_models(SqliteStore& store, const BuildOptions& options,
                                                         std::span<const PreparedModel> models,
                                                         const std::string& root, const std::string& digest) {
  std::map<std::string, std::int64_t> model_ids;
  std::vector<std::int64_t> ids;
  for (const PreparedModel& m : models) {
    ids.push_back(store.insert_original_model(original_model_record(m)));
    model_ids[m.file.name] = ids.back();
  }
  insert_neighbours(store, models, ids, options.neighbours);
  store.set_meta("model_root", root);
  for (const auto& [key, value] : build_settings(options)) store.set_meta(key, value);
  store.set_meta("build.models_digest", digest);
  return model_ids;
}

/// A resumed build's model ids by name.
inline std::map<std::string, std::int64_t> stored_model_ids(const SqliteStore& store) {
  std::map<std::string, std::int64_t> model_ids;
  for (const OriginalModelRecord& r : store.original_models()) model_ids[r.name] = r.id;
  return model_ids;
}

/// The scaled models, hands and pending jobs of the requested scales and hands that the store
/// does not hold yet (every shard's jobs: a shard only runs its own).
inline void insert_missing_jobs(SqliteStore& store, const BuildOptions& options,
                                std::span<const PreparedModel> models,
                                const std::map<std::string, std::int64_t>& model_ids) {
  std::map<std::pair<std::int64_t, double>, std::int64_t> scaled_ids;
  for (const ScaledModelRecord& s : store.scaled_models()) scaled_ids[{s.original_model_id, s.scale}] = s.id;
  std::map<std::string, std::int64_t> hand_ids;
  for (const std::string& h : options.hands) hand_ids[h] = store.ensure_hand(h);
  std::set<std::pair<std::int64_t, std::int64_t>> have_jobs;
  for (const BuildJobRecord& j : store.jobs()) have_jobs.insert({j.scaled_model_id, j.hand_id});
  for (const PreparedModel& m : models) {
    const std::int64_t model_id = model_ids.at(m.file.name);
    for (const auto& [scale, radius] : m.scaled_radii) {
      auto it = scaled_ids.find({model_id, scale});
      if (it == scaled_ids.end()) {
        ScaledModelRecord s;
        s.original_model_id = model_id;
        s.name = scaled_model_name(m.file.name, scale);
        s.scale = scale;
        s.approximate_radius = radius;
        it = scaled_ids.emplace(std::pair{model_id, scale}, store.insert_scaled_model(s)).first;
      }
      for (const std::string& h : options.hands) {
        if (have_jobs.count({it->second, hand_ids.at(h)})) continue;
        BuildJobRecord j;
        j.scaled_model_id = it->second;
        j.hand_id = hand_ids.at(h);
        j.seed = job_seed(options.seed, m.file.name, scale, h);
        store.insert_job(j);
      }
    }
  }
}

}  // namespace graspdb::detail
