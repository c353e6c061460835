#pragma once
/// \file
/// The stages of `build_database` that run jobs: the selection of this call's jobs, one job
/// (load, scale, plan), and the run itself, where worker threads plan and the calling thread
/// alone writes to the store and talks to the observer.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <stop_token>
#include <string>
#include <vector>

#include "graspdb/core/parallel.hpp"
#include "graspdb/database/build_jobs.hpp"
#include "graspdb/database/build_options.hpp"
#include "graspdb/database/prepared_model.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/eigengrasp_planner.hpp"

namespace graspdb::detail {

/// A job as the workers see it.
struct RunnableJob {
  BuildJob job;
  std::filesystem::path mesh;
  double rescale = 1.0;
};

/// The jobs of one call and the counts its observer starts from.
struct JobSelection {
  /// This shard's pending jobs of the requested hands and scales, in `sort_jobs` order.
  std::vector<RunnableJob> queue;
  /// `total` and `done` of the selection.
  BuildProgress progress;
  /// Jobs in the database, every shard's.
  std::size_t jobs_in_database = 0;
  /// The grasp source the grasps are stored under.
  std::int64_t source_id = 0;
};

/// Selects this call's jobs from the store's (`models` give each job's file and rescale).
inline JobSelection select_jobs(const SqliteStore& store, const BuildOptions& options,
                                std::span<const PreparedModel> models) {
  std::map<std::string, const PreparedModel*> prepared;
  for (const PreparedModel& m : models) prepared[m.file.name] = &m;
  std::map<std::int64_t, std::string> model_name;
  for (const OriginalModelRecord& r : store.original_models()) model_name[r.id] = r.name;
  std::map<std::int64_t, ScaledModelRecord> scaled;
  for (const ScaledModelRecord& s : store.scaled_models()) scaled[s.id] = s;
  std::map<std::int64_t, std::string> hand_name;
  for (const HandRecord& h : store.hands()) hand_name[h.id] = h.name;
  JobSelection selection;
  for (const GraspSourceRecord& s : store.grasp_sources()) {
    if (s.name == eigengrasp_source_name) selection.source_id = s.id;
  }
  const std::vector<BuildJobRecord> all_jobs = store.jobs();
  selection.jobs_in_database = all_jobs.size();
  std::vector<JobKey> keys;
  keys.reserve(all_jobs.size());
  for (const BuildJobRecord& j : all_jobs) {
    const ScaledModelRecord& s = scaled.at(j.scaled_model_id);
    keys.push_back({model_name.at(s.original_model_id), s.scale, hand_name.at(j.hand_id)});
  }
  const std::set<std::string> want_hands(options.hands.begin(), options.hands.end());
  const std::set<double> want_scales(options.scales.begin(), options.scales.end());
  const std::vector<std::size_t> order = sort_jobs(keys);
  for (std::size_t position = 0; position < order.size(); ++position) {
    const BuildJobRecord& j = all_jobs[order[position]];
    const JobKey& key = keys[order[position]];
    if (!options.shard.contains(position) || !want_hands.count(key.hand) || !want_scales.count(key.scale)) {
      continue;
    }
    ++selection.progress.total;
    if (j.status == JobStatus::done) {
      ++selection.progress.done;
      continue;
    }
    const PreparedModel& m = *prepared.at(key.model);
    selection.queue.push_back({{j.id, j.scaled_model_id, j.hand_id, key.model, key.scale, key.hand, j.seed},
                               m.file.path, m.rescale});
  }
  return selection;
}

/// A planned job, ready to commit.
struct PlannedJob {
  std::vector<GraspRecord> grasps;
  JobOutcome outcome;
};

/// One job: loads and scales its mesh and runs the eigengrasp planner on one thread (the
/// parallelism is across jobs).
inline PlannedJob plan_job(const RunnableJob& r, const BuildOptions& options, std::int64_t source_id) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const Object object(scaled_model_mesh(load_mesh(r.mesh), r.rescale, r.job.scale),
                      r.job.model + " at " + scale_text(r.job.scale));
  EigengraspPlannerOptions p = options.planner;
  p.grasps = options.grasps;
  p.time_limit = options.time_limit;
  p.seed = r.job.seed;
  p.threads = 1;
  const EigengraspPlannerResult result =
      with_hand(r.job.hand, [&](const auto& hand) { return plan_eigengrasp(hand, object, p); });
  PlannedJob planned;
  planned.outcome.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  planned.outcome.grasps = static_cast<std::int64_t>(result.grasps.size());
  planned.outcome.evaluations = result.evaluations + result.polish_evaluations;
  planned.outcome.status = result.status;
  for (const Grasp& g : result.grasps) {
    planned.outcome.best_epsilon = std::max(planned.outcome.best_epsilon, g.epsilon);
    planned.grasps.push_back({0, r.job.scaled_model_id, r.job.hand_id, source_id, g});
  }
  return planned;
}

/// Runs the selected jobs on `options.threads` workers (`parallel_consume`): the calling
/// thread tells the observer each start, commits each job in job order (one
/// `SqliteStore::complete_job` transaction) and then tells the observer, and polls its stop
/// request. Adds to `summary` the jobs run and grasps stored, and whether a stop cut the
/// selection short.
inline void run_jobs(const JobSelection& selection, const BuildOptions& options, SqliteStore& store,
                     BuildObserver& observer, BuildSummary& summary) {
  using Clock = std::chrono::steady_clock;
  const std::vector<RunnableJob>& queue = selection.queue;
  BuildProgress progress = selection.progress;
  const auto run_start = Clock::now();
  std::size_t started = 0;
  const auto update = [&] {
    progress.elapsed = std::chrono::duration<double>(Clock::now() - run_start).count();
    progress.running = started - summary.jobs_run;
    progress.finished = summary.jobs_run;
    progress.grasps = summary.grasps_run;
    progress.rate = progress.elapsed > 0.0 ? static_cast<double>(summary.jobs_run) / progress.elapsed : 0.0;
    progress.eta = progress.rate > 0.0 ? static_cast<double>(progress.total - progress.done) / progress.rate
                                       : std::numeric_limits<double>::infinity();
  };
  std::stop_source stop;
  ConsumerHooks hooks;
  hooks.stop = stop.get_token();
  hooks.poll = [&] {
    if (!stop.stop_requested() && observer.stop_requested()) {
      stop.request_stop();
      summary.interrupted = true;
    }
  };
  hooks.started = [&](std::size_t i) {
    ++started;
    update();
    observer.job_started(queue[i].job, progress);
  };
  const auto commit = [&](std::size_t i, PlannedJob&& planned) {
    const BuildJob& job = queue[i].job;
    store.complete_job(job.job_id, planned.outcome.seconds, planned.outcome.evaluations, planned.grasps);
    ++summary.jobs_run;
    ++progress.done;
    summary.grasps_run += planned.outcome.grasps;
    update();
    observer.job_finished(job, planned.outcome, progress);
  };
  (void)parallel_consume(
      queue.size(), options.threads, no_scratch,
      [&](std::size_t i, NoScratch&) { return plan_job(queue[i], options, selection.source_id); }, commit,
      hooks);
  if (summary.interrupted && progress.done == progress.total) summary.interrupted = false;
}

}  // namespace graspdb::detail
