#pragma once
/// \file
/// The resumable batch builder behind `graspdb build` (Goldfeder et al., ICRA 2009, section
/// III: every model at four scales, the eigengrasp planner run for each hand until 15
/// form-closure grasps or a time limit). `build_database(options, store, observer)`:
///
/// - First run on an empty store: prepares every model of the directory
///   (`database/model_set.hpp`) before anything is written, so a malformed model aborts the
///   build with an error naming its file; then, in ONE transaction, inserts the original
///   models (rescale, radius, centre, axes, Zernike descriptor), their scaled versions, the
///   hands, the grasp source EIGENGRASPS, the neighbour tables (ZERNIKE: the `neighbours`
///   nearest by descriptor distance; PSB: the other models of the same finest class, nearest
///   by descriptor distance first, at most `neighbours`), the meta values (`model_root`, the
///   absolute models directory, and the build settings under `build.*`) and a pending job for
///   every (scaled model, hand): all jobs, every shard's; a shard only runs its own.
/// - A later run checks that the models directory, its files (names, paths, an FNV-1a digest
///   of their bytes) and the settings that shape the grasps (seed, grasps per job, time
///   limit, planner options, graspable range) are those of the first run, and throws `Error`
///   saying which differs otherwise. New hands or scales add their scaled models and jobs.
/// - Then it runs the pending jobs of its shard whose hand and scale are requested: `threads`
///   workers plan (`plan_eigengrasp` with one thread each: the parallelism is across jobs),
///   the calling thread alone writes, one `SqliteStore::complete_job` per job, which commits
///   the grasps and the done mark in one transaction. A build killed at any moment (SIGKILL
///   included) therefore loses at most the jobs that were running, which stay pending and run
///   again on the next call; no grasp is lost or stored twice.
///
/// Stopping: when `observer.stop_requested()` turns true, no further job starts; the running
/// jobs finish and are committed, then the call returns with `interrupted` set (a running
/// planner cannot be cut short; a caller that cannot wait may exit the process, which leaves
/// those jobs pending). The CLI maps SIGINT and SIGTERM to this flag, a second signal to an
/// immediate exit, and exits with status 130.
///
/// Determinism: a job's grasps depend on the build seed, the model's name, the scale, the
/// hand and the settings only (`database/build_jobs.hpp`), so a build is the same at any
/// thread count and a merge of its shards equals a single build; ids may differ, contents
/// compared by names do not. The exception is a job cut short by its time limit: what it
/// found by then depends on the machine's speed and load.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/build_jobs.hpp"
#include "graspdb/database/graspable_size.hpp"
#include "graspdb/database/model_set.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/eigengrasp_planner.hpp"
#include "graspdb/shape/shape_index.hpp"
#include "graspdb/shape/zernike.hpp"

namespace graspdb {

/// Settings of `build_database`.
struct BuildOptions {
  /// The models directory (`database/model_set.hpp`).
  std::filesystem::path models;
  /// Hand registry names (`hand/registry.hpp`).
  std::vector<std::string> hands{"barrett-metal", "barrett-rubber", "human"};
  /// Scales relative to the graspable size (the paper's four by default).
  std::vector<double> scales{database_scales.begin(), database_scales.end()};
  /// Form-closure grasps each job asks the planner for (the paper: 15).
  int grasps = 15;
  /// Wall-clock limit of each job, s (the paper: 20 minutes).
  double time_limit = 1200.0;
  /// Jobs planned in parallel; 0: `std::thread::hardware_concurrency()`.
  int threads = 0;
  /// The build seed (each job's seed is derived from it, `job_seed`).
  std::uint64_t seed = 1;
  /// The subset of jobs this call runs.
  Shard shard;
  /// Planner settings; `grasps`, `time_limit`, `seed` and `threads` are set per job from
  /// the fields above.
  EigengraspPlannerOptions planner;
  /// The graspable size models are rescaled into.
  GraspableRange range;
  /// Neighbours stored per model and distance function (the CGDB: 25).
  int neighbours = 25;
};

/// One job as the observer sees it.
struct BuildJob {
  std::int64_t job_id = 0;
  std::int64_t scaled_model_id = 0;
  std::int64_t hand_id = 0;
  std::string model;
  double scale = 1.0;
  std::string hand;
  std::uint64_t seed = 0;
};

/// What a finished job produced.
struct JobOutcome {
  std::int64_t grasps = 0;
  std::int64_t evaluations = 0;
  /// Wall time of the job (load, scale, plan), s.
  double seconds = 0.0;
  PlannerStatus status = PlannerStatus::found;
  /// The best epsilon among its grasps (0 without grasps).
  double best_epsilon = 0.0;
};

/// Counts at an observer callback.
struct BuildProgress {
  /// Jobs of this call's selection (its shard, hands and scales), done and pending.
  std::size_t total = 0;
  /// Of them, done (before this call or by it).
  std::size_t done = 0;
  /// Jobs running now.
  std::size_t running = 0;
  /// Jobs this call finished.
  std::size_t finished = 0;
  /// Grasps this call stored.
  std::int64_t grasps = 0;
  /// Seconds since this call started running jobs.
  double elapsed = 0.0;
  /// Jobs finished per second in this call (0 before the first).
  double rate = 0.0;
  /// Estimated seconds until the selection is done (infinity before the first job finishes).
  double eta = std::numeric_limits<double>::infinity();
};

/// Hooks of `build_database`, all called from its calling thread (never concurrently).
class BuildObserver {
 public:
  virtual ~BuildObserver() = default;
  /// The models are prepared and the jobs known: `models` in the directory, `jobs` in the
  /// database, `pending` of them to run in this call.
  virtual void prepared(std::size_t /*models*/, std::size_t /*jobs*/, std::size_t /*pending*/) {}
  virtual void job_started(const BuildJob&, const BuildProgress&) {}
  /// After the job's grasps are committed.
  virtual void job_finished(const BuildJob&, const JobOutcome&, const BuildProgress&) {}
  /// Polled before the first job starts and about ten times a second while jobs run: true
  /// stops taking jobs.
  virtual bool stop_requested() { return false; }
};

/// What a call did and the database's state after it.
struct BuildSummary {
  /// Jobs this call ran to completion.
  std::size_t jobs_run = 0;
  /// Jobs done and pending in the whole database (every shard's).
  std::size_t jobs_done = 0;
  std::size_t jobs_pending = 0;
  /// Grasps stored by this call, and in the database.
  std::int64_t grasps_run = 0;
  std::int64_t grasps = 0;
  /// Wall time of the call, s.
  double seconds = 0.0;
  /// The observer asked to stop before every job of the selection was done.
  bool interrupted = false;
};

/// Name of the grasp source the builder stores its grasps under.
inline constexpr std::string_view eigengrasp_source_name = "EIGENGRASPS";

namespace detail {

inline std::string hand_list() {
  std::string known;
  for (const std::string_view n : hand_names) known += (known.empty() ? "" : ", ") + std::string(n);
  return known;
}

}  // namespace detail

/// Throws `Error` for options `build_database` refuses: no hands or an unknown one (the
/// message lists the known hands), a hand or scale listed twice, no scales or one not positive
/// and finite, fewer than 1 grasp, a time limit not positive, negative threads or neighbours,
/// a shard outside 1 <= I <= N, a models path that is not a directory.
inline void check_build_options(const BuildOptions& o) {
  if (o.hands.empty()) throw Error("build options", "hands", "at least one hand is needed");
  std::set<std::string> hands;
  for (const std::string& h : o.hands) {
    if (!is_hand_name(h)) {
      throw Error("hand '" + h + "'", "hands", "unknown hand; known hands: " + detail::hand_list());
    }
    if (!hands.insert(h).second) throw Error("hand '" + h + "'", "hands", "listed twice");
  }
  if (o.scales.empty()) throw Error("build options", "scales", "at least one scale is needed");
  std::set<double> scales;
  for (const double s : o.scales) {
    if (!(std::isfinite(s) && s > 0.0)) {
      throw Error("scale " + scale_text(s), "scales", "must be positive and finite");
    }
    if (!scales.insert(s).second) throw Error("scale " + scale_text(s), "scales", "listed twice");
  }
  if (o.grasps < 1) throw Error("build options", "grasps", "must be at least 1");
  if (!(o.time_limit > 0.0)) throw Error("build options", "time limit", "must be positive");
  if (o.threads < 0) throw Error("build options", "threads", "must be non-negative (0: all cores)");
  if (o.neighbours < 0) throw Error("build options", "neighbours", "must be non-negative");
  check_shard(o.shard);
  std::error_code ec;
  if (!std::filesystem::is_directory(o.models, ec)) {
    throw Error(o.models.string(), "", "the models directory does not exist or is not a directory");
  }
}

namespace detail {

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

inline std::string hex64(std::uint64_t x) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, x >>= 4) s[static_cast<std::size_t>(i)] = digits[x & 15];
  return s;
}

/// A digest of the directory's models: names, relative paths and file digests in name order.
inline std::string models_digest(std::span<const PreparedModel> models) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const PreparedModel& m : models) {
    const std::string line = m.file.name + '\n' + m.file.relative_path + '\n' + hex64(m.digest) + '\n';
    h = fnv1a(std::span<const char>(line.data(), line.size()), h);
  }
  return std::to_string(models.size()) + ":" + hex64(h);
}

inline std::string scaled_model_name(const std::string& model, double scale) {
  return model + "_" + scale_text(scale);
}

/// Prepares every model on `threads` workers; results in `files` order, the first error (in
/// that order) rethrown after all workers end.
inline std::vector<PreparedModel> prepare_models(std::span<const ModelFile> files,
                                                 std::span<const double> scales, bool descriptors,
                                                 const GraspableRange& range, int threads) {
  std::vector<PreparedModel> out(files.size());
  std::vector<std::exception_ptr> errors(files.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    ZernikeScratch scratch;
    for (std::size_t i = next++; i < files.size(); i = next++) {
      try {
        out[i] = prepare_model(files[i], scales, descriptors, scratch, range);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  const int workers = std::max(1, std::min<int>(threads, static_cast<int>(files.size())));
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return out;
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
    if (!models[i].file.tags.empty()) {
      const std::string& cls = models[i].file.tags.front();
      const auto other_class = [&](std::int64_t id) {
        const PreparedModel& o = models[row_of.at(id)];
        return id == ids[i] || o.file.tags.empty() || o.file.tags.front() != cls;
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
  r.tags = m.file.tags;
  r.rescale = m.rescale;
  r.approximate_radius = m.approximate_radius;
  r.center_of_mass = m.center_of_mass;
  r.principal_axes = m.principal_axes;
  r.descriptor.assign(m.descriptor.data(), m.descriptor.data() + m.descriptor.size());
  return r;
}

/// A job as the workers see it.
struct RunnableJob {
  BuildJob job;
  std::filesystem::path mesh;
  double rescale = 1.0;
};

}  // namespace detail

/// Builds or resumes the database in `store` (see the file comment). Throws `Error` for
/// invalid options, a models directory with a problem (`find_models`, `prepare_model`), a
/// store built with other settings or from another directory, or a job whose planner fails
/// (after the running jobs end; the finished ones are committed).
inline BuildSummary build_database(const BuildOptions& options, SqliteStore& store,
                                   BuildObserver& observer) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  check_build_options(options);
  const int threads = options.threads > 0
                          ? options.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::vector<ModelFile> files = find_models(options.models);
  const std::string root = std::filesystem::absolute(options.models).lexically_normal().string();
  const std::string db = store.path().string();

  // First run or resume: the settings and the models must match the first run's.
  const std::optional<std::string> stored_seed = store.meta("build.seed");
  const bool first = !stored_seed.has_value();
  if (first && !store.original_models().empty()) {
    throw Error(db, "", "holds models but no build settings: not a database made by graspdb build");
  }
  if (!first) {
    const std::string stored_root = store.meta("model_root").value_or("");
    if (stored_root != root) {
      throw Error(db, "model_root",
                  "was built from the models directory " + stored_root + ", not " + root +
                      " (build into a new database, or point --models at the original directory)");
    }
    for (const auto& [key, value] : detail::build_settings(options)) {
      const std::string stored = store.meta(key).value_or("(none)");
      if (stored != value) {
        throw Error(db, key,
                    "was built with " + stored + ", this build asks for " + value +
                        " (a database keeps the settings of its first build)");
      }
    }
  }
  // Descriptors are needed for the neighbour table only, on the first run.
  const std::vector<PreparedModel> models =
      detail::prepare_models(files, options.scales, first, options.range, threads);
  const std::string digest = detail::models_digest(models);
  if (!first) {
    const std::string stored = store.meta("build.models_digest").value_or("(none)");
    if (stored != digest) {
      throw Error(db, "build.models_digest",
                  "the models directory " + root +
                      " changed since the first build (models added, removed or edited: digest " +
                      stored + " then, " + digest + " now)");
    }
  }

  // Rows: models, scaled models, hands, source, neighbours, meta, jobs; one transaction.
  {
    auto transaction = store.transaction();
    std::map<std::string, std::int64_t> model_ids;
    if (first) {
      std::vector<std::int64_t> ids;
      for (const PreparedModel& m : models) {
        ids.push_back(store.insert_original_model(detail::original_model_record(m)));
        model_ids[m.file.name] = ids.back();
      }
      detail::insert_neighbours(store, models, ids, options.neighbours);
      store.set_meta("model_root", root);
      for (const auto& [key, value] : detail::build_settings(options)) store.set_meta(key, value);
      store.set_meta("build.models_digest", digest);
    } else {
      for (const OriginalModelRecord& r : store.original_models()) model_ids[r.name] = r.id;
    }
    store.ensure_grasp_source(std::string(eigengrasp_source_name),
                              "graspdb's eigengrasp planner (planner/eigengrasp_planner.hpp)");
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
          s.name = detail::scaled_model_name(m.file.name, scale);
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
    transaction.commit();
  }

  // The jobs of this call: this shard's pending ones of the requested hands and scales.
  std::map<std::int64_t, std::string> model_name;
  std::map<std::string, const PreparedModel*> prepared;
  for (const PreparedModel& m : models) prepared[m.file.name] = &m;
  for (const OriginalModelRecord& r : store.original_models()) model_name[r.id] = r.name;
  std::map<std::int64_t, ScaledModelRecord> scaled;
  for (const ScaledModelRecord& s : store.scaled_models()) scaled[s.id] = s;
  std::map<std::int64_t, std::string> hand_name;
  for (const HandRecord& h : store.hands()) hand_name[h.id] = h.name;
  std::int64_t source_id = 0;
  for (const GraspSourceRecord& s : store.grasp_sources()) {
    if (s.name == eigengrasp_source_name) source_id = s.id;
  }
  const std::vector<BuildJobRecord> all_jobs = store.jobs();
  std::vector<JobKey> keys;
  keys.reserve(all_jobs.size());
  for (const BuildJobRecord& j : all_jobs) {
    const ScaledModelRecord& s = scaled.at(j.scaled_model_id);
    keys.push_back({model_name.at(s.original_model_id), s.scale, hand_name.at(j.hand_id)});
  }
  const std::set<std::string> want_hands(options.hands.begin(), options.hands.end());
  const std::set<double> want_scales(options.scales.begin(), options.scales.end());
  const std::vector<std::size_t> order = sort_jobs(keys);
  std::vector<detail::RunnableJob> queue;
  BuildProgress progress;
  for (std::size_t position = 0; position < order.size(); ++position) {
    const BuildJobRecord& j = all_jobs[order[position]];
    const JobKey& key = keys[order[position]];
    if (!options.shard.contains(position) || !want_hands.count(key.hand) || !want_scales.count(key.scale)) {
      continue;
    }
    ++progress.total;
    if (j.status == JobStatus::done) {
      ++progress.done;
      continue;
    }
    const PreparedModel& m = *prepared.at(key.model);
    queue.push_back({{j.id, j.scaled_model_id, j.hand_id, key.model, key.scale, key.hand, j.seed},
                     m.file.path, m.rescale});
  }
  observer.prepared(models.size(), all_jobs.size(), queue.size());

  // Workers plan; this thread writes. Events pass through one mutex-guarded queue.
  struct Event {
    std::size_t index = 0;
    bool finished = false;
    std::vector<GraspRecord> grasps;
    JobOutcome outcome;
    std::exception_ptr error;
  };
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<Event> events;
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> next{0};
  int exited = 0;  // workers that took their last job, guarded by `mutex`
  const auto work = [&] {
    while (!stop.load()) {
      const std::size_t i = next++;
      if (i >= queue.size()) break;
      const detail::RunnableJob& r = queue[i];
      {
        std::lock_guard lock(mutex);
        events.push_back({i, false, {}, {}, {}});
      }
      wake.notify_one();
      Event done{i, true, {}, {}, {}};
      try {
        const auto job_start = Clock::now();
        const Object object(scaled_model_mesh(load_mesh(r.mesh), r.rescale, r.job.scale),
                            r.job.model + " at " + scale_text(r.job.scale));
        EigengraspPlannerOptions p = options.planner;
        p.grasps = options.grasps;
        p.time_limit = options.time_limit;
        p.seed = r.job.seed;
        p.threads = 1;
        const EigengraspPlannerResult result =
            with_hand(r.job.hand, [&](const auto& hand) { return plan_eigengrasp(hand, object, p); });
        done.outcome.seconds = since(job_start);
        done.outcome.grasps = static_cast<std::int64_t>(result.grasps.size());
        done.outcome.evaluations = result.evaluations + result.polish_evaluations;
        done.outcome.status = result.status;
        for (const Grasp& g : result.grasps) {
          done.outcome.best_epsilon = std::max(done.outcome.best_epsilon, g.epsilon);
          done.grasps.push_back({0, r.job.scaled_model_id, r.job.hand_id, source_id, g});
        }
      } catch (...) {
        done.error = std::current_exception();
        stop = true;
      }
      {
        std::lock_guard lock(mutex);
        events.push_back(std::move(done));
      }
      wake.notify_one();
    }
    {
      std::lock_guard lock(mutex);
      ++exited;
    }
    wake.notify_one();
  };
  BuildSummary summary;
  const auto run_start = Clock::now();
  std::exception_ptr failure;
  // A stop asked for while the models were prepared starts no job.
  if (!queue.empty() && observer.stop_requested()) {
    stop = true;
    summary.interrupted = true;
  }
  const int workers = summary.interrupted ? 0 : std::min<int>(threads, static_cast<int>(queue.size()));
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(std::max(0, workers)));
  try {
    for (int t = 0; t < workers; ++t) pool.emplace_back(work);
  } catch (...) {
    stop = true;
    for (std::thread& t : pool) t.join();
    throw;
  }
  std::size_t started = 0, ended = 0;
  const auto update = [&] {
    progress.elapsed = since(run_start);
    progress.running = started - ended;
    progress.finished = summary.jobs_run;
    progress.grasps = summary.grasps_run;
    progress.rate = progress.elapsed > 0.0 ? static_cast<double>(summary.jobs_run) / progress.elapsed : 0.0;
    progress.eta = progress.rate > 0.0 ? static_cast<double>(progress.total - progress.done) / progress.rate
                                       : std::numeric_limits<double>::infinity();
  };
  // Until every worker has exited and its events are handled.
  while (true) {
    std::unique_lock lock(mutex);
    wake.wait_for(lock, std::chrono::milliseconds(100), [&] { return !events.empty(); });
    std::deque<Event> batch;
    batch.swap(events);
    lock.unlock();
    for (Event& e : batch) {
      const BuildJob& job = queue[e.index].job;
      if (!e.finished) {
        ++started;
        update();
        observer.job_started(job, progress);
        continue;
      }
      ++ended;
      if (e.error) {
        if (!failure) failure = e.error;
        continue;
      }
      if (failure) continue;  // the build is failing: keep the store as it is
      try {
        store.complete_job(job.job_id, e.outcome.seconds, e.outcome.evaluations, e.grasps);
      } catch (...) {
        failure = std::current_exception();
        stop = true;
        continue;
      }
      ++summary.jobs_run;
      ++progress.done;
      summary.grasps_run += e.outcome.grasps;
      update();
      observer.job_finished(job, e.outcome, progress);
    }
    if (!stop && observer.stop_requested()) {
      stop = true;
      summary.interrupted = true;
    }
    std::lock_guard guard(mutex);
    if (exited == workers && events.empty()) break;
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (summary.interrupted && progress.done == progress.total) summary.interrupted = false;

  const SqliteStore::Counts counts = store.counts();
  summary.jobs_done = static_cast<std::size_t>(counts.jobs_done);
  summary.jobs_pending = static_cast<std::size_t>(counts.jobs_pending);
  summary.grasps = counts.grasps;
  summary.seconds = since(start);
  return summary;
}

}  // namespace graspdb
