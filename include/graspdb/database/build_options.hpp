#pragma once
/// \file
/// What `build_database` (`database/builder.hpp`) takes and reports: its settings and their
/// check, the hooks its observer receives with the job and progress counts, and the summary of
/// a call.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/build_jobs.hpp"
#include "graspdb/dataset/graspable_size.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/eigengrasp_planner.hpp"

namespace graspdb {

/// Settings of `build_database`.
struct BuildOptions {
  /// The models directory (`dataset/model_directory.hpp`).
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
  /// Jobs started and not yet committed (commits follow job order, so a finished job waits
  /// for the jobs before it).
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
  /// A job was handed to a worker (in job order).
  virtual void job_started(const BuildJob&, const BuildProgress&) {}
  /// After the job's grasps are committed (in job order).
  virtual void job_finished(const BuildJob&, const JobOutcome&, const BuildProgress&) {}
  /// Polled before the first job starts, then before each job on one thread or about ten times
  /// a second while jobs run on several: true stops taking jobs.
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

}  // namespace graspdb
